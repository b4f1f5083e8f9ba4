#pragma once
// Which fidelity a scene needs, and why (SPEC.md "Fidelity: skip what a scene doesn't need").
// The test for collective (cloud) settling is the fall-out height of a particle cloud released as
// a compact mass, Bush, Thurber & Blanchette (2003, JFM 489:29), high-Re_p fit:
//   Z_f / a = 9 N^(1/2)     (a = stone radius, N = stones released together)
// Below Z_f the group descends as a thermal faster than single stones; below it they rain out
// individually. If Z_f is small against the depth, one-way coupling (a prescribed current, no
// grid) is accurate; otherwise two-way CFD-DEM is needed.
#include <cstddef>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "coupling/simulation.hpp"

namespace riprap::coupling {

enum class CouplingRequest { automatic, one_way, two_way };

struct FidelityChoice {
  std::string coupling;                ///< "one_way" (the only solver wired to the run loop so far)
  std::string contacts;                ///< how stone-bed and stone-stone contacts are handled
  std::string reason;                  ///< one sentence, for summary.json and the report
  std::size_t group_size = 0;          ///< N: most stones released within one settling-time window
  double fallout_height = 0.0;         ///< Z_f of that group [m]
  double group_solid_fraction = 0.0;   ///< of that group, in the sphere around it
  bool cloud_effects_ignored = false;  ///< true: Z_f is a sizeable part of the depth
};

/// Largest number of stones released together (within the time a stone takes to sink its own
/// diameter), their mean radius, and their solid fraction in the sphere that holds them (Bush et
/// al.'s clouds start as compact masses; a spread-out row is not a cloud).
void release_group(const std::vector<StoneInit>& stones, const std::vector<double>& w_s,
                   std::size_t& n, double& mean_radius, double& solid_fraction);

FidelityChoice choose_fidelity(CouplingRequest request, const std::vector<StoneInit>& stones,
                               const std::vector<double>& terminal_speeds, double depth,
                               bool water);

}  // namespace riprap::coupling
