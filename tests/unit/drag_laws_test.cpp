// Drag laws against C_D tables (values computed from the
// published formulas; printed to 3-4 significant figures, hence the 0.5 % tolerance).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/drag_laws.hpp"

namespace riprap::coupling {
namespace {

struct Row {
  double re;
  double sn, kh, hkl, df, hl, ganser, bl, cheng;
};

// C_D of an isolated sphere (HKL-Benyahia at phi = 1e-6).
const Row kTable[] = {
    {0.1, 247.4, 241.1, 240.9, 249.9, 249.9, 245.9, 247.5, 242.8},
    {1, 27.60, 25.09, 24.49, 29.49, 28.47, 26.68, 27.60, 26.62},
    {10, 4.151, 3.486, 2.845, 4.613, 4.411, 3.618, 4.128, 4.255},
    {100, 1.092, 1.326, 0.681, 1.232, 1.150, 0.805, 1.073, 1.102},
    {1e3, 0.440, 1.110, 0.464, 0.611, 0.484, 0.374, 0.463, 0.466},
    {1e4, 0.440, 1.088, 0.442, 0.460, 0.440, 0.440, 0.411, 0.417},
    {1e5, 0.440, 1.086, 0.440, 0.416, 0.490, 0.469, 0.466, 0.470},
    {1e6, 0.440, 1.086, 0.440, 0.403, 0.471, 0.452, 0.447, 0.475},
};

void expect_cd(const DragLaw& law, double re, double expected, double eps = 1.0) {
  const double cd = drag_cd(law, re, eps);
  EXPECT_NEAR(cd / expected, 1.0, 5e-3)
      << drag_name(law) << " at Re = " << re << ": C_D = " << cd << ", table " << expected;
}

TEST(DragLaws, IsolatedSphereTableOracles45) {
  for (const Row& r : kTable) {
    expect_cd(SchillerNaumann{}, r.re, r.sn);
    expect_cd(KochHillCfdem{}, r.re, r.kh);
    expect_cd(BenyahiaHkl{}, r.re, r.hkl, 1.0 - 1e-6);
    expect_cd(DiFelice{}, r.re, r.df);
    expect_cd(HaiderLevenspiel{1.0}, r.re, r.hl);
    expect_cd(Ganser{1.0}, r.re, r.ganser);
    expect_cd(BrownLawler{}, r.re, r.bl);
    expect_cd(Cheng{}, r.re, r.cheng);
  }
}

TEST(DragLaws, VoidageDependenceAtRe1e5Oracles43) {
  // phi = solids fraction seen by the stone: {phi, KochHill, HKL-Benyahia, DiFelice}.
  const double rows[][4] = {{0.02, 1.098, 0.626, 0.431},
                            {0.065, 1.114, 0.956, 0.467},
                            {0.20, 1.110, 1.110, 0.611},
                            {0.40, 1.169, 1.169, 1.004}};
  for (const auto& r : rows) {
    // The table's first row is labelled "0.019 ... ~ 0.02"; its HKL value (0.626) is the one at
    // phi = 0.02 (0.617 at 0.019); KochHill and DiFelice agree at both to the printed digits.
    const double phi = r[0];
    expect_cd(KochHillCfdem{}, 1e5, r[1], 1.0 - phi);
    expect_cd(BenyahiaHkl{}, 1e5, r[2], 1.0 - phi);
    expect_cd(DiFelice{}, 1e5, r[3], 1.0 - phi);
  }
}

TEST(DragLaws, ShapeCorrectionsAtRe1e5) {
  // Haider & Levenspiel (1989) / Ganser (1993) C_D at Re = 1e5 by sphericity (2 digits printed).
  const double rows[][3] = {
      {0.9, 0.89, 0.95}, {0.8, 1.42, 1.38}, {0.7, 2.01, 1.92}, {0.6, 2.69, 2.66}};
  for (const auto& r : rows) {
    EXPECT_NEAR(drag_cd(HaiderLevenspiel{r[0]}, 1e5), r[1], 0.006) << "H-L phi_s = " << r[0];
    EXPECT_NEAR(drag_cd(Ganser{r[0]}, 1e5), r[2], 0.006) << "Ganser phi_s = " << r[0];
  }
}

TEST(DragLaws, EachLawReachesItsOwnCreepingFlowLimit) {
  // As Re -> 0 an isolated sphere's C_D Re / 24 tends to each law's own limit: 1 (Stokes) for
  // every law built on 24/Re (1 + ...), and 4.8^2 / 24 = 0.96 for Di Felice, whose Dallavalle
  // C_D = (0.63 + 4.8 / Re^(1/2))^2 is 23.04 / Re there. At Re = 1e-8 the corrections are below
  // 2e-6 (H-L: 0.186 Re^0.653; Dallavalle: 2 x 0.63 / 4.8 Re^(1/2) = 2.6e-5).
  for (const auto& name : drag_names()) {
    DragLaw law;
    ASSERT_TRUE(make_drag_law(name, 1.0, law));
    const double limit = name == "di_felice" ? 4.8 * 4.8 / 24.0 : 1.0;
    EXPECT_NEAR(drag_cd(law, 1e-8) * 1e-8 / 24.0, limit, 3e-5) << name;
  }
}

TEST(DragLaws, ContinuousAcrossRegimeSwitches) {
  // Schiller-Naumann switches to 0.44 at Re = 1000 with a known 0.35 % step (0.4385 -> 0.44).
  const double below = drag_cd(SchillerNaumann{}, 1000.0),
               above = drag_cd(SchillerNaumann{}, 1000.0001);
  EXPECT_NEAR(below, 0.4385, 5e-4);
  EXPECT_LT(std::abs(above / below - 1.0), 4e-3);
  // HKL-Benyahia switches between its low- and high-Re branches at Re_T2 (dense) and Re_T1
  // (dilute). C_D Re is proportional to F, whose steepest form F0 + F1 Re^2 has
  // d ln F / d ln Re < 2, so between neighbours 0.1 % apart in Re it changes by less than
  // 2 ln(1.001) = 0.2 %; a jump at a switch would show as more.
  for (double phi : {0.005, 0.05, 0.2}) {
    double prev = drag_cd(BenyahiaHkl{}, 0.01, 1.0 - phi) * 0.01;
    for (double re = 0.01 * 1.001; re < 1e4; re *= 1.001) {
      const double cur = drag_cd(BenyahiaHkl{}, re, 1.0 - phi) * re;  // C_D Re, smooth in Re
      EXPECT_LT(std::abs(std::log(cur / prev)), 2.0 * std::log(1.001) * (1.0 + 1e-6))
          << "phi " << phi << " Re " << re;
      prev = cur;
    }
  }
}

TEST(DragLaws, TableNamesRoundTrip) {
  for (const auto& name : drag_names()) {
    DragLaw law;
    ASSERT_TRUE(make_drag_law(name, 0.8, law));
    EXPECT_EQ(drag_name(law), name);
    EXPECT_FALSE(drag_reference(law).empty());
    EXPECT_GT(drag_beta(law, {0.2, 1.0, 1000.0, 1e-6, 1.0}), 0.0);
  }
  DragLaw law;
  EXPECT_FALSE(make_drag_law("stokes_only", 1.0, law));
}

}  // namespace
}  // namespace riprap::coupling

