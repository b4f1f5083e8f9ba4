#pragma once
// The eddy viscosity of a uniform open channel, prescribed from its bed shear velocity u*
// (Nezu, I. & Nakagawa, H. 1993, Turbulence in Open-Channel Flows, IAHR Monograph, section 4.2:
// the log law with the linear shear stress u*^2 (1 - z/H)):
//   nu_t(z) = kappa u* z (1 - z/H).
// In a uniform channel it gives du/dz = u*^2 (1 - z/H) / nu_t = u* / (kappa z), the log law, as
// the mixing length l^2 = (kappa z)^2 (1 - z/H) does; unlike nu_t = l^2 |S| it does not respond to
// the resolved strain, so a flow the grid resolves on top of the channel (a falling cloud's
// downdraft and the stones' wakes) is mixed by the channel's turbulence and not by a mixing
// length meant for the wall layer (fluid_spec.hpp EddyViscosity::channel; used by the two-way
// tier with current.turbulence, coupling/turbulence/subgrid.hpp). It is the eddy viscosity of
// the Nezu-Nakagawa walk's time scale T_L = nu_t / sigma_v^2 (coupling/turbulence/
// nezu_nakagawa.hpp), so the grid and the walk describe one turbulence.
#include <algorithm>

#include "fluid/current.hpp"

namespace riprap::fluid {

/// nu_t at height z above the bed in a channel of depth H with bed shear velocity u* [m^2/s]
/// (0 outside the water column).
inline double channel_eddy_viscosity(double z, double depth, double u_star) {
  if (!(depth > 0.0) || !(u_star > 0.0)) return 0.0;
  const double zc = std::clamp(z, 0.0, depth);
  return kVonKarman * u_star * zc * (1.0 - zc / depth);
}

}  // namespace riprap::fluid
