#pragma once
// Boundary conditions of the box on the staggered grid.
//
// Normal component on a face: the lattice node lies on the face. Walls hold 0, the inlet holds
// the Current profile, the outlet node is set by the pressure corrector (see piso.cpp).
// Tangential components: a ghost node at h/2 outside the face with ghost = a * interior + b:
//   slip, outlet, wall_function  a = 1,  b = 0          (zero gradient; the wall function adds
//                                                        its shear as an implicit sink instead)
//   no_slip                      a = -1, b = 2 U_wall    (value U_wall on the face)
//   inlet                        a = -1, b = 2 U_in(x,t)
// Cell-centred scalars (fluid fraction, viscosity, sources) have zero-gradient ghosts; the
// pressure has zero-gradient ghosts except at the outlet (ghost = 2 p_b - interior).
#include <array>
#include <vector>

#include "fluid/current.hpp"
#include "fluid/fluid_spec.hpp"
#include "fluid/grid.hpp"

namespace riprap::fluid {

/// Ghost rule ghost = a * interior + b of one tangential component on one face.
struct GhostRule {
  double a = 1.0, b = 0.0;
};

class Boundaries {
 public:
  Boundaries() = default;
  /// Throws InputError for an inlet or outlet on the bed or surface face, or a wall
  /// function whose first node lies inside the roughness (ln(30 z_P / k_s) < 1).
  Boundaries(const Grid& grid, const BoundarySpec& spec, const Current& current);

  /// Face f = 2 d + side (side 0 = min, 1 = max).
  const FaceBc& face(int f) const { return spec_.face[f]; }
  bool has_outlet() const {
    for (const FaceBc& f : spec_.face)
      if (f.type == BcType::outlet) return true;
    return false;
  }
  bool is_outlet(int f) const { return spec_.face[f].type == BcType::outlet; }
  /// Inlet velocity at point x (box coordinates) and time t.
  Vec3 inlet_velocity(const Vec3& x, double t) const;
  /// Rule of tangential component c at face f at boundary point x and time t.
  GhostRule ghost_rule(int f, int c, const Vec3& x, double t) const;
  /// (kappa / ln(30 z_P / k_s))^2 of a wall-function face, z_P = h/2 (0 for other types).
  double wall_function_cf(int f) const { return cf_[f]; }

  /// Set the boundary-normal nodes of lattice c (walls, inlet); outlet nodes are left alone.
  void set_normal_nodes(int c, std::vector<double>& u, double t) const;
  /// Fill all ghost nodes of lattice c (tangential rules; along c a copy of the face node).
  void fill_velocity_ghosts(int c, std::vector<double>& u, double t) const;
  /// Zero-gradient ghosts of a padded cell array.
  void fill_cell_ghosts(std::vector<double>& q) const;
  /// Pressure ghosts (zero gradient, Dirichlet at the outlet).
  void fill_pressure_ghosts(std::vector<double>& p) const;

 private:
  Grid grid_;
  BoundarySpec spec_;
  Current current_;
  std::array<double, 6> cf_{};
};

}  // namespace riprap::fluid
