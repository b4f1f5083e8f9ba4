// Scene parsing: defaults, comments, overrides, error messages, presets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {
namespace {

const char* kMinimal = R"({
  // engineers annotate their inputs
  "water": {"depth": 12.0},
  "stones": {"gradation": {"table": [{"diameter": 0.3, "count": 4}]}},
  "release": {"preset": "point", "position": [0, 0, 11.5]}   /* block comments too */
})";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_scene_text(text, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, DefaultsOfSpec) {
  const Scene s = load_scene_text(kMinimal);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.water.density, 1000.0);
  EXPECT_EQ(s.water.viscosity, 1.0e-6);
  EXPECT_EQ(s.current.mean_speed, 0.0);
  EXPECT_EQ(s.stones.classes[0].density, 2650.0);
  EXPECT_EQ(s.material.youngs_modulus, 5.0e10);
  // No shape given: quarry rock (sphericity 0.8) and the shape-aware Ganser drag.
  EXPECT_TRUE(s.stones.rock);
  EXPECT_EQ(s.stones.sphericity, 0.8);
  EXPECT_EQ(coupling::drag_name(s.fluid.drag), "ganser");
  EXPECT_NEAR(coupling::drag_cd(s.fluid.drag, 1e5), 1.38, 0.01);  // Ganser (1993) at psi 0.8
  EXPECT_EQ(s.fluid.added_mass, 0.5);
  EXPECT_TRUE(s.time.auto_end);
  EXPECT_EQ(s.output.frames_per_second, 20.0);
  EXPECT_TRUE(s.domain.contains(s.release.position));
}

TEST(Scene, StoneShapeSetsTheDefaultDrag) {
  const auto with_stones = [](const std::string& stones, const std::string& fluid = "") {
    return std::string(R"({"water": {"depth": 12.0}, "stones": {)") + stones +
           R"(, "gradation": {"table": [{"diameter": 0.3, "count": 4}]}},)" + fluid +
           R"( "release": {"preset": "point", "position": [0, 0, 11.5]}})";
  };
  const Scene sphere = load_scene_text(with_stones(R"("shape": "sphere")"));
  EXPECT_FALSE(sphere.stones.rock);
  EXPECT_EQ(coupling::drag_name(sphere.fluid.drag), "schiller_naumann");
  const Scene rock = load_scene_text(with_stones(R"("shape": {"rock": {"sphericity": 0.7}})"));
  EXPECT_TRUE(rock.stones.rock);
  EXPECT_EQ(coupling::drag_name(rock.fluid.drag), "ganser");
  // Ganser (1993) at psi = 0.7, Newton regime: C_D = 0.4305 K2 / (1 + 3305 / (Re K1 K2)) with
  // K1 = 3 / (1 + 2 / sqrt(0.7)), K2 = 10^(1.8148 (-log10 0.7)^0.5743).
  const double k1 = 3.0 / (1.0 + 2.0 / std::sqrt(0.7));
  const double k2 = std::pow(10.0, 1.8148 * std::pow(-std::log10(0.7), 0.5743));
  const double re = 1e6;
  const double cd = k2 * (24.0 / (re * k1 * k2) * (1.0 + 0.1118 * std::pow(re * k1 * k2, 0.6567)) +
                          0.4305 / (1.0 + 3305.0 / (re * k1 * k2)));
  EXPECT_NEAR(coupling::drag_cd(rock.fluid.drag, re), cd, 1e-9 * cd);
  // A named law wins over the shape's default; the sphericity still reaches shape-aware laws.
  const Scene named = load_scene_text(with_stones(R"("shape": {"rock": {"sphericity": 0.7}})",
                                                  R"("fluid": {"drag": "koch_hill_cfdem"},)"));
  EXPECT_EQ(coupling::drag_name(named.fluid.drag), "koch_hill_cfdem");
  EXPECT_TRUE(named.fluid.drag_given);
  // Refusals name the key.
  EXPECT_NE(error_of(with_stones(R"("shape": "cube")")).find("/stones/shape"), std::string::npos);
  EXPECT_NE(error_of(with_stones(R"("shape": {"rock": {"sphericity": 1.5}})"))
                .find("/stones/shape/rock/sphericity"),
            std::string::npos);
  EXPECT_NE(
      error_of(with_stones(R"("shape": "sphere", "sphericity": 0.8)")).find("/stones/sphericity"),
      std::string::npos);
}

