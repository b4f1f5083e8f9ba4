// Point queries for the coupling: trilinear interpolation on the staggered lattices.
#include <algorithm>
#include <cmath>

#include "fluid/piso.hpp"

namespace riprap::fluid {
namespace {

// Continuous index of x along direction d on a lattice whose nodes sit at offset (0 for face
// nodes, 0.5 for cell centres), clamped to [lo, hi]; returns the base node and the weight.
inline void locate(const Grid& g, const Vec3& x, int d, double offset, double lo, double hi,
                   int& i0, double& w) {
  const double s = std::clamp((x[d] - g.origin[d]) / g.h[d] - offset, lo, hi);
  const int top = int(std::ceil(hi));  // highest node that may be read
  i0 = int(std::floor(s));
  if (i0 + 1 > top) i0 = top - 1;
  w = s - i0;
}

// Trilinear blend of value(i, j, k) over the 8 nodes around (i0, j0, k0).
template <class F>
double blend(const std::array<int, 3>& i0, const std::array<double, 3>& w, F&& value) {
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, d = (c >> 2) & 1;
    const double wt = (a ? w[0] : 1 - w[0]) * (b ? w[1] : 1 - w[1]) * (d ? w[2] : 1 - w[2]);
    if (wt != 0.0) sum += wt * value(i0[0] + a, i0[1] + b, i0[2] + d);
  }
  return sum;
}

}  // namespace

Vec3 FluidSolver::velocity(const Vec3& x) const {
  Vec3 out;
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    std::array<int, 3> i0{};
    std::array<double, 3> w{};
    for (int d = 0; d < 3; ++d) {
      if (d == c) {
        locate(grid_, x, d, 0.0, 0.0, double(grid_.n[d]), i0[d], w[d]);
      } else {  // tangential: down to the wall, through the ghost node (which holds the BC)
        locate(grid_, x, d, 0.5, -0.5, grid_.n[d] - 0.5, i0[d], w[d]);
      }
    }
    out[c] = blend(i0, w, [&](int i, int j, int k) { return f_.u[c][L.id(i, j, k)]; });
  }
  return out;
}

Vec3 FluidSolver::kinematic_pressure_gradient(const Vec3& x) const {
  const Box cells = grid_.cells();
  Vec3 out;
  for (int c = 0; c < 3; ++c) {
    std::array<int, 3> i0{};
    std::array<double, 3> w{};
    for (int d = 0; d < 3; ++d) {
      if (d == c) {
        locate(grid_, x, d, 0.0, 0.0, double(grid_.n[d]), i0[d], w[d]);
      } else {
        locate(grid_, x, d, 0.5, 0.0, grid_.n[d] - 1.0, i0[d], w[d]);
      }
    }
    const std::ptrdiff_t s = cells.stride(c);
    const double ih = 1.0 / grid_.h[c];
    // face gradient (p_i - p_{i-1}) / h; the ghosts hold the pressure boundary condition
    out[c] = blend(i0, w, [&](int i, int j, int k) {
      const std::ptrdiff_t q = cells.id(i, j, k);
      return (f_.p[q] - f_.p[q - s]) * ih;
    });
  }
  return out;
}

Vec3 FluidSolver::cell_velocity(int i, int j, int k) const {
  Vec3 out;
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    const std::ptrdiff_t q = L.id(i, j, k);
    out[c] = 0.5 * (f_.u[c][q] + f_.u[c][q + L.stride(c)]);
  }
  return out;
}

}  // namespace riprap::fluid
