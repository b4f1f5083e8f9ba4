#pragma once
// Small drivers shared by the DEM tests: one or two spheres, no gravity unless asked.
#include <cmath>
#include <limits>

#include "dem/advance.hpp"

namespace riprap::dem::test {

/// Material of one Chung & Ooi (2011) case.
struct CoMaterial {
  double E, nu, rho;
};

inline DemSpec collision_spec(const CoMaterial& mat, double e, double mu, double dt, bool with_bed,
                              bool limit_force = false, bool limit_total = false) {
  DemSpec s;
  s.stone = {mat.E, mat.nu};
  s.bed_material = {std::numeric_limits<double>::infinity(), mat.nu};  // rigid plane
  s.stone_stone = {e, mu, limit_force, limit_total, RollingNone{}};
  s.stone_bed = s.stone_stone;
  if (!with_bed) s.bed.reset();
  s.time.dem_step = dt;
  return s;
}

/// Observables of one impact, sampled every step (the Hertz quantities of Johnson 1985: delta_max,
/// F_max, t_c).
struct Impact {
  double max_overlap = 0.0, max_force = 0.0, duration = 0.0;
  int steps = 0;
};

/// Advances one step at a time until the stones have touched and separated; `overlap` gives the
/// current overlap, `force` the contact force magnitude. Contact start and end are located by
/// linear interpolation of the overlap between steps.
template <class Overlap, class Force>
Impact run_impact(const DemModel& m, DemState& st, Particles& p, double dt, int max_steps,
                  Overlap overlap, Force force) {
  Impact out;
  const auto zero = [](std::size_t, const Vec3&, const Vec3&, double) { return ParticleLoad{}; };
  double prev = overlap(), t_start = std::isnan(prev) ? 0.0 : (prev > 0.0 ? 0.0 : -1.0);
  bool touched = prev > 0.0;
  for (int k = 0; k < max_steps; ++k) {
    advance(m, st, p, dt, zero);
    ++out.steps;
    const double d = overlap();
    if (d > 0.0) {
      if (!touched) t_start = st.t - dt * d / (d - prev);
      touched = true;
      out.max_overlap = std::max(out.max_overlap, d);
      out.max_force = std::max(out.max_force, force());
    } else if (touched) {
      out.duration = (st.t - dt * (-d) / (prev - d)) - t_start;
      return out;
    }
    prev = d;
  }
  return out;
}

}  // namespace riprap::dem::test
