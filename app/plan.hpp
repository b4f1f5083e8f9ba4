#pragma once
// `riprap plan`: where to release so that the load lands on a target (issue "engineering
// answers", release planning). See plan.cpp for the method.
#include <filesystem>
#include <string>
#include <vector>

namespace riprap::app {

struct PlanOptions {
  std::filesystem::path scene, out;
  std::vector<std::string> overrides;
  std::string target;       ///< "X,Y" [m] or "design" (the design area's centroid)
  double tolerance = 0.05;  ///< accepted miss of the resting mass centroid [m]
  int max_fast = 8;         ///< search iterations on the fast tier
  int max_full = 3;         ///< correction iterations at the scene's own fidelity
  /// "centroid": the resting mass centroid on the target; "share": the largest mass share
  /// resting inside the design area (a bounded compass search, plan.cpp).
  std::string objective = "centroid";
  int max_share = 40;  ///< fast-tier simulations of the share search
  /// With /current/turbulence: members of the turbulent ensemble that confirms the plan found
  /// on the mean flow (0: none).
  int ensemble = 8;
  bool quiet = false;
};

/// Finds the release position, writes DIR/planned-scene.json (ready to run) and DIR/plan.json
/// (the search, the offsets per class, the practice formula's offset). Returns the exit code.
int plan_command(const PlanOptions& o);

}  // namespace riprap::app
