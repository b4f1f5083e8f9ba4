// bench_dem: the two LAMMPS DEM workloads of shared/bench/peers/dem (README "DEM workloads"),
// run by riprap with the same physics and a fixed step (equal work), and by LAMMPS (`lmp`) in
// the same invocation, interleaved, when it is installed. Prints particle-steps/s and ratios.
//
//   bench_dem PEERS_DIR [--work DIR] [--repeats N] [--steps-a N] [--steps-b N] [--no-lammps]
//             [--only a|b]
//
// PEERS_DIR is shared/bench/peers/dem (the repo's ../shared/...). The decks, gen_particles.py
// and b_pile20k.data.gz are copied / unpacked into the work directory (default
// /tmp/riprap-bench-dem). Timing: riprap's stepping loop only (reading excluded), against
// LAMMPS's own "Loop time" line.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/timer.hpp"
#include "dem/advance.hpp"

using namespace riprap;
using namespace riprap::dem;

namespace {

struct Options {
  std::string peers, work = "/tmp/riprap-bench-dem", only;
  int repeats = 3;
  long steps_a = 200000, steps_b = 5000;
  bool lammps = true;
};

int sh(const std::string& cmd) {
  return std::system(cmd.c_str());
}

/// Reads the Atoms section of a LAMMPS atom_style sphere data file: id type d rho x y z.
Particles read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  Particles p;
  const std::vector<double> diam = {0.075, 0.110, 0.160, 0.260, 0.300};
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (p.size() > 0) break;
      continue;
    }
    std::istringstream ss(line);
    long id = 0;
    int type = 0;
    double d = 0, rho = 0, x = 0, y = 0, z = 0;
    if (!(ss >> id >> type >> d >> rho >> x >> y >> z)) break;
    p.add_sphere(id, type - 1, Vec3(x, y, z), d, rho);
  }
  // Optional Velocities section: id vx vy vz wx wy wz.
  std::vector<std::size_t> index_of;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = static_cast<std::size_t>(p.id[i]);
    if (index_of.size() <= id) index_of.resize(id + 1, p.size());
    index_of[id] = i;
  }
  while (std::getline(in, line) && line.rfind("Velocities", 0) != 0) {
  }
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::size_t id = 0;
    double v[6];
    if (!(ss >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5])) {
      if (line.empty()) continue;
      break;
    }
    if (id >= index_of.size() || index_of[id] == p.size()) throw std::runtime_error("bad id");
    p.v[index_of[id]] = Vec3(v[0], v[1], v[2]);
    p.omega[index_of[id]] = Vec3(v[3], v[4], v[5]);
  }
  return p;
}

/// The decks' physics: hertz/material 5e10 0.3 0.45, mindlin, mu 0.5, same-material walls.
DemSpec deck_spec(double half_width) {
  DemSpec s;
  s.stone = {5.0e10, 0.45};
  s.bed_material = s.wall_material = s.stone;
  s.stone_stone = {0.3, 0.5, false, true, RollingNone{}};  // LAMMPS mindlin: cap spring + damping
  s.stone_bed = s.stone_wall = s.stone_stone;
  s.walls = {-half_width, half_width, -half_width, half_width};
  s.time.dem_step = 9.72e-6;
  s.time.free_flight = false;  // equal work: every sphere takes every step, as in LAMMPS
  s.skin = 0.02;
  return s;
}

struct Result {
  double loop_s = 0, ke = 0;
  std::size_t contacts = 0, rebuilds = 0;
};