TEST(Scene, OverridesAreValidatedLikeTheFile) {
  const Scene s = load_scene_text(kMinimal, {"fluid.drag=di_felice", "current.mean_speed=1.5",
                                             "water.depth=14", "name=override test"});
  EXPECT_EQ(coupling::drag_name(s.fluid.drag), "di_felice");
  EXPECT_EQ(s.current.mean_speed, 1.5);
  EXPECT_EQ(s.water.depth, 14.0);
  EXPECT_EQ(s.name, "override test");
  EXPECT_NE(error_of(kMinimal, {"fluid.drag=nonsense"}).find("/fluid/drag"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"water.depth=-1"}).find("/water/depth"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"no_equals_sign"}).find("--set"), std::string::npos);
}

TEST(Scene, UnknownKeySuggestsNearestName) {
  const std::string e = error_of(R"({"water": {"depth": 5}, "relase": {}})");
  EXPECT_NE(e.find("/relase"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean \"release\""), std::string::npos) << e;
}

TEST(Scene, DryRunNeedsNoCurrentOrFluid) {
  const Scene s = load_scene_text(
      R"({"water": null, "release": {"preset": "explicit", "stones": [{"position": [0,0,1], "diameter": 0.2}]}})");
  EXPECT_FALSE(s.water.present);
  ASSERT_EQ(s.release.stones.size(), 1u);
}

TEST(Scene, ExplicitStonesGroupIntoClassesBySize) {
  const Scene s =
      load_scene_text(R"({"water": {"depth": 10}, "release": {"preset": "explicit", "stones": [
      {"position": [0,0,5], "diameter": 0.3}, {"position": [1,0,5], "diameter": 0.2},
      {"position": [2,0,5], "diameter": 0.3, "density": 2800}, {"position": [3,0,5], "diameter": 0.2}]}})");
  const auto st = make_stones(s);
  ASSERT_EQ(st.size(), 4u);
  EXPECT_EQ(st[1].cls, st[3].cls);
  EXPECT_NE(st[0].cls, st[2].cls);  // same size, other density
  EXPECT_EQ(st[2].density, 2800.0);
}

TEST(Scene, MassGivesEquivalentDiameter) {
  // The source study's table 1: 5 kg at 2831 kg/m^3 is the 0.150 m sphere.
  const Scene s = load_scene_text(R"({"water": {"depth": 15},
      "stones": {"gradation": {"table": [{"mass": 5, "density": 2831, "count": 1}]}},
      "release": {"position": [0, 0, 10]}})");
  EXPECT_NEAR(s.stones.classes[0].diameter, 0.150, 5e-4);
}

TEST(Presets, BagIsPackedWithoutOverlapAtRequestedFraction) {
  const Scene s = load_scene_text(R"({"water": {"depth": 15}, "seed": 3,
      "stones": {"gradation": {"table": [{"diameter": 0.15, "count": 150}, {"diameter": 0.6, "count": 15}]}},
      "release": {"preset": "bag", "position": [0, 0, 10], "solid_fraction": 0.3}})");
  const auto st = make_stones(s);
  ASSERT_EQ(st.size(), 165u);
  double v = 0.0, r_max = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    v += sphere_volume(st[i].diameter);
    EXPECT_EQ(st[i].release_time, 0.0);
    for (std::size_t j = i + 1; j < st.size(); ++j) {
      const double gap =
          (st[i].position - st[j].position).norm() - 0.5 * (st[i].diameter + st[j].diameter);
      ASSERT_GT(gap, 0.0) << "stones " << i << " and " << j << " overlap";
    }
    r_max = std::max(r_max, (st[i].position - s.release.position).norm() + 0.5 * st[i].diameter);
  }
  const double fraction = v / (4.0 / 3.0 * kPi * r_max * r_max * r_max);
  EXPECT_GT(fraction, 0.2);  // the bag radius may grow by 3 % steps when RSA jams
  EXPECT_LE(fraction, 0.3 + 1e-9);
  // Same seed, same bag.
  const auto again = make_stones(s);
  for (std::size_t i = 0; i < st.size(); ++i) EXPECT_EQ(st[i].position, again[i].position);
}

