#pragma once
// Turbulence in the two-way tier: the grid carries the eddy viscosity, the walk the sub-grid
// variance, nothing twice.
//
// Grid: with current.turbulence on, the two-way grid solver runs the eddy viscosity of a uniform
// open channel, nu_t = kappa u* z (1 - z/H) with the walk's own u* (fluid/eddy_viscosity.hpp,
// EddyViscosity::channel; Nezu & Nakagawa 1993, section 4.2): the log law with the linear shear
// stress u*^2 (1 - z/H), du/dz = u* / (kappa z), and exactly the eddy viscosity from which the
// walk's time scale T_L = nu_t / sigma_v^2 is built (nezu_nakagawa.hpp). The solver's mixing
// length l^2 |S|, l^2 = (kappa z)^2 (1 - z/H), gives the same nu_t in the undisturbed channel
// but responds to the strain of the flow the grid resolves on top of it: in the paper sample's
// cloud (l up to ~2 m) it damped the cloud's downdraft and moved the class drifts by 9-18 % with
// no walk at all, so the two-way tier prescribes the channel's profile instead. Verified on the
// grid by tests/turbulence (log law of the mean profile, nu_t).
//
// Walk: the turbulent kinetic energy splits into the part the grid resolves and the rest,
// k_sgs = k_total - k_resolved. The channel eddy viscosity is a Reynolds-averaged (RANS) closure:
// its nu_t carries the whole Reynolds stress -<u'w'> = nu_t du/dz = u*^2 (1 - xi) (which is why
// the mean profile comes out as the log law), so the resolved field is the ensemble-mean flow plus
// the stones' own disturbance (their wakes and the cloud's entrained flow, which the coupling
// resolves and the walk does not model). Its channel-turbulence part is therefore
// k_resolved = 0 by construction, and the walk carries k_sgs = k_total: the Nezu-Nakagawa
// intensities and time scales of the one-way tier. No double counting, term by term:
//   - the mean: the grid's nu_t shapes the mean profile only; the walk has zero mean (its mean
//     drift is within 1 % of the mean-flow drift, tests/turbulence), so it adds no mean flow;
//   - the variance: the grid adds no channel-turbulence fluctuation (RANS), the walk adds all
//     of it once;
//   - the stones' disturbance: resolved on the grid only.
// SubgridTurbulence below is the general rule for a closure that resolves part of the energy
// (k_resolved > 0, e.g. an LES grid fine enough to carry the large eddies): the walk's variances
// scale by k_sgs / k_total, and at the same dissipation rate epsilon the sub-grid eddies' time
// and length scales shrink as k/epsilon and k^(3/2)/epsilon (Pope, S. B. 2000, Turbulent Flows,
// Cambridge, sections 6.5 and 13.2): T_sgs = T_L (k_sgs / k), L_sgs = L_E (k_sgs / k)^(3/2).
// With the channel eddy viscosity its k_resolved is 0 and it returns the base statistics unchanged
// (a factor of exactly 1).
#include <functional>
#include <memory>

#include "coupling/turbulence/statistics.hpp"

namespace riprap::coupling::turbulence {

/// What the two-way tier does (summary.json run.turbulence.two_way).
struct SubgridRule {
  const char* closure;        ///< the grid's eddy-viscosity model
  double k_resolved;          ///< channel-turbulence TKE the grid resolves, as a share of k
  const char* walk_variance;  ///< what the walk carries
  const char* reason;         ///< why nothing is counted twice
};
SubgridRule subgrid_rule();

/// The sub-grid part of base's turbulence: k_sgs = max(0, k - k_resolved(height, column)),
/// sigma_i scaled by sqrt(k_sgs / k), T_L by k_sgs / k, L_E by (k_sgs / k)^(3/2).
class SubgridTurbulence final : public TurbulenceStatistics {
 public:
  /// k_resolved: resolved TKE at (height, column) [m^2/s^2]; empty: 0 (a RANS grid).
  SubgridTurbulence(std::shared_ptr<const TurbulenceStatistics> base,
                    std::function<double(double, double)> k_resolved = {});
  LocalTurbulence at(double height, double column) const override;

 private:
  std::shared_ptr<const TurbulenceStatistics> base_;
  std::function<double(double, double)> k_resolved_;
};

}  // namespace riprap::coupling::turbulence
