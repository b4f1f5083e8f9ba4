#include "coupling/fidelity.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

namespace riprap::coupling {

const char* release_kind_name(ReleaseKind k) {
  switch (k) {
    case ReleaseKind::none:
      return "none";
    case ReleaseKind::compact:
      return "compact";
    case ReleaseKind::spread:
      return "spread";
    case ReleaseKind::sustained:
      return "sustained";
  }
  return "none";
}

void release_group(const std::vector<StoneInit>& stones, const std::vector<double>& w_s,
                   std::size_t& n, double& mean_radius, double& solid_fraction) {
  n = 0;
  mean_radius = 0.0;
  solid_fraction = 0.0;
  std::vector<std::size_t> order(stones.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return stones[a].release_time < stones[b].release_time;
  });
  // Sliding window over release times; window = time for the median stone to sink one diameter.
  std::vector<double> tau;
  for (std::size_t i = 0; i < stones.size(); ++i) {
    tau.push_back(w_s[i] > 0.0 ? stones[i].diameter / w_s[i] : 0.0);
  }
  if (tau.empty()) return;
  std::nth_element(tau.begin(), tau.begin() + static_cast<std::ptrdiff_t>(tau.size() / 2),
                   tau.end());
  const double window = tau[tau.size() / 2];
  std::size_t lo = 0;
  for (std::size_t hi = 0; hi < order.size(); ++hi) {
    while (stones[order[hi]].release_time - stones[order[lo]].release_time > window) ++lo;
    const std::size_t count = hi - lo + 1;
    if (count > n) {
      n = count;
      double sum = 0.0, volume = 0.0;
      Vec3 centre = Vec3::Zero();
      for (std::size_t k = lo; k <= hi; ++k) {
        sum += 0.5 * stones[order[k]].diameter;
        volume += sphere_volume(stones[order[k]].diameter);
        centre += stones[order[k]].position;
      }
      mean_radius = sum / static_cast<double>(count);
      centre /= static_cast<double>(count);
      double extent = 0.0;  // radius of the sphere around the group's centroid that holds it
      for (std::size_t k = lo; k <= hi; ++k) {
        extent = std::max(
            extent, (stones[order[k]].position - centre).norm() + 0.5 * stones[order[k]].diameter);
      }
      solid_fraction = volume / sphere_volume(2.0 * extent);
    }
  }
}

namespace {

// Root of f(w) = 0 on [0, inf) for f decreasing from f(0) > 0 (bisection, relative 1e-12).
template <class F>
double decreasing_root(const F& f) {
  if (!(f(0.0) > 0.0)) return 0.0;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; f(hi) > 0.0; ++it) {
    if (it > 200) return hi;  // no finite root: cannot happen for finite fluxes
    lo = hi;
    hi *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double slip_sum(const std::vector<double>& b, const std::vector<double>& w_s, double w) {
  double s = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) s += b[k] / (w + w_s[k]);
  return s;
}

}  // namespace

double line_plume_speed(const std::vector<double>& buoyancy_flux, const std::vector<double>& w_s,
                        double alpha) {
  return decreasing_root(
      [&](double w) { return slip_sum(buoyancy_flux, w_s, w) - 2.0 * alpha * w * w; });
}

double round_plume_speed(const std::vector<double>& buoyancy_flux, const std::vector<double>& w_s,
                         double z, double alpha) {
  const double k = 25.0 / (48.0 * kPi * alpha * alpha * z);
  return decreasing_root([&](double w) { return k * slip_sum(buoyancy_flux, w_s, w) - w * w; });
}

