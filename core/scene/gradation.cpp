// Grading curves and their sampling (see gradation.hpp for the model and its sources).
#include "scene/gradation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/vec3.hpp"

namespace riprap::scene {

namespace {

constexpr double kLn2 = 0.69314718055994531;

// Index k of the segment [k, k+1] holding value v of the ascending array a (clamped).
std::size_t segment(const std::vector<double>& a, double v) {
  const auto it = std::upper_bound(a.begin(), a.end(), v);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - a.begin() - 1, 0));
  return std::min(k, a.size() - 2);
}

// Number of stones per segment of the curve (up to the common factor 1/c), Gradation.hpp.
std::vector<double> segment_numbers(const GradingCurve& c) {
  std::vector<double> w(c.y.size() - 1, 0.0);
  for (std::size_t k = 0; k + 1 < c.y.size(); ++k) {
    const double dt = c.log_d[k + 1] - c.log_d[k], dy = c.y[k + 1] - c.y[k];
    if (dt <= 0.0 || dy <= 0.0) continue;
    w[k] = dy / dt * (std::exp(-3.0 * c.log_d[k]) - std::exp(-3.0 * c.log_d[k + 1])) / 3.0;
  }
  return w;
}

}  // namespace

double GradingCurve::passing(double d) const {
  const double t = std::log(d);
  if (t <= log_d.front()) return 0.0;
  if (t >= log_d.back()) return 1.0;
  const std::size_t k = segment(log_d, t);
  const double f = (t - log_d[k]) / (log_d[k + 1] - log_d[k]);
  return y[k] + f * (y[k + 1] - y[k]);
}

double GradingCurve::diameter_at(double fraction) const {
  if (fraction <= y.front()) return std::exp(log_d.front());
  if (fraction >= y.back()) return std::exp(log_d.back());
  std::size_t k = segment(y, fraction);
  while (k + 2 < y.size() && y[k + 1] <= fraction) ++k;  // skip flat stretches
  const double dy = y[k + 1] - y[k];
  const double f = dy > 0.0 ? (fraction - y[k]) / dy : 0.0;
  return std::exp(log_d[k] + f * (log_d[k + 1] - log_d[k]));
}

double GradingCurve::d_min() const {
  return std::exp(log_d.front());
}
double GradingCurve::d_max() const {
  return std::exp(log_d.back());
}

double GradingCurve::mean_mass(double density) const {
  double n = 0.0;
  for (double w : segment_numbers(*this)) n += w;
  return kPi / 6.0 * density / n;  // total mass 1 over the number (1/c) sum w
}

GradingCurve curve_from_d15_d50_d85(double d15, double d50, double d85) {
  const double t15 = std::log(d15), t50 = std::log(d50), t85 = std::log(d85);
  // Extend the outer segments with their own slopes to y = 0 and y = 1.
  const double t0 = t15 - 0.15 / 0.35 * (t50 - t15);
  const double t100 = t85 + 0.15 / 0.35 * (t85 - t50);
  return {{t0, t15, t50, t85, t100}, {0.0, 0.15, 0.50, 0.85, 1.0}};
}

double n_rrm_from_width(double m85_over_m15) {
  return std::log(std::log(1.0 - 0.15) / std::log(1.0 - 0.85)) / std::log(1.0 / m85_over_m15);
}

GradingCurve curve_rosin_rammler(double m50, double n_rrm, double density) {
  // M at mass fraction y: M50 (-ln(1 - y) / ln 2)^(1/n); knots uniform in y between the cuts,
  // renormalised to 0..1 (the 0.1 % tails are left out).
  constexpr int kKnots = 200;
  constexpr double lo = 0.001, hi = 0.999;
  GradingCurve c;
  for (int i = 0; i < kKnots; ++i) {
    const double y = lo + (hi - lo) * i / (kKnots - 1);
    const double m = m50 * std::pow(-std::log(1.0 - y) / kLn2, 1.0 / n_rrm);
    c.log_d.push_back(std::log(sphere_diameter(m / density)));
    c.y.push_back((y - lo) / (hi - lo));
  }
  return c;
}

