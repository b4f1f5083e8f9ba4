#pragma once
// Continuous random walk (Langevin equation, an Ornstein-Uhlenbeck process) for the turbulent
// part of the fluid velocity a stone sees (Thomson, D. J. 1987, J. Fluid Mech. 180, 529-556, for
// the Gaussian stationary case; as a particle model: Sawford, B. L. 1991, Phys. Fluids A 3,
// 1577-1586):
//   du_i = -u_i / T_i dt + sqrt(2 sigma_i^2 / T_i) dW_i
// with T_i the crossing-trajectory time scales of the stone (crossing_trajectories.hpp) and
// sigma_i the local intensities (statistics.hpp). It is integrated exactly for the normalised
// velocity a_i = u_i / sigma_i on a fixed time grid t_k = k dt (the same grid for every stone,
// whatever its own time steps or the output cadence):
//   a_i(t_{k+1}) = a_i(t_k) rho_i + sqrt(1 - rho_i^2) xi_{i,k},  rho_i = exp(-dt / T_i),
// xi ~ N(0, 1); a is held over [t_k, t_{k+1}) and the stone sees u' = sigma(z) a at its current
// height, so a stone keeps the local variance as it sinks through the profile. A stone joins at
// the stationary state (a drawn from N(0, 1)) at the first grid point at or before its first
// use. Piecewise-constant holding changes the dispersion by O(dt^2 / T^2) (0.1 % at dt = T/10;
// Taylor's law is exact for the sampled sequence as dt -> 0, tests/turbulence).
//
// Random numbers: xi_{i,k} is a pure function of (scene seed, stone id, k) (counter-based: the
// xoshiro generator of common/rng.hpp seeded by a splitmix64 hash of the three, stream
// "current.turbulence"), so draws do not depend on thread order or on which stones exist, and a
// resumed run only needs (k, a) per stone (save/restore) to continue bit for bit.
#include <cstdint>
#include <memory>
#include <vector>

#include "common/archive.hpp"
#include "common/vec3.hpp"
#include "coupling/turbulence/statistics.hpp"

namespace riprap::coupling::turbulence {

class StochasticVelocity {
 public:
  StochasticVelocity() = default;
  /// stats: the turbulence (non-null); direction_deg: the current's direction (streamwise axis);
  /// time_step: dt of the walk's grid [s].
  StochasticVelocity(std::shared_ptr<const TurbulenceStatistics> stats, std::uint64_t seed,
                     double direction_deg, double time_step);

  /// One walker per stone id (ids fix the random draws).
  void resize(const std::vector<std::int64_t>& ids);
  std::size_t size() const { return walkers_.size(); }
  bool started(std::size_t i) const { return walkers_[i].started != 0; }

  /// Brings walker i to the last grid time at or before t (joining at the stationary state if it
  /// has not started). height/column: the stone's height above the local bed and the local
  /// water depth [m]; slip: fluid velocity seen minus stone velocity, for the crossing-trajectory
  /// time scales (the same values are used for every grid step this call covers).
  void advance_to(std::size_t i, double t, double height, double column, const Vec3& slip);
  /// Turbulent velocity seen by stone i at height above the bed in a column (world frame) [m/s];
  /// zero before the walker started.
  Vec3 fluctuation(std::size_t i, double height, double column) const;
  /// First grid time after walker i's current value, i.e. when it changes next [s].
  double next_time(std::size_t i) const;
  double time_step() const { return dt_; }
  const TurbulenceStatistics& statistics() const { return *stats_; }

  /// The walkers' state (grid index and normalised velocity per stone).
  void save(ArchiveWriter& ar) const;
  void restore(ArchiveReader& ar);

  /// The three N(0, 1) draws of stone id at grid step k (exposed for the tests).
  static Vec3 normals(std::uint64_t seed, std::int64_t id, std::int64_t k);

 private:
  struct Walker {
    std::int64_t id = 0;
    std::int64_t k = 0;  ///< a holds on [k dt, (k + 1) dt)
    Vec3 a = Vec3::Zero();
    std::uint8_t started = 0;
  };
  std::int64_t grid_index(double t) const;

  std::shared_ptr<const TurbulenceStatistics> stats_;
  std::uint64_t seed_ = 0;
  double dt_ = 0.01;
  Vec3 axes_[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  std::vector<Walker> walkers_;
};

}  // namespace riprap::coupling::turbulence
