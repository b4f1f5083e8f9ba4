#include "coupling/solid_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace riprap::coupling {
namespace {

// Standard normal cumulative distribution.
double phi(double u) {
  return 0.5 * std::erfc(-u * 0.70710678118654752440);
}

// 1D weights along one direction: cells [k0, k0 + w.size()) of n cells of size h from o.
// Centre mode (or a vanishing kernel): the cell holding x. Kernel: the Gaussian of width s cut
// symmetrically at 4 s (so the cut moves no centroid), and its two mirror images about o and
// o + n h, integrated exactly over each cell, then renormalised to sum 1.
void weights_1d(double o, double h, int n, double x, double s, bool centre, int& k0,
                std::vector<double>& w) {
  w.clear();
  const double top = o + n * h;
  x = std::clamp(x, o, top);
  const int kc = std::clamp(int(std::floor((x - o) / h)), 0, n - 1);
  if (centre || !(s > 1e-9 * h)) {
    k0 = kc;
    w.push_back(1.0);
    return;
  }
  const double reach = 4.0 * s;
  k0 = std::clamp(int(std::floor((x - reach - o) / h)), 0, n - 1);
  const int k1 = std::clamp(int(std::floor((x + reach - o) / h)), 0, n - 1);
  const double lo_img = 2.0 * o - x, hi_img = 2.0 * top - x, is = 1.0 / s;
  // Kernel mass in [a, b]: the stone plus its images (an image's mass inside the box is the
  // stone's mass outside it, reflected).
  const auto part = [&](double a, double b, double c) {  // one kernel centred at c, cut at 4 s
    a = std::max(a, c - reach), b = std::min(b, c + reach);
    return b > a ? phi((b - c) * is) - phi((a - c) * is) : 0.0;
  };
  const auto mass = [&](double a, double b) {
    double m = part(a, b, x);
    if (x - o < reach) m += part(a, b, lo_img);
    if (top - x < reach) m += part(a, b, hi_img);
    return m;
  };
  double sum = 0.0;
  for (int k = k0; k <= k1; ++k) {
    const double m = mass(o + k * h, o + (k + 1) * h);
    w.push_back(m);
    sum += m;
  }
  if (!(sum > 0.0)) {  // cannot happen for s > 0; keep the volume in the centre cell
    k0 = kc;
    w.assign(1, 1.0);
    return;
  }
  for (double& v : w) v /= sum;
}

}  // namespace

void stone_weights(const fluid::Grid& g, const MapSpec& s, const Vec3& x, double d,
                   std::vector<CellWeight>& out) {
  out.clear();
  const bool centre = s.mode == MapMode::centre;
  const double sigma = s.kernel_width * d;
  thread_local std::array<std::vector<double>, 3> w;
  std::array<int, 3> k0{};
  for (int a = 0; a < 3; ++a)
    weights_1d(g.origin[a], g.h[a], g.n[a], x[a], sigma, centre, k0[a], w[a]);
  out.reserve(w[0].size() * w[1].size() * w[2].size());
  for (std::size_t k = 0; k < w[2].size(); ++k)
    for (std::size_t j = 0; j < w[1].size(); ++j) {
      const double wjk = w[1][j] * w[2][k];
      for (std::size_t i = 0; i < w[0].size(); ++i) {
        const auto c = g.cell_index(k0[0] + int(i), k0[1] + int(j), k0[2] + int(k));
        out.push_back({static_cast<std::uint32_t>(c), w[0][i] * wjk});
      }
    }
}

void SolidMap::reset(const fluid::Grid& g) {
  offset.assign(1, 0);
  entry.clear();
  solid.assign(g.cell_count(), 0.0);
  alpha.assign(g.cell_count(), 1.0);
  clamped_cells = 0;
  clamped_volume = mapped_volume = 0.0;
}

std::size_t SolidMap::add(const fluid::Grid& g, const MapSpec& s, const Vec3& x, double d,
                          double vol) {
  thread_local std::vector<CellWeight> w;
  stone_weights(g, s, x, d, w);
  const double share = vol / g.cell_volume();
  for (const CellWeight& cw : w) {
    solid[cw.cell] += cw.w * share;
    entry.push_back(cw);
  }
  offset.push_back(static_cast<std::uint32_t>(entry.size()));
  return rows() - 1;
}

void SolidMap::finish(const fluid::Grid& g, const MapSpec& s) {
  const double vc = g.cell_volume();
  clamped_cells = 0;
  clamped_volume = mapped_volume = 0.0;
  for (std::size_t c = 0; c < solid.size(); ++c) {
    mapped_volume += solid[c] * vc;
    const double a = 1.0 - solid[c];
    if (a < s.alpha_min) {
      ++clamped_cells;
      clamped_volume += (s.alpha_min - a) * vc;
      alpha[c] = s.alpha_min;
    } else {
      alpha[c] = a;
    }
  }
}

}  // namespace riprap::coupling
