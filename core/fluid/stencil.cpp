#include "fluid/stencil.hpp"

#include <cmath>

namespace riprap::fluid {

void Stencil7::resize(const Box& bx) {
  box = bx;
  const std::size_t m = bx.padded_size();
  for (auto* v : {&ap, &aw, &ae, &as, &an, &ab, &at, &b}) v->assign(m, 0.0);
  // Ghost rows solve x = 0 so that a sweep over them (never done) or a stray read is harmless.
  for (std::size_t c = 0; c < m; ++c) ap[c] = 1.0;
}

void rb_gauss_seidel(const Stencil7& a, std::vector<double>& x, const std::vector<double>* rhs,
                     bool reverse) {
  const Box& bx = a.box;
  const std::vector<double>& bb = rhs ? *rhs : a.b;
  const std::ptrdiff_t sx = bx.sx(), sxy = bx.sxy();
  for (int pass = 0; pass < 2; ++pass) {
    const int colour = reverse ? 1 - pass : pass;
#pragma omp parallel for collapse(2) schedule(static) if (bx.real_size() > kParallelMinNodes)
    for (int k = 0; k < bx.n[2]; ++k) {
      for (int j = 0; j < bx.n[1]; ++j) {
        const int i0 = (colour + j + k) & 1;
        std::ptrdiff_t c = bx.id(i0, j, k);
        for (int i = i0; i < bx.n[0]; i += 2, c += 2) {
          const double s = bb[c] + a.aw[c] * x[c - 1] + a.ae[c] * x[c + 1] + a.as[c] * x[c - sx] +
                           a.an[c] * x[c + sx] + a.ab[c] * x[c - sxy] + a.at[c] * x[c + sxy];
          x[c] = s / a.ap[c];
        }
      }
    }
  }
}

void residual(const Stencil7& a, const std::vector<double>& x, const std::vector<double>& rhs,
              std::vector<double>& r) {
  const Box& bx = a.box;
  r.assign(bx.padded_size(), 0.0);
#pragma omp parallel for collapse(2) schedule(static) if (bx.real_size() > kParallelMinNodes)
  for (int k = 0; k < bx.n[2]; ++k) {
    for (int j = 0; j < bx.n[1]; ++j) {
      std::ptrdiff_t c = bx.id(0, j, k);
      for (int i = 0; i < bx.n[0]; ++i, ++c) r[c] = rhs[c] - a.apply(x, c);
    }
  }
}

double norm_factor(const Stencil7& a, const std::vector<double>& x) {
  const Box& bx = a.box;
  double sum = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : sum) schedule(static) if (bx.real_size() > kParallelMinNodes)
  for (int k = 0; k < bx.n[2]; ++k) {
    for (int j = 0; j < bx.n[1]; ++j) {
      std::ptrdiff_t c = bx.id(0, j, k);
      for (int i = 0; i < bx.n[0]; ++i, ++c) sum += x[c];
    }
  }
  const double mean = sum / double(bx.real_size());
  double nf = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : nf) schedule(static) if (bx.real_size() > kParallelMinNodes)
  for (int k = 0; k < bx.n[2]; ++k) {
    for (int j = 0; j < bx.n[1]; ++j) {
      std::ptrdiff_t c = bx.id(0, j, k);
      for (int i = 0; i < bx.n[0]; ++i, ++c) {
        const double row = a.ap[c] - (a.aw[c] + a.ae[c] + a.as[c] + a.an[c] + a.ab[c] + a.at[c]);
        const double axbar = row * mean;
        nf += std::abs(a.apply(x, c) - axbar) + std::abs(a.b[c] - axbar);
      }
    }
  }
  return nf + 1e-20;
}

double residual_l1(const Stencil7& a, const std::vector<double>& x) {
  const Box& bx = a.box;
  double s = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : s) schedule(static) if (bx.real_size() > kParallelMinNodes)
  for (int k = 0; k < bx.n[2]; ++k) {
    for (int j = 0; j < bx.n[1]; ++j) {
      std::ptrdiff_t c = bx.id(0, j, k);
      for (int i = 0; i < bx.n[0]; ++i, ++c) s += std::abs(a.b[c] - a.apply(x, c));
    }
  }
  return s;
}

int solve_gauss_seidel(const Stencil7& a, std::vector<double>& x, double tolerance, int max_sweeps,
                       double& final_residual) {
  const double nf = norm_factor(a, x);
  final_residual = residual_l1(a, x) / nf;
  int sweeps = 0;
  while (final_residual > tolerance && sweeps < max_sweeps) {
    rb_gauss_seidel(a, x, nullptr, (sweeps & 1) != 0);
    ++sweeps;
    final_residual = residual_l1(a, x) / nf;
  }
  return sweeps;
}

}  // namespace riprap::fluid
