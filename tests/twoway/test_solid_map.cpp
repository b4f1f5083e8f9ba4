// Solids to the grid (coupling/solid_map.hpp): solid volume is conserved exactly for stones at
// cell corners, against the boundaries and for d / dx from 0.2 to 4; the kernel keeps the stone's
// centroid where it has room; the centre mode is the particle-centroid method; the clamp of
// alpha_f is counted with the volume it left out.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/solid_map.hpp"

namespace riprap::coupling {
namespace {

fluid::Grid box_grid(double h) {
  fluid::GridSpec gs;
  gs.origin = Vec3(0.0, 0.0, 0.0);
  gs.length = Vec3(4.0, 3.0, 2.0);
  gs.cell_size = h;
  return fluid::Grid(gs);
}

double mapped_volume(const fluid::Grid& g, const MapSpec& s, const Vec3& x, double d) {
  SolidMap m;
  m.reset(g);
  m.add(g, s, x, d, sphere_volume(d));
  m.finish(g, s);
  return m.mapped_volume;
}

TEST(SolidMap, VolumeConservedAtCornersBoundariesAndAllSizes) {
  const double h = 0.2;
  const fluid::Grid g = box_grid(h);
  double worst = 0.0;
  for (double ratio : {0.2, 0.33, 0.5, 1.0, 2.0, 3.0, 4.0}) {
    const double d = ratio * h;
    const std::vector<Vec3> places = {
        Vec3(2.0, 1.4, 1.0),                  // cell corner
        Vec3(2.1, 1.5, 1.1),                  // cell centre
        Vec3(1.0, 1.0, 0.5 * d),              // resting on the bed
        Vec3(0.0, 0.0, 0.0),                  // box corner (centre on three faces)
        Vec3(4.0, 3.0, 2.0),                  // opposite corner (surface)
        Vec3(0.03, 2.97, 1.93),               // inside, within a cell of three faces
        Vec3(2.0 + 1e-13, 1.4 - 1e-13, 1.0),  // a hair off a corner
    };
    for (const auto mode : {MapMode::kernel, MapMode::centre})
      for (double width : {0.5, 1.0, 2.0}) {
        MapSpec s;
        s.mode = mode;
        s.kernel_width = width;
        s.alpha_min = 1e-9;  // no clamp: the test is the mapping
        for (const Vec3& x : places) {
          const double v = sphere_volume(d);
          const double rel = std::abs(mapped_volume(g, s, x, d) - v) / v;
          worst = std::max(worst, rel);
          EXPECT_LT(rel, 1e-12) << "d/dx " << ratio << " at " << x.transpose();
        }
      }
  }
  RecordProperty("worst_relative_volume_error", std::to_string(worst));
}

TEST(SolidMap, WeightsArePositiveAndKernelKeepsCentroidAwayFromWalls) {
  const double h = 0.05;
  const fluid::Grid g = box_grid(h);
  MapSpec s;
  for (double ratio : {1.0, 2.0, 4.0}) {
    const double d = ratio * h;  // sigma = d >= h, walls out of reach
    const Vec3 x(2.037, 1.461, 1.013);
    std::vector<CellWeight> w;
    stone_weights(g, s, x, d, w);
    Vec3 c = Vec3::Zero();
    for (const auto& e : w) {
      EXPECT_GE(e.w, 0.0);
      const int i = int(e.cell % g.n[0]), j = int((e.cell / g.n[0]) % g.n[1]),
                k = int(e.cell / (std::size_t(g.n[0]) * g.n[1]));
      c += e.w * g.cell_centre(i, j, k);
    }
    EXPECT_LT((c - x).norm(), 1e-3 * h) << "d/dx " << ratio;
  }
  // Against the bed the mirrored kernel folds inward: the centroid moves up, never below z = 0.
  std::vector<CellWeight> w;
  stone_weights(g, s, Vec3(2.0, 1.5, 0.1), 0.2, w);
  double zc = 0.0;
  for (const auto& e : w) zc += e.w * (double(e.cell / (std::size_t(g.n[0]) * g.n[1])) + 0.5) * h;
  EXPECT_GT(zc, 0.1);
  EXPECT_LT(zc, 0.1 + 0.2);
}

TEST(SolidMap, CentreModeIsTheCellOfTheCentre) {
  const fluid::Grid g = box_grid(0.2);
  MapSpec s;
  s.mode = MapMode::centre;
  std::vector<CellWeight> w;
  stone_weights(g, s, Vec3(1.05, 0.61, 0.39), 0.5, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].cell, g.cell_index(5, 3, 1));
  EXPECT_DOUBLE_EQ(w[0].w, 1.0);
}

TEST(SolidMap, ClampIsCountedWithTheVolumeItLeavesOut) {
  const fluid::Grid g = box_grid(0.2);
  MapSpec s;
  s.mode = MapMode::centre;
  s.alpha_min = 0.1;
  SolidMap m;
  m.reset(g);
  const double vc = g.cell_volume(), d = 0.2;  // V_p / V_c = pi / 6 = 0.524 per stone
  for (int k = 0; k < 3; ++k) m.add(g, s, Vec3(1.1, 1.1, 1.1), d, sphere_volume(d));
  m.add(g, s, Vec3(2.1, 1.1, 1.1), d, sphere_volume(d));  // alone: not clamped
  m.finish(g, s);
  EXPECT_EQ(m.clamped_cells, 1u);
  const double solid = 3.0 * sphere_volume(d) / vc;
  EXPECT_NEAR(m.clamped_volume, (solid - 0.9) * vc, 1e-15);
  EXPECT_DOUBLE_EQ(m.alpha[g.cell_index(5, 5, 5)], 0.1);
  EXPECT_NEAR(m.alpha[g.cell_index(10, 5, 5)], 1.0 - kPi / 6.0, 1e-14);
}

}  // namespace
}  // namespace riprap::coupling
