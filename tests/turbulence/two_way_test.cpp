// Turbulence in the two-way tier (coupling/turbulence/subgrid.hpp):
//  - the coupler takes the fluid velocity at a stone through its FlowSource: a perturbation that
//    adds nothing changes no bit of a two-way run, one that adds a known velocity moves the
//    stones by it (so the turbulent walk reaches two-way stones);
//  - the grid's channel eddy viscosity, switched on by /current/turbulence, keeps the
//    log-law mean profile of the walk's own u* (Nezu & Nakagawa 1993; Nikuradse 1933) and its
//    nu_t is the walk's nu_t = kappa u* h xi (1 - xi);
//  - identical stones from one line two-way with turbulence spread as they do one-way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "coupling/simulation.hpp"
#include "coupling/turbulence/nezu_nakagawa.hpp"
#include "coupling/turbulence/subgrid.hpp"
#include "fluid/current.hpp"
#include "io/turbulence_json.hpp"
#include "scene/scene.hpp"
#include "two_way_scene.hpp"

namespace riprap {
namespace {

// The three-stone throw of tests/support/two_way_scene.hpp at 10 frames/s.
scene::Scene bag_scene() {
  return test::three_stone_scene(10.0);
}

std::unique_ptr<coupling::Simulation> make(const scene::Scene& sc) {
  return test::make_run(sc);
}

// A fixed velocity u' for every stone in the water; counts its begin_step calls.
class FixedPerturbation final : public coupling::FlowPerturbation {
 public:
  explicit FixedPerturbation(const Vec3& u) : u_(u) {}
  void begin_step(std::size_t, const Vec3&, const Vec3&, double,
                  const coupling::FlowSample&) override {
    ++calls;
  }
  Vec3 velocity(std::size_t, const Vec3&, double) const override { return u_; }
  void save(ArchiveWriter&) const override {}
  void restore(ArchiveReader&) override {}
  long calls = 0;

 private:
  Vec3 u_;
};

TEST(TwoWayTurbulence, ZeroPerturbationChangesNoBitAndAFixedOneMovesTheStones) {
  const scene::Scene sc = bag_scene();
  auto plain = make(sc);
  auto zero = make(sc);
  auto side = make(sc);
  ASSERT_NE(plain->two_way(), nullptr);
  auto pz = std::make_shared<FixedPerturbation>(Vec3::Zero());
  const double u_side = 0.3;  // across the current [m/s]
  auto ps = std::make_shared<FixedPerturbation>(Vec3(0.0, u_side, 0.0));
  zero->add_flow_perturbation(pz);
  side->add_flow_perturbation(ps);
  for (auto* s : {plain.get(), zero.get(), side.get()})
    while (!s->finished()) s->advance_frame();
  EXPECT_GT(pz->calls, 0) << "the coupler never asked the perturbation";
  const auto& a = plain->particles();
  const auto& b = zero->particles();
  const auto& c = side->particles();
  double dy = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.x[i], b.x[i]) << "position of stone " << i;
    EXPECT_EQ(a.v[i], b.v[i]) << "velocity of stone " << i;
    dy += (c.x[i].y() - a.x[i].y()) / static_cast<double>(a.size());
  }
  const fluid::FlowSnapshot fa = fluid::snapshot(plain->two_way()->solver());
  const fluid::FlowSnapshot fb = fluid::snapshot(zero->two_way()->solver());
  EXPECT_EQ(fa.velocity, fb.velocity);
  EXPECT_EQ(fa.pressure, fb.pressure);
  EXPECT_EQ(plain->two_way()->totals().audit_max, zero->two_way()->totals().audit_max);
  // A stone relaxes to the fluid's velocity within its drag time (~0.3 s for 16 kg): over about
  // 1 s in the water it takes at least a third of u' x 1 s sideways; without the source path it
  // would stay where the plain run puts it.
  std::printf("fixed u' = %.2f m/s across: mean sideways shift %.3f m after %.2f s\n", u_side, dy,
              plain->time());
  EXPECT_GT(dy, 0.33 * u_side * 1.0);
  EXPECT_LT(dy, u_side * plain->time());
  // The momentum audit stays exact with the perturbation (its impulse goes back to the grid).
  EXPECT_LT(side->two_way()->totals().audit_max, 1e-9);
}

