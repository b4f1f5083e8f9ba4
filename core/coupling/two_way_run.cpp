// The two-way path of the run loop (simulation.hpp): the coupler advances the stones of this run
// and the grid together (two_way.hpp); the DEM statistics go into the run's contact totals as in
// contact_run.cpp.
#include "coupling/simulation.hpp"

namespace riprap::coupling {

void Simulation::release_flow_frames(std::size_t k) {
  if (s_.two_way) s_.two_way->release_flow_frames(k);
}

void Simulation::advance_two_way(double t1) {
  CoupledRun run{model_, *dem_model_, s_};
  const double dt = t1 - s_.t;
  add_outer_step(s_.totals, s_.two_way->advance(run, t1), dt);
}

}  // namespace riprap::coupling
