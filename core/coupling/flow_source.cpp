#include "coupling/flow_source.hpp"

namespace riprap::coupling {

FlowSample PrescribedFlow::sample(std::size_t /*stone*/, const Vec3& x, double t) const {
  FlowSample f;
  // In air the loads are weight only; the current is still given (a point particle's water
  // entry is an event located on its path, and it then takes the water's load from there).
  f.water = m_.water.present && x.z() < m_.water.depth;
  f.velocity = current_velocity(m_, x, t);  // one field for every stone (one_way.hpp)
  f.acceleration = current_acceleration(m_, x, t);
  // The column is inviscid along streamlines: its pressure gradient drives its acceleration.
  f.pressure_gradient = -m_.water.density * f.acceleration;
  f.fluid_fraction = 1.0;
  return f;
}

FlowSample PerturbedFlow::sample(std::size_t stone, const Vec3& x, double t) const {
  FlowSample f = base_->sample(stone, x, t);
  if (f.water) f.velocity += pert_->velocity(stone, x, t);
  return f;
}

void PerturbedFlow::begin_step(std::size_t stone, const Vec3& x, const Vec3& v, double t) {
  base_->begin_step(stone, x, v, t);
  pert_->begin_step(stone, x, v, t, base_->sample(stone, x, t));
}

void PerturbedFlow::save(ArchiveWriter& ar) const {
  base_->save(ar);
  pert_->save(ar);
}

void PerturbedFlow::restore(ArchiveReader& ar) {
  base_->restore(ar);
  pert_->restore(ar);
}

LoadParams load_params(const OneWayModel& m) {
  LoadParams q;
  q.gravity = m.gravity;
  q.density = m.water.density;
  q.viscosity = m.water.viscosity;
  q.drag = m.drag;
  q.added_mass = m.added_mass;
  q.form = LoadForm::model_a;
  q.clamps = m.drag_clamps.get();
  return q;
}

Vec3 water_force(const LoadParams& q, double diameter, double mass, const FlowSample& f,
                 const Vec3& v, bool moving) {
  const dem::ParticleLoad l = fluid_load(q, diameter, mass, f, v).load;
  if (moving) return mass * (load_acceleration(l, mass, v) - q.gravity);
  // Held still: dv/dt = 0, so the added-mass reaction -C_a rho V dv/dt vanishes; what is left is
  // Archimedes, drag and the flow's pressure-gradient and added-mass terms (fluid_load.hpp (1)).
  const double vol = sphere_volume(diameter), rho = q.density;
  const double c = q.form == LoadForm::model_a ? 1.0 : 0.0;
  return -rho * vol * q.gravity + l.drag_coeff * (l.fluid_velocity - v) +
         (q.added_mass * rho * vol * f.acceleration - c * vol * f.pressure_gradient);
}

}  // namespace riprap::coupling
