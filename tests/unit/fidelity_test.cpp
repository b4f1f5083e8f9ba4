// The fidelity choice: Bush, Thurber & Blanchette (2003) fall-out height Z_f = 9 a N^(1/2) of a
// compact group against the depth; spread-out releases are not clouds.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/fidelity.hpp"

namespace riprap::coupling {
namespace {

std::vector<StoneInit> row(int n, double spacing, double d) {
  std::vector<StoneInit> st;
  for (int i = 0; i < n; ++i) {
    StoneInit s;
    s.id = i;
    s.diameter = d;
    s.density = 2650;
    s.position = Vec3(0, spacing * i, 10);
    st.push_back(s);
  }
  return st;
}

TEST(Fidelity, CompactGroupIsACloudSpreadRowIsNot) {
  const std::vector<double> w(100, 2.0);
  // 100 stones of d = 0.2 touching in a 10 x 10 x 1 block: compact; Z_f = 9 x 0.1 x 10 = 9 m.
  std::vector<StoneInit> block;
  for (int i = 0; i < 100; ++i) {
    StoneInit s;
    s.diameter = 0.2;
    s.position = Vec3(0.2 * (i % 10), 0.2 * (i / 10 % 10), 10);
    block.push_back(s);
  }
  const FidelityChoice c = choose_fidelity(CouplingRequest::automatic, block, w, 15.0, true);
  EXPECT_EQ(c.group_size, 100u);
  EXPECT_NEAR(c.fallout_height, 9.0, 1e-12);
  EXPECT_TRUE(c.cloud_effects_ignored);
  // The same stones in a row 1 m apart: solid fraction ~1e-5, individual settling.
  const FidelityChoice r =
      choose_fidelity(CouplingRequest::automatic, row(100, 1.0, 0.2), w, 15.0, true);
  EXPECT_LT(r.group_solid_fraction, 0.01);
  EXPECT_FALSE(r.cloud_effects_ignored);
  // One stone: nothing to couple.
  EXPECT_FALSE(choose_fidelity(CouplingRequest::automatic, row(1, 1.0, 0.2), w, 15.0, true)
                   .cloud_effects_ignored);
}

}  // namespace
}  // namespace riprap::coupling
