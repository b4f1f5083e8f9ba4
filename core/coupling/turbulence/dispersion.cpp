#include "coupling/turbulence/dispersion.hpp"

namespace riprap::coupling::turbulence {

TurbulentDispersion::TurbulentDispersion(StochasticVelocity walk,
                                         const std::vector<std::int64_t>& ids, BedSurface bed,
                                         double depth)
    : walk_(std::move(walk)), bed_(std::move(bed)), depth_(depth) {
  walk_.resize(ids);
  max_sink_.assign(ids.size(), 0.0);
  landed_.assign(ids.size(), 0);
}

void TurbulentDispersion::begin_step(std::size_t i, const Vec3& x, const Vec3& v, double t,
                                     const FlowSample& base) {
  if (!base.water || landed_[i]) return;
  const double sink = -v.z();
  max_sink_[i] = std::max(max_sink_[i], sink);
  if (max_sink_[i] > 0.2 && sink < 0.1 * max_sink_[i]) {
    landed_[i] = 1;
    return;
  }
  const double zb = bed_.height(x.x(), x.y());
  const Vec3 slip = base.velocity + velocity(i, x, t) - v;
  walk_.advance_to(i, t, x.z() - zb, depth_ - zb, slip);
}

Vec3 TurbulentDispersion::velocity(std::size_t i, const Vec3& x, double /*t*/) const {
  if (landed_[i]) return Vec3::Zero();
  const double zb = bed_.height(x.x(), x.y());
  return walk_.fluctuation(i, x.z() - zb, depth_ - zb);
}

void TurbulentDispersion::save(ArchiveWriter& ar) const {
  ar.begin("coupling::turbulence::TurbulentDispersion", 1);
  walk_.save(ar);
  ar.put(max_sink_);
  ar.put(landed_);
}

void TurbulentDispersion::restore(ArchiveReader& ar) {
  ar.begin("coupling::turbulence::TurbulentDispersion", 1);
  walk_.restore(ar);
  const std::size_t n = landed_.size();
  ar.get(max_sink_);
  ar.get(landed_);
  if (max_sink_.size() != n || landed_.size() != n)
    throw CheckpointError("checkpoint: turbulence state of another set of stones");
}

}  // namespace riprap::coupling::turbulence
