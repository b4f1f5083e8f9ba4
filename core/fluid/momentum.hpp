#pragma once
// Assembly of the momentum predictor systems (step 2 of piso.hpp). Internal to riprap_fluid.
#include "fluid/boundary.hpp"
#include "fluid/fluid_spec.hpp"
#include "fluid/piso.hpp"
#include "fluid/stencil.hpp"

namespace riprap::fluid {

struct MomentumInputs {
  const Grid& grid;
  const Boundaries& bc;
  const FlowFields& f;  ///< u = u^n, flux = eps_f u^n, eps_f_old, k_f, src_f, alpha, nu_eff
  const std::vector<double>& enu;  ///< eps * nu_eff per cell (padded, ghosts filled)
  double dt = 0.0;
  double t_new = 0.0;  ///< time of the boundary values
  Convection scheme = Convection::linear_upwind;
  bool transpose_term = false;  ///< include div(eps nu (grad u^T - 2/3 div u I))
  bool reference = false;       ///< generic kernel everywhere (tests compare the fast one)
};

/// Fill `a` (already sized to lattice c) with the momentum system of component c, pressure
/// gradient excluded. Boundary-normal nodes become identity rows holding their value.
void assemble_momentum(int c, const MomentumInputs& in, Stencil7& a);

}  // namespace riprap::fluid
