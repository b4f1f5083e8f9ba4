#include "coupling/fidelity.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace riprap::coupling {

void release_group(const std::vector<StoneInit>& stones, const std::vector<double>& w_s,
                   std::size_t& n, double& mean_radius, double& solid_fraction) {
  n = 0;
  mean_radius = 0.0;
  solid_fraction = 0.0;
  std::vector<std::size_t> order(stones.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return stones[a].release_time < stones[b].release_time;
  });
  // Sliding window over release times; window = time for the median stone to sink one diameter.
  std::vector<double> tau;
  for (std::size_t i = 0; i < stones.size(); ++i) {
    tau.push_back(w_s[i] > 0.0 ? stones[i].diameter / w_s[i] : 0.0);
  }
  if (tau.empty()) return;
  std::nth_element(tau.begin(), tau.begin() + static_cast<std::ptrdiff_t>(tau.size() / 2),
                   tau.end());
  const double window = tau[tau.size() / 2];
  std::size_t lo = 0;
  for (std::size_t hi = 0; hi < order.size(); ++hi) {
    while (stones[order[hi]].release_time - stones[order[lo]].release_time > window) ++lo;
    const std::size_t count = hi - lo + 1;
    if (count > n) {
      n = count;
      double sum = 0.0, volume = 0.0;
      Vec3 centre = Vec3::Zero();
      for (std::size_t k = lo; k <= hi; ++k) {
        sum += 0.5 * stones[order[k]].diameter;
        volume += sphere_volume(stones[order[k]].diameter);
        centre += stones[order[k]].position;
      }
      mean_radius = sum / static_cast<double>(count);
      centre /= static_cast<double>(count);
      double extent = 0.0;  // radius of the sphere around the group's centroid that holds it
      for (std::size_t k = lo; k <= hi; ++k) {
        extent = std::max(
            extent, (stones[order[k]].position - centre).norm() + 0.5 * stones[order[k]].diameter);
      }
      solid_fraction = volume / sphere_volume(2.0 * extent);
    }
  }
}

FidelityChoice choose_fidelity(CouplingRequest request, const std::vector<StoneInit>& stones,
                               const std::vector<double>& terminal_speeds, double depth,
                               bool water) {
  FidelityChoice c;
  c.coupling = "one_way";
  c.contacts = "none: stones are point particles; the bed stops a stone at first contact";
  if (!water) {
    c.reason = "dry run (water: null): no fluid forces";
    return c;
  }
  double a = 0.0;
  release_group(stones, terminal_speeds, c.group_size, a, c.group_solid_fraction);
  c.fallout_height = 9.0 * a * std::sqrt(static_cast<double>(c.group_size));
  const double share = c.fallout_height / depth;
  if (c.group_size > 1 && c.group_solid_fraction < 0.01) {
    c.reason = fmt::format(
        "one_way: the {} stones released together are spread out (solid fraction {:.4f} of the "
        "sphere around them, below 0.01), not a compact mass, so they settle individually and a "
        "prescribed current is accurate",
        c.group_size, c.group_solid_fraction);
    return c;
  }
  if (c.group_size <= 1 || share < 0.1) {
    c.reason = fmt::format(
        "one_way: at most {} stone(s) released together; their cloud would rain out within "
        "Z_f = {:.2f} m ({:.0f} % of the {:.1f} m depth; Bush et al. 2003, Z_f/a = 9 N^1/2), so "
        "stones settle individually and a prescribed current is accurate",
        c.group_size, c.fallout_height, 100.0 * share, depth);
    return c;
  }
  c.cloud_effects_ignored = true;
  const char* why = request == CouplingRequest::one_way
                        ? "one_way was requested"
                        : "the two-way CFD-DEM solver is not wired into the run loop yet";
  c.reason = fmt::format(
      "one_way ({}): {} stones released together stay a collective cloud for about "
      "Z_f = {:.1f} m ({:.0f} % of the {:.1f} m depth; Bush et al. 2003, Z_f/a = 9 N^1/2); "
      "group effects (faster cloud descent, less drift of fine stones) are not modelled",
      why, c.group_size, c.fallout_height, 100.0 * share, depth);
  return c;
}

}  // namespace riprap::coupling
