// The contact path of the run loop (see simulation.hpp): stones join the DEM when they are
// released under water or reach the surface, the DEM advances them in outer steps on a fixed
// time grid (cut at a join only where something could meet the joining stone before the next
// grid time; see joins.hpp) with the current's loads, and landing (first contact with the
// bed or a landed stone, located by the DEM inside its substeps), exit and rest are read off
// after each outer step. Frames are recorded from that grid; one that falls between two outer
// steps is recorded from a copy advanced to its time.
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "coupling/events.hpp"
#include "coupling/joins.hpp"
#include "coupling/simulation.hpp"
#include "dem/advance.hpp"

namespace riprap::coupling {

namespace {

// Time for a ballistic fall (gravity g, g_z < 0) from height z0 with vertical speed vz to reach
// the surface at `depth` below it: root of z0 + vz t + g_z t^2 / 2 = depth.
double time_to_surface(double z0, double vz, double gz, double depth) {
  const double disc = vz * vz - 2.0 * gz * (z0 - depth);
  return (-vz - std::sqrt(std::max(disc, 0.0))) / gz;
}

}  // namespace

void Simulation::prepare_contacts(const ContactSetup& c) {
  const std::size_t n = s_.particles.size();
  s_.join_time.resize(n);
  s_.join_x.resize(n);
  s_.join_v.resize(n);
  s_.rest_speed.resize(n);
  const Vec3 g = model_.gravity;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x0 = s_.particles.x[i], v0 = s_.particles.v[i];
    double te = 0.0;
    if (model_.water.present && x0.z() >= model_.water.depth) {
      te = time_to_surface(x0.z(), v0.z(), g.z(), model_.water.depth);
    }
    s_.join_time[i] = s_.tracks[i].release_time + te;
    s_.join_x[i] = x0 + te * v0 + 0.5 * te * te * g;
    s_.join_v[i] = v0 + te * g;
    const double d = 2.0 * s_.particles.radius[i];
    s_.rest_speed[i] =
        0.01 * (model_.water.present ? s_.terminal_speed[i] : std::sqrt(g.norm() * d));
  }
  // Sleeping uses the rest speed of SPEC.md (1 % of the settling velocity) per stone.
  dem::DemSpec spec = c.spec;
  spec.sleep.rest_speed = s_.rest_speed;
  // The rest window scales with the speed seen in it, down to 0.1 T_r (docs/dem.md, "Sleeping"):
  // a deposit far stiller than v_r sleeps sooner with the same bound on its mean acceleration.
  // barge-300t: 17 % fewer contact particle-steps, 8 % less CPU time, every class mean within
  // 0.6 % of the baseline (docs/dem.md, "Benchmark", session 8).
  spec.sleep.min_window = 0.1;
  dem_model_ = dem::make_dem_model(spec, s_.particles);
  s_.dem.resize(s_.particles);
  s_.dem.t = 0.0;
}

bool Simulation::near_bed(std::size_t i) const {
  return s_.tracks[i].status == StoneStatus::landed ||
         (i < s_.dem.landing_time.size() && std::isfinite(s_.dem.landing_time[i]));
}

// The stones' loads for the DEM: the one load equation (fluid_load.hpp) on the run's flow
// source: weight, buoyancy and the pressure gradient as an explicit force, drag as beta (u - v)
// (integrated exactly by the DEM), added mass as inertia. In air: weight only.
dem::ParticleLoad Simulation::stone_load(std::size_t i, const Vec3& x, const Vec3& v,
                                         double t) const {
  // One field for every stone (flow_source.hpp); a landed stone resting on other landed stones
  // feels it at its height above the deposit under it, not above the original bed (the deposit
  // is the bed its wall layer grows on; dem::DemState::support_height).
  Vec3 xf = x;
  if (i < s_.dem.support_height.size() && std::isfinite(s_.dem.support_height[i])) {
    const double zs = model_.bed.height(x.x(), x.y()) + s_.dem.support_height[i];
    if (zs < x.z()) xf.z() = zs;
  }
  return fluid_load(load_params_, 2.0 * s_.particles.radius[i], s_.particles.mass[i],
                    s_.flow->sample(i, xf, t), v)
      .load;
}

