// Placement metrics on constructed deposits whose answers are known by construction: a uniform
// layer, the same layer with a square hole, every stone outside, a shifted layer; the thickness
// map keeps every stone's volume (conservation), polygon area and centroid against hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/placement.hpp"
#include "common/vec3.hpp"

namespace riprap::analysis {
namespace {

constexpr double kH = 0.5;  // map cell [m]
constexpr double kD = 0.5;  // stone diameter = the cell: one stone per cell, wholly inside it

PlacementSpec square_design(double thickness) {
  PlacementSpec s;
  s.area = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  s.thickness = thickness;
  s.porosity = 0.4;
  s.cell_size = kH;
  return s;
}

// One stone at the centre of every cell of [x0, x0 + 10] x [y0, y0 + 10], except those for which
// skip(i, j) holds.
template <class Skip>
std::vector<DepositStone> lattice(double x0, double y0, Skip skip) {
  std::vector<DepositStone> st;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      if (skip(i, j)) continue;
      DepositStone s;
      s.x = x0 + (i + 0.5) * kH;
      s.y = y0 + (j + 0.5) * kH;
      s.diameter = kD;
      s.mass = 2650.0 * sphere_volume(kD);
      st.push_back(s);
    }
  return st;
}

// Bulk thickness of one stone spread over one cell: V / ((1 - n) h^2).
double one_stone_layer() {
  return sphere_volume(kD) / (0.6 * kH * kH);
}

TEST(Placement, UniformLayerCoversTheAreaWithZeroVariation) {
  const double t = one_stone_layer();
  const Placement p = evaluate_placement(square_design(t * (1 - 1e-9)),
                                         lattice(0, 0, [](int, int) { return false; }));
  EXPECT_EQ(p.cells_inside, 400u);
  EXPECT_NEAR(p.mean_thickness_inside, t, 1e-12 * t);
  EXPECT_LT(p.thickness_cv, 1e-12);
  ASSERT_TRUE(p.coverage.has_value());
  EXPECT_DOUBLE_EQ(*p.coverage, 1.0);
  ASSERT_TRUE(p.thin_patch.has_value());
  EXPECT_EQ(p.thin_patch->cells, 0u);
  EXPECT_EQ(p.inside, 400u);
  EXPECT_NEAR(p.rock_volume_wasted, 0.0, 1e-12);
  EXPECT_NEAR(std::hypot(p.centroid_offset[0], p.centroid_offset[1]), 0.0, 1e-12);
}

TEST(Placement, SquareHoleIsTheBarePatchAndTheMissingCoverage) {
  const double t = one_stone_layer();
  // A 4 x 4 hole: cells 6..9 in i and 11..14 in j, i.e. [3, 5] x [5.5, 7.5].
  const auto hole = [](int i, int j) { return i >= 6 && i <= 9 && j >= 11 && j <= 14; };
  const Placement p = evaluate_placement(square_design(t * (1 - 1e-9)), lattice(0, 0, hole));
  ASSERT_TRUE(p.coverage.has_value());
  EXPECT_DOUBLE_EQ(*p.coverage, 1.0 - 16.0 / 400.0);
  ASSERT_TRUE(p.thin_patch.has_value());
  EXPECT_EQ(p.thin_patch->cells, 16u);
  EXPECT_DOUBLE_EQ(p.thin_patch->area, 16 * kH * kH);
  EXPECT_NEAR(p.thin_patch->centre[0], 4.0, 1e-12);
  EXPECT_NEAR(p.thin_patch->centre[1], 6.5, 1e-12);
  // 16 empty cells of 400: mean (384/400) t, CV sqrt(p (1 - p)) / (1 - p) with p = 16/400.
  const double q = 16.0 / 400.0;
  EXPECT_NEAR(p.mean_thickness_inside, (1 - q) * t, 1e-12 * t);
  EXPECT_NEAR(p.thickness_cv, std::sqrt(q * (1 - q)) / (1 - q), 1e-12);
}

TEST(Placement, AllStonesOutsideWasteEverything) {
  const double t = one_stone_layer();
  const auto st = lattice(20, 0, [](int, int) { return false; });
  const Placement p = evaluate_placement(square_design(t), st);
  EXPECT_EQ(p.inside, 0u);
  EXPECT_DOUBLE_EQ(p.mass_inside, 0.0);
  EXPECT_NEAR(p.rock_volume_wasted, p.rock_volume, 1e-15 * p.rock_volume);
  EXPECT_NEAR(p.rock_volume, 400 * sphere_volume(kD), 1e-12);
  ASSERT_TRUE(p.coverage.has_value());
  EXPECT_DOUBLE_EQ(*p.coverage, 0.0);
  EXPECT_EQ(p.thin_patch->cells, 400u);  // the whole area is bare
  EXPECT_DOUBLE_EQ(p.thin_patch->area, 100.0);
}

TEST(Placement, ExitedStonesAreWastedAndNotMapped) {
  auto st = lattice(0, 0, [](int, int) { return false; });
  for (std::size_t k = 0; k < st.size(); k += 2) st[k].resting = false;  // half left the domain
  const Placement p = evaluate_placement(square_design(0.0), st);
  EXPECT_EQ(p.resting, 200u);
  EXPECT_NEAR(p.rock_volume_wasted, 200 * sphere_volume(kD), 1e-12);
  EXPECT_NEAR(p.mean_thickness_inside, 0.5 * one_stone_layer(), 1e-12);
  EXPECT_FALSE(p.coverage.has_value());  // no design thickness: no coverage
}

TEST(Placement, CentroidOffsetSplitsAlongAndAcrossTheCurrent) {
  // The layer shifted by (+1, +0.5); current towards +y: along = +0.5, across (left) = -1.
  PlacementSpec spec = square_design(0.0);
  spec.current_direction_deg = 90.0;
  const Placement p = evaluate_placement(spec, lattice(1.0, 0.5, [](int, int) { return false; }));
  EXPECT_NEAR(p.centroid_offset[0], 1.0, 1e-12);
  EXPECT_NEAR(p.centroid_offset[1], 0.5, 1e-12);
  EXPECT_NEAR(p.along_bias, 0.5, 1e-12);
  EXPECT_NEAR(p.cross_bias, -1.0, 1e-12);
  ASSERT_EQ(p.classes.size(), 1u);
  EXPECT_NEAR(p.classes[0].along, 0.5, 1e-12);
}

TEST(Placement, MapKeepsEveryStonesVolume) {
  // Stones of mixed sizes, some larger than a cell and some far smaller, at random positions:
  // the bulk volume on the map times (1 - n) is the rock volume (conservation).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 13.0), dia(0.01, 1.6);
  std::vector<DepositStone> st(500);
  double vol = 0.0;
  for (DepositStone& s : st) {
    s.x = pos(rng), s.y = pos(rng), s.diameter = dia(rng), s.mass = 1.0;
    vol += sphere_volume(s.diameter);
  }
  const Placement p = evaluate_placement(square_design(0.3), st);
  double bulk = 0.0;
  for (double t : p.map.thickness) bulk += t * p.map.cell_area();
  EXPECT_NEAR(bulk * 0.6, vol, 1e-12 * vol);
}

TEST(Placement, AutoCellIsTwiceTheMedianRestingDiameter) {
  auto st = lattice(0, 0, [](int, int) { return false; });
  for (std::size_t k = 0; k < st.size(); ++k) st[k].diameter = k < 150 ? 0.2 : 0.4;
  EXPECT_DOUBLE_EQ(auto_cell_size(st, 10.0), 0.8);
  EXPECT_DOUBLE_EQ(auto_cell_size(st, 1000.0), 1000.0 / 400.0);  // at most 400 cells a side
}

TEST(Polygon, LShapeAreaAndCentroidByHand) {
  // Two unit squares plus one: area 3; centroid ((2 x 1 + 0.5) / 3, (2 x 0.5 + 1.5) / 3).
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(area(l), 3.0);
  EXPECT_NEAR(centroid(l)[0], 2.5 / 3.0, 1e-15);
  EXPECT_NEAR(centroid(l)[1], 2.5 / 3.0, 1e-15);
  EXPECT_TRUE(inside(l, 0.5, 1.5));
  EXPECT_FALSE(inside(l, 1.5, 1.5));
}

}  // namespace
}  // namespace riprap::analysis
