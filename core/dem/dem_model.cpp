#include "dem/dem_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "common/error.hpp"

namespace riprap::dem {

BedPlane sloped_bed(double slope_deg) {
  const double s = slope_deg * kPi / 180.0;
  return {Vec3::Zero(), Vec3(std::sin(s), 0.0, std::cos(s))};
}

namespace {

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void check_positive(double v, const char* key, const char* allowed) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(key, std::to_string(v), allowed);
}

// Inputs with a scene key are named by its JSON pointer (/time/dem_step, ...); the fixed
// parameters a scene cannot set are named by their struct field (dem::StepSpec::...), so no
// message points at a key that does not exist (tests/unit/docs_keys_test.cpp checks both).
void check_step_spec(const StepSpec& t) {
  if (!(t.dem_step >= 0.0) || !std::isfinite(t.dem_step))
    throw InputError("/time/dem_step", std::to_string(t.dem_step), ">= 0 s (0 = automatic)");
  check_positive(t.rayleigh_fraction, "dem::StepSpec::rayleigh_fraction", "(0, 1]");
  check_positive(t.hertz_fraction, "dem::StepSpec::hertz_fraction", "(0, 1]");
  check_positive(t.drag_fraction, "dem::StepSpec::drag_fraction", "> 0");
  check_positive(t.min_step, "dem::StepSpec::min_step", "> 0 s");
  if (t.rayleigh_fraction > 1.0)
    throw InputError("dem::StepSpec::rayleigh_fraction", std::to_string(t.rayleigh_fraction),
                     "(0, 1]");
  if (!(t.reach_safety >= 1.0))
    throw InputError("dem::StepSpec::reach_safety", std::to_string(t.reach_safety), ">= 1");
  if (!(t.load_tolerance >= 0.0) || !(t.load_tolerance < 1.0))
    throw InputError("/time/dem_load_tolerance", std::to_string(t.load_tolerance), "[0, 1)");
  check_positive(t.margin, "dem::StepSpec::margin", "> 0 (fraction of the Verlet skin)");
  if (t.max_chunks <= 0)
    throw InputError("dem::StepSpec::max_chunks", std::to_string(t.max_chunks), "> 0");
  if (t.max_substeps <= 0)
    throw InputError("dem::StepSpec::max_substeps", std::to_string(t.max_substeps), "> 0");
}

}  // namespace

DemModel make_dem_model(const DemSpec& spec, const Particles& p) {
  check_step_spec(spec.time);
  DemModel m;
  m.stone = spec.stone;
  m.stone_stone =
      make_contact_model(spec.stone, spec.stone, spec.stone_stone, "/material/friction");
  m.stone_bed = make_contact_model(spec.stone, spec.bed_material, spec.stone_bed, "/bed/friction");
  m.stone_wall =
      make_contact_model(spec.stone, spec.wall_material, spec.stone_wall, "/material/friction");
  m.bed = spec.bed;
  m.bed_surface = spec.bed_surface;
  if (m.bed_surface) m.bed.reset();
  if (m.bed) {
    const double nn = m.bed->normal.norm();
    if (!(nn > 0.0) || !std::isfinite(nn))
      throw InputError("dem::DemSpec::bed", "zero or non-finite", "a non-zero vector");
    m.bed->normal /= nn;
  }
  m.walls = spec.walls;
  if (m.walls.x_min && m.walls.x_max && !(*m.walls.x_min < *m.walls.x_max))
    throw InputError("/domain/x", std::to_string(*m.walls.x_min), "x_min < x_max");
  if (m.walls.y_min && m.walls.y_max && !(*m.walls.y_min < *m.walls.y_max))
    throw InputError("/domain/y", std::to_string(*m.walls.y_min), "y_min < y_max");
  m.time = spec.time;
  m.sleep = spec.sleep;
  if (m.sleep.enabled) {
    if (m.sleep.rest_speed.size() != p.size())
      throw InputError("/contact/sleep", std::to_string(m.sleep.rest_speed.size()) + " rest speeds",
                       "one per stone (" + std::to_string(p.size()) + ")");
    for (double v : m.sleep.rest_speed)
      if (!(v >= 0.0) || !std::isfinite(v))  // 0: the stone never sleeps
        throw InputError("/contact/sleep", "rest speed " + std::to_string(v), ">= 0 m/s");
    check_positive(m.sleep.force_fraction, "dem::SleepSpec::force_fraction", "> 0");
    check_positive(m.sleep.load_fraction, "dem::SleepSpec::load_fraction", "> 0");
    if (!(m.sleep.min_window > 0.0 && m.sleep.min_window <= 1.0))
      throw InputError("dem::SleepSpec::min_window", std::to_string(m.sleep.min_window),
                       "in (0, 1]");
  }
  m.overlap_limit = spec.overlap_limit;
  check_positive(spec.overlap_limit, "dem::DemSpec::overlap_limit", "> 0");
  if (!(spec.r_bound >= 0.0) || !std::isfinite(spec.r_bound))
    throw InputError("dem::DemSpec::r_bound", std::to_string(spec.r_bound), ">= 0 m");
  m.r_max = spec.r_bound;  // raised below if a stone is larger
  m.r_min = std::numeric_limits<double>::infinity();
  m.rayleigh_min = std::numeric_limits<double>::infinity();
  const auto& hm = std::get<HertzMindlin>(m.stone_stone.law);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    if (!(r > 0.0) || !(p.mass[i] > 0.0))
      throw InputError("/stones", "radius or mass of stone " + std::to_string(p.id[i]), "> 0");
    m.r_max = std::max(m.r_max, r);
    m.r_min = std::min(m.r_min, r);
    const double rho = p.mass[i] / (4.0 / 3.0 * kPi * r * r * r);
    m.rayleigh_min = std::min(m.rayleigh_min, critical_dt(hm, m.stone, r, rho, 0.0).rayleigh);
  }
  if (!(spec.crush_strength >= 0.0) || !std::isfinite(spec.crush_strength))
    throw InputError("dem::DemSpec::crush_strength", std::to_string(spec.crush_strength),
                     ">= 0 Pa (0 = stones never crush)");
  m.crush_coeff = crush_coefficient(spec.crush_strength, m.stone.youngs_modulus, hm.youngs_eff);
  m.skin = spec.skin > 0.0 ? spec.skin : spec.skin_fraction * 2.0 * m.r_max;
  if (!(m.skin > 0.0) && p.size() > 0)
    throw InputError("dem::DemSpec::skin_fraction", std::to_string(spec.skin_fraction), "> 0");
  if (spec.time.dem_step > 0.0 && p.size() > 0 && spec.time.dem_step > m.rayleigh_min)
    throw InputError("/time/dem_step", fmt_g(spec.time.dem_step),
                     "<= " + fmt_g(m.rayleigh_min) +
                         " s (Rayleigh time of the smallest stone, r = " + fmt_g(m.r_min) +
                         " m; 0 = automatic)");
  return m;
}