void Simulation::advance_with_contacts(double t1) {
  const OneWayModel& m = model_;
  auto loads = [this](std::size_t i, const Vec3& x, const Vec3& v, double t) {
    return stone_load(i, x, v, t);
  };
  const double eps = 1e-12 * std::max(1.0, t1);
  double t = s_.t;
  std::vector<std::uint32_t> cand, early;
  while (t < t1 - eps) {
    bool any_active = false;
    cand.clear();
    for (std::size_t i = 0; i < s_.particles.size(); ++i) {
      StoneTrack& tr = s_.tracks[i];
      const bool joined = !release_for_join(s_, m, i, t, eps);  // run_state.hpp
      if (!joined && tr.status == StoneStatus::moving && s_.join_time[i] <= t + eps) {
        s_.particles.x[i] = s_.join_x[i];
        s_.particles.v[i] = s_.join_v[i];
        s_.particles.active[i] = 1;
        tr.submerged = m.water.present;
        record_entry(tr, s_.join_x[i], s_.join_v[i], s_.join_time[i]);
      } else if (!joined) {
        if (s_.join_time[i] < t1 - eps) cand.push_back(static_cast<std::uint32_t>(i));
        if (tr.status == StoneStatus::moving) place_in_air(s_, m.gravity, i, t);  // for the frames
      }
      any_active |= s_.particles.active[i] != 0;
    }
    // joins.hpp: a joiner nothing can meet before t1 flies alone to it and joins there
    dem::AdvanceStats pre;
    const dem::DemModel& dm = *dem_model_;
    const double t_next =
        plan_joins(s_, dm, m.gravity.norm(), t, t1, cand, early, pre,
                   [&](std::uint32_t i, double t_entry, double dt, dem::AdvanceStats& st) {
                     s_.flow->begin_step(i, s_.particles.x[i], s_.particles.v[i], t_entry);
                     return dem::fly_alone(dm, s_.dem, s_.particles, i, t_entry, dt, loads, st);
                   });
    if (any_active) {
      for (std::size_t i = 0; i < s_.particles.size(); ++i)
        if (s_.particles.active[i] != 0)
          s_.flow->begin_step(i, s_.particles.x[i], s_.particles.v[i], t);
      dem::AdvanceStats st = dem::advance(*dem_model_, s_.dem, s_.particles, t_next - t, loads);
      st.free_substeps += pre.free_substeps;
      st.particle_steps += pre.particle_steps;
      add_outer_step(s_.totals, st, t_next - t);
    } else {
      s_.dem.t = t_next;
    }
    // The stones that flew alone to t_next join now (their entry is recorded where it was).
    for (const auto i : early) {
      StoneTrack& tr = s_.tracks[i];
      if (tr.status == StoneStatus::pending) tr.status = StoneStatus::moving;
      s_.particles.active[i] = 1;
      tr.submerged = m.water.present;
      record_entry(tr, s_.join_x[i], s_.join_v[i], s_.join_time[i]);
    }
    t = t_next;
    update_events(m.domain, s_.particles, s_.dem, s_.tracks, s_.rest_speed, t);
  }
}

double Simulation::outer_step() const {
  if (!s_.two_way) return controls_.outer_step;
  const fluid::TimeSpec& ts = s_.two_way->solver().spec().time;
  return ts.fixed_dt > 0.0 ? ts.fixed_dt : ts.dt_max;
}

void Simulation::advance_outer(double t1) {
  if (s_.two_way) {
    advance_two_way(t1);
  } else {
    advance_with_contacts(t1);
  }
}

void Simulation::advance_frame_on_grid() {
  const double h = outer_step();
  const double eps = 1e-6 * h;
  double t1 = s_.frames.back().time + controls_.frame_interval;
  if (!controls_.auto_end) t1 = std::min(t1, controls_.end_time);
  for (;;) {
    // Outer steps on the grid k h (k an integer: the same times whatever the frame interval),
    // and to the fixed end time.
    const double k = std::floor(s_.t / h + 1e-6) + 1.0;
    double target = k * h;
    if (!controls_.auto_end && target > controls_.end_time - eps) target = controls_.end_time;
    if (target > t1 + eps) break;  // the frame falls inside the next outer step
    advance_outer(target);
    s_.t = target;
    if (controls_.auto_end && all_settled()) {
      s_.finished = true;  // rest is judged at every outer step; the last frame is recorded here
      record_frame();
      return;
    }
    if (!controls_.auto_end && s_.t >= controls_.end_time - eps) {
      s_.finished = true;
      record_frame();
      return;
    }
    if (controls_.auto_end && s_.t > s_.time_cap) throw_time_cap();
    if (s_.t >= t1 - eps) {
      record_frame();
      return;
    }
  }
  record_frame_ahead(t1);
}

void Simulation::record_frame_ahead(double t_f) {
  dem::Particles p = s_.particles;
  std::vector<StoneTrack> tracks = s_.tracks;
  dem::DemState st = s_.dem;
  const ContactTotals totals = s_.totals;
  const double t = s_.t;
  ArchiveWriter coupler;  // two-way: the grid solver and the exchange go back as well
  if (s_.two_way) s_.two_way->save_state(coupler);
  advance_outer(t_f);
  s_.t = t_f;
  record_frame();
  if (s_.two_way) {
    ArchiveReader r(coupler.bytes());
    s_.two_way->restore_state(r);
  }
  s_.particles = std::move(p);
  s_.tracks = std::move(tracks);
  s_.dem = std::move(st);
  s_.totals = totals;
  s_.t = t;
}

}  // namespace riprap::coupling
