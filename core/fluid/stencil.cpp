#include "fluid/stencil.hpp"

#include <cmath>

#include "fluid/parallel.hpp"

namespace riprap::fluid {

void Stencil7::resize(const Box& bx) {
  box = bx;
  const std::size_t m = bx.padded_size();
  for (auto* v : {&ap, &aw, &ae, &as, &an, &ab, &at, &b}) v->assign(m, 0.0);
  // Ghost rows solve x = 0 so that a sweep over them (never done) or a stray read is harmless.
  for (std::size_t c = 0; c < m; ++c) ap[c] = 1.0;
}

namespace {

// Lexicographic Gauss-Seidel, forward or backward: one pass over memory instead of the two a
// red-black sweep needs; used up to kParallelMinNodes, whatever the thread count.
void lex_gauss_seidel(const Stencil7& a, std::vector<double>& x, const std::vector<double>& bb,
                      bool backward) {
  const Box& bx = a.box;
  const std::ptrdiff_t sx = bx.sx(), sxy = bx.sxy();
  const double* ap = a.ap.data();
  const double *aw = a.aw.data(), *ae = a.ae.data(), *as = a.as.data(), *an = a.an.data();
  const double *ab = a.ab.data(), *at = a.at.data(), *b = bb.data();
  double* xx = x.data();
  const int nk = bx.n[2], nj = bx.n[1], ni = bx.n[0];
  // symmetric: read aw[c] as ae[c - 1], as[c] as an[c - sx], ab[c] as at[c - sxy]
  std::ptrdiff_t ow = 0, os = 0, ob = 0;
  if (a.symmetric) aw = ae, as = an, ab = at, ow = -1, os = -sx, ob = -sxy;
  for (int kk = 0; kk < nk; ++kk) {
    const int k = backward ? nk - 1 - kk : kk;
    for (int jj = 0; jj < nj; ++jj) {
      const int j = backward ? nj - 1 - jj : jj;
      const std::ptrdiff_t c0 = bx.id(0, j, k);
      if (!backward) {
        for (std::ptrdiff_t c = c0; c < c0 + ni; ++c) {
          // only the x[c - 1] term is on the loop-carried chain, one multiply-add: the rest,
          // 1/a_P and the scaled link are computed off the chain
          const double inv = 1.0 / ap[c];
          const double rest =
              (b[c] + ae[c] * xx[c + 1] + as[c + os] * xx[c - sx] + an[c] * xx[c + sx] +
               ab[c + ob] * xx[c - sxy] + at[c] * xx[c + sxy]) *
              inv;
          xx[c] = rest + (aw[c + ow] * inv) * xx[c - 1];
        }
      } else {
        for (std::ptrdiff_t c = c0 + ni - 1; c >= c0; --c) {
          const double inv = 1.0 / ap[c];
          const double rest =
              (b[c] + aw[c + ow] * xx[c - 1] + as[c + os] * xx[c - sx] + an[c] * xx[c + sx] +
               ab[c + ob] * xx[c - sxy] + at[c] * xx[c + sxy]) *
              inv;
          xx[c] = rest + (ae[c] * inv) * xx[c + 1];
        }
      }
    }
  }
}

}  // namespace

void gauss_seidel(const Stencil7& a, std::vector<double>& x, const std::vector<double>* rhs,
                  bool reverse) {
  const Box& bx = a.box;
  const std::vector<double>& bb = rhs ? *rhs : a.b;
  if (!large_loop(bx.real_size())) {
    lex_gauss_seidel(a, x, bb, reverse);
    return;
  }
  // Red-black: a node of one colour reads only nodes of the other, so the rows of a pass can run
  // in any order and on any number of threads with the same result.
  const std::ptrdiff_t sx = bx.sx(), sxy = bx.sxy();
  for (int pass = 0; pass < 2; ++pass) {
    const int colour = reverse ? 1 - pass : pass;
    for_rows(bx.n[2], bx.n[1], bx.real_size(), [&](int k, int j) {
      const int i0 = (colour + j + k) & 1;
      std::ptrdiff_t c = bx.id(i0, j, k);
      for (int i = i0; i < bx.n[0]; i += 2, c += 2) {
        const double s = bb[c] + a.aw[c] * x[c - 1] + a.ae[c] * x[c + 1] + a.as[c] * x[c - sx] +
                         a.an[c] * x[c + sx] + a.ab[c] * x[c - sxy] + a.at[c] * x[c + sxy];
        x[c] = s / a.ap[c];
      }
    });
  }
}

void residual(const Stencil7& a, const std::vector<double>& x, const std::vector<double>& rhs,
              std::vector<double>& r) {
  const Box& bx = a.box;
  if (r.size() != bx.padded_size()) r.assign(bx.padded_size(), 0.0);  // ghosts stay 0
  for_rows(bx.n[2], bx.n[1], bx.real_size(), [&](int k, int j) {
    const std::ptrdiff_t c0 = bx.id(0, j, k);
    for (std::ptrdiff_t c = c0; c < c0 + bx.n[0]; ++c) r[c] = rhs[c] - a.apply(x, c);
  });
}

double norm_factor(const Stencil7& a, const std::vector<double>& x, double* residual,
                   std::vector<double>* r) {
  const Box& bx = a.box;
  const std::size_t nodes = bx.real_size();
  const double sum = sum_rows(bx.n[2], bx.n[1], nodes, [&](int k, int j, double& s) {
    const std::ptrdiff_t c0 = bx.id(0, j, k);
    for (std::ptrdiff_t c = c0; c < c0 + bx.n[0]; ++c) s += x[c];
  });
  const double mean = sum / double(nodes);
  double nf = 0.0, res = 0.0;
  sum_rows(bx.n[2], bx.n[1], nodes, nf, res, [&](int k, int j, double& nfs, double& rs) {
    const std::ptrdiff_t c0 = bx.id(0, j, k);
    for (std::ptrdiff_t c = c0; c < c0 + bx.n[0]; ++c) {
      const double row = a.ap[c] - (a.aw[c] + a.ae[c] + a.as[c] + a.an[c] + a.ab[c] + a.at[c]);
      const double axbar = row * mean, ax = a.apply(x, c);
      nfs += std::abs(ax - axbar) + std::abs(a.b[c] - axbar);
      rs += std::abs(a.b[c] - ax);
      if (r) (*r)[std::size_t(c)] = a.b[c] - ax;
    }
  });
  if (residual) *residual = res;
  return nf + 1e-20;
}

double residual_l1(const Stencil7& a, const std::vector<double>& x) {
  const Box& bx = a.box;
  return sum_rows(bx.n[2], bx.n[1], bx.real_size(), [&](int k, int j, double& s) {
    const std::ptrdiff_t c0 = bx.id(0, j, k);
    for (std::ptrdiff_t c = c0; c < c0 + bx.n[0]; ++c) s += std::abs(a.b[c] - a.apply(x, c));
  });
}

int solve_gauss_seidel(const Stencil7& a, std::vector<double>& x, double tolerance, int max_sweeps,
                       double& final_residual) {
  double r0 = 0.0;
  const double nf = norm_factor(a, x, &r0);
  final_residual = r0 / nf;
  int sweeps = 0;
  while (final_residual > tolerance && sweeps < max_sweeps) {
    gauss_seidel(a, x, nullptr, (sweeps & 1) != 0);
    ++sweeps;
    final_residual = residual_l1(a, x) / nf;
  }
  return sweeps;
}

}  // namespace riprap::fluid
