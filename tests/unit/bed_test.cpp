// Bed geometry: planes, heightmaps and what the one-way run makes of them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/bed_surface.hpp"
#include "common/error.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

fs::path write_csv(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (name + std::to_string(getpid()) + ".csv");
  std::ofstream(p) << text;
  return p;
}

TEST(Bed, HeightmapOfAPlaneIsThatPlane) {
  // z = 1 + 0.2 x - 0.1 y sampled on a grid: bilinear reproduces it exactly.
  HeightGrid g{-5.0, -4.0, 1.0, 2.0, 11, 5, {}};
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) g.z.push_back(1.0 + 0.2 * (g.x0 + i) - 0.1 * (g.y0 + 2.0 * j));
  const BedSurface hm = BedSurface::heightmap(g);
  const Vec3 n = Vec3(-0.2, 0.1, 1.0).normalized();
  const BedSurface pl = BedSurface::plane(Vec3(0, 0, 1), n);
  for (const Vec3& x : {Vec3(0.3, 0.7, 4.0), Vec3(-2.2, 1.9, -1.0), Vec3(3.9, -3.1, 2.5)}) {
    EXPECT_NEAR(hm.height(x.x(), x.y()), 1.0 + 0.2 * x.x() - 0.1 * x.y(), 1e-12);
    EXPECT_NEAR(hm.nearest(x).distance, pl.nearest(x).distance, 1e-12);
    EXPECT_NEAR((hm.nearest(x).normal - n).norm(), 0.0, 1e-12);
  }
}

TEST(Bed, HeightmapNearestPointMatchesBruteForceOnACurvedBed) {
  // z = 0.05 (x^2 + y^2) on a 0.25 m grid; the distance to the bilinear surface by brute force
  // over a fine sampling of it, against the three-step foot-point iteration.
  HeightGrid g{-4.0, -4.0, 0.25, 0.25, 33, 33, {}};
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.x0 + i * g.dx, y = g.y0 + j * g.dy;
      g.z.push_back(0.05 * (x * x + y * y));
    }
  const BedSurface hm = BedSurface::heightmap(g);
  for (const Vec3& c : {Vec3(1.3, 0.4, 0.6), Vec3(-2.1, 1.7, 0.9), Vec3(0.0, -2.6, 0.5)}) {
    double best = 1e9;
    for (double x = c.x() - 1.0; x <= c.x() + 1.0; x += 0.002)
      for (double y = c.y() - 1.0; y <= c.y() + 1.0; y += 0.002)
        best = std::min(best, (c - Vec3(x, y, hm.height(x, y))).norm());
    EXPECT_NEAR(hm.nearest(c).distance, best, 2e-3 * best) << c.transpose();
  }
}

TEST(Bed, HeightmapCsvIsReadAndBadFilesNameTheKey) {
  const fs::path ok = write_csv("hm_ok", "# a comment\nx0,y0,dx,dy\n-1,-2,0.5,1\n0,0,1\n1,1,2\n");
  const HeightGrid g = read_height_csv(ok, "/bed/file");
  EXPECT_EQ(g.nx, 3);
  EXPECT_EQ(g.ny, 2);
  EXPECT_EQ(g.z[5], 2.0);
  EXPECT_EQ(g.x1(), 0.0);
  for (const char* bad : {"x,y\n0,0,1,1\n0,0\n0,0\n", "x0,y0,dx,dy\n0,0,0,1\n0,0\n0,0\n",
                          "x0,y0,dx,dy\n0,0,1,1\n0,0\n0,zz\n", "x0,y0,dx,dy\n0,0,1,1\n0,0\n0\n",
                          "x0,y0,dx,dy\n0,0,1,1\n0,0\n"}) {
    const fs::path p = write_csv("hm_bad", bad);
    try {
      read_height_csv(p, "/bed/file");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.pointer(), "/bed/file") << bad;
    }
  }
  fs::remove(ok);
}

