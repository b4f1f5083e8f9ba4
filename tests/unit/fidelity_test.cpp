// The fidelity criterion (coupling/fidelity.hpp): Bush, Thurber & Blanchette (2003) fall-out
// height of a compact group, per class; the Morton, Taylor & Turner (1956) plume of a sustained
// release (line and round forms, with the stones' slip); the per-class verdict of the samples.
#include <gtest/gtest.h>

#include <cmath>

#include "common/vec3.hpp"
#include "coupling/fidelity.hpp"
#include "scene/scene.hpp"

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

// n stones of diameter d in a touching cubic block of side m stones, class cls, at height z.
void block(std::vector<StoneInit>& st, int n, int m, double d, int cls, double z) {
  for (int i = 0; i < n; ++i) {
    StoneInit s;
    s.id = static_cast<std::int64_t>(st.size());
    s.cls = cls;
    s.diameter = d;
    s.density = 2650;
    s.position = Vec3(d * (i % m), d * (i / m % m), z - d * (i / (m * m)));
    st.push_back(s);
  }
}

TEST(Fidelity, CompactGroupIsACloudSpreadRowIsNot) {
  const std::vector<double> w(100, 2.0);
  // 100 stones of d = 0.2 touching in a 10 x 10 x 1 block: compact; Bush et al.'s
  // Z_f = 9 a N^(1/2) = 9 x 0.1 x 10 = 9 m, against a 9.9 m fall: the thermal takes
  // Z_f / (2 w_s) instead of Z_f / w_s, so fall time and drift shrink by 9 / (2 x 9.9).
  std::vector<StoneInit> b;
  block(b, 100, 10, 0.2, 0, 10.0);
  const FidelityChoice c = choose_fidelity(CouplingRequest::automatic, b, w, 15.0, true);
  EXPECT_EQ(c.release, ReleaseKind::compact);
  EXPECT_EQ(c.group_size, 100u);
  EXPECT_NEAR(c.fallout_height, 9.0, 1e-12);
  ASSERT_EQ(c.classes.size(), 1u);
  EXPECT_NEAR(c.classes[0].drift_change, 9.0 / (2.0 * 9.9), 1e-12);
  EXPECT_EQ(c.recommended, "two_way");
  EXPECT_EQ(c.coupling, "one_way");  // what runs
  EXPECT_TRUE(c.cloud_effects_ignored);
  // The same stones in a row 1 m apart: solid fraction ~1e-5, individual settling.
  const FidelityChoice r =
      choose_fidelity(CouplingRequest::automatic, row(100, 1.0, 0.2), w, 15.0, true);
  EXPECT_EQ(r.release, ReleaseKind::spread);
  EXPECT_LT(r.group_solid_fraction, 0.01);
  EXPECT_FALSE(r.cloud_effects_ignored);
  EXPECT_EQ(r.recommended, "one_way");
  // One stone: nothing to couple.
  EXPECT_FALSE(choose_fidelity(CouplingRequest::automatic, row(1, 1.0, 0.2), w, 15.0, true)
                   .cloud_effects_ignored);
}

TEST(Fidelity, FineClassesOfAMixedCloudFallOutLater) {
  // 64 stones of 0.1 m and 64 of 0.3 m released together. The thermal's buoyancy is that of all
  // N = 128 stones, Q ~ N <a^3>; class k rains out where the thermal has slowed to its w_s,k ~
  // a_k^(1/2): Z_f,k = 9 (N <a^3> / a_k)^(1/2). So Z_f,fine / Z_f,coarse = (a_c / a_f)^(1/2) =
  // sqrt(3), and the mean radius (0.1 m) would give neither.
  std::vector<StoneInit> st;
  block(st, 64, 4, 0.1, 0, 10.0);
  block(st, 64, 4, 0.3, 1, 9.0);
  std::vector<double> w;
  for (const auto& s : st) w.push_back(s.diameter < 0.2 ? 1.3 : 2.3);
  const FidelityChoice c = choose_fidelity(CouplingRequest::automatic, st, w, 15.0, true);
  ASSERT_EQ(c.release, ReleaseKind::compact);
  ASSERT_EQ(c.classes.size(), 2u);
  const double a3 = 0.5 * (std::pow(0.05, 3) + std::pow(0.15, 3));
  EXPECT_NEAR(c.classes[0].fallout_height, 9.0 * std::sqrt(128 * a3 / 0.05), 1e-9);
  EXPECT_NEAR(c.classes[1].fallout_height, 9.0 * std::sqrt(128 * a3 / 0.15), 1e-9);
  EXPECT_NEAR(c.classes[0].fallout_height / c.classes[1].fallout_height, std::sqrt(3.0), 1e-12);
  EXPECT_GT(c.classes[0].drift_change, c.classes[1].drift_change);
  EXPECT_NEAR(c.classes[0].terminal_speed, 1.3, 1e-12);
}

TEST(Fidelity, LinePlumeSpeedMatchesTheEntrainmentSolution) {
  // Without slip the line plume of buoyancy flux F per unit length moves at
  // w = (F / (2 alpha))^(1/3) at every depth (MTT entrainment, half-width b = alpha z).
  EXPECT_NEAR(line_plume_speed({3.0}, {0.0}, 0.11), std::cbrt(3.0 / 0.22), 1e-9);
  // With slip w_s the stones spend 1/(w + w_s) per metre in it: 2 alpha w^2 (w + w_s) = F.
  // F = 2 x 0.11 x 1 x (1 + 2) = 0.66 has the root w = 1.
  EXPECT_NEAR(line_plume_speed({0.66}, {2.0}, 0.11), 1.0, 1e-9);
  // Two classes add their buoyancy: each term b_k / (w + w_s,k).
  EXPECT_NEAR(line_plume_speed({0.22, 0.33}, {1.0, 2.0}, 0.11), 1.0, 1e-9);
  EXPECT_EQ(line_plume_speed({0.0}, {2.0}), 0.0);
}

