// The coupler's mutable state (two_way.hpp), for checkpoints and for frames recorded from a copy
// advanced ahead (simulation.hpp): the solver's fields (fluid/solver_state.cpp), the grid flow
// the stones sample (the previous velocity gives Du/Dt), the explicit exchange waiting for the
// next fluid step, the open audit, the totals and the clock. What map_solids rebuilds at every
// step start (map, rows, frozen loads, K) is not saved; the flow frames are the run's output and
// live in the checkpoint's frame log.
#include "coupling/two_way.hpp"

namespace riprap::coupling {

void GridFlow::save(ArchiveWriter& ar) const {
  ar.begin("coupling::GridFlow", 1);
  ar.put(u_);
  ar.put(u_old_);
  ar.put(u_int_);
  ar.put(grad_p_);
  ar.put(alpha_);
  ar.put(dt_);
  ar.put(primed_);
}

void GridFlow::restore(ArchiveReader& ar) {
  ar.begin("coupling::GridFlow", 1);
  ar.get(u_);
  ar.get(u_old_);
  ar.get(u_int_);
  ar.get(grad_p_);
  ar.get(alpha_);
  ar.get(dt_);
  ar.get(primed_);
}

namespace {

void save(ArchiveWriter& ar, const TwoWayTotals& t) {
  ar.begin("coupling::TwoWayTotals", 1);
  ar.put(t.fluid_steps);
  ar.put(t.dt_min);
  ar.put(t.dt_max);
  ar.put(t.pressure_iterations);
  ar.put(t.clamped_cell_steps);
  ar.put(static_cast<std::uint64_t>(t.max_clamped_cells));
  ar.put(t.clamped_volume_max);
  ar.put(t.audit_max);
  ar.put(t.audited_steps);
  ar.put(static_cast<std::uint64_t>(t.bed_solid_cells));
  ar.put(t.wall_fluid);
  ar.put(t.wall_dem);
}

void restore(ArchiveReader& ar, TwoWayTotals& t) {
  ar.begin("coupling::TwoWayTotals", 1);
  ar.get(t.fluid_steps);
  ar.get(t.dt_min);
  ar.get(t.dt_max);
  ar.get(t.pressure_iterations);
  ar.get(t.clamped_cell_steps);
  t.max_clamped_cells = static_cast<std::size_t>(ar.get<std::uint64_t>());
  ar.get(t.clamped_volume_max);
  ar.get(t.audit_max);
  ar.get(t.audited_steps);
  t.bed_solid_cells = static_cast<std::size_t>(ar.get<std::uint64_t>());
  ar.get(t.wall_fluid);
  ar.get(t.wall_dem);
}

}  // namespace

// Layout 2: + the filtered flow of each stone (seen_, tau_): a sleeper's drag and load come
// from it, so a resume (or a frame recorded ahead) needs it.
void TwoWayCoupler::save_state(ArchiveWriter& ar) const {
  ar.begin("coupling::TwoWayCoupler", 2);
  solver_->save_state(ar);
  flow_.save(ar);
  ar.put(rest_);
  ar.put(force_);
  save(ar, totals_);
  ar.put(audit_s_);
  ar.put(audit_f_);
  ar.put(pending_s_);
  ar.put(pending_i_);
  ar.put(step_implicit_);
  ar.put(pending_scale_);
  ar.put(pending_);
  ar.put(t_);
  ar.put(tau_);
  ar.put(static_cast<std::uint64_t>(seen_.size()));
  for (const FlowSample& f : seen_) {
    ar.put(f.velocity);
    ar.put(f.acceleration);
    ar.put(f.pressure_gradient);
    ar.put(f.fluid_fraction);
    ar.put(f.water);
  }
  if (perturbation_) perturbation_->save(ar);  // turb: the walk (none: nothing, as before)
}

void TwoWayCoupler::restore_state(ArchiveReader& ar) {
  ar.begin("coupling::TwoWayCoupler", 2);
  solver_->restore_state(ar);
  flow_.restore(ar);
  ar.get(rest_);
  ar.get(force_);
  restore(ar, totals_);
  ar.get(audit_s_);
  ar.get(audit_f_);
  ar.get(pending_s_);
  ar.get(pending_i_);
  ar.get(step_implicit_);
  ar.get(pending_scale_);
  ar.get(pending_);
  ar.get(t_);
  ar.get(tau_);
  const auto ns = ar.get<std::uint64_t>();
  if (ns != tau_.size())
    throw CheckpointError("checkpoint: the coupler's filtered flow does not fit its stones");
  seen_.assign(static_cast<std::size_t>(ns), FlowSample{});
  for (FlowSample& f : seen_) {
    ar.get(f.velocity);
    ar.get(f.acceleration);
    ar.get(f.pressure_gradient);
    ar.get(f.fluid_fraction);
    ar.get(f.water);
  }
  if (perturbation_) perturbation_->restore(ar);
  if (rest_.size() != solver_->grid().cell_count())
    throw CheckpointError("checkpoint: the coupler's exchange field does not fit the grid");
}

}  // namespace riprap::coupling