// Sphere of radius r between two rock surfaces, diametral load P (docs/dem.md, "Crushed
// stones"): each contact stores (2/5) P delta with delta = (3 P / (4 E* sqrt r))^(2/3) (Hertz;
// Johnson 1985, eq. 4.23), the stone holds V sigma_c^2 / (2 E) at its compressive strength
// (V = 4/3 pi r^3). Setting P = c r^2: (4/5) c^(5/3) (3 / (4 E*))^(2/3) = (2/3) pi sigma_c^2 / E.
double crush_coefficient(double sigma_c, double youngs, double youngs_eff) {
  if (!(sigma_c > 0.0)) return 0.0;
  const double c53 =
      (5.0 * kPi / 6.0) * sigma_c * sigma_c / youngs * std::pow(4.0 * youngs_eff / 3.0, 2.0 / 3.0);
  return std::pow(c53, 0.6);
}

std::string describe(const AdvanceStats& s) {
  char buf[384];
  std::snprintf(
      buf, sizeof buf,
      "dem: %d chunks, %lld contact substeps, %lld free-flight steps, dt %.3g..%.3g s, %zu stones "
      "in contact mode, %zu free, %zu contacts (max %zu), %zu list builds, %d fallbacks, "
      "%zu asleep (+%zu, woken %zu), %zu crushed",
      s.chunks, static_cast<long long>(s.contact_substeps), static_cast<long long>(s.free_substeps),
      s.dt_min, s.dt_max, s.contact_mode, s.free_mode, s.contacts, s.max_contacts, s.rebuilds,
      s.fallbacks, s.sleeping, s.sleeps, s.wakes, s.crushed);
  return buf;
}