TEST(Presets, PointReleasesInOrderAtInterval) {
  const Scene s = load_scene_text(R"({"water": {"depth": 15},
      "stones": {"gradation": {"table": [{"diameter": 0.2, "count": 3}, {"diameter": 0.4, "count": 2}]}},
      "release": {"preset": "point", "position": [0, 0, 14], "interval": 0.5, "order": "coarse_first"}})");
  const auto st = make_stones(s);
  ASSERT_EQ(st.size(), 5u);
  // Ids in class order; the coarse stones leave first.
  EXPECT_EQ(st[3].release_time, 0.0);
  EXPECT_EQ(st[4].release_time, 0.5);
  EXPECT_EQ(st[0].release_time, 1.0);
  EXPECT_EQ(st[2].release_time, 2.0);
}

}  // namespace
}  // namespace riprap::scene

namespace riprap::scene {
namespace {

const char* kGrab = R"({"water": {"depth": 10.0}, "seed": 2,
  "stones": {"gradation": {"table": [{"diameter": 0.2, "count": 3}, {"diameter": 0.35, "count": 1}]}},
  "release": {"preset": "grab", "position": [0, 0, 12.5], "capacity": 1.5, "porosity": 0.4,
              "opening_time": 2.0}})";

TEST(Presets, GrabFillsItsCapacityWithoutOverlapBottomFirst) {
  const Scene s = load_scene_text(kGrab);
  const auto st = make_stones(s);
  double v = 0.0, t_max = 0.0, t_min = 1e9;
  for (std::size_t i = 0; i < st.size(); ++i) {
    v += sphere_volume(st[i].diameter);
    t_min = std::min(t_min, st[i].release_time);
    t_max = std::max(t_max, st[i].release_time);
    for (std::size_t j = i + 1; j < st.size(); ++j) {
      const double gap =
          (st[i].position - st[j].position).norm() - 0.5 * (st[i].diameter + st[j].diameter);
      ASSERT_GT(gap, 0.0) << i << " " << j;
      // Bottom layers leave first: release time grows with height.
      if (st[i].position.z() < st[j].position.z()) {
        EXPECT_LE(st[i].release_time, st[j].release_time);
      }
    }
  }
  // Solid volume = capacity x (1 - porosity), within one (the largest) stone.
  EXPECT_LE(std::abs(v - 1.5 * 0.6), sphere_volume(0.35));
  // The jaws open over 2 s: the first stone leaves at 0, the last at 2 s.
  EXPECT_EQ(t_min, 0.0);
  EXPECT_NEAR(t_max, 2.0, 1e-12);
}

TEST(Presets, GrabAboveWaterEntersAtFreeFallSpeed) {
  // Released at rest h above the surface, a stone enters at sqrt(2 g h) (air drag neglected).
  const Scene s = load_scene_text(kGrab);
  const auto stones = make_stones(s);
  coupling::Simulation sim(make_one_way_model(s), stones, make_run_controls(s));
  while (!sim.finished()) sim.advance_frame();
  for (std::size_t i = 0; i < stones.size(); ++i) {
    const auto& tr = sim.tracks()[i];
    ASSERT_TRUE(tr.entered);
    const double h = stones[i].position.z() - 10.0;
    ASSERT_GT(h, 0.0);
    EXPECT_NEAR(tr.entry_velocity.norm() / std::sqrt(2.0 * 9.81 * h), 1.0, 0.01) << "stone " << i;
    EXPECT_NEAR(tr.entry_time - tr.release_time, std::sqrt(2.0 * h / 9.81), 1e-6);
  }
}

}  // namespace
}  // namespace riprap::scene

