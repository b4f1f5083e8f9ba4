#include "coupling/turbulence/subgrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace riprap::coupling::turbulence {

SubgridRule subgrid_rule() {
  return {"channel: nu_t = kappa u* z (1 - z/H) with the walk's u*", 0.0,
          "k_sgs = k_total - k_resolved = k_total (Nezu-Nakagawa)",
          "the grid's eddy viscosity is RANS: its nu_t carries the whole Reynolds stress, "
          "so the grid resolves the mean flow and the stones' own disturbance and no channel "
          "turbulence (k_resolved = 0); the walk has zero mean and carries the whole variance "
          "once"};
}

SubgridTurbulence::SubgridTurbulence(std::shared_ptr<const TurbulenceStatistics> base,
                                     std::function<double(double, double)> k_resolved)
    : base_(std::move(base)), k_resolved_(std::move(k_resolved)) {
  if (!base_) throw std::invalid_argument("SubgridTurbulence: no base statistics");
}

LocalTurbulence SubgridTurbulence::at(double height, double column) const {
  LocalTurbulence s = base_->at(height, column);
  if (!k_resolved_) return s;
  const double k = 0.5 * s.sigma.squaredNorm();
  if (!(k > 0.0)) return s;
  const double r = std::clamp(1.0 - k_resolved_(height, column) / k, 0.0, 1.0);
  s.sigma *= std::sqrt(r);
  s.lagrangian_time *= r;
  s.eulerian_length *= r * std::sqrt(r);
  return s;
}

}  // namespace riprap::coupling::turbulence