void DemState::resize(const Particles& p) {
  const std::size_t n = p.size();
  // Masses and inertias are fixed once a stone is added (Particles), so only new stones need
  // their inverses (this runs at every advance() call: over all stones it was 8 % of a
  // 30 000-stone run).
  const std::size_t n0 = std::min(inv_mass.size(), inv_inertia.size());
  inv_mass.resize(n);
  inv_inertia.resize(n);
  for (std::size_t i = n0; i < n; ++i) {
    inv_mass[i] = 1.0 / p.mass[i];
    inv_inertia[i] = 1.0 / p.inertia[i];
  }
  if (wall_history.size() == n) return;
  wall_history.resize(n);
  wall_touch.resize(n, 0);
  force.resize(n, Vec3::Zero());
  torque.resize(n, Vec3::Zero());
  load.resize(n);
  landing_time.resize(n, std::numeric_limits<double>::quiet_NaN());
  landing_position.resize(n, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  touching.resize(n, 0);
  contact_mode.resize(n, 0);
  support_height.resize(n, std::numeric_limits<double>::quiet_NaN());
  sleeping.resize(n, 0);
  still_time.resize(n, 0.0);
  window_speed.resize(n, 0.0);
  sleep_load.resize(n, Vec3::Zero());
  crushed.resize(n, 0);
  load_abs.resize(n, 0.0);
  wake_flag.resize(n, 0);
  landed_now.resize(n, 0);
  kick.resize(n);
  load_ref.resize(n);
  slack.resize(n, std::numeric_limits<double>::infinity());
  pairs.grow(n);
  pairs.x_build.resize(n, Vec3::Zero());
  landing_velocity.resize(n, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
}

void save(ArchiveWriter& ar, const ParticleLoad& l) {
  ar.put(l.force);
  ar.put(l.drag_coeff);
  ar.put(l.fluid_velocity);
  ar.put(l.added_mass);
  ar.put(l.torque);
}

void restore(ArchiveReader& ar, ParticleLoad& l) {
  ar.get(l.force);
  ar.get(l.drag_coeff);
  ar.get(l.fluid_velocity);
  ar.get(l.added_mass);
  ar.get(l.torque);
}

// Layout 6 (session 7): + window_speed.
// Layout 5 (session 6): + landing_velocity.
// Layout 4 (session 5): + crushed.
// Layout 3 (session 4): + support_height (the deposit height reference).
// Layout 2 (session 2): + sleeping, still_time, sleep_load (sleep state) and load_ref (lazy
// contact-mode loads; kept although rebuilt when a stone enters contact mode, so a resume
// never depends on that).
void save(ArchiveWriter& ar, const LoadRef& r) {
  ar.put(r.x);
  ar.put(r.v);
  ar.put(r.dv2);
  ar.put(r.dx2);
  ar.put(r.t_next);
}

void restore(ArchiveReader& ar, LoadRef& r) {
  ar.get(r.x);
  ar.get(r.v);
  ar.get(r.dv2);
  ar.get(r.dx2);
  ar.get(r.t_next);
}

void save(ArchiveWriter& ar, const DemState& s) {
  ar.begin("dem::DemState", 6);
  save(ar, s.pairs);
  save(ar, s.grid);
  ar.begin("dem::WallHistory", kContactHistoryLayout);
  ar.put(static_cast<std::uint64_t>(s.wall_history.size()));
  for (const auto& row : s.wall_history)
    for (const ContactHistory& h : row) save(ar, h);
  ar.put(s.wall_touch);
  ar.put(s.force);
  ar.put(s.torque);
  ar.put(s.inv_mass);
  ar.put(s.inv_inertia);
  ar.put_structs("dem::ParticleLoad", kParticleLoadLayout, s.load);
  ar.put(s.landing_time);
  ar.put(s.landing_position);
  ar.put(s.touching);
  ar.put(s.contact_mode);
  ar.put(s.members);
  ar.put(s.slack);
  ar.put(static_cast<std::uint64_t>(s.contacts));
  ar.put(s.t);
  ar.put(s.sleeping);
  ar.put(s.still_time);
  ar.put(s.sleep_load);
  ar.put_structs("dem::LoadRef", 1, s.load_ref);
  ar.put(s.support_height);
  ar.put(s.crushed);
  ar.put(s.landing_velocity);
  ar.put(s.window_speed);
}

void restore(ArchiveReader& ar, DemState& s) {
  ar.begin("dem::DemState", 6);
  restore(ar, s.pairs);
  restore(ar, s.grid);
  ar.begin("dem::WallHistory", kContactHistoryLayout);
  s.wall_history.resize(ar.length(kWallSlots * 9 * sizeof(double)));
  for (auto& row : s.wall_history)
    for (ContactHistory& h : row) restore(ar, h);
  ar.get(s.wall_touch);
  ar.get(s.force);
  ar.get(s.torque);
  ar.get(s.inv_mass);
  ar.get(s.inv_inertia);
  ar.get_structs("dem::ParticleLoad", kParticleLoadLayout, s.load);
  ar.get(s.landing_time);
  ar.get(s.landing_position);
  ar.get(s.touching);
  ar.get(s.contact_mode);
  ar.get(s.members);
  ar.get(s.slack);
  s.contacts = static_cast<std::size_t>(ar.get<std::uint64_t>());
  ar.get(s.t);
  ar.get(s.sleeping);
  ar.get(s.still_time);
  ar.get(s.sleep_load);
  ar.get_structs("dem::LoadRef", 1, s.load_ref);
  ar.get(s.support_height);
  ar.get(s.crushed);
  ar.get(s.landing_velocity);
  ar.get(s.window_speed);
}

}  // namespace riprap::dem
