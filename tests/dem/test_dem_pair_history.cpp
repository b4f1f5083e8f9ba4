// Contact history across a change of the pair's owner (issue 11, defect 3). A pair is listed
// once; with sleeping, a pair of a sleeper and an awake stone moves to the awake stone's row
// (PairList::rebuild). The tangential (Mindlin) and rolling (EPSD) histories are stored as seen
// from the owner, so they must change sign with the roles: Newton's third law makes the force on
// stone 0 computed from (1, 0) the negative of the one computed from (0, 1), bit for bit once
// the history is negated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/archive.hpp"
#include "common/rng.hpp"
#include "dem/advance.hpp"

namespace riprap::dem {
namespace {

struct Loads {
  Vec3 force_on_0, torque_on_0, torque_on_1;
};

/// Force and torques of the listed pair of stones 0 and 1, whichever owns it.
Loads pair_loads(const ContactModel& cm, PairList& pl, const Particles& p, double dt) {
  const std::uint32_t owner = pl.offset[1] > pl.offset[0] ? 0 : 1;
  const std::uint32_t other = 1 - owner;
  EXPECT_EQ(pl.pairs(), 1u);
  const std::uint32_t k = pl.offset[owner];
  EXPECT_EQ(pl.partner[k], other);
  const Vec3 d = p.x[owner] - p.x[other];
  const double ri = p.radius[owner], rj = p.radius[other], dist = d.norm();
  const double overlap = ri + rj - dist, mi = p.mass[owner], mj = p.mass[other];
  const ContactGeom g{d / dist,
                      overlap,
                      ri * rj / (ri + rj),
                      mi * mj / (mi + mj),
                      ri - 0.5 * overlap,
                      rj - 0.5 * overlap,
                      p.v[owner] - p.v[other],
                      p.omega[owner],
                      p.omega[other],
                      mi * ri * ri,
                      mj * rj * rj};
  const ContactForce c = std::visit(
      [&](const auto& law, const auto& roll) { return contact(law, roll, g, pl.history[k], dt); },
      cm.law, cm.rolling);
  if (owner == 0) return {c.force, c.torque_i, c.torque_j};
  return {-c.force, c.torque_j, c.torque_i};
}

double rel(const Vec3& a, const Vec3& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

TEST(PairHistory, OwnerSwapMidContactKeepsTheForces) {
  // Two 0.2 m rock spheres pressed together (overlap 20 um) while one slides slowly past the
  // other and both spin: the Mindlin spring sticks (|k_t xi| < mu F_n) and the EPSD spring
  // stays below its limit, so the whole force depends on the stored history.
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, 0), 0.2, 2650);
  p.add_sphere(1, 0, Vec3(0.2 - 2e-5, 0, 0), 0.2, 2650);
  p.v[1] = Vec3(0, 2e-4, 1e-4);
  p.omega[0] = Vec3(1e-3, 0, 2e-3);
  p.omega[1] = Vec3(0, -2e-3, 0);
  ContactSpec spec;
  spec.restitution = 0.3;
  spec.friction = 0.5;
  spec.rolling = RollingEpsd{0.1, 0.5, true};
  const ElasticMaterial rock{5e10, 0.45};
  const ContactModel cm = make_contact_model(rock, rock, spec);
  const std::vector<std::uint32_t> members{0, 1};
  const std::vector<std::uint8_t> awake{0, 0}, zero_asleep{1, 0};
  PairList a, b;  // a: owner 0 throughout; b: owner changes to 1 at step 40
  CellGrid ga, gb;
  a.skin = b.skin = 0.01;
  a.rebuild(p, members, 0.1, ga, awake);
  b.rebuild(p, members, 0.1, gb, awake);
  const double dt = 1e-5;
  double worst = 0.0, shear_seen = 0.0;
  for (int k = 0; k < 100; ++k) {
    if (k == 40) {
      b.rebuild(p, members, 0.1, gb, zero_asleep);  // stone 0 asleep: the pair moves to row 1
      ASSERT_EQ(b.offset[1], 0u) << "the pair did not change owner";
    }
    const Loads la = pair_loads(cm, a, p, dt), lb = pair_loads(cm, b, p, dt);
    if (k >= 40) {
      worst = std::max({worst, rel(lb.force_on_0, la.force_on_0),
                        rel(lb.torque_on_0, la.torque_on_0), rel(lb.torque_on_1, la.torque_on_1)});
    }
    shear_seen = std::max(shear_seen, a.history[0].shear.norm());
    // Prescribed motion (no integration): the history, not the kinematics, carries the test.
    for (std::size_t i = 0; i < 2; ++i) p.x[i] += dt * p.v[i];
  }
  std::printf("owner swap: largest relative difference %.3g (shear history %.3g m)\n", worst,
              shear_seen);
  EXPECT_GT(shear_seen, 1e-9);  // the tangential spring was loaded
  EXPECT_LE(worst, 1e-12);
}

/// Sleep/wake transitions move the affected pairs to their new owner in place
/// (PairList::reown) instead of rebuilding the list. The reference is the rebuild itself, at the
/// same positions: every row (partners, in order, and histories, bit for bit) must be the same,
/// over several rounds of random flips (rows with room after the first), and a checkpoint
/// round trip (packed rows) must give the same rows again.
TEST(PairHistory, InPlaceOwnerChangeGivesTheRowsOfARebuild) {
  Particles p;
  Rng rng(11, "reown");
  for (int i = 0; i < 300; ++i)
    p.add_sphere(i, 0, Vec3(rng.uniform(0, 2), rng.uniform(0, 2), rng.uniform(0, 1)),
                 rng.uniform() < 0.5 ? 0.1 : 0.3, 2650);
  std::vector<std::uint32_t> all(p.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<std::uint8_t> asleep(p.size(), 0);
  for (auto& a : asleep) a = rng.uniform() < 0.4;
  PairList in_place;
  CellGrid grid;
  in_place.skin = 0.01;
  in_place.rebuild(p, all, 0.15, grid, asleep);
  ASSERT_GT(in_place.pairs(), 300u);
  // Distinct, orientation-carrying histories (as seen from the owner).
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = in_place.offset[i]; k < in_place.row_end(i); ++k) {
      const double a = i, b = in_place.partner[k];
      in_place.history[k] = {Vec3(a, b, 1), Vec3(b, 2 * a, 3), Vec3(a + 0.5, -b, a * b)};
    }
  const auto same_rows = [&](const PairList& x, const PairList& y) {
    std::size_t rows_checked = 0;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(x.used[i], y.used[i]) << "row " << i;
      if (x.used[i] != y.used[i]) return;
      for (std::uint32_t c = 0; c < x.used[i]; ++c) {
        const std::uint32_t kx = x.offset[i] + c, ky = y.offset[i] + c;
        EXPECT_EQ(x.partner[kx], y.partner[ky]) << "row " << i;
        for (int d = 0; d < 3; ++d) {
          EXPECT_EQ(x.history[kx].shear[d], y.history[ky].shear[d]) << "row " << i;
          EXPECT_EQ(x.history[kx].rolling[d], y.history[ky].rolling[d]) << "row " << i;
          EXPECT_EQ(x.history[kx].force[d], y.history[ky].force[d]) << "row " << i;
        }
      }
      rows_checked += x.used[i] > 0;
    }
    EXPECT_GT(rows_checked, 100u);
  };
  std::size_t moved = 0;
  for (int round = 0; round < 5; ++round) {
    PairList rebuilt = in_place;
    std::vector<std::uint32_t> changed;
    for (std::uint32_t i = 0; i < p.size(); ++i)
      if (rng.uniform() < 0.1) {
        asleep[i] = !asleep[i];
        changed.push_back(i);
      }
    CellGrid g2;
    rebuilt.rebuild(p, all, 0.15, g2, asleep);
    in_place.reown(changed, asleep);
    EXPECT_EQ(in_place.pairs(), rebuilt.pairs());
    same_rows(in_place, rebuilt);
    moved = in_place.moved;
  }
  EXPECT_GT(moved, 100u) << "the flips moved pairs";
  ArchiveWriter w;
  save(w, in_place);
  ArchiveReader r(w.bytes());
  PairList restored;
  restore(r, restored);
  same_rows(restored, in_place);
}

}  // namespace
}  // namespace riprap::dem
