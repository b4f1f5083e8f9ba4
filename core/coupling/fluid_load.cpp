#include "coupling/fluid_load.hpp"

namespace riprap::coupling {

StoneLoad fluid_load(const LoadParams& q, double d, double mass, const FlowSample& f,
                     const Vec3& slip_velocity) {
  StoneLoad out;
  dem::ParticleLoad& l = out.load;
  if (!f.water) {  // in air: weight only (air drag neglected, one_way.hpp)
    l.force = mass * q.gravity;
    out.held = l.force;
    return out;
  }
  const double rho = q.density, vol = sphere_volume(d), eps = f.fluid_fraction;
  double beta =
      drag_beta(q.drag, {d, (f.velocity - slip_velocity).norm(), rho, q.viscosity, eps, q.clamps});
  const double c = q.form == LoadForm::model_a ? 1.0 : 0.0;
  if (q.form == LoadForm::model_b) beta /= eps;
  out.held = (mass - rho * vol) * q.gravity - c * vol * f.pressure_gradient;
  l.force = out.held + q.added_mass * rho * vol * f.acceleration;
  l.drag_coeff = beta;
  l.fluid_velocity = f.velocity;
  l.added_mass = q.added_mass * rho * vol;
  return out;
}

}  // namespace riprap::coupling