double en13383_limit_diameter(const En13383Class& c, double limit, double density) {
  if (std::string(c.group) == "coarse") return std::cbrt(6.0 / kPi) * 0.84 * limit;
  return sphere_diameter(limit / density);
}

RrmFit en13383_fit(const En13383Class& c, double density) {
  // The Rosin-Rammler curve closest to the middle of every window of the class: a search over
  // n_RRM (log-spaced 0.8..15) and M50 (log-spaced NLL..NUL) minimising the squared distances
  // from the window centres in units of their half-widths (mass share below NLL and below NUL,
  // and the mean mass M_em of the truncated curve that is sampled, when the class has a window),
  // with the shares below ELL and above EUL held to at most half of what the standard allows.
  const bool coarse = std::string(c.group) == "coarse";
  const auto mass = [&](double limit) {
    return coarse ? density * sphere_volume(en13383_limit_diameter(c, limit, density)) : limit;
  };
  const double m_lo = mass(c.nll), m_hi = mass(c.nul), m_ell = mass(c.ell), m_eul = mass(c.eul);
  const auto y_of = [](double m, double m50, double n) {
    return 1.0 - std::exp(-kLn2 * std::pow(m / m50, n));
  };
  const auto sq = [](double v, double lo, double hi) {
    const double z = (v - 0.5 * (lo + hi)) / (0.5 * (hi - lo));
    return z * z;
  };
  constexpr int kSteps = 300;
  RrmFit best;
  double best_cost = 1e300;
  for (int i = 0; i < kSteps; ++i) {
    const double n = 0.8 * std::pow(15.0 / 0.8, i / (kSteps - 1.0));
    const double mem_per_m50 =
        c.mem_lo > 0.0 ? curve_rosin_rammler(1.0, n, density).mean_mass(density) : 0.0;
    for (int j = 0; j < kSteps; ++j) {
      const double m50 = m_lo * std::pow(m_hi / m_lo, j / (kSteps - 1.0));
      double cost =
          sq(y_of(m_lo, m50, n), c.nll_lo, c.nll_hi) + sq(y_of(m_hi, m50, n), c.nul_lo, c.nul_hi);
      if (c.mem_lo > 0.0) cost += sq(mem_per_m50 * m50, c.mem_lo, c.mem_hi);
      // ELL and EUL are one-sided: keep their shares at least halfway inside the limit.
      const double over_ell = std::max(0.0, y_of(m_ell, m50, n) - 0.5 * c.ell_max);
      const double under_eul = std::max(0.0, 0.5 * (1.0 + c.eul_min) - y_of(m_eul, m50, n));
      cost += 1e6 * (over_ell * over_ell + under_eul * under_eul);
      if (c.mid > 0.0) {  // at most mid_max passing the intermediate sieve: keep a 0.05 margin
        const double over_mid = std::max(0.0, y_of(mass(c.mid), m50, n) - (c.mid_max - 0.05));
        cost += 1e6 * over_mid * over_mid;
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = {m50, n};
      }
    }
  }
  return best;
}