namespace riprap::scene {
namespace {

TEST(Presets, SideDumpPushesRowsOverAMovingEdge) {
  // 23 stones over a 3 m edge at 0.4 m/s push speed from a vessel heading 90 deg at 1.5 m/s.
  const Scene s = load_scene_text(R"({"water": {"depth": 10.0}, "seed": 5,
    "stones": {"gradation": {"table": [{"diameter": 0.3, "count": 15}, {"mass": 16, "count": 8}]}},
    "release": {"preset": "side_dump", "position": [0, 0, 11.0], "heading_deg": 90,
                "edge_length": 3.0, "push_speed": 0.4, "vessel_speed": 1.5, "duration": 20}})");
  const auto st = make_stones(s);
  ASSERT_EQ(st.size(), 23u);  // the table's counts exactly
  double mass = 0.0;
  for (const auto& x : st) mass += x.density * sphere_volume(x.diameter);
  EXPECT_NEAR(mass, 15 * 2650.0 * sphere_volume(0.3) + 8 * 16.0, 1e-9);
  const Vec3 along(0, 1, 0), out(1, 0, 0);  // heading +y; starboard = +x
  double t_max = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const auto& x = st[i];
    EXPECT_GE(x.release_time, 0.0);
    t_max = std::max(t_max, x.release_time);
    EXPECT_NEAR((x.velocity - (0.4 * out + 1.5 * along)).norm(), 0.0, 1e-12);
    // On the edge, which moved with the vessel: along-edge offset within +-L/2.
    const Vec3 rel = x.position - Vec3(0, 0, 11.0) - 1.5 * x.release_time * along;
    EXPECT_LE(std::abs(rel.dot(along)), 1.5 + 1e-12);
    EXPECT_NEAR(rel.dot(out), 0.5 * x.diameter, 1e-12);
    for (std::size_t j = i + 1; j < st.size(); ++j) {
      if (st[j].release_time != x.release_time) continue;  // same row: side by side
      EXPECT_GE((st[j].position - x.position).norm(), 0.5 * (x.diameter + st[j].diameter));
    }
  }
  EXPECT_NEAR(t_max, 20.0, 1e-9);  // the last row leaves at the end of the duration
}

}  // namespace
}  // namespace riprap::scene

namespace riprap::scene {
namespace {

TEST(Presets, BargeReleasesItsLoadThroughTheDoorsOverTheOpeningTime) {
  // 60 t of 100 kg stones (bulk at porosity 0.4) in a 12 x 5 x 3 m hold, doors 2 m under the
  // surface, opening over 8 s while the barge sails at 1 m/s toward +y.
  const Scene s = load_scene_text(R"({"water": {"depth": 12.0}, "seed": 9,
    "stones": {"gradation": {"table": [{"mass": 100, "count": 1}]}},
    "release": {"preset": "barge", "position": [0, 0], "hold_length": 12, "hold_width": 5,
                "hold_height": 3, "load_mass": 60000, "draft": 2.0, "opening_time": 8,
                "heading_deg": 90, "vessel_speed": 1.0}})");
  const auto st = make_stones(s);
  double mass = 0.0, t_min = 1e9, t_max = 0.0;
  for (const auto& x : st) {
    mass += x.density * sphere_volume(x.diameter);
    t_min = std::min(t_min, x.release_time);
    t_max = std::max(t_max, x.release_time);
    EXPECT_GE(x.position.z() - 0.5 * x.diameter, 10.0 - 1e-9);  // above the doors
    EXPECT_NEAR((x.velocity - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(mass, 60000.0, 100.0);  // within one stone
  EXPECT_EQ(t_min, 0.0);
  EXPECT_NEAR(t_max, 8.0, 1e-12);  // the load leaves over the opening time
  for (std::size_t i = 0; i < st.size(); ++i) {
    for (std::size_t j = i + 1; j < st.size(); ++j) {
      // Undo the sailing (stones leave from where the hold is at their release) to compare the
      // packing in the hold: no overlap, lower stones leave first.
      const Vec3 pi = st[i].position - st[i].release_time * Vec3(0, 1, 0);
      const Vec3 pj = st[j].position - st[j].release_time * Vec3(0, 1, 0);
      ASSERT_GE((pi - pj).norm(), 0.5 * (st[i].diameter + st[j].diameter)) << i << " " << j;
      if (pi.z() < pj.z()) {
        EXPECT_LE(st[i].release_time, st[j].release_time);
      }
    }
  }
}

}  // namespace
}  // namespace riprap::scene