Result run_riprap(const std::string& data, double half_width, long steps) {
  Particles p = read_lammps_data(data);
  const DemModel m = make_dem_model(deck_spec(half_width), p);
  DemState st;
  const auto loads = gravity_loads(p, Vec3(0, 0, -9.81 * (2650.0 - 1000.0) / 2650.0));
  const long chunk = 1000;
  Result r;
  {
    ScopedTimer timer(r.loop_s);
    for (long done = 0; done < steps; done += chunk) {
      const long n = std::min(chunk, steps - done);
      const AdvanceStats s = advance(m, st, p, static_cast<double>(n) * 9.72e-6, loads);
      r.rebuilds += s.rebuilds;
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    r.ke += 0.5 * p.mass[i] * p.v[i].squaredNorm();  // translational, as LAMMPS `ke`
  r.contacts = st.contacts;
  return r;
}

/// Runs one LAMMPS deck and returns its "Loop time" [s] (negative on failure).
double run_lammps(const Options& o, const std::string& deck, long steps, const std::string& tag) {
  const std::string log = o.work + "/log." + tag;
  const std::string cmd = "cd " + o.work + " && lmp -in " + deck + " -var nsteps " +
                          std::to_string(steps) + " -log " + log + " -screen none > /dev/null 2>&1";
  if (sh(cmd) != 0) return -1.0;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("Loop time of ", 0) == 0) return std::stod(line.substr(13));
  return -1.0;
}

void prepare(const Options& o) {
  if (sh("mkdir -p " + o.work + " && cp " + o.peers + "/in.*.lmp " + o.peers +
         "/gen_particles.py " + o.work + "/") != 0)
    throw std::runtime_error("cannot copy the decks from " + o.peers);
  if (sh("test -f " + o.work + "/a_cluster277.data || (cd " + o.work +
         " && python3 gen_particles.py . > /dev/null)") != 0)
    throw std::runtime_error("gen_particles.py failed (python3 needed)");
  if (sh("test -f " + o.work + "/b_pile20k.data || gunzip -c " + o.peers + "/b_pile20k.data.gz > " +
         o.work + "/b_pile20k.data") != 0)
    throw std::runtime_error("cannot unpack b_pile20k.data.gz");
}

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void workload(const Options& o, const char* name, const std::string& data, const std::string& deck,
              double half_width, long steps, bool lammps) {
  std::vector<double> ours, theirs;
  std::size_t n = read_lammps_data(o.work + "/" + data).size();
  for (int k = 0; k < o.repeats; ++k) {
    const Result r = run_riprap(o.work + "/" + data, half_width, steps);
    ours.push_back(r.loop_s);
    std::printf(
        "%s riprap run %d: loop %.3f s, %.3e particle-steps/s, KE %.4g J, contacts %zu, "
        "rebuilds %zu\n",
        name, k, r.loop_s, static_cast<double>(n) * static_cast<double>(steps) / r.loop_s, r.ke,
        r.contacts, r.rebuilds);
    if (lammps) {
      const double t = run_lammps(o, deck, steps, std::string(name) + "-" + std::to_string(k));
      if (t > 0) theirs.push_back(t);
      std::printf("%s LAMMPS run %d: loop %.3f s\n", name, k, t);
    }
    std::fflush(stdout);
  }
  const double ps = static_cast<double>(n) * static_cast<double>(steps);
  const double mo = median(ours), mt = median(theirs);
  std::printf("RESULT %s N=%zu steps=%ld riprap %.3e particle-steps/s (median loop %.3f s)", name,
              n, steps, ps / mo, mo);
  if (mt > 0)
    std::printf(" | LAMMPS %.3e particle-steps/s (median loop %.3f s) | ratio riprap/LAMMPS %.2fx",
                ps / mt, mt, mt / mo);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_dem PEERS_DIR [--work DIR] [--repeats N] [--steps-a N] "
                 "[--steps-b N] [--no-lammps] [--only a|b]\n");
    return 2;
  }
  o.peers = argv[1];
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    const auto next = [&]() -> std::string {
      if (k + 1 >= argc) throw std::runtime_error("missing value after " + a);
      return argv[++k];
    };
    if (a == "--work")
      o.work = next();
    else if (a == "--repeats")
      o.repeats = std::stoi(next());
    else if (a == "--steps-a")
      o.steps_a = std::stol(next());
    else if (a == "--steps-b")
      o.steps_b = std::stol(next());
    else if (a == "--no-lammps")
      o.lammps = false;
    else if (a == "--only")
      o.only = next();
    else
      throw std::runtime_error("unknown option " + a);
  }
  prepare(o);
  const bool lmp = o.lammps && sh("command -v lmp > /dev/null 2>&1") == 0;
  if (!lmp) std::printf("lmp not found (or --no-lammps): riprap figures only\n");
  std::printf(
      "physics: Hertz + Mindlin history, e 0.3 (riprap: LIGGGHTS beta(e) damping; LAMMPS: "
      "Tsuji), mu 0.5 (both cap spring + damping), same-material walls, g' 6.108, dt 9.72e-6 s "
      "fixed, skin 0.02 m, every sphere every step, 1 core\n");
  if (o.only != "b")
    workload(o, "DEM-A", "a_cluster277.data", "in.a_cluster277.lmp", 3.0, o.steps_a, lmp);
  if (o.only != "a")
    workload(o, "DEM-B", "b_pile20k.data", "in.b_pile20k.lmp", 2.5, o.steps_b, lmp);
  return 0;
}
