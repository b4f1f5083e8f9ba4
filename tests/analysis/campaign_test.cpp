// Campaign analysis on constructed thickness maps with known answers: the largest deficit region
// (by missing volume, not by area), its deficit-weighted centre, the excess above the design, and
// the suggested next throw (release = centre - offset, load = missing rock, capped at the hold).
#include <gtest/gtest.h>

#include "analysis/campaign.hpp"

namespace riprap::analysis {
namespace {

// 20 x 10 cells of 0.5 m, all inside, at the design thickness 1 m except where set.
ThicknessMap layer() {
  ThicknessMap m;
  m.x0 = 10.0, m.y0 = -2.5, m.h = 0.5, m.nx = 20, m.ny = 10;
  m.thickness.assign(200, 1.0);
  m.in_area.assign(200, 1);
  return m;
}

TEST(CampaignAnalysis, LargestDeficitIsTheMostMissingVolume) {
  ThicknessMap m = layer();
  // A bare 2 x 2 block (missing 4 x 1 x 0.25 = 1.0 m^3) and a half-thick 3 x 3 block (missing
  // 9 x 0.5 x 0.25 = 1.125 m^3): the second is the larger deficit, though shallower.
  for (int j = 1; j <= 2; ++j)
    for (int i = 1; i <= 2; ++i) m.thickness[m.index(i, j)] = 0.0;
  for (int j = 5; j <= 7; ++j)
    for (int i = 12; i <= 14; ++i) m.thickness[m.index(i, j)] = 0.5;
  const auto d = largest_deficit(m, 1.0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->cells, 9u);
  EXPECT_NEAR(d->area, 9 * 0.25, 1e-12);
  EXPECT_NEAR(d->bulk_volume, 1.125, 1e-12);
  // Centre of cell (13, 6): x = 10 + 13.5 * 0.5, y = -2.5 + 6.5 * 0.5.
  EXPECT_NEAR(d->centre[0], 16.75, 1e-12);
  EXPECT_NEAR(d->centre[1], 0.75, 1e-12);
  EXPECT_NEAR(excess_volume(m, 1.0), 0.0, 1e-12);
}

TEST(CampaignAnalysis, CentreIsDeficitWeighted) {
  ThicknessMap m = layer();
  // Two neighbouring cells, one bare (missing 1 m) and one at 0.75 m (missing 0.25 m): the
  // centre lies 1/5 of the way from the bare cell's centre to the other's.
  m.thickness[m.index(4, 4)] = 0.0;
  m.thickness[m.index(5, 4)] = 0.75;
  m.thickness[m.index(8, 8)] = 1.5;  // 0.5 m too thick over one cell
  const auto d = largest_deficit(m, 1.0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->cells, 2u);
  EXPECT_NEAR(d->centre[0], 10.0 + 4.5 * 0.5 + 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(d->centre[1], -2.5 + 4.5 * 0.5, 1e-12);
  EXPECT_NEAR(excess_volume(m, 1.0), 0.5 * 0.25, 1e-12);
}

TEST(CampaignAnalysis, OutsideCellsAndAFullLayerHaveNoDeficit) {
  ThicknessMap m = layer();
  m.in_area[m.index(0, 0)] = 0;
  m.thickness[m.index(0, 0)] = 0.0;  // bare, but outside the design area
  EXPECT_FALSE(largest_deficit(m, 1.0));
  EXPECT_FALSE(suggest_next_throw(m, 1.0, 0.4, {1.0, 0.0}, 2650.0, 1e4));
  EXPECT_FALSE(largest_deficit(m, 0.0));  // no design thickness
}

TEST(CampaignAnalysis, NextThrowAimsItsCentroidAtTheDeficit) {
  ThicknessMap m = layer();
  for (int j = 5; j <= 7; ++j)
    for (int i = 12; i <= 14; ++i) m.thickness[m.index(i, j)] = 0.5;
  // Missing bulk 1.125 m^3 at porosity 0.4: 0.675 m^3 of rock, 1788.75 kg at 2650 kg/m^3.
  const auto t = suggest_next_throw(m, 1.0, 0.4, {2.0, -0.5}, 2650.0, 1e4);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->release[0], 16.75 - 2.0, 1e-12);
  EXPECT_NEAR(t->release[1], 0.75 + 0.5, 1e-12);
  EXPECT_NEAR(t->deficit_mass, 1788.75, 1e-9);
  EXPECT_NEAR(t->load_mass, 1788.75, 1e-9);
  EXPECT_FALSE(t->capped);
  const auto c = suggest_next_throw(m, 1.0, 0.4, {2.0, -0.5}, 2650.0, 1000.0);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->capped);
  EXPECT_NEAR(c->load_mass, 1000.0, 1e-12);
}

}  // namespace
}  // namespace riprap::analysis