// The grid of a turbulent two-way scene: the channel eddy viscosity of the walk's u*; driven by the
// body force u*^2 / H that balances the bed shear of the walk's u*, it keeps the rough-wall log law
// u = (u*/kappa) ln(30 z / k_s) (Nikuradse 1933; Nezu & Nakagawa 1993, eq. 2.15 with A_r = 8.5)
// within 3 %, and its nu_t follows kappa u* z (1 - z/H) within 5 % over 0.1 < xi < 0.9.
TEST(TwoWayTurbulence, GridEddyViscosityGivesTheLogLawOfTheWalksFrictionVelocity) {
  const double H = 2.0, ks = 0.05, h = 0.1;
  const scene::Scene sc = scene::load_scene_file(
      std::string(RIPRAP_SOURCE_DIR) + "/samples/single-stone.json",
      {"fluid.coupling=two_way", "fluid.cell_size=0.1", "water.depth=2", "current.profile=log",
       "current.mean_speed=1.0", "current.bed_roughness=0.05", "current.turbulence=nezu_nakagawa",
       "release.position=[0.5, 0.0, 1.9]", "domain.x=[0.0, 12.0]", "domain.y=[-0.1, 0.1]",
       "stones.gradation.table=[{\"mass\": 0.05, \"density\": 2650, \"count\": 1}]"});
  const auto stones = scene::make_stones(sc);
  coupling::TwoWaySetup tw = scene::make_two_way_setup(sc, stones);
  ASSERT_TRUE(tw.enabled);
  ASSERT_EQ(tw.fluid.eddy_viscosity, fluid::EddyViscosity::channel);
  EXPECT_NEAR(tw.fluid.friction_velocity,
              coupling::turbulence::log_law_friction_velocity(1.0, H, ks), 1e-15);
  const fluid::Current cur(sc.current, H);
  const double us = coupling::turbulence::log_law_friction_velocity(cur.depth_mean(), H, ks);
  fluid::FluidSolver fs(tw.fluid);
  fs.set_velocity([&](const Vec3& x) { return cur.velocity(x, 0.0); });
  for (auto& f : fs.sources().body_force) f = Vec3(us * us / H, 0.0, 0.0);
  while (fs.time() < 30.0) fs.step();
  const fluid::Grid& g = fs.grid();
  const int i = int(0.8 * g.n[0]);
  double worst_u = 0.0, worst_nu = 0.0;
  for (int k = 0; k < g.n[2]; ++k) {
    const double z = (k + 0.5) * g.h[2], xi = z / H;
    const double log_law = us / fluid::kVonKarman * std::log(30.0 * z / ks);
    worst_u = std::max(worst_u, std::abs(fs.face_velocity(0, i, 0, k) - log_law) / log_law);
    if (xi < 0.1 || xi > 0.9) continue;
    const double nu_walk = fluid::kVonKarman * us * H * xi * (1.0 - xi);
    const double nu_grid =
        fs.fields().nu_eff[std::size_t(g.cells().id(i, 0, k))] - sc.water.viscosity;
    worst_nu = std::max(worst_nu, std::abs(nu_grid - nu_walk) / nu_walk);
  }
  std::printf(
      "grid (h = %.2f m): u* = %.4f m/s, log-law deviation %.2f %%, nu_t vs the walk's "
      "%.2f %%\n",
      h, us, 100 * worst_u, 100 * worst_nu);
  EXPECT_LT(worst_u, 0.03);
  EXPECT_LT(worst_nu, 0.05);
}

// 24 identical 50 kg spheres released one by one along a line across a 2 m/s current in 15 m of
// water (0.75 m apart, consecutive releases 5.25 m apart, 0.25 s between them, so no stone
// falls in another's wake), once one-way (point particles) and once two-way on a 1 m grid, both
// with the same seed: each stone's walk has the same draws in both. Band: the two-way spread of
// the drift along and across the current is that of the one-way run within 10 %, and the calm
// two-way spread (no turbulence) is below a third of it.
std::string line_scene(const std::string& coupling, const std::string& turbulence) {
  std::string stones;
  for (int j = 0; j < 24; ++j) {
    const int slot = (j * 7) % 24;
    const double y = -8.625 + 0.75 * slot;
    stones += (j ? "," : "") + std::string("{\"position\": [0, ") + std::to_string(y) +
              ", 14.5], \"diameter\": 0.33, \"density\": 2659, \"release_time\": " +
              std::to_string(0.25 * j) + "}";
  }
  return R"({"seed": 5, "water": {"depth": 15.0},
    "current": {"profile": "uniform", "mean_speed": 2.0, "bed_layer": "none", "turbulence": ")" +
         turbulence + R"("},
    "domain": {"x": [-4, 16], "y": [-10, 10]},
    "fluid": {"coupling": ")" +
         coupling + R"(", "cell_size": 1.0},
    "release": {"preset": "explicit", "stones": [)" +
         stones + R"(]},
    "contact": {"model": ")" +
         (coupling == "two_way" ? "hertz_mindlin" : "none") +
         R"("}, "output": {"frames_per_second": 2, "vtk": false, "hdf5": false, "report": false}})";
}

struct Spread {
  double mean = 0.0, sd_x = 0.0, sd_y = 0.0;
  std::size_t landed = 0;
};

Spread run_line(const std::string& coupling, const std::string& turbulence) {
  const scene::Scene s = scene::load_scene_text(line_scene(coupling, turbulence));
  auto sim = make(s);
  if (auto p = scene::make_flow_perturbation(s, scene::make_stones(s)))
    sim->add_flow_perturbation(p);
  while (!sim->finished()) sim->advance_frame();
  std::vector<Vec3> d;
  for (const auto& t : sim->tracks())
    if (t.status == coupling::StoneStatus::landed) d.push_back(t.landing_point - t.entry_point);
  Spread r;
  r.landed = d.size();
  const double n = static_cast<double>(d.size());
  double my = 0.0;
  for (const Vec3& v : d) {
    r.mean += v.x() / n;
    my += v.y() / n;
  }
  for (const Vec3& v : d) {
    r.sd_x += (v.x() - r.mean) * (v.x() - r.mean) / (n - 1);
    r.sd_y += (v.y() - my) * (v.y() - my) / (n - 1);
  }
  r.sd_x = std::sqrt(r.sd_x);
  r.sd_y = std::sqrt(r.sd_y);
  return r;
}

