#pragma once
// Plain, typed description of the grid fluid solver (SI units). The scene layer fills these
// structs; every field has a documented default. No JSON here.
#include <array>

#include "common/vec3.hpp"
#include "fluid/current.hpp"
#include "fluid/grid.hpp"
#include "fluid/pressure_solver.hpp"

namespace riprap::fluid {

/// Zhou et al. (2010, JFM 661:482-510) / CFDEM model types:
/// A ("type II"): the fluid-fraction field multiplies the pressure gradient, -eps grad p;
/// B ("type III"): the pressure gradient acts on the mixture, -grad p.
enum class CouplingModel { A, B };

/// Convection scheme: implicit upwind plus an explicit (deferred) correction to the scheme.
/// linear_upwind = OpenFOAM `linearUpwind grad(U)` on a uniform grid (Fromm's scheme).
enum class Convection { upwind, linear_upwind, central };

/// Eddy viscosity nu_t = l^2 |S|, |S| = sqrt(2 S_ij S_ij):
///  smagorinsky (Smagorinsky 1963): l = C_s Delta, Delta = (dx dy dz)^(1/3);
///  mixing_length (Prandtl; open channel): l = kappa z sqrt(1 - z/H), z above the bed, which
///  with the shear stress u*^2 (1 - z/H) of a uniform open channel gives the log law exactly.
///  channel (turb, issue 13): prescribed nu_t = kappa u* z (1 - z/H) of a uniform open channel,
///  independent of the resolved strain (eddy_viscosity.hpp); u* = FluidSpec::friction_velocity.
enum class EddyViscosity { none, smagorinsky, mixing_length, channel };

/// Boundary types of the six box faces.
///  inlet:     velocity from the Current profile (side faces: x, y); p zero gradient
///  outlet:    U zero gradient, p fixed (side faces); tangential inflow is set to zero
///             (inletOutlet) so that backflow cannot feed itself
///  slip:      zero normal velocity, zero shear (free-slip wall, rigid lid)
///  no_slip:   velocity = wall_velocity (moving lid of a cavity); default 0
///  wall_function: rough-wall log law (Nikuradse): tau/rho = [kappa / ln(30 z_P / k_s)]^2 |u|u
///             at the first node, z_P = h/2 (bed only in practice; any face accepted)
enum class BcType { inlet, outlet, slip, no_slip, wall_function };

struct FaceBc {
  BcType type = BcType::slip;
  Vec3 wall_velocity = Vec3::Zero();  ///< no_slip: tangential wall velocity [m/s]
  double roughness = 0.1;             ///< wall_function: Nikuradse k_s [m]
  double pressure = 0.0;              ///< outlet: fixed kinematic pressure p/rho [m^2/s^2]
};

/// Face order: x_min, x_max, y_min, y_max, z_min (bed), z_max (surface).
struct BoundarySpec {
  std::array<FaceBc, 6> face{FaceBc{BcType::inlet}, FaceBc{BcType::outlet},  FaceBc{BcType::slip},
                             FaceBc{BcType::slip},  FaceBc{BcType::no_slip}, FaceBc{BcType::slip}};
};

struct TimeSpec {
  double fixed_dt = 0.0;    ///< > 0: fixed step [s]; 0: adaptive from cfl_target
  double cfl_target = 0.8;  ///< adaptive: dt = cfl_target / max_cells(|u|/dx + |v|/dy + |w|/dz)
  double dt_max = 0.05;     ///< adaptive upper bound [s]
  double dt_growth = 1.2;   ///< adaptive: dt may grow by at most this factor per step
  double cfl_max = 4.0;     ///< guard: a step whose CFL exceeds this throws NumericalError
};

struct FluidSpec {
  GridSpec grid;
  double density = 1000.0;              ///< [kg/m^3], converts kinematic p to Pa in sampling
  double kinematic_viscosity = 1.0e-6;  ///< [m^2/s]
  CouplingModel model = CouplingModel::A;
  Convection convection = Convection::linear_upwind;
  EddyViscosity eddy_viscosity = EddyViscosity::none;
  double smagorinsky_cs = 0.17;     ///< C_s (OpenFOAM Ck = 0.094, Ce = 1.048 give 0.167)
  double friction_velocity = 0.0;   ///< EddyViscosity::channel: bed shear velocity u* [m/s]
  bool ddt_fluid_fraction = false;  ///< continuity source d(eps)/dt (CFDEM useDDTvoidfraction)
  BoundarySpec boundary;
  CurrentSpec current;  ///< inlet profile (depth = grid length z)
  TimeSpec time;
  PressureSolverSpec pressure;
  int piso_correctors = 2;
  double momentum_tolerance = 1e-5;  ///< normalised residual of each velocity component
  int momentum_max_sweeps = 5;
  bool reference_assembly = false;  ///< testing: boundary-aware momentum kernel on every node
  double divergence_max = 1e-3;     ///< guard: max |div(eps u) + d(eps)/dt| dt / eps
};

}  // namespace riprap::fluid
