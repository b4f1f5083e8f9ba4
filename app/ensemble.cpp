#include "app/ensemble.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "common/error.hpp"
#include "scene/scene.hpp"

extern char** environ;

namespace riprap::app {

std::filesystem::path self_path() {
  return std::filesystem::read_symlink("/proc/self/exe");
}

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+@%") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::string> member_arguments(const EnsembleOptions& o, const EnsembleMember& m) {
  std::vector<std::string> a{"run", std::filesystem::absolute(o.scene).string(), "--out",
                             (std::filesystem::absolute(o.out) / m.folder).string(), "--quiet"};
  for (const auto& s : o.overrides) {
    a.push_back("--set");
    a.push_back(s);
  }
  for (const auto& s : m.sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

namespace {

pid_t spawn(const std::filesystem::path& exe, const std::vector<std::string>& args,
            const std::filesystem::path& log) {
  std::vector<std::string> all{exe.string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0)
    throw std::runtime_error("cannot start " + exe.string() + " (errno " + std::to_string(rc) +
                             ")");
  return pid;
}

}  // namespace

std::string pin_auto_coupling(const std::filesystem::path& scene,
                              const std::vector<std::string>& overrides,
                              std::vector<EnsembleMember>& members, const char* command) {
  const scene::Scene sc = scene::load_scene_file(scene, overrides);
  if (sc.fluid.coupling != coupling::CouplingRequest::automatic) return "";
  for (const auto& m : members)
    for (const auto& s : m.sets)
      if (s.rfind("fluid.coupling=", 0) == 0) return "";  // the members choose it themselves
  for (auto& m : members) m.sets.push_back("fluid.coupling=one_way");
  const scene::CouplingDecision d = scene::decide_coupling(sc, scene::make_stones(sc));
  if (!d.two_way) return "";
  return std::string(
             "fluid.coupling auto: the members run one_way, the ensemble tier, although "
             "the scene's criterion asks for two_way (") +
         d.reason + "); `riprap run` on the scene gives the coupled result, `--set " +
         "fluid.coupling=two_way` runs every member two-way (riprap " + command + ")";
}

std::vector<int> run_members(const EnsembleOptions& o, const std::vector<EnsembleMember>& members) {
  const std::filesystem::path exe = self_path();
  const int jobs =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Members run side by side: one thread each, so `jobs` members use `jobs` cores.
  setenv("OMP_NUM_THREADS", "1", 1);
  std::vector<int> codes(members.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  while (done < members.size()) {
    while (next < members.size() && static_cast<int>(running.size()) < jobs) {
      const EnsembleMember& m = members[next];
      const std::filesystem::path dir = std::filesystem::absolute(o.out) / m.folder;
      std::filesystem::create_directories(dir.parent_path());
      running[spawn(exe, member_arguments(o, m), dir.string() + ".log")] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed while running the members");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t k = it->second;
    codes[k] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    running.erase(it);
    ++done;
    if (!o.quiet)
      std::fprintf(stderr, "riprap: %s %s (%zu/%zu)\n", members[k].folder.c_str(),
                   codes[k] == 0 ? "done" : "FAILED, see its .log", done, members.size());
  }
  return codes;
}

std::vector<std::filesystem::path> emit_slurm(const EnsembleOptions& o, const std::string& name,
                                              const std::vector<EnsembleMember>& members,
                                              const std::vector<std::string>& gather_args) {
  const std::filesystem::path out = std::filesystem::absolute(o.out);
  std::filesystem::create_directories(out);
  const std::string exe = shell_quote(self_path().string());
  std::ostringstream a;
  a << "#!/bin/bash\n"
    << "# riprap " << name << ": one Slurm array task per member (" << members.size()
    << " members). Submit:\n"
    << "#   jid=$(sbatch --parsable " << shell_quote((out / (name + ".sbatch")).string()) << ")\n"
    << "#   sbatch --dependency=afterok:$jid "
    << shell_quote((out / (name + "-gather.sbatch")).string()) << "\n"
    << "# Locally (what tests/turbulence does): SRUN= SLURM_ARRAY_TASK_ID=k bash " << name
    << ".sbatch\n"
    << "#SBATCH --job-name=riprap-" << name << "\n"
    << "#SBATCH --array=0-" << (members.empty() ? 0 : members.size() - 1) << "\n"
    << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (out / "slurm-%A_%a.log").string() << "\n"
    << "set -euo pipefail\n"
    << "RIPRAP=${RIPRAP:-" << exe << "}\n"
    << "SRUN=${SRUN-srun}\n"
    << "export OMP_NUM_THREADS=1\n"
    << "case \"${SLURM_ARRAY_TASK_ID:?not an array task}\" in\n";
  for (std::size_t k = 0; k < members.size(); ++k) {
    a << "  " << k << ") $SRUN \"$RIPRAP\"";
    for (const auto& w : member_arguments(o, members[k])) a << ' ' << shell_quote(w);
    a << " ;;\n";
  }
  a << "  *) echo \"no member $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  std::ostringstream g;
  g << "#!/bin/bash\n# riprap " << name << ": the aggregate of the members (after the array).\n"
    << "#SBATCH --job-name=riprap-" << name << "-gather\n#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << (out / "slurm-gather-%j.log").string() << "\n"
    << "set -euo pipefail\nRIPRAP=${RIPRAP:-" << exe << "}\n\"$RIPRAP\"";
  for (const auto& w : gather_args) g << ' ' << shell_quote(w);
  g << "\n";
  const std::filesystem::path pa = out / (name + ".sbatch"), pg = out / (name + "-gather.sbatch");
  write_text_atomic(pa, a.str());
  write_text_atomic(pg, g.str());
  return {pa, pg};
}

io::OrderedJson read_member_summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in)
    throw InputError(dir.string(), "no summary.json",
                     "a finished member run (see its .log; rerun the member's command)");
  return io::OrderedJson::parse(in);
}

}  // namespace riprap::app
