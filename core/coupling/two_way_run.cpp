// The two-way path of the run loop (simulation.hpp): the coupler advances the stones of this run
// and the grid together (two_way.hpp); the DEM statistics go into the run's contact totals as in
// contact_run.cpp.
#include "coupling/simulation.hpp"

namespace riprap::coupling {

void Simulation::release_flow_frames(std::size_t k) {
  if (s_.two_way) s_.two_way->release_flow_frames(k);
}

void Simulation::advance_two_way(double t1) {
  CoupledRun run;
  run.model = &model_;
  run.p = &s_.particles;
  run.tracks = &s_.tracks;
  run.dem = &*dem_model_;
  run.st = &s_.dem;
  run.join_time = &s_.join_time;
  run.join_x = &s_.join_x;
  run.join_v = &s_.join_v;
  run.rest_speed = &s_.rest_speed;
  const double dt = t1 - s_.t;
  add_outer_step(s_.totals, s_.two_way->advance(run, t1), dt);
}

}  // namespace riprap::coupling
