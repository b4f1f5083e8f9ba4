// Restart through the CLI (issue 5 acceptance): a run to the end vs the same run SIGKILLed at a
// random time after a checkpoint and continued with `riprap resume DIR`: identical summary.json
// (outside "wall_time"), results.h5 datasets and VTK files, bit for bit. On the DEM path the
// newest checkpoint is also cut short before the resume, which must detect it and use the
// previous one. A two-way run (grid flow, its files and the coupler's state) is killed after a
// checkpoint with sleeping stones. `resume` on a finished run or a folder that is no run fails
// with a clear error.
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const std::string kPaper = RIPRAP_SOURCE_DIR "/samples/paper-2.00.json";

std::vector<std::string> point_args() {
  // The 277-stone paper case on small steps (about 0.5 s of work): long enough to be killed.
  // (contact.model set explicitly: the default may change to DEM contacts; one-way pinned: the
  // bag is a cloud, which auto runs two-way).
  return {"--set", "contact.model=none",    "--set", "time.relaxation_fraction=0.002",
          "--set", "fluid.coupling=one_way"};
}

std::vector<std::string> dem_args(const char* coupling = "fluid.coupling=one_way") {
  // 40 stones dropped as a bag onto the bed with Hertz-Mindlin contacts: they pile up.
  return {"--set",
          coupling,
          "--set",
          "contact.model=hertz_mindlin",
          "--set",
          R"(stones.gradation.table=[{"diameter":0.3,"count":30},{"diameter":0.5,"count":10}])",
          "--set",
          "water.depth=2.5",
          "--set",
          "release.position=[2,5,1.6]",
          "--set",
          "current.mean_speed=0.5",
          "--set",
          "time.end=2.5"};
}

fs::path scratch(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("riprap_restart_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// Starts the riprap binary with args, output to log; returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{RIPRAP_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

std::string text_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Exit {
  int code = -1;
  std::string output;
};

Exit run_cli(const std::vector<std::string>& args, const fs::path& log) {
  int status = 0;
  ::waitpid(spawn(args, log), &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text_of(log)};
}

std::size_t checkpoints_in(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "checkpoint", ec))
    n += e.path().extension() == ".rrck";
  return n;
}

/// Sequence number of the newest checkpoint on disk (0: none). With a checkpoint every frame,
/// checkpoint k holds frames 0..k.
unsigned newest_checkpoint(const fs::path& dir) {
  unsigned seq = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "checkpoint", ec)) {
    const std::string f = e.path().filename().string();
    if (e.path().extension() == ".rrck" && f.rfind("checkpoint_", 0) == 0)
      seq = std::max(seq, static_cast<unsigned>(std::stoul(f.substr(11, 6))));
  }
  return seq;
}

/// Runs with a checkpoint every frame and SIGKILLs it at a random time after checkpoint
/// `armed_at` (and at least two) exist. Returns false if the run ended before the kill landed.
bool run_and_kill(const std::vector<std::string>& args, const fs::path& out, unsigned armed_at,
                  std::mt19937& rng, int max_delay_ms) {
  std::vector<std::string> a{
      "run", kPaper, "--out", out.string(), "--quiet", "--checkpoint-every", "1frame"};
  a.insert(a.end(), args.begin(), args.end());
  const pid_t pid = spawn(a, out.string() + ".log");
  int status = 0;
  while (checkpoints_in(out) < 2 || newest_checkpoint(out) < armed_at) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const int delay = std::uniform_int_distribution<int>(0, max_delay_ms)(rng);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  const bool killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  std::cerr << "killed after " << delay << " ms: " << (killed ? "yes" : "no (run had ended)")
            << ", " << checkpoints_in(out) << " checkpoints on disk\n";
  return killed;
}

nlohmann::ordered_json summary_without_wall_time(const fs::path& dir) {
  auto j = nlohmann::ordered_json::parse(text_of(dir / "summary.json"));
  EXPECT_TRUE(j.contains("wall_time"));
  j.erase("wall_time");  // every wall-clock figure (two-way's fluid, DEM and companion too)
  return j;
}

/// Raw bytes of an HDF5 dataset in its native type.
std::string dataset_bytes(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (d < 0) return "<missing>";
  const hid_t ft = H5Dget_type(d);
  const hid_t mt = H5Tget_native_type(ft, H5T_DIR_ASCEND);
  const hid_t sp = H5Dget_space(d);
  std::string buf(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)) * H5Tget_size(mt),
                  '\0');
  if (!buf.empty()) H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
  H5Sclose(sp);
  H5Tclose(mt);
  H5Tclose(ft);
  H5Dclose(d);
  return buf;
}

