#pragma once
// riprap montecarlo SCENE --out DIR [--members N]: the scene's Monte Carlo ensemble (members
// perturbed as /uncertainty says, docs/scene.md), run here in parallel or emitted as a Slurm job
// array, and one aggregate (montecarlo.cpp).
#include "app/ensemble.hpp"

namespace riprap::app {

struct MonteCarloOptions {
  EnsembleOptions ensemble;
  int members = 0;    ///< 0 = /uncertainty/members
  double cell = 0.0;  ///< landing-map cell [m]; 0 = design.map_cell_size, else the auto rule
};

int montecarlo_command(const MonteCarloOptions& o);

/// What a sweep varies: key=v1,v2,...
struct SweepOptions {
  EnsembleOptions ensemble;
  std::vector<std::string> vary;
};

int sweep_command(const SweepOptions& o);

}  // namespace riprap::app
