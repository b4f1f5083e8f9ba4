// The two-way path of the run loop (simulation.hpp): the coupler advances the stones of this run
// and the grid together (two_way.hpp); the DEM statistics go into the run's contact totals as in
// contact_run.cpp.
#include "coupling/simulation.hpp"

namespace riprap::coupling {

const fluid::FlowSnapshot* OneWaySimulation::flow_frame(std::size_t k) const {
  return two_way_ ? two_way_->flow_frame(k) : nullptr;
}

void OneWaySimulation::release_flow_frames(std::size_t k) {
  if (two_way_) two_way_->release_flow_frames(k);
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
  add_outer_step(totals_, two_way_->advance(run, t1), dt);
}

}  // namespace riprap::coupling
