#include "fluid/boundary.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace riprap::fluid {
namespace {

const char* kFaceName[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

// Calls fn(ghost index, interior index, i, j, k of the ghost) for every ghost node of `box`
// on face (d, side), over the full padded range of the other two directions (so edges and
// corners are filled when the three directions are done in order).
template <class Fn>
void for_ghosts(const Box& box, int d, int side, Fn&& fn) {
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  const int g = side ? box.n[d] : -1;
  const int in = side ? box.n[d] - 1 : 0;
  std::array<int, 3> idx{};
  for (int q = -1; q <= box.n[b]; ++q) {
    for (int p = -1; p <= box.n[a]; ++p) {
      idx[a] = p, idx[b] = q, idx[d] = g;
      const std::ptrdiff_t gi = box.id(idx[0], idx[1], idx[2]);
      const std::array<int, 3> ghost = idx;
      idx[d] = in;
      fn(gi, box.id(idx[0], idx[1], idx[2]), ghost);
    }
  }
}

}  // namespace

Boundaries::Boundaries(const Grid& grid, const BoundarySpec& spec, const Current& current)
    : grid_(grid), spec_(spec), current_(current) {
  for (int f = 0; f < 6; ++f) {
    const BcType t = spec.face[f].type;
    const std::string ptr = std::string("/fluid/boundary/") + kFaceName[f];
    if (t == BcType::inlet && f >= 4)
      throw InputError(ptr, "inlet", "an inlet on a side face (x_min, x_max, y_min, y_max)");
    if (t == BcType::outlet && f >= 4)
      throw InputError(ptr, "outlet", "an outlet on a side face (x_min, x_max, y_min, y_max)");
    if (t == BcType::wall_function) {
      const double zp = 0.5 * grid.h[f / 2];
      const double ks = spec.face[f].roughness;
      const double lg = ks > 0.0 ? std::log(30.0 * zp / ks) : 0.0;
      if (!(lg >= 1.0))
        throw InputError(ptr + "/roughness", std::to_string(ks),
                         "k_s < 30 z_P / e = " + std::to_string(30.0 * zp / std::exp(1.0)) +
                             " m (first node above the roughness; coarsen the grid)");
      cf_[f] = std::pow(kVonKarman / lg, 2);
    }
  }
}

Vec3 Boundaries::inlet_velocity(const Vec3& x, double t) const {
  Vec3 rel = x - grid_.origin;
  return current_.velocity(rel, t);
}

GhostRule Boundaries::ghost_rule(int f, int c, const Vec3& x, double t) const {
  const FaceBc& bc = spec_.face[f];
  switch (bc.type) {
    case BcType::no_slip:
      return {-1.0, 2.0 * bc.wall_velocity[c]};
    case BcType::inlet:
      return {-1.0, 2.0 * inlet_velocity(x, t)[c]};
    case BcType::slip:
    case BcType::outlet:
    case BcType::wall_function:
      return {1.0, 0.0};
  }
  return {1.0, 0.0};
}

void Boundaries::set_normal_nodes(int c, std::vector<double>& u, double t) const {
  const Box box = grid_.lattice(c);
  for (int side = 0; side < 2; ++side) {
    const int f = 2 * c + side;
    const BcType type = spec_.face[f].type;
    if (type == BcType::outlet) continue;
    const int node = side ? box.n[c] - 1 : 0;
    const int a = (c + 1) % 3, b = (c + 2) % 3;
    std::array<int, 3> idx{};
    for (int q = 0; q < box.n[b]; ++q) {
      for (int p = 0; p < box.n[a]; ++p) {
        idx[a] = p, idx[b] = q, idx[c] = node;
        double v = 0.0;
        if (type == BcType::inlet) v = inlet_velocity(grid_.node(c, idx[0], idx[1], idx[2]), t)[c];
        u[box.id(idx[0], idx[1], idx[2])] = v;
      }
    }
  }
}

void Boundaries::fill_velocity_ghosts(int c, std::vector<double>& u, double t) const {
  const Box box = grid_.lattice(c);
  for (int d = 0; d < 3; ++d) {
    for (int side = 0; side < 2; ++side) {
      if (d == c) {
        for_ghosts(box, d, side,
                   [&](std::ptrdiff_t g, std::ptrdiff_t in, const auto&) { u[g] = u[in]; });
        continue;
      }
      const int f = 2 * d + side;
      const bool uniform_rule = spec_.face[f].type != BcType::inlet;
      const GhostRule r0 = uniform_rule ? ghost_rule(f, c, Vec3::Zero(), t) : GhostRule{};
      for_ghosts(box, d, side, [&](std::ptrdiff_t g, std::ptrdiff_t in, const auto& gi) {
        GhostRule r = r0;
        if (!uniform_rule) {
          Vec3 x = grid_.node(c, gi[0], gi[1], gi[2]);
          x[d] = grid_.origin[d] + (side ? grid_.n[d] * grid_.h[d] : 0.0);
          r = ghost_rule(f, c, x, t);
        }
        u[g] = r.a * u[in] + r.b;
      });
    }
  }
}

void Boundaries::fill_cell_ghosts(std::vector<double>& q) const {
  const Box box = grid_.cells();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side)
      for_ghosts(box, d, side,
                 [&](std::ptrdiff_t g, std::ptrdiff_t in, const auto&) { q[g] = q[in]; });
}

void Boundaries::fill_pressure_ghosts(std::vector<double>& p) const {
  const Box box = grid_.cells();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      const FaceBc& bc = spec_.face[2 * d + side];
      const bool dirichlet = bc.type == BcType::outlet;
      for_ghosts(box, d, side, [&](std::ptrdiff_t g, std::ptrdiff_t in, const auto&) {
        p[g] = dirichlet ? 2.0 * bc.pressure - p[in] : p[in];
      });
    }
}

}  // namespace riprap::fluid