TEST(TwoWayTurbulence, SpreadOfIdenticalStonesIsTheOneWaySpread) {
  const Spread one = run_line("one_way", "nezu_nakagawa");
  const Spread two = run_line("two_way", "nezu_nakagawa");
  const Spread calm = run_line("two_way", "none");
  std::printf(
      "drift mean / sd along / sd across [m]: one-way %.3f / %.3f / %.3f, two-way %.3f / "
      "%.3f / %.3f, two-way calm %.3f / %.3f / %.3f\n",
      one.mean, one.sd_x, one.sd_y, two.mean, two.sd_x, two.sd_y, calm.mean, calm.sd_x, calm.sd_y);
  ASSERT_EQ(one.landed, 24u);
  ASSERT_EQ(two.landed, 24u);
  ASSERT_EQ(calm.landed, 24u);
  EXPECT_NEAR(two.sd_x / one.sd_x, 1.0, 0.10);
  EXPECT_NEAR(two.sd_y / one.sd_y, 1.0, 0.10);
  EXPECT_LT(calm.sd_x, one.sd_x / 3.0);
  EXPECT_LT(calm.sd_y, one.sd_y / 3.0);
}

// summary.json run.turbulence records the model that ran: u* from the rough-bed log law of the
// depth mean (Keulegan 1938: U = (u*/kappa)(ln(h/z0) - 1 + z0/h), z0 = k_s/30) and the
// Nezu-Nakagawa intensities at mid-depth, sigma_i = D_i u* exp(-1/2); "none" says so.
TEST(TurbulenceSummary, RecordsTheModelItsFrictionVelocityAndTheTwoWayRule) {
  const std::string text = line_scene("one_way", "nezu_nakagawa");
  const scene::Scene s = scene::load_scene_text(text);
  const auto j = io::turbulence_json(s, false);
  EXPECT_EQ(j["model"], "nezu_nakagawa");
  const double z0 = 0.1 / 30.0, h = 15.0;  // default bed_roughness 0.1 m
  const double us = 0.41 * 2.0 / (std::log(h / z0) - 1.0 + z0 / h);
  EXPECT_NEAR(j["friction_velocity"].get<double>(), us, 1e-12);
  const auto& sig = j["mid_depth"]["sigma"];
  EXPECT_NEAR(sig[0].get<double>(), 2.30 * us * std::exp(-0.5), 1e-12);
  EXPECT_NEAR(sig[1].get<double>(), 1.63 * us * std::exp(-0.5), 1e-12);
  EXPECT_NEAR(sig[2].get<double>(), 1.27 * us * std::exp(-0.5), 1e-12);
  EXPECT_EQ(j["seed"], 5);
  EXPECT_FALSE(j.contains("two_way"));
  const auto k = io::turbulence_json(s, true);
  EXPECT_EQ(k["two_way"]["grid_eddy_viscosity"].get<std::string>().rfind("channel", 0), 0u);
  EXPECT_EQ(k["two_way"]["k_resolved"], 0.0);
  const auto n = io::turbulence_json(scene::load_scene_text(line_scene("one_way", "none")), false);
  EXPECT_EQ(n["model"], "none");
}

// The sub-grid rule: with half of k resolved the walk keeps half the variance, half the time
// scale and 2^(-3/2) of the length (Pope 2000, k/epsilon and k^(3/2)/epsilon at fixed epsilon).
TEST(TurbulenceSummary, SubgridPartKeepsTheUnresolvedEnergy) {
  auto base = coupling::turbulence::make_statistics(
      coupling::turbulence::TurbulenceSpec{coupling::turbulence::TurbulenceModel::nezu_nakagawa},
      15.0, 2.0, 0.1);
  const auto b = base->at(7.5, 15.0);
  const double k = 0.5 * b.sigma.squaredNorm();
  const coupling::turbulence::SubgridTurbulence half(base, [&](double, double) { return 0.5 * k; });
  const auto a = half.at(7.5, 15.0);
  EXPECT_NEAR(a.sigma.squaredNorm(), 0.5 * b.sigma.squaredNorm(), 1e-12);
  EXPECT_NEAR(a.lagrangian_time, 0.5 * b.lagrangian_time, 1e-12);
  EXPECT_NEAR(a.eulerian_length, std::pow(0.5, 1.5) * b.eulerian_length, 1e-12);
  const coupling::turbulence::SubgridTurbulence rans(base);
  EXPECT_EQ(rans.at(7.5, 15.0).sigma, b.sigma);
}

}  // namespace
}  // namespace riprap
