// The two-way path of the run loop (simulation.hpp): the coupler advances the stones of this run
// and the grid together (two_way.hpp); the DEM statistics go into the run's contact totals as in
// contact_run.cpp.
#include <algorithm>

#include "coupling/simulation.hpp"

namespace riprap::coupling {

const std::vector<fluid::FlowSnapshot>& OneWaySimulation::flow_frames() const {
  static const std::vector<fluid::FlowSnapshot> none;
  return two_way_ ? two_way_->flow_frames() : none;
}

void OneWaySimulation::advance_two_way(double t1) {
  CoupledRun run;
  run.model = &model_;
  run.p = &p_;
  run.tracks = &tracks_;
  run.dem = &*dem_model_;
  run.st = &dem_state_;
  run.join_time = &join_time_;
  run.join_x = &join_x_;
  run.join_v = &join_v_;
  run.rest_speed = &rest_speed_;
  const double dt = t1 - t_;
  const dem::AdvanceStats st = two_way_->advance(run, t1);
  totals_.contact_substeps += st.contact_substeps;
  totals_.free_substeps += st.free_substeps;
  totals_.particle_steps += st.particle_steps;
  totals_.max_contacts = std::max(totals_.max_contacts, st.max_contacts);
  totals_.fallbacks += st.fallbacks;
  totals_.outer_dt_min = totals_.outer_steps ? std::min(totals_.outer_dt_min, dt) : dt;
  totals_.outer_dt_max = std::max(totals_.outer_dt_max, dt);
  ++totals_.outer_steps;
  totals_.contact_particle_steps += st.particle_steps - st.free_substeps;
  totals_.max_contact_mode = std::max(totals_.max_contact_mode, st.contact_mode);
  totals_.sleeps += st.sleeps;
  totals_.wakes += st.wakes;
  totals_.max_sleeping = std::max(totals_.max_sleeping, st.sleeping);
  totals_.sleeping_at_end = st.sleeping;
  if (st.dt_max > 0.0) {
    totals_.dt_min = totals_.dt_min > 0.0 ? std::min(totals_.dt_min, st.dt_min) : st.dt_min;
    totals_.dt_max = std::max(totals_.dt_max, st.dt_max);
  }
}

}  // namespace riprap::coupling
