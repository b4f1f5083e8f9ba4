// The paper sample with contacts (issue 11, defect 1): the output cadence changes no physical
// result (SPEC: "output cadence ... never change a physical result"), and every landing is a
// contact with the bed or with a stone that had landed before (docs/dem.md, "Landing"), checked
// against the recorded frame history.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "coupling/simulation.hpp"
#include "scene/scene.hpp"

namespace riprap {
namespace {

std::unique_ptr<coupling::Simulation> run_paper(double fps) {
  const scene::Scene sc =
      scene::load_scene_file(std::string(RIPRAP_SOURCE_DIR) + "/samples/paper-2.00.json",
                             {"output.frames_per_second=" + std::to_string(fps), "output.vtk=false",
                              "output.hdf5=false", "output.report=false"});
  const auto stones = scene::make_stones(sc);
  auto sim = std::make_unique<coupling::Simulation>(scene::make_one_way_model(sc), stones,
                                                    scene::make_run_controls(sc),
                                                    scene::make_contact_setup(sc, stones.size()));
  EXPECT_TRUE(sim->contacts());
  while (!sim->finished()) sim->advance_frame();
  return sim;
}

struct ClassMeans {
  std::vector<double> drift, settling;
};

ClassMeans class_means(const coupling::Simulation& sim) {
  ClassMeans c;
  std::vector<int> n;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& tr = sim.tracks()[i];
    if (tr.status != coupling::StoneStatus::landed) continue;
    const auto k = static_cast<std::size_t>(p.cls[i]);
    if (k >= n.size()) {
      n.resize(k + 1, 0);
      c.drift.resize(k + 1, 0.0);
      c.settling.resize(k + 1, 0.0);
    }
    const Vec3 d = tr.landing_point - tr.entry_point;
    c.drift[k] += std::hypot(d.x(), d.y());
    c.settling[k] += tr.landing_time - tr.entry_time;
    ++n[k];
  }
  for (std::size_t k = 0; k < n.size(); ++k) {
    c.drift[k] /= n[k];
    c.settling[k] /= n[k];
  }
  return c;
}

TEST(PaperCadence, FramesPerSecondChangesNoResultAndEveryLandingTouchesTheDeposit) {
  const auto a = run_paper(20), b = run_paper(100);
  const ClassMeans ma = class_means(*a), mb = class_means(*b);
  ASSERT_EQ(ma.drift.size(), 5u);
  ASSERT_EQ(mb.drift.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    std::printf("class %zu: drift %.4f / %.4f m, settling %.4f / %.4f s (20 / 100 frames/s)\n", k,
                ma.drift[k], mb.drift[k], ma.settling[k], mb.settling[k]);
    // The integration does not see the frames: the same to rounding (acceptance: 2 %).
    EXPECT_NEAR(mb.drift[k], ma.drift[k], 1e-12 * ma.drift[k]) << "class " << k;
    EXPECT_NEAR(mb.settling[k], ma.settling[k], 1e-12 * ma.settling[k]) << "class " << k;
  }
  for (std::size_t i = 0; i < a->particles().size(); ++i)
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]) << "final position of stone " << i;
  EXPECT_EQ(a->time(), b->time());

  // Landing: at its landing time a stone touches the bed or a stone that landed before it.
  // Positions of the others at that instant from the 100 frames/s history, linear between the
  // two frames around it: off by |dv| dt / 4 for one velocity jump dv within the frame interval
  // dt, plus 5 mm (3 % of the finest stone's diameter) for several contacts within it. A
  // stone landing in open water misses its nearest landed neighbour by decimetres.
  const auto& sim = *b;
  const auto& p = sim.particles();
  const auto& frames = sim.frames();
  int on_bed = 0, on_stones = 0, unsupported = 0;
  double worst_gap = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& ti = sim.tracks()[i];
    if (ti.status != coupling::StoneStatus::landed) continue;
    const Vec3 xi = ti.landing_point;
    const double ri = p.radius[i];
    if (xi.z() - ri - sim.model().bed.height(xi.x(), xi.y()) < 0.01 * ri) {
      ++on_bed;
      continue;
    }
    std::size_t f = 1;
    while (f + 1 < frames.size() && frames[f].time < ti.landing_time) ++f;
    const auto& f0 = frames[f - 1];
    const auto& f1 = frames[f];
    const double dt = f1.time - f0.time, s = (ti.landing_time - f0.time) / dt;
    double best = 1e300;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const auto& tj = sim.tracks()[j];
      if (j == i || tj.status != coupling::StoneStatus::landed ||
          !(tj.landing_time < ti.landing_time))
        continue;
      const Vec3 xj = (1.0 - s) * f0.x[j] + s * f1.x[j];
      const double tol = 0.25 * dt * (f1.v[j] - f0.v[j]).norm() + 5e-3;
      best = std::min(best, (xi - xj).norm() - ri - p.radius[j] - tol);
    }
    worst_gap = std::max(worst_gap, best);
    if (best <= 0.0) {
      ++on_stones;
    } else {
      ++unsupported;
      ADD_FAILURE() << "stone " << p.id[i] << " landed " << xi.z() - ri
                    << " m above the bed at t = " << ti.landing_time
                    << " s with no landed stone touching it (gap " << best << " m)";
    }
  }
  std::printf("landings: %d on the bed, %d on landed stones, %d unsupported (worst gap %.3g m)\n",
              on_bed, on_stones, unsupported, worst_gap);
  EXPECT_GT(on_bed, 0);
  EXPECT_GT(on_stones, 0);
}

}  // namespace
}  // namespace riprap
