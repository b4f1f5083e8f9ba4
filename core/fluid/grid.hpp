#pragma once
// Uniform Cartesian grid over the water box and the padded index boxes its fields live on.
//
// The pressure, the fluid fraction and every coupling source live at cell centres. The three
// velocity components live on their own staggered (MAC) lattices: u at the x-faces, v at the
// y-faces, w at the z-faces (Harlow & Welch 1965). Lattice c has one more node than there are
// cells along direction c; node 0 and node n_c sit on the two boundary faces.
//
// Every array carries one ghost layer on each side ("padded"): index -1 and n of each direction
// exist. Ghosts hold boundary-condition values so that interior loops need no branches.
#include <array>
#include <cstddef>

#include "common/vec3.hpp"

namespace riprap::fluid {

/// Loops over fewer nodes than this run serially: an OpenMP region costs more than it saves
/// on the coarse multigrid levels, and far more when the cores are shared.
inline constexpr std::size_t kParallelMinNodes = 32768;

/// An index box with one ghost layer: nodes (i, j, k) with i in [-1, n[0]] etc.
struct Box {
  std::array<int, 3> n{1, 1, 1};  ///< real nodes per direction

  std::ptrdiff_t sx() const { return n[0] + 2; }
  std::ptrdiff_t sxy() const { return std::ptrdiff_t(n[0] + 2) * (n[1] + 2); }
  /// Stride of one step along direction d.
  std::ptrdiff_t stride(int d) const { return d == 0 ? 1 : (d == 1 ? sx() : sxy()); }
  std::size_t padded_size() const { return std::size_t(sxy()) * std::size_t(n[2] + 2); }
  std::size_t real_size() const { return std::size_t(n[0]) * std::size_t(n[1]) * n[2]; }
  std::ptrdiff_t id(int i, int j, int k) const {
    return (i + 1) + sx() * (j + 1) + sxy() * (k + 1);
  }
  bool real(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
  }
};

/// Plain description of the grid (filled by the scene layer from `fluid.cell_size` and the
/// domain): the box [origin, origin + length] with z from the bed (origin.z) to the surface.
struct GridSpec {
  Vec3 origin = Vec3::Zero();  ///< lower corner [m]; origin.z is the bed
  Vec3 length = Vec3::Ones();  ///< box size; length.z is the water depth [m]
  double cell_size = 0.5;      ///< target cell edge [m]; per direction n = max(1, round(L/h))
};

/// The grid: cell counts, spacing and the boxes of the five staggered or centred lattices.
struct Grid {
  explicit Grid(const GridSpec& spec);
  Grid() = default;

  Vec3 origin = Vec3::Zero();
  std::array<int, 3> n{1, 1, 1};     ///< cells per direction
  std::array<double, 3> h{1, 1, 1};  ///< spacing per direction [m]

  Box cells() const { return Box{n}; }
  /// Lattice of velocity component c (one extra node along c).
  Box lattice(int c) const {
    Box b{n};
    b.n[c] += 1;
    return b;
  }
  std::size_t cell_count() const { return std::size_t(n[0]) * std::size_t(n[1]) * n[2]; }
  /// Unpadded cell index used by the coupling interface: i + nx (j + ny k).
  std::size_t cell_index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n[0]) * (std::size_t(j) + std::size_t(n[1]) * k);
  }
  double cell_volume() const { return h[0] * h[1] * h[2]; }
  /// Centre of cell (i, j, k) [m].
  Vec3 cell_centre(int i, int j, int k) const {
    return origin + Vec3((i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]);
  }
  /// Position of node (i, j, k) of lattice c [m].
  Vec3 node(int c, int i, int j, int k) const {
    Vec3 x = cell_centre(i, j, k);
    x[c] -= 0.5 * h[c];
    return x;
  }
};

}  // namespace riprap::fluid
