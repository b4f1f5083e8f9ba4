// Pressure solver on a manufactured solution.
//
// -lap p = f on the unit cube, dp/dn = 0 on five faces and p = 0 on x = 1, with
//   p(x, y, z) = cos(pi x / 2) cos(pi y) cos(pi z),  f = (pi^2/4 + 2 pi^2) p.
// (1) The discrete system built from A p_exact is solved back to the solver tolerance.
// (2) The discrete solution converges to the continuous one at second order.
// (3) The singular all-Neumann variant (zero-mean) converges as well.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/pressure_solver.hpp"

namespace riprap::fluid {
namespace {

double p_exact(double x, double y, double z) {
  return std::cos(kPi * x / 2) * std::cos(kPi * y) * std::cos(kPi * z);
}

// 7-point -laplacian per unit volume on n^3 cells of the unit cube; Dirichlet at x = 1 unless
// `neumann_only`.
Stencil7 laplacian(int n, bool neumann_only) {
  Stencil7 a;
  const Box box{{n, n, n}};
  a.resize(box);
  a.symmetric = true;
  const double h = 1.0 / n, k = 1.0 / (h * h);
  for (int kk = 0; kk < n; ++kk)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto q = box.id(i, j, kk);
        a.aw[q] = i > 0 ? k : 0.0;
        a.ae[q] = i < n - 1 ? k : (neumann_only ? 0.0 : 2.0 * k);
        a.as[q] = j > 0 ? k : 0.0;
        a.an[q] = j < n - 1 ? k : 0.0;
        a.ab[q] = kk > 0 ? k : 0.0;
        a.at[q] = kk < n - 1 ? k : 0.0;
        a.ap[q] = a.aw[q] + a.ae[q] + a.as[q] + a.an[q] + a.ab[q] + a.at[q];
      }
  return a;
}

struct Result {
  double max_error = 0.0, max_p = 0.0;
  SolveReport rep;
};

Result solve_continuous(int n, PressureMethod method) {
  Stencil7 a = laplacian(n, false);
  const double h = 1.0 / n, lam = kPi * kPi / 4 + 2 * kPi * kPi;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        a.b[a.box.id(i, j, k)] = lam * p_exact((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
  PressureSolverSpec spec;
  spec.method = method;
  spec.tolerance = 1e-10;
  PressureSolver solver(a.box, spec);
  std::vector<double> x(a.box.padded_size(), 0.0);
  Result r;
  r.rep = solver.solve(a, x, false, true);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double pe = p_exact((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
        r.max_error = std::max(r.max_error, std::abs(x[a.box.id(i, j, k)] - pe));
        r.max_p = std::max(r.max_p, std::abs(pe));
      }
  return r;
}

TEST(PressureSolver, DiscreteManufacturedSolutionToTolerance) {
  // b = A p_exact, so the discrete solution is p_exact itself; the error is the solver's.
  for (bool neumann_only : {false, true}) {
    const int n = 24;
    Stencil7 a = laplacian(n, neumann_only);
    std::vector<double> pe(a.box.padded_size(), 0.0), x(a.box.padded_size(), 0.0);
    const double h = 1.0 / n;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          pe[a.box.id(i, j, k)] = p_exact((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
    if (neumann_only) remove_mean(a.box, pe);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) a.b[a.box.id(i, j, k)] = a.apply(pe, a.box.id(i, j, k));
    PressureSolverSpec spec;
    spec.tolerance = 1e-9;
    PressureSolver solver(a.box, spec);
    const SolveReport rep = solver.solve(a, x, neumann_only, true);
    EXPECT_LE(rep.final_residual, 1e-9);
    EXPECT_LT(rep.iterations, 25) << "MG-PCG should need few iterations";
    double err = 0.0;
    for (std::size_t q = 0; q < x.size(); ++q) err = std::max(err, std::abs(x[q] - pe[q]));
    EXPECT_LT(err, 1e-6) << "neumann_only " << neumann_only;
  }
}

TEST(PressureSolver, SecondOrderAgainstContinuousSolution) {
  for (PressureMethod m : {PressureMethod::mg_pcg, PressureMethod::multigrid}) {
    const Result c = solve_continuous(16, m), f = solve_continuous(32, m);
    const double order = std::log2(c.max_error / f.max_error);
    EXPECT_GE(order, 1.9) << "errors " << c.max_error << " " << f.max_error;
    EXPECT_LT(f.max_error / f.max_p, 2e-3);
    EXPECT_LE(f.rep.final_residual, 1e-10);
  }
}

TEST(PressureSolver, OddSizesAndThinBoxes) {
  // 75 x 50 x 75 is the 0.2 m benchmark grid's shape scaled down: odd counts and a 1-cell box.
  for (const Box box : {Box{{15, 10, 15}}, Box{{37, 25, 1}}, Box{{1, 1, 40}}}) {
    Stencil7 a;
    a.resize(box);
    for (int k = 0; k < box.n[2]; ++k)
      for (int j = 0; j < box.n[1]; ++j)
        for (int i = 0; i < box.n[0]; ++i) {
          const auto q = box.id(i, j, k);
          a.aw[q] = i > 0 ? 1.0 : 0.0;
          a.ae[q] = i < box.n[0] - 1 ? 1.0 : 2.0;
          a.as[q] = j > 0 ? 1.0 : 0.0;
          a.an[q] = j < box.n[1] - 1 ? 1.0 : 0.0;
          a.ab[q] = k > 0 ? 1.0 : 0.0;
          a.at[q] = k < box.n[2] - 1 ? 1.0 : 0.0;
          a.ap[q] = a.aw[q] + a.ae[q] + a.as[q] + a.an[q] + a.ab[q] + a.at[q];
          a.b[q] = std::sin(0.3 * i) + std::cos(0.2 * j * k);
        }
    PressureSolver solver(box, PressureSolverSpec{});
    std::vector<double> x(box.padded_size(), 0.0);
    const SolveReport rep = solver.solve(a, x, false, true);
    EXPECT_LE(rep.final_residual, 1e-6);
    EXPECT_LE(rep.iterations, 40);
  }
}

}  // namespace
}  // namespace riprap::fluid