TEST(Bed, OneWayStoneLandsOnTheSlopedPlaneWithItsSurfaceTouching) {
  // 20 deg slope descending toward +y (dip direction 90) through (0, 0, 0), 12 m of still
  // water: the stone stops when its centre is r from the plane along the normal.
  const Scene s = load_scene_text(R"({"water": {"depth": 12},
      "bed": {"type": "plane", "slope_deg": 20, "dip_direction_deg": 90},
      "stones": {"gradation": {"table": [{"diameter": 0.4, "count": 1}]}},
      "release": {"preset": "point", "position": [1, 3, 11]}})");
  coupling::Simulation sim(make_one_way_model(s), make_stones(s), make_run_controls(s));
  while (!sim.finished()) sim.advance_frame();
  const auto& tr = sim.tracks()[0];
  ASSERT_EQ(tr.status, coupling::StoneStatus::landed);
  const Vec3 n(0.0, std::sin(20 * kDeg), std::cos(20 * kDeg));
  EXPECT_NEAR(tr.landing_point.dot(n), 0.2, 1e-9);
  // Falling straight down in still water, it lands at z = bed(3) + r / cos(20 deg).
  EXPECT_NEAR(tr.landing_point.z(), -3.0 * std::tan(20 * kDeg) + 0.2 / std::cos(20 * kDeg), 1e-6);
}

TEST(Bed, CurrentProfileFollowsTheLocalColumnOverASlope) {
  // Log profile in 10 m of water over a bed 2 m below z = 0 at x = 10 (slope 11.31 deg): at
  // mid-column the speed is the flat profile's at mid-depth; at the bed it is zero.
  const std::string text = R"({"water": {"depth": 10},
      "current": {"profile": "log", "mean_speed": 1.5, "bed_roughness": 0.1},
      "bed": {"type": "plane", "slope_deg": 11.309932474020215},
      "stones": {"gradation": {"table": [{"diameter": 0.3, "count": 1}]}},
      "release": {"position": [0, 0, 9]}})";
  const coupling::OneWayModel m = make_one_way_model(load_scene_text(text));
  const double zb = -2.0;  // bed height at x = 10
  EXPECT_NEAR(m.bed.height(10.0, 0.0), zb, 1e-12);
  const double u_mid = coupling::current_velocity(m, Vec3(10.0, 0.0, 0.5 * (10.0 + zb)), 0.0).x();
  EXPECT_NEAR(u_mid, m.current.speed(5.0), 1e-12);
  EXPECT_EQ(coupling::current_velocity(m, Vec3(10.0, 0.0, zb), 0.0).norm(), 0.0);
  // Depth mean over the local column is still the requested 1.5 m/s (midpoint rule).
  double sum = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double z = zb + (k + 0.5) * (10.0 - zb) / n;
    sum += coupling::current_velocity(m, Vec3(10.0, 0.0, z), 0.0).x();
  }
  EXPECT_NEAR(sum / n, 1.5, 2e-3);
}

TEST(Bed, HeightmapSceneDefaultsTheDomainToTheGridAndRefusesReleasesBelowIt) {
  const fs::path csv = write_csv("hm_scene", "x0,y0,dx,dy\n0,0,5,5\n0,0,0\n1,1,1\n2,2,2\n");
  const auto scene_at = [&](const char* z) {
    return std::string(R"({"water": {"depth": 10}, "bed": {"type": "heightmap", "file": ")") +
           csv.string() +
           R"(", "friction": 0.7}, "stones": {"gradation": {"table": [{"diameter": 0.3,
           "count": 1}]}}, "release": {"position": [5, 5, )" +
           z + "]}}";
  };
  const std::string ok = scene_at("8");
  const Scene s = load_scene_text(ok);
  EXPECT_EQ(s.domain.x1, 10.0);
  EXPECT_EQ(s.domain.y1, 10.0);
  EXPECT_EQ(s.contact.dem.stone_bed.friction, 0.7);
  EXPECT_NEAR(s.bed.surface.height(5, 5), 1.0, 1e-12);
  try {
    load_scene_text(scene_at("1.1"));
    ADD_FAILURE() << "release inside the bed accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/release/position");
  }
  fs::remove(csv);
}

}  // namespace
}  // namespace riprap::scene