namespace {

struct ClassAcc {
  std::size_t n = 0;
  double d = 0.0, w = 0.0, volume = 0.0, reduced_gravity = 0.0;
};

// Plan extent of the release points along their principal axes (length >= width), stones'
// sizes included.
void plan_extent(const std::vector<StoneInit>& stones, double& length, double& width) {
  double mx = 0.0, my = 0.0, d = 0.0;
  for (const auto& s : stones) {
    mx += s.position.x();
    my += s.position.y();
    d += s.diameter;
  }
  const double n = static_cast<double>(stones.size());
  mx /= n;
  my /= n;
  d /= n;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const auto& s : stones) {
    const double dx = s.position.x() - mx, dy = s.position.y() - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // major axis
  const double cx = std::cos(angle), cy = std::sin(angle);
  double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
  for (const auto& s : stones) {
    const double dx = s.position.x() - mx, dy = s.position.y() - my;
    const double a = dx * cx + dy * cy, b = -dx * cy + dy * cx;
    a0 = std::min(a0, a);
    a1 = std::max(a1, a);
    b0 = std::min(b0, b);
    b1 = std::max(b1, b);
  }
  length = a1 - a0 + d;
  width = b1 - b0 + d;
  if (width > length) std::swap(width, length);
}

std::string percent_range(const std::vector<ClassVerdict>& v) {
  double lo = 1e300, hi = 0.0;
  for (const auto& c : v) {
    lo = std::min(lo, c.drift_change);
    hi = std::max(hi, c.drift_change);
  }
  return std::abs(hi - lo) < 0.005 ? fmt::format("{:.0f} %", 100.0 * hi)
                                   : fmt::format("{:.0f}-{:.0f} %", 100.0 * lo, 100.0 * hi);
}

}  // namespace

namespace {

// Per class: the compact-group estimate (1)-(2).
void judge_cloud(FidelityChoice& c, const std::vector<ClassAcc>& acc, std::size_t n_total,
                 double a3_mean) {
  for (std::size_t k = 0; k < acc.size(); ++k) {
    ClassVerdict& v = c.classes[k];
    const double a_k = 0.5 * v.diameter;
    v.fallout_height = 9.0 * std::sqrt(static_cast<double>(n_total) * a3_mean / a_k);
    const double z = v.fallout_height, h = c.fall_height;
    v.drift_change = z <= h ? z / (2.0 * h) : 1.0 - h / (2.0 * z);
    c.fallout_height = std::max(c.fallout_height, z);
  }
}

// Per class: the plume estimate (3) or (4).
void judge_plume(FidelityChoice& c, const std::vector<ClassAcc>& acc) {
  std::vector<double> b(acc.size()), w_s(acc.size());
  const bool line = c.source_length >= 3.0 * c.source_width;
  c.plume_source = line ? "line" : "round";
  for (std::size_t k = 0; k < acc.size(); ++k) {
    const double flux = acc[k].volume / c.release_duration / (line ? c.source_length : 1.0);
    b[k] = acc[k].reduced_gravity * flux;
    w_s[k] = c.classes[k].terminal_speed;
  }
  if (line) {
    const double w = line_plume_speed(b, w_s);
    for (std::size_t k = 0; k < acc.size(); ++k) {
      ClassVerdict& v = c.classes[k];
      v.plume_speed = w;
      v.plume_ratio = w / v.terminal_speed;
      v.drift_change = w / (w + v.terminal_speed);
    }
    return;
  }
  // Round plume: w(z) on a grid graded toward the source, the same for every class.
  constexpr int kN = 400;
  std::vector<double> dz(kN), w(kN);
  double w_mean = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double s0 = static_cast<double>(i) / kN, s1 = static_cast<double>(i + 1) / kN;
    const double z0 = c.fall_height * s0 * s0, z1 = c.fall_height * s1 * s1;
    dz[i] = z1 - z0;
    w[i] = round_plume_speed(b, w_s, 0.5 * (z0 + z1));
    w_mean += w[i] * dz[i] / c.fall_height;
  }
  for (std::size_t k = 0; k < acc.size(); ++k) {
    ClassVerdict& v = c.classes[k];
    double t = 0.0;
    for (int i = 0; i < kN; ++i) t += dz[i] / (v.terminal_speed + w[i]);
    v.plume_speed = w_mean;
    v.plume_ratio = w_mean / v.terminal_speed;
    v.drift_change = 1.0 - t * v.terminal_speed / c.fall_height;
  }
}

