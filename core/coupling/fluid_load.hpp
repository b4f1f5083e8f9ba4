#pragma once
// The one fluid-load equation of a stone, for every flow source (the prescribed current of
// one-way coupling, the grid of two-way coupling), in the form the DEM integrates
// (dem::ParticleLoad: explicit force, implicit drag beta (u - v), added mass as inertia):
//   (m + C_a rho V) dv/dt = (m - rho V) g - c V grad p + C_a rho V Du/Dt + beta (u - v)      (1)
// p is the pressure without its hydrostatic part (CFDEM's gravity-free kinematic pressure times
// rho, Zhou et al. 2010), so (m - rho V) g is weight plus Archimedes, and - V grad p is the force
// of the flow's pressure field on the stone's volume (CFDEM gradPForce). Zhou et al. (2010, J.
// Fluid Mech. 661:482) model A ("type II"): c = 1 and beta from the drag law at the local fluid
// fraction eps; model B ("type III"): c = 0 (the pressure gradient acts on the mixture in the
// fluid equation) and beta / eps (CFDEM: only model B divides the drag coefficient by eps).
// The prescribed current is an inviscid column whose pressure gradient drives its acceleration,
// grad p = -rho Du/Dt, so (1) with c = 1 and eps = 1 is the one-way equation (1) of one_way.hpp,
// (1 + C_a) rho V Du/Dt: the Archimedes + pressure-gradient pair replaces that term, it is not
// added to it.
// What goes back to the fluid in two-way coupling is the exchange part only: drag, the added-mass
// force C_a rho V (Du/Dt - dv/dt) (its reaction included). Weight, Archimedes and - c V grad p are
// not exchanged: Archimedes is the hydrostatic pressure, which the gravity-free fluid equation
// does not carry, and - V grad p is balanced by the eps in the fluid's -eps grad p (model A).
#include "common/vec3.hpp"
#include "coupling/drag_laws.hpp"
#include "dem/dem_model.hpp"

namespace riprap::coupling {

/// The flow at a stone, from one call of a flow source.
struct FlowSample {
  Vec3 velocity = Vec3::Zero();           ///< u [m/s]
  Vec3 acceleration = Vec3::Zero();       ///< Du/Dt [m/s^2]
  Vec3 pressure_gradient = Vec3::Zero();  ///< grad p without the hydrostatic part [Pa/m]
  double fluid_fraction = 1.0;            ///< eps at the stone [-]
  bool water = true;                      ///< false: the stone is in air (weight only)
};

enum class LoadForm {
  model_a,  ///< c = 1, beta(eps) (also the one-way equation with grad p = -rho Du/Dt)
  model_b,  ///< c = 0, beta(eps) / eps
};

struct LoadParams {
  Vec3 gravity{0.0, 0.0, -9.81};
  double density = 1000.0;    ///< water [kg/m^3]
  double viscosity = 1.0e-6;  ///< kinematic [m^2/s]
  DragLaw drag = SchillerNaumann{};
  double added_mass = 0.5;  ///< C_a
  LoadForm form = LoadForm::model_a;
  DragClamps* clamps = nullptr;  ///< counts drag evaluations with a clamped eps when set
};

struct StoneLoad {
  dem::ParticleLoad load;
  Vec3 held =
      Vec3::Zero();  ///< explicit part that is not exchanged: (m - rho V) g - c V grad p [N]
};

/// Load (1) on a stone of diameter d and mass m moving at v in the flow f. `slip_velocity`: the
/// velocity the drag coefficient is evaluated at (v itself, or the start of a coupling step).
StoneLoad fluid_load(const LoadParams& q, double d, double mass, const FlowSample& f,
                     const Vec3& slip_velocity);

}  // namespace riprap::coupling
