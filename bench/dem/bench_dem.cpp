// bench_dem: the two LAMMPS DEM workloads of shared/bench/peers/dem (README "DEM workloads"),
// run by riprap with the same physics and a fixed step (equal work), and by LAMMPS (`lmp`) in
// the same invocation, interleaved, when it is installed. Prints particle-steps/s and ratios.
//
//   bench_dem PEERS_DIR [--work DIR] [--repeats N] [--steps-a N] [--steps-b N] [--no-lammps]
//             [--only a|b|w]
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

/// Quadratic drag in still water (C_D = 0.44, Newton regime), buoyancy, added mass 0.5.
struct StillWater {
  const Particles* p;
  ParticleLoad operator()(std::size_t i, const Vec3&, const Vec3& v, double) const {
    const double r = p->radius[i], vol = 4.0 / 3.0 * kPi * r * r * r;
    ParticleLoad l;
    l.force = Vec3(0, 0, -9.81 * (p->mass[i] - 1000.0 * vol));
    l.drag_coeff = 0.5 * 1000.0 * 0.44 * kPi * r * r * v.norm();
    l.added_mass = 0.5 * 1000.0 * vol;
    return l;
  }
};

/// DEM-W (riprap only): the DEM-A stones spread 3x horizontally and 4x vertically (solid
/// fraction 0.005, bottom 10 m above the bed) sinking in still water until the last one lands,
/// with automatic steps, once with free-flight sub-cycling and once with every stone on contact
/// steps; prints cost and the landing differences between the two.
void sub_cycling_workload(const Options& o) {
  struct Run {
    double wall = 0;
    std::int64_t psteps = 0;
    std::vector<double> t_land;
    std::vector<Vec3> x_land;
  };
  const auto run = [&](bool free_flight) {
    Particles p = read_lammps_data(o.work + "/a_cluster277.data");
    for (auto& x : p.x) x = Vec3(3.0 * x.x(), 3.0 * x.y(), 10.0 + 4.0 * (x.z() - 1.5));
    DemSpec s = deck_spec(3.0);
    s.time.dem_step = 0.0;
    s.time.free_flight = free_flight;
    const DemModel m = make_dem_model(s, p);
    DemState st;
    Run r;
    {
      ScopedTimer timer(r.wall);
      for (int k = 0; k < 2000; ++k) {  // 10 s at the 5 ms coupling step
        r.psteps += advance(m, st, p, 5e-3, StillWater{&p}).particle_steps;
        bool all = true;
        for (double t : st.landing_time) all = all && !std::isnan(t);
        if (all) break;
      }
    }
    r.t_land = st.landing_time;
    r.x_land = st.landing_position;
    return r;
  };
  const Run a = run(true), b = run(false);
  std::vector<double> dts, dxs;
  double t_last = 0;
  for (std::size_t i = 0; i < a.t_land.size(); ++i) {
    if (std::isnan(a.t_land[i]) || std::isnan(b.t_land[i])) continue;
    dts.push_back(std::abs(a.t_land[i] - b.t_land[i]));
    dxs.push_back((a.x_land[i] - b.x_land[i]).norm());
    t_last = std::max(t_last, b.t_land[i]);
  }
  const double dt_max = dts.empty() ? -1 : *std::max_element(dts.begin(), dts.end());
  const double dx_max = dxs.empty() ? -1 : *std::max_element(dxs.begin(), dxs.end());
  std::printf(
      "RESULT DEM-W 277 spread stones sinking in still water to the last landing (%.2f s): "
      "sub-cycled %.3f s wall, %.3e particle-steps | all contact steps %.3f s, %.3e "
      "particle-steps | speed-up %.1fx | %zu landed in both; landing difference median %.2e s "
      "%.2e m, max %.2e s %.2e m\n",
      t_last, a.wall, static_cast<double>(a.psteps), b.wall, static_cast<double>(b.psteps),
      b.wall / a.wall, dts.size(), median(dts), median(dxs), dt_max, dx_max);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_dem PEERS_DIR [--work DIR] [--repeats N] [--steps-a N] "
                 "[--steps-b N] [--no-lammps] [--only a|b|w]\n");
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
  if (o.only != "b" && o.only != "w")
    workload(o, "DEM-A", "a_cluster277.data", "in.a_cluster277.lmp", 3.0, o.steps_a, lmp);
  if (o.only.empty() || o.only == "w") sub_cycling_workload(o);
  if (o.only != "a" && o.only != "w")
    workload(o, "DEM-B", "b_pile20k.data", "in.b_pile20k.lmp", 2.5, o.steps_b, lmp);
  return 0;
}