std::string verdict_text(const FidelityChoice& c, const FidelityInput& in) {
  const CouplingRequest request = in.request;
  if (c.recommended == "one_way") {
    return fmt::format(
        "within the {:.0f} % tolerance on drift, so a prescribed current is accurate",
        100.0 * c.tolerance);
  }
  return fmt::format(
      "above the {:.0f} % tolerance on drift, so two-way coupling is recommended; one_way runs "
      "because {}, and collective settling (faster descent, less drift) is not modelled",
      100.0 * c.tolerance,
      request == CouplingRequest::one_way
          ? "one_way was requested"
          : "auto cannot run two-way here: " + (in.auto_fallback.empty()
                                                    ? std::string("the caller ran the one-way tier")
                                                    : in.auto_fallback));
}

std::string range_of(const std::vector<ClassVerdict>& v, double ClassVerdict::*field,
                     const char* spec) {
  double lo = 1e300, hi = -1e300;
  for (const auto& c : v) {
    lo = std::min(lo, c.*field);
    hi = std::max(hi, c.*field);
  }
  const std::string a = fmt::format(fmt::runtime(spec), lo),
                    b = fmt::format(fmt::runtime(spec), hi);
  return a == b ? a : a + "-" + b;
}

}  // namespace

FidelityChoice choose_fidelity(const FidelityInput& in, const std::vector<StoneInit>& stones,
                               const std::vector<double>& terminal_speeds) {
  FidelityChoice c;
  c.coupling = "one_way";
  c.recommended = "one_way";
  c.tolerance = in.tolerance;
  c.contacts = "none: stones are point particles; the bed stops a stone at first contact";
  if (!in.water) {
    c.reason = "dry run (water: null): no fluid forces";
    return c;
  }
  c.group_size = stones.size();
  if (stones.size() < 2) {
    c.reason = "one_way: a single stone settles on its own; a prescribed current is accurate";
    return c;
  }
  // Per class: count, mean size and settling speed, solid volume, reduced gravity.
  std::map<int, std::size_t> index;
  std::vector<ClassAcc> acc;
  double t0 = 1e300, t1 = -1e300, height = 0.0, w_mean = 0.0, a3 = 0.0, volume = 0.0;
  Vec3 centre = Vec3::Zero();
  for (std::size_t i = 0; i < stones.size(); ++i) {
    const StoneInit& s = stones[i];
    auto [it, fresh] = index.try_emplace(s.cls, acc.size());
    if (fresh) acc.emplace_back();
    ClassAcc& a = acc[it->second];
    const double v = sphere_volume(s.diameter);
    a.n += 1;
    a.d += s.diameter;
    a.w += terminal_speeds[i];
    a.volume += v;
    a.reduced_gravity += v * in.gravity * (s.density - in.water_density) / in.water_density;
    t0 = std::min(t0, s.release_time);
    t1 = std::max(t1, s.release_time);
    height += std::max(std::min(s.position.z(), in.depth) - 0.5 * s.diameter, 0.5 * s.diameter);
    w_mean += terminal_speeds[i];
    a3 += std::pow(0.5 * s.diameter, 3);
    volume += v;
    centre += s.position;
  }
  const double n = static_cast<double>(stones.size());
  c.fall_height = height / n;
  c.fall_time = c.fall_height / (w_mean / n);
  c.release_duration = t1 - t0;
  for (const auto& [cls, k] : index) {
    ClassAcc& a = acc[k];
    a.reduced_gravity /= a.volume;  // volume-weighted g'
    ClassVerdict v;
    v.cls = cls;
    v.count = a.n;
    v.diameter = a.d / static_cast<double>(a.n);
    v.terminal_speed = a.w / static_cast<double>(a.n);
    c.classes.push_back(v);
  }
  // c.classes is in class order (std::map); acc follows it through `index`.
  std::vector<ClassAcc> ordered;
  for (const auto& [cls, k] : index) ordered.push_back(acc[k]);
  centre /= n;
  double extent = 0.0;
  for (const auto& s : stones) {
    extent = std::max(extent, (s.position - centre).norm() + 0.5 * s.diameter);
  }
  c.group_solid_fraction = volume / sphere_volume(2.0 * extent);
  if (c.release_duration < c.fall_time) {
    if (c.group_solid_fraction < 0.01) {
      c.release = ReleaseKind::spread;
      c.reason = fmt::format(
          "one_way: the {} stones released together are spread out (solid fraction {:.4f} of the "
          "sphere around them, below 0.01), not a compact mass, so they settle individually and "
          "a prescribed current is accurate",
          stones.size(), c.group_solid_fraction);
      return c;
    }
    c.release = ReleaseKind::compact;
    judge_cloud(c, ordered, stones.size(), a3 / n);
  } else if (n * c.fall_time / c.release_duration < 1.0) {
    // Fewer than one stone in the water at a time: no plume, each stone falls on its own.
    c.release = ReleaseKind::spread;
    c.reason = fmt::format(
        "one_way: the {} stones leave one at a time over {:.1f} s, {:.2f} of them in the water at "
        "once (fall time {:.1f} s): no plume forms, they settle individually and a prescribed "
        "current is accurate",
        stones.size(), c.release_duration, n * c.fall_time / c.release_duration, c.fall_time);
    return c;
  } else {
    c.release = ReleaseKind::sustained;
    plan_extent(stones, c.source_length, c.source_width);
    judge_plume(c, ordered);
  }
  for (auto& v : c.classes) {
    v.exceeds_tolerance = v.drift_change > c.tolerance;
    c.max_drift_change = std::max(c.max_drift_change, v.drift_change);
  }
  c.recommended = c.max_drift_change > c.tolerance ? "two_way" : "one_way";
  c.cloud_effects_ignored = c.recommended != c.coupling;
  const std::string verdict = verdict_text(c, in);
  if (c.release == ReleaseKind::compact) {
    c.reason = fmt::format(
        "one_way: {} stones released within {:.1f} s (less than their {:.1f} s fall time) "
        "descend as a cloud; per class it rains out after Z_f = {} m (Bush et al. 2003, "
        "Z_f = 9 (N <a^3> / a_k)^1/2) of the {:.1f} m fall, which shortens fall time and drift "
        "by about {} per class: {}",
        stones.size(), c.release_duration, c.fall_time,
        range_of(c.classes, &ClassVerdict::fallout_height, "{:.1f}"), c.fall_height,
        percent_range(c.classes), verdict);
  } else {
    c.reason = fmt::format(
        "one_way: the stones leave over {:.1f} s (longer than their {:.1f} s fall time) from a "
        "{:.1f} x {:.1f} m source and form a {} plume (Morton, Taylor & Turner 1956 entrainment"
        "{}); its downflow of {} m/s is {} of the classes' settling speeds and shortens fall "
        "time and drift by about {} per class: {}",
        c.release_duration, c.fall_time, c.source_length, c.source_width, c.plume_source,
        c.plume_source == "line" ? ", line-plume alpha 0.11" : ", round-plume alpha 0.1",
        range_of(c.classes, &ClassVerdict::plume_speed, "{:.2f}"),
        range_of(c.classes, &ClassVerdict::plume_ratio, "{:.2f}"), percent_range(c.classes),
        verdict);
  }
  return c;
}

FidelityChoice choose_fidelity(CouplingRequest request, const std::vector<StoneInit>& stones,
                               const std::vector<double>& terminal_speeds, double depth,
                               bool water) {
  FidelityInput in;
  in.request = request;
  in.depth = depth;
  in.water = water;
  return choose_fidelity(in, stones, terminal_speeds);
}

}  // namespace riprap::coupling