namespace riprap::coupling {
namespace {

TEST(DragLaws, ClampedFluidFractionsAreCounted) {
  // CFDEM clamps the fluid fraction it interpolates to [0.4, 1] (KochHillDrag) and [0.3, 1]
  // (DiFeliceDrag); the clamp changes nothing below the floor, so each use is counted.
  DragClamps c;
  const auto beta = [&](const DragLaw& law, double eps) {
    return drag_beta(law, {0.2, 1.0, 1000.0, 1e-6, eps, &c});
  };
  EXPECT_EQ(beta(KochHillCfdem{}, 0.2), beta(KochHillCfdem{}, 0.4));
  EXPECT_EQ(c.below.load(), 1);
  beta(KochHillCfdem{}, 1.2);
  EXPECT_EQ(c.above.load(), 1);
  beta(DiFelice{}, 0.35);  // inside Di Felice's range
  EXPECT_EQ(c.total(), 2);
  beta(DiFelice{}, 0.25);
  EXPECT_EQ(c.below.load(), 2);
  beta(SchillerNaumann{}, 0.1);  // an isolated-sphere law ignores eps: nothing clamped
  beta(KochHillCfdem{}, 0.7);
  EXPECT_EQ(c.total(), 3);
  EXPECT_EQ(drag_fluid_fraction_floor(KochHillCfdem{}), 0.4);
  EXPECT_EQ(drag_fluid_fraction_floor(DiFelice{}), 0.3);
}

}  // namespace
}  // namespace riprap::coupling