void finish_gradation(GradationSpec& g) {
  const auto quarters = [&](const std::vector<double>& y) {
    g.bin_edges.clear();
    g.bin_names.clear();
    const char* names[] = {"d < d15", "d15-d50", "d50-d85", "d > d85"};
    g.bin_edges.push_back(g.curve.d_min());
    for (double q : y) g.bin_edges.push_back(g.curve.diameter_at(q));
    g.bin_edges.push_back(g.curve.d_max());
    for (const char* n : names) g.bin_names.emplace_back(n);
  };
  switch (g.kind) {
    case GradationKind::table:
      return;
    case GradationKind::curve:
      g.curve = curve_from_d15_d50_d85(g.d15, g.d50, g.d85);
      quarters({0.15, 0.50, 0.85});
      return;
    case GradationKind::rosin_rammler:
      g.curve = curve_rosin_rammler(g.m50, g.n_rrm, g.density);
      quarters({0.15, 0.50, 0.85});
      return;
    case GradationKind::standard:
      break;
  }
  const En13383Class& c = *find_en13383(g.standard);
  const RrmFit f = en13383_fit(c, g.density);
  g.m50 = f.m50;
  g.n_rrm = f.n_rrm;
  g.curve = curve_rosin_rammler(f.m50, f.n_rrm, g.density);
  // Classes between the limits that the curve reaches; class j lies below limit k = names[k].
  const double lo = g.curve.d_min(), hi = g.curve.d_max();
  const double limits[] = {c.ell, c.nll, c.nul, c.eul};
  const char* names[] = {"< ELL", "ELL-NLL", "NLL-NUL", "NUL-EUL", "> EUL"};
  g.bin_edges = {lo};
  g.bin_names.clear();
  int below_lo = 0, last = -1;
  for (int k = 0; k < 4; ++k) {
    const double d = en13383_limit_diameter(c, limits[k], g.density);
    if (d <= lo) ++below_lo;
    if (d <= lo || d >= hi) continue;
    g.bin_edges.push_back(d);
    g.bin_names.emplace_back(names[k]);
    last = k;
  }
  g.bin_edges.push_back(hi);
  g.bin_names.emplace_back(names[last >= 0 ? last + 1 : below_lo]);
}

std::vector<double> sample_diameters(const GradationSpec& g, double total_mass, int count, Rng& rng,
                                     const std::string& pointer, std::size_t max_stones) {
  const GradingCurve& c = g.curve;
  const std::vector<double> w = segment_numbers(c);
  std::vector<double> cum(w.size() + 1, 0.0);
  for (std::size_t k = 0; k < w.size(); ++k) cum[k + 1] = cum[k] + w[k];
  const double mean = c.mean_mass(g.density);
  const double n_real = count > 0 ? count : std::round(total_mass / mean);
  if (n_real > static_cast<double>(max_stones)) {
    throw InputError(pointer, fmt::format("{:.4g} kg", total_mass),
                     fmt::format("a load of at most {} stones (this one needs {:.3g} of mean mass "
                                 "{:.3g} kg)",
                                 max_stones, n_real, mean));
  }
  const auto n = static_cast<std::size_t>(std::max(1.0, n_real));
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double target =
        (static_cast<double>(i) + rng.uniform()) / static_cast<double>(n) * cum.back();
    std::size_t k = segment(cum, target);
    while (k + 1 < w.size() && w[k] <= 0.0) ++k;
    const double f = w[k] > 0.0 ? std::clamp((target - cum[k]) / w[k], 0.0, 1.0) : 0.0;
    const double ea = std::exp(-3.0 * c.log_d[k]), eb = std::exp(-3.0 * c.log_d[k + 1]);
    d[i] = std::pow(ea - f * (ea - eb), -1.0 / 3.0);
  }
  std::sort(d.begin(), d.end());
  if (count <= 0) {
    double sum = 0.0;
    for (double x : d) sum += g.density * sphere_volume(x);
    const double scale = std::cbrt(total_mass / sum);
    for (double& x : d) x *= scale;
  }
  return d;
}

double mass_quantile(std::vector<std::pair<double, double>> dm, double fraction) {
  if (dm.empty()) return 0.0;
  std::sort(dm.begin(), dm.end());
  double total = 0.0;
  for (const auto& x : dm) total += x.second;
  double below = 0.0, prev_f = 0.0, prev_t = std::log(dm.front().first);
  for (std::size_t i = 0; i < dm.size(); ++i) {
    const double f = (below + 0.5 * dm[i].second) / total, t = std::log(dm[i].first);
    if (f >= fraction) {
      if (i == 0 || f <= prev_f) return dm[i].first;
      return std::exp(prev_t + (fraction - prev_f) / (f - prev_f) * (t - prev_t));
    }
    below += dm[i].second;
    prev_f = f;
    prev_t = t;
  }
  return dm.back().first;
}

}  // namespace riprap::scene
