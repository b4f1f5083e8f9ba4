#pragma once
// Turbulent dispersion of the one-way tier as a flow perturbation (flow_source.hpp): every stone
// in the water column sees the flow source's velocity plus u' from its own continuous random
// walk (langevin.hpp) with the local intensities and crossing-trajectory time scales of the
// scene's turbulence (statistics.hpp). Stones that have landed (on the bed or on the deposit)
// see the mean flow: the run's contact mechanics hold them, and near-bed entrainment by
// turbulent bursts is a sediment-transport question this model does not answer. A stone counts
// as landed here once it has sunk at more than 0.2 m/s and its sinking speed then drops below
// 10 % of the fastest it reached (only an obstacle does that: turbulence changes the sinking
// speed by sigma_v / w_s ~ 3-5 %). The flag is latched and saved with the walks.
#include <memory>
#include <vector>

#include "common/bed_surface.hpp"
#include "coupling/flow_source.hpp"
#include "coupling/turbulence/langevin.hpp"

namespace riprap::coupling::turbulence {

class TurbulentDispersion final : public FlowPerturbation {
 public:
  /// ids: the stones (walker draws derive from seed and id); bed, depth: the local water column
  /// (height above the bed and column depth for the profiles).
  TurbulentDispersion(StochasticVelocity walk, const std::vector<std::int64_t>& ids, BedSurface bed,
                      double depth);
  void begin_step(std::size_t stone, const Vec3& x, const Vec3& v, double t,
                  const FlowSample& base) override;
  Vec3 velocity(std::size_t stone, const Vec3& x, double t) const override;
  void save(ArchiveWriter& ar) const override;
  void restore(ArchiveReader& ar) override;
  const StochasticVelocity& walk() const { return walk_; }

 private:
  StochasticVelocity walk_;
  BedSurface bed_;
  double depth_;
  std::vector<double> max_sink_;  ///< fastest sinking speed seen per stone [m/s]
  std::vector<std::uint8_t> landed_;
};

}  // namespace riprap::coupling::turbulence