void expect_same_results_h5(const fs::path& a, const fs::path& b, bool flow = false) {
  const hid_t fa = H5Fopen(a.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t fb = H5Fopen(b.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(fa, 0) << a;
  ASSERT_GE(fb, 0) << b;
  for (const char* ds : {"stones/id",
                         "stones/class",
                         "stones/diameter",
                         "stones/mass",
                         "stones/density",
                         "stones/status",
                         "stones/steps",
                         "stones/release_time",
                         "stones/release_point",
                         "stones/entry_time",
                         "stones/entry_point",
                         "stones/landing_time",
                         "stones/landing_point",
                         "stones/landing_velocity",
                         "stones/rest_time",
                         "stones/exit_time",
                         "stones/exit_point",
                         "history/time",
                         "history/position",
                         "history/velocity",
                         "history/angular_velocity",
                         "history/fluid_force",
                         "history/contact_force",
                         "history/status"}) {
    const std::string x = dataset_bytes(fa, ds), y = dataset_bytes(fb, ds);
    EXPECT_GT(x.size(), 0u) << ds;
    EXPECT_TRUE(x == y) << "results.h5 dataset " << ds << " differs";
  }
  if (flow) {  // two-way: the grid flow (planes rebuilt from the frame log, the last field)
    for (const std::string plane : {"mid_depth", "near_bed", "centreline", "stone_plane"})
      for (const char* field : {"velocity", "pressure", "fluid_fraction", "solid_velocity"}) {
        const std::string ds = "flow/" + plane + "/" + field;
        const std::string x = dataset_bytes(fa, ds), y = dataset_bytes(fb, ds);
        EXPECT_GT(x.size(), 0u) << ds;
        EXPECT_TRUE(x == y) << "results.h5 dataset " << ds << " differs";
      }
    for (const char* ds : {"flow/time", "flow/stone_plane/y", "flow/last/velocity",
                           "flow/last/pressure", "flow/last/fluid_fraction"}) {
      const std::string x = dataset_bytes(fa, ds), y = dataset_bytes(fb, ds);
      EXPECT_GT(x.size(), 0u) << ds;
      EXPECT_TRUE(x == y) << "results.h5 dataset " << ds << " differs";
    }
  }
  const hid_t ga = H5Gopen2(fa, "run", H5P_DEFAULT), gb = H5Gopen2(fb, "run", H5P_DEFAULT);
  for (const char* name : {"steps", "simulated_time", "frames", "stones", "frame_interval"}) {
    std::array<char, 8> va{}, vb{};
    const hid_t aa = H5Aopen(ga, name, H5P_DEFAULT), ab = H5Aopen(gb, name, H5P_DEFAULT);
    const hid_t t = H5Aget_type(aa);
    H5Aread(aa, t, va.data());
    H5Aread(ab, t, vb.data());
    EXPECT_EQ(va, vb) << "/run/" << name;
    H5Tclose(t);
    H5Aclose(aa);
    H5Aclose(ab);
  }
  H5Gclose(ga);
  H5Gclose(gb);
  H5Fclose(fa);
  H5Fclose(fb);
}

void expect_same_vtk(const fs::path& a, const fs::path& b) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(a / "vtk")) {
    const fs::path other = b / "vtk" / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_TRUE(text_of(e.path()) == text_of(other)) << e.path().filename() << " differs";
    ++n;
  }
  std::size_t m = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(b / "vtk")) ++m;
  EXPECT_EQ(n, m) << "the resumed run's vtk/ holds other files";
  EXPECT_GT(n, 10u);
}