TEST(Fidelity, RoundPlumeSpeedMatchesMortonTaylorTurner) {
  // MTT (1956) pure round plume, top hat: w = (5 / (6 alpha)) (9 alpha F / (10 pi))^(1/3)
  // z^(-1/3).
  const double f = 2.0, alpha = 0.1;
  for (double z : {0.5, 3.0, 12.0}) {
    const double mtt =
        5.0 / (6.0 * alpha) * std::cbrt(9.0 * alpha * f / (10.0 * kPi)) / std::cbrt(z);
    EXPECT_NEAR(round_plume_speed({f}, {0.0}, z, alpha), mtt, 1e-9 * mtt) << "z = " << z;
  }
}

TEST(Fidelity, SustainedCurtainIsALinePlume) {
  // 600 stones of 0.3 m along a 30 m line, released evenly over 20 s at 7 m above the bed:
  // a curtain. q = V / (T L), g' = 9.81 x 1.65; the plume speed solves 2 alpha w^2 (w + w_s)
  // = g' q and each class's drift shrinks by w / (w + w_s).
  std::vector<StoneInit> st;
  for (int i = 0; i < 600; ++i) {
    StoneInit s;
    s.id = i;
    s.diameter = 0.3;
    s.density = 2650;
    s.position = Vec3(0.05 * i, 0.3 * (i % 3), 7.0);
    s.release_time = 20.0 * i / 599.0;
    st.push_back(s);
  }
  const std::vector<double> w(st.size(), 2.5);
  const FidelityChoice c = choose_fidelity(CouplingRequest::automatic, st, w, 10.0, true);
  ASSERT_EQ(c.release, ReleaseKind::sustained);
  EXPECT_EQ(c.plume_source, "line");
  const double length = 0.05 * 599 + 0.3;
  EXPECT_NEAR(c.source_length, length, 1e-5 * length);  // principal axis ~ x
  const double q = 600 * sphere_volume(0.3) / (20.0 * length);
  const double gq = 9.81 * 1.65 * q;
  const double wp = c.classes[0].plume_speed;
  EXPECT_NEAR(2.0 * kAlphaLinePlume * wp * wp * (wp + 2.5), gq, 1e-5 * gq);
  EXPECT_NEAR(c.classes[0].drift_change, wp / (wp + 2.5), 1e-12);
  EXPECT_GT(c.classes[0].drift_change, kDriftTolerance);
  EXPECT_EQ(c.recommended, "two_way");
  EXPECT_EQ(c.reason.find("a prescribed current is accurate"), std::string::npos);
  // The same stones one by one from a point, 10 s apart: 0.3 of them in the water at once, no
  // plume.
  for (std::size_t i = 0; i < st.size(); ++i) {
    st[i].position = Vec3(0, 0, 7.0);
    st[i].release_time = 10.0 * static_cast<double>(i);
  }
  const FidelityChoice p = choose_fidelity(CouplingRequest::automatic, st, w, 10.0, true);
  EXPECT_EQ(p.release, ReleaseKind::spread);
  EXPECT_EQ(p.recommended, "one_way");
  EXPECT_NE(p.reason.find("a prescribed current is accurate"), std::string::npos);
}

FidelityChoice sample_verdict(const std::string& name) {
  const scene::Scene s = scene::load_scene_file(RIPRAP_SOURCE_DIR "/samples/" + name);
  const auto stones = scene::make_stones(s);
  const OneWayModel m = scene::make_one_way_model(s);
  std::vector<double> w;
  for (const auto& st : stones) {
    w.push_back(terminal_speed(m, {st.diameter, st.density * sphere_volume(st.diameter)}));
  }
  FidelityInput in;
  in.depth = s.water.depth;
  in.water_density = s.water.density;
  return choose_fidelity(in, stones, w);
}

TEST(Fidelity, SamplesGetAPerClassVerdict) {
  const FidelityChoice bag = sample_verdict("paper-2.00.json");
  EXPECT_EQ(bag.release, ReleaseKind::compact);
  ASSERT_EQ(bag.classes.size(), 5u);
  for (std::size_t k = 1; k < bag.classes.size(); ++k) {
    // Finer classes stay in the cloud longer (class 0 is the finest).
    EXPECT_GT(bag.classes[k - 1].fallout_height, bag.classes[k].fallout_height);
  }
  EXPECT_EQ(bag.recommended, "two_way");
  const FidelityChoice barge = sample_verdict("barge-300t.json");
  EXPECT_EQ(barge.release, ReleaseKind::sustained);
  EXPECT_EQ(barge.plume_source, "line");
  EXPECT_GE(barge.classes.size(), 3u);
  for (const auto& v : barge.classes) {
    EXPECT_GT(v.plume_speed, 0.0);
    EXPECT_GT(v.drift_change, 0.0);
  }
  EXPECT_EQ(barge.reason.find("a prescribed current is accurate"), std::string::npos)
      << barge.reason;
  std::printf("paper-2.00: %s\nbarge-300t: %s\n", bag.reason.c_str(), barge.reason.c_str());
}

}  // namespace
}  // namespace riprap::coupling
