#include "coupling/turbulence/langevin.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "coupling/turbulence/crossing_trajectories.hpp"

namespace riprap::coupling::turbulence {
namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

StochasticVelocity::StochasticVelocity(std::shared_ptr<const TurbulenceStatistics> stats,
                                       std::uint64_t seed, double direction_deg, double time_step)
    : stats_(std::move(stats)), seed_(seed), dt_(time_step) {
  if (!stats_) throw std::invalid_argument("StochasticVelocity: no turbulence statistics");
  if (!(dt_ > 0.0)) throw std::invalid_argument("StochasticVelocity: time step must be > 0");
  const double th = direction_deg * std::numbers::pi / 180.0;
  axes_[0] = Vec3(std::cos(th), std::sin(th), 0.0);
  axes_[1] = Vec3(-std::sin(th), std::cos(th), 0.0);
  axes_[2] = Vec3::UnitZ();
}

void StochasticVelocity::resize(const std::vector<std::int64_t>& ids) {
  walkers_.assign(ids.size(), Walker{});
  for (std::size_t i = 0; i < ids.size(); ++i) walkers_[i].id = ids[i];
}

Vec3 StochasticVelocity::normals(std::uint64_t seed, std::int64_t id, std::int64_t k) {
  const std::uint64_t key = splitmix(splitmix(splitmix(seed) ^ static_cast<std::uint64_t>(id)) ^
                                     static_cast<std::uint64_t>(k));
  Rng rng(key, "current.turbulence");
  const double a = rng.normal(), b = rng.normal(), c = rng.normal();
  return {a, b, c};
}

std::int64_t StochasticVelocity::grid_index(double t) const {
  // The grid point at or before t; the tolerance keeps t = k dt (computed as k * dt elsewhere)
  // on k despite round-off.
  return static_cast<std::int64_t>(std::floor(t / dt_ + 1e-9));
}

void StochasticVelocity::advance_to(std::size_t i, double t, double height, double column,
                                    const Vec3& slip) {
  Walker& w = walkers_[i];
  const std::int64_t k = grid_index(t);
  if (!w.started) {
    w.k = k;
    w.a = normals(seed_, w.id, k);
    w.started = 1;
    return;
  }
  if (k <= w.k) return;
  const LocalTurbulence s = stats_->at(height, column);
  if (!(s.lagrangian_time > 0.0)) {  // no turbulence here: nothing to correlate with
    w.k = k;
    return;
  }
  const Vec3 tau = crossing_time_scales(s.lagrangian_time, s.eulerian_length, slip, axes_);
  Vec3 rho, q;
  for (int j = 0; j < 3; ++j) {
    rho[j] = std::exp(-dt_ / tau[j]);
    q[j] = std::sqrt(std::max(0.0, 1.0 - rho[j] * rho[j]));
  }
  // A guard, not physics: a caller that skips more than 1e6 grid steps at once (hours of
  // simulated time) has lost track of the walk; stop with a message rather than spin.
  if (k - w.k > 1000000) {
    throw NumericalError("turbulence", "stone " + std::to_string(w.id),
                         "random walk asked to skip " + std::to_string(k - w.k) + " grid steps");
  }
  for (std::int64_t step = w.k + 1; step <= k; ++step) {
    const Vec3 xi = normals(seed_, w.id, step);
    w.a = rho.cwiseProduct(w.a) + q.cwiseProduct(xi);
  }
  w.k = k;
}

Vec3 StochasticVelocity::fluctuation(std::size_t i, double height, double column) const {
  const Walker& w = walkers_[i];
  if (!w.started) return Vec3::Zero();
  const Vec3 u = stats_->at(height, column).sigma.cwiseProduct(w.a);
  return u.x() * axes_[0] + u.y() * axes_[1] + u.z() * axes_[2];
}

double StochasticVelocity::next_time(std::size_t i) const {
  return static_cast<double>(walkers_[i].k + 1) * dt_;
}

void StochasticVelocity::save(ArchiveWriter& ar) const {
  ar.begin("coupling::turbulence::StochasticVelocity", 1);
  ar.put(static_cast<std::uint64_t>(walkers_.size()));
  for (const Walker& w : walkers_) {
    ar.put(w.id);
    ar.put(w.k);
    ar.put(w.a);
    ar.put(w.started);
  }
}

void StochasticVelocity::restore(ArchiveReader& ar) {
  ar.begin("coupling::turbulence::StochasticVelocity", 1);
  if (ar.get<std::uint64_t>() != walkers_.size())
    throw CheckpointError("checkpoint: turbulence walkers do not match the scene's stones");
  for (Walker& w : walkers_) {
    const std::int64_t id = ar.get<std::int64_t>();
    if (id != w.id) throw CheckpointError("checkpoint: turbulence walker of another stone");
    ar.get(w.k);
    ar.get(w.a);
    ar.get(w.started);
  }
}

}  // namespace riprap::coupling::turbulence