/// The whole acceptance check for one scene; `cut_newest`: truncate the newest checkpoint before
/// resuming (a write cut short), which must make resume fall back to the previous one.
void check_kill_and_resume(const std::string& tag, const std::vector<std::string>& args,
                           unsigned armed_at, bool cut_newest, int max_delay_ms = 300,
                           bool flow = false) {
  const fs::path ref = scratch(tag + "_ref"), out = scratch(tag + "_killed");
  std::vector<std::string> a{"run", kPaper, "--out", ref.string(), "--quiet"};
  a.insert(a.end(), args.begin(), args.end());
  const Exit r = run_cli(a, ref.string() + ".log");
  ASSERT_EQ(r.code, 0) << r.output;

  std::random_device seed;
  std::mt19937 rng(seed());
  bool killed = false;
  for (int attempt = 0, delay = max_delay_ms; attempt < 4 && !killed; ++attempt, delay /= 4)
    killed = run_and_kill(args, out, armed_at, rng, delay);
  ASSERT_TRUE(killed) << "the run always ended before it could be killed";
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // The kill can land after the last frame, while the run writes its files: results.h5 (written
  // under a temporary name and renamed) may then be there, but only whole; summary.json comes
  // last and marks a finished run.
  if (fs::exists(out / "results.h5")) {
    std::cerr << "killed while the finished run wrote its files\n";
    const hid_t f = H5Fopen((out / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << "a killed run left a results.h5 that does not open";
    if (f >= 0) H5Fclose(f);
  }
  EXPECT_NE(text_of(out / "status.json").find("\"running\""), std::string::npos);
  if (cut_newest) {
    fs::path newest;
    for (const auto& e : fs::directory_iterator(out / "checkpoint"))
      if (e.path().extension() == ".rrck" && e.path().filename() > newest.filename())
        newest = e.path();
    fs::resize_file(newest, fs::file_size(newest) / 2);
  }
  const Exit res = run_cli({"resume", out.string(), "--quiet"}, out.string() + ".resume.log");
  ASSERT_EQ(res.code, 0) << res.output;
  if (cut_newest) {
    EXPECT_NE(res.output.find("skipped"), std::string::npos) << res.output;
  }

  EXPECT_EQ(summary_without_wall_time(ref).dump(), summary_without_wall_time(out).dump());
  expect_same_results_h5(ref / "results.h5", out / "results.h5", flow);
  expect_same_vtk(ref, out);
  EXPECT_FALSE(fs::exists(out / "checkpoint")) << "a finished run keeps no checkpoint";
  EXPECT_NE(text_of(out / "status.json").find("\"done\""), std::string::npos);

  // Nothing left to resume: a clear error, exit code 2.
  const Exit again = run_cli({"resume", out.string()}, out.string() + ".again.log");
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("finished"), std::string::npos) << again.output;
  for (const fs::path& d : {ref, out}) {
    fs::remove_all(d);
    for (const char* s : {".log", ".resume.log", ".again.log"}) fs::remove(d.string() + s);
  }
}

}  // namespace

TEST(RestartCli, PointParticlesKilledAndResumedEndBitIdentical) {
  check_kill_and_resume("point", point_args(), 2, false);
}

TEST(RestartCli, DemKilledNewestCheckpointCutShortResumedEndsBitIdentical) {
  // Armed from frame 22 (t = 1.1 s): the stones are landing on each other, contacts carry
  // tangential histories (checkpoint_test.cpp checks the count at frame 30).
  check_kill_and_resume("dem", dem_args(), 22, true);
}

TEST(RestartCli, TwoWayKilledWithSleepersResumedEndsBitIdentical) {
  // The DEM scene two-way: the grid (0.6 m cells over 2.5 m of water), its solver state, the
  // exchange waiting for the next fluid step and the sleepers' filtered flow go through the
  // checkpoint; the flow frames on disk stay, results.h5 /flow is rebuilt from the frame log.
  // Killed as soon as checkpoint 40 (t = 2.0 s: the bag has landed, stones are asleep) is on
  // disk, with 4 s of run left: no race with the end of the run, even on a loaded machine.
  std::vector<std::string> args = dem_args("fluid.coupling=two_way");
  args.back() = "time.end=6.0";
  args.push_back("--set");
  args.push_back("output.report=false");
  check_kill_and_resume("twoway", args, 40, false, 0, true);
}

TEST(RestartCli, ResumeOfAFolderThatIsNoRunFailsClearly) {
  const fs::path empty = scratch("empty");
  fs::create_directories(empty);
  Exit e = run_cli({"resume", empty.string()}, empty.string() + ".log");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("not a riprap run folder"), std::string::npos) << e.output;
  e = run_cli({"resume", (empty / "nowhere").string()}, empty.string() + ".log");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("output folder of a riprap run"), std::string::npos) << e.output;
  // A finished run without checkpoints, and a bad cadence (rejected before any work).
  const fs::path done = scratch("done");
  e = run_cli({"run", kPaper, "--out", done.string(), "--quiet", "--set", "contact.model=none"},
              empty.string() + ".log");
  ASSERT_EQ(e.code, 0) << e.output;
  e = run_cli({"resume", done.string()}, empty.string() + ".log");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("status.json: done"), std::string::npos) << e.output;
  const fs::path never = scratch("never");
  e = run_cli({"run", kPaper, "--out", never.string(), "--checkpoint-every", "5"},
              empty.string() + ".log");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("--checkpoint-every"), std::string::npos) << e.output;
  EXPECT_FALSE(fs::exists(never)) << "a bad option must not touch the output folder";
  // Every checkpoint unusable: a clear error naming them, not a crash.
  const fs::path broken = scratch("broken");
  fs::create_directories(broken / "checkpoint");
  std::ofstream(broken / "checkpoint" / "checkpoint_000001.rrck") << "not a checkpoint";
  std::ofstream(broken / "status.json") << R"({"state": "running", "detail": ""})";
  e = run_cli({"resume", broken.string()}, empty.string() + ".log");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("no usable checkpoint"), std::string::npos) << e.output;
  for (const fs::path& d : {empty, done, never, broken}) fs::remove_all(d);
  fs::remove(empty.string() + ".log");
}
