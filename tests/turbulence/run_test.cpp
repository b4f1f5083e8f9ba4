// The turbulent dispersion model in the run (one-way tier): identical stones from one point no
// longer land at one point, their mean drift stays that of the mean current (within 1 %), the
// spread is reproducible from the seed, and a resumed run continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "common/archive.hpp"
#include "coupling/simulation.hpp"
#include "scene/scene.hpp"

namespace riprap {
namespace {

// 200 identical 50 kg spheres (d = 0.33 m) released one after the other at one point near the
// surface of 15 m of water flowing at 2 m/s; point particles (no contacts) so each stone is an
// independent sample.
std::string scene(const std::string& turbulence, const std::string& contact = "none") {
  return R"({"seed": 5, "water": {"depth": 15.0},
    "current": {"profile": "uniform", "mean_speed": 2.0, "bed_layer": "none", "turbulence": )" +
         turbulence + R"(},
    "domain": {"x": [-20, 80], "y": [-20, 20]},
    "stones": {"shape": "sphere", "gradation": {"table": [{"mass": 50, "density": 2659,
      "count": 200}]}},
    "release": {"preset": "point", "position": [0, 0, 14.5]},
    "contact": {"model": ")" +
         contact + R"("}, "output": {"frames_per_second": 5}})";
}

struct Landing {
  double mean = 0.0, sd = 0.0, sd_y = 0.0;
};

Landing run(const std::string& text) {
  const scene::Scene s = scene::load_scene_text(text);
  const auto stones = scene::make_stones(s);
  coupling::Simulation sim(scene::make_one_way_model(s), stones, scene::make_run_controls(s),
                           scene::make_contact_setup(s, stones.size()));
  if (auto p = scene::make_flow_perturbation(s, stones)) sim.add_flow_perturbation(p);
  while (!sim.finished()) sim.advance_frame();
  Landing l;
  const auto& tr = sim.tracks();
  const double n = static_cast<double>(tr.size());
  double my = 0.0;
  for (const auto& t : tr) {
    EXPECT_EQ(t.status, coupling::StoneStatus::landed);
    l.mean += (t.landing_point - t.entry_point).x() / n;
    my += (t.landing_point - t.entry_point).y() / n;
  }
  for (const auto& t : tr) {
    const Vec3 d = t.landing_point - t.entry_point;
    l.sd += (d.x() - l.mean) * (d.x() - l.mean) / (n - 1);
    l.sd_y += (d.y() - my) * (d.y() - my) / (n - 1);
  }
  l.sd = std::sqrt(l.sd);
  l.sd_y = std::sqrt(l.sd_y);
  return l;
}

TEST(TurbulentRun, IdenticalStonesSpreadAroundTheMeanDrift) {
  const Landing calm = run(scene("\"none\""));
  const Landing turb = run(scene("\"nezu_nakagawa\""));
  EXPECT_LT(calm.sd, 1e-6);  // one point without turbulence (round-off of the release times)
  EXPECT_GT(turb.sd, 0.1);   // not with it
  EXPECT_GT(turb.sd_y, 0.1);
  // The mean drift is the mean current's (the fluctuations have zero mean; drag is nonlinear
  // in the slip only to second order in u'/w_s ~ 0.05).
  EXPECT_NEAR(turb.mean / calm.mean, 1.0, 0.01);
  RecordProperty("drift_mean_calm", std::to_string(calm.mean));
  RecordProperty("drift_mean_turbulent", std::to_string(turb.mean));
  RecordProperty("drift_sd_x", std::to_string(turb.sd));
  RecordProperty("drift_sd_y", std::to_string(turb.sd_y));
  std::printf("drift mean %.4f m (calm %.4f m), sd x %.3f m, sd y %.3f m\n", turb.mean, calm.mean,
              turb.sd, turb.sd_y);
  // Same seed, same spread; another seed, another one.
  const Landing again = run(scene("\"nezu_nakagawa\""));
  EXPECT_EQ(again.sd, turb.sd);
}

TEST(TurbulentRun, ResumeIsBitIdentical) {
  for (const std::string contact : {"none", "hertz_mindlin"}) {
    std::string text = scene("{\"model\": \"nezu_nakagawa\"}", contact);
    text.replace(text.find("\"count\": 200"), 12, "\"count\": 12");
    const scene::Scene s = scene::load_scene_text(text);
    const auto stones = scene::make_stones(s);
    auto make = [&] {
      auto sim = std::make_unique<coupling::Simulation>(
          scene::make_one_way_model(s), stones, scene::make_run_controls(s),
          scene::make_contact_setup(s, stones.size()));
      sim->add_flow_perturbation(scene::make_flow_perturbation(s, stones));
      return sim;
    };
    auto whole_p = make(), first_p = make(), resumed_p = make();
    coupling::Simulation &whole = *whole_p, &first = *first_p, &resumed = *resumed_p;
    for (int k = 0; k < 8; ++k) {
      whole.advance_frame();
      first.advance_frame();
    }
    ArchiveWriter w;
    first.save_state(w);
    ArchiveReader r(w.bytes());
    resumed.restore_state(r, first.frames());
    for (int k = 0; k < 12; ++k) {
      whole.advance_frame();
      resumed.advance_frame();
    }
    ASSERT_EQ(whole.particles().size(), resumed.particles().size());
    for (std::size_t i = 0; i < whole.particles().size(); ++i) {
      EXPECT_EQ(whole.particles().x[i], resumed.particles().x[i]) << contact << " stone " << i;
      EXPECT_EQ(whole.particles().v[i], resumed.particles().v[i]) << contact << " stone " << i;
    }
  }
}

TEST(TurbulentRun, BadValuesNameTheKey) {
  auto error_of = [](const std::string& t) {
    try {
      scene::load_scene_text(scene(t));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("\"nezu\"").find("/current/turbulence"), std::string::npos);
  EXPECT_NE(error_of("\"nezu\"").find("nezu_nakagawa"), std::string::npos);  // did you mean
  EXPECT_NE(error_of("{\"model\": \"homogeneous\", \"sigma\": [0.1, 0.1, 0.1]}")
                .find("/current/turbulence/lagrangian_time"),
            std::string::npos);
  EXPECT_NE(error_of("{\"friction_velocity\": 5}").find("/current/turbulence/friction_velocity"),
            std::string::npos);
  EXPECT_NE(
      error_of("{\"coefficients\": [2.3, -1, 1.27]}").find("/current/turbulence/coefficients/1"),
      std::string::npos);
  EXPECT_NE(error_of("{\"model\": \"nezu_nakagawa\", \"sigma\": [0.1, 0.1, 0.1]}")
                .find("/current/turbulence/sigma"),
            std::string::npos);
}

}  // namespace
}  // namespace riprap
