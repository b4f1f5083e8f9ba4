#pragma once
// Seven-point linear systems on a padded box: a_P x_P = sum_nb a_nb x_nb + b.
//
// Both the momentum predictor (one system per velocity component) and the pressure equation
// take this form. Links to ghost nodes carry either a zero coefficient (the boundary condition
// was folded into a_P and b) or a Dirichlet coefficient whose ghost value is kept at zero and
// whose boundary value sits in b. Ghost entries of x must therefore stay finite (zero or a
// boundary value times a zero coefficient).
//
// Residuals are normalised the way OpenFOAM's lduMatrix does it (OpenFOAM User Guide, "Solution
// and algorithm control"): |b - A x|_1 / (|A x - A xbar|_1 + |b - A xbar|_1), xbar the mean of x,
// so that a tolerance of 1e-6 here means the same as `tolerance 1e-6` in fvSolution.
#include <vector>

#include "fluid/grid.hpp"

namespace riprap::fluid {

struct Stencil7 {
  Box box;
  std::vector<double> ap, aw, ae, as, an, ab, at, b;  ///< padded, per node
  /// aw, as, ab equal ae, an, at of the previous node (a symmetric operator whose low-side
  /// boundary links are zero, like the pressure equation): Gauss-Seidel then reads three
  /// coefficient arrays fewer.
  bool symmetric = false;

  void resize(const Box& bx);
  /// (A x)_P = a_P x_P - sum a_nb x_nb at one node.
  double apply(const std::vector<double>& x, std::ptrdiff_t c) const {
    const std::ptrdiff_t sx = box.sx(), sxy = box.sxy();
    return ap[c] * x[c] - (aw[c] * x[c - 1] + ae[c] * x[c + 1] + as[c] * x[c - sx] +
                           an[c] * x[c + sx] + ab[c] * x[c - sxy] + at[c] * x[c + sxy]);
  }
  /// H_P = sum a_nb x_nb + b at one node (OpenFOAM's H(), before division by a_P).
  double h_op(const std::vector<double>& x, std::ptrdiff_t c) const {
    return b[c] + ap[c] * x[c] - apply(x, c);
  }
};

/// One Gauss-Seidel sweep: red then black (black then red when reverse) when OpenMP runs it on
/// several threads; lexicographic forward (backward when reverse) on one thread or a small
/// box. Either way a forward sweep followed by a reverse one is symmetric.
/// `rhs` overrides b when not null (used by multigrid on correction equations).
void gauss_seidel(const Stencil7& a, std::vector<double>& x, const std::vector<double>* rhs,
                  bool reverse);

/// r = rhs - A x on real nodes (r is sized on first use; its ghost entries are never written).
void residual(const Stencil7& a, const std::vector<double>& x, const std::vector<double>& rhs,
              std::vector<double>& r);

/// OpenFOAM normalisation factor of the system for the current x (see header comment);
/// `residual`, when given, receives |b - A x|_1 from the same pass, and `r` (sized to the
/// box) the residual vector b - A x.
double norm_factor(const Stencil7& a, const std::vector<double>& x, double* residual = nullptr,
                   std::vector<double>* r = nullptr);

/// Sum over real nodes of |b - A x|.
double residual_l1(const Stencil7& a, const std::vector<double>& x);

/// Gauss-Seidel sweeps until the normalised residual is below `tolerance` or `max_sweeps` ran.
/// Returns the number of sweeps; `final_residual` receives the normalised residual.
int solve_gauss_seidel(const Stencil7& a, std::vector<double>& x, double tolerance, int max_sweeps,
                       double& final_residual);

}  // namespace riprap::fluid
