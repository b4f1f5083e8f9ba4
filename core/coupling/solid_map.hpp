#pragma once
// Solids to the grid (Lagrange -> Euler): each stone's volume, and through the same weights its
// drag coefficient and its share of the exchange, to the cells of the fluid grid; and back, the
// fluid seen by a stone as the same weighted mean of the cells (the transpose, so what the stones
// take from the fluid is exactly what the cells give; two_way.hpp).
//
// Two modes (scene `fluid.mapping`):
//  kernel (default): a Gaussian of standard deviation sigma = kernel_width x d, set by the stone,
//    not the cell (Keane et al. 2023: kernels that scale with d converge under grid refinement),
//    integrated exactly over each cell (a product of three 1D erf differences, so a stone much
//    smaller than a cell puts its volume into the cells its kernel overlaps, and one much larger
//    spreads smoothly), cut symmetrically at 4 sigma, mirrored at the six faces of the box (the
//    bed, the surface and the sides: the part of the kernel outside the water folds back in, as an
//    image source), and each 1D factor renormalised to sum 1, so the weights of a stone sum to 1 to
//    round-off and solid volume is conserved exactly. Width: sigma = d keeps the self-induced
//    (undisturbed-velocity) error of the sampled slip at C_D (d / sigma)^2 / 32 ~ 1.4 % for
//    C_D = 0.44 (Oseen estimate, high Re_sigma; the research note's section 2.2 derivation after
//    Balachandar, Liu & Lakhote 2019, J. Comput. Phys. 376:160).
//  centre: the whole stone in the cell that holds its centre (particle-centroid method). This is
//    what CFDEM's `centre`, and at d / dx <= 0.5 its `divided` (29 satellite points within 0.91 R
//    of the centre, CFDEMcoupling-PUBLIC dividedVoidFraction.C), do: the study's mapping.
// Fluid fraction: alpha_f = 1 - sum_p w_pc V_p / V_c, clamped to alpha_min; every clamped cell
// and the volume it could not take are counted (CFDEM drops that volume silently unless
// `verbose`), never hidden.
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "fluid/grid.hpp"

namespace riprap::coupling {

enum class MapMode { kernel, centre };

struct MapSpec {
  MapMode mode = MapMode::kernel;
  double kernel_width = 1.0;  ///< sigma / d of the kernel [-]
  double alpha_min = 0.1;     ///< lower clamp of alpha_f (CFDEM alphaMin default)
};

struct CellWeight {
  std::uint32_t cell = 0;  ///< Grid::cell_index
  double w = 0.0;          ///< share of the stone in this cell; a stone's shares sum to 1
};

/// Weights of one stone of diameter d centred at x (outside the box: clamped into it).
/// `out` is cleared first. Sum of the weights = 1 to round-off.
void stone_weights(const fluid::Grid& g, const MapSpec& s, const Vec3& x, double d,
                   std::vector<CellWeight>& out);

/// Per-stone weight lists of one coupling step, in compressed rows (stone k: entries
/// offset[k] .. offset[k + 1]), and the fluid fraction they give.
struct SolidMap {
  std::vector<std::uint32_t> offset{0};
  std::vector<CellWeight> entry;
  std::vector<double> solid;  ///< mapped solid volume fraction per cell, before the clamp [-]
  std::vector<double> alpha;  ///< alpha_f per cell after the clamp
  std::size_t clamped_cells = 0;
  double clamped_volume = 0.0;  ///< solid volume the clamp left out [m^3]
  double mapped_volume = 0.0;   ///< sum over cells of solid x V_c [m^3]

  std::size_t rows() const { return offset.size() - 1; }
  /// Starts a new map over g: no stones, alpha = 1.
  void reset(const fluid::Grid& g);
  /// Adds a stone (the next row) of volume vol at x; returns its row.
  std::size_t add(const fluid::Grid& g, const MapSpec& s, const Vec3& x, double d, double vol);
  /// alpha_f from `solid` with the clamp (counts the clamped cells and volume).
  void finish(const fluid::Grid& g, const MapSpec& s);
  /// Weighted mean over stone row k of a cell field.
  template <class T>
  T gather(std::size_t k, const std::vector<T>& field) const {
    T sum = field[entry[offset[k]].cell] * 0.0;
    for (std::uint32_t e = offset[k]; e < offset[k + 1]; ++e)
      sum += entry[e].w * field[entry[e].cell];
    return sum;
  }
};

}  // namespace riprap::coupling
