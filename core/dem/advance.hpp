#pragma once
// DEM time stepping over one outer (fluid / coupling) step.
//
// Algorithm of advance(model, state, particles, dt_outer, loads):
//  1. Loads. `loads(i, x, v, t)` gives the external load of stone i at its current state
//     (ParticleLoad, dem/dem_model.hpp). It is evaluated for every stone at the start of each
//     chunk (step 2) and once per substep per moving stone, after the drift, and reused by the
//     next first half-kick.
//  2. Chunks and sub-cycling split (classify). The outer step is cut into chunks short enough
//     that the fastest awake stone moves at most one Verlet skin per chunk (at most
//     StepSpec::max_chunks). Per chunk, each awake stone gets a deviation bound dev = reach_safety
//     x |a| dt^2 / 2 + margin x skin from its straight line x + v t (a from its load and last
//     contact force). Two stones can only meet if their gap is below |v_i - v_j| dt + dev_i + dev_j
//     (a group sinking together stays apart), a wall if its gap is below |v_i| dt + dev_i; such
//     stones are in *contact mode*; the others fly free. Two sets that cannot meet within the
//     chunk evolve independently.
//  3. Contact mode: all contact-mode stones share substeps h = dt / ceil(dt / dt_c) (dt: chunk),
//     dt_c = /time/dem_step if set, else min(rayleigh_fraction x Rayleigh time of the smallest
//     stone in the set or asleep, hertz_fraction x Hertz estimate at v_max = 2 max(|v| + |a| dt)),
//     the LIGGGHTS `fix check/timestep/gran` criteria. Each substep is velocity Verlet (LAMMPS
//     `Verlet::run` order): half-kick, drift (x += h v, quaternion q += h/2 (0, w) q,
//     renormalised), neighbour check / rebuild (skin/2 displacement), contact forces (pairs, bed,
//     side walls), loads, half-kick. With StepSpec::load_tolerance (scene /time/dem_load_tolerance)
//     > 0 a stone's load is evaluated again only when its velocity or position changed enough
//     (advance_impl.hpp, mark_load).
//  4. Free flight: each free stone sub-cycles on its own with h_i = dt / ceil(dt /
//     (drag_fraction (m + m_a) / beta)) (one step if beta = 0: gravity alone is exact in
//     velocity Verlet). No contact search at all.
//  5. Guarantee check. A free stone that strayed from its straight line by more than its dev,
//     or a contact-mode stone (or woken sleeper) by more than its slack (room before it could
//     meet a free stone), breaks the assumption of step 2: the chunk is rolled back and redone
//     with every awake stone in contact mode (AdvanceStats::fallbacks counts this). So no
//     contact is ever missed.
//  6. Sleeping (DemModel::sleep.enabled; SleepSpec). A contact-mode stone *rests* after a
//     substep when it touches something, its centre and rim speeds are below its rest speed v_r
//     and the net force on it (contacts + load) is below force_fraction x |F_explicit|. Resting
//     without a break for T_w = 2 (m + m_a) v_w / (force_fraction |F_explicit|), v_w the largest
//     centre or rim speed seen in the window (at least min_window x v_r; T_r is T_w at v_w = v_r):
//     a speed that stays within v_w over T_w bounds the mean acceleration by force_fraction
//     |F_explicit| / (m + m_a), the same bound as T_r at v_r, so a stone found still sooner
//     (speeds far below v_r) sleeps sooner with the same guarantee; it falls asleep: v = w = 0,
//     it is no longer integrated and takes no contact steps, its wall and pair histories are
//     kept frozen, and it stays in the pair list as a fixed obstacle (no reaction is applied to
//     it). It wakes (a) when a stone touching it moves faster than its v_r at the contact rim
//     (|v| + r |w|: it is hit or pushed), checked every substep, or (b) when its load at zero
//     velocity (F_explicit + beta u_f) has changed by more than load_fraction x |F_explicit|
//     since it fell asleep, checked at the start of each call. A woken stone starts from rest
//     with the contact force it had when it fell asleep. Pairs of two sleepers are skipped; a
//     pair of a sleeper and an awake stone is listed under the awake one (PairList::rebuild),
//     and the contact step also covers the sleepers (one may wake). A deposit at rest therefore
//     costs no contact steps at all.
//
// Half-kick with the drag integrated exactly over h/2 for frozen F, beta, u_f (exponential
// integrator: L-stable for h >> (m + m_a)/beta, where it relaxes to the terminal velocity
// u_f + F/beta; second order in kick-drift-kick form; the plain implicit-Euler half-kick is only
// first order in the relaxation rate and lags a settling stone by ~h/4):
//   v <- phi v + (1 - phi) u_f + (h/2) g / (m + m_a) (F_contact + F_ext),
//   phi = exp(-x), g = (1 - phi)/x, x = (h/2) beta / (m + m_a)
//   w <- w + h/2 (T_contact + T_ext) / I
// Added mass multiplies the inertia for contact forces too (CFDEM `nve/sphere/addedMass`).
//
// Events: state.landing_time / landing_position (landing: first contact with the bed or with a
// stone that landed in an earlier contact pass, i.e. the deposit; located within the substep
// where that overlap begins, at zero overlap along the approach speed), state.touching (touches
// anything at the last substep). Inactive stones (active == 0) are skipped entirely. Guards
// (NumericalError naming the stone id): non-finite state or load, overlap > overlap_limit x smaller
// radius, contact step below min_step, too many substeps.
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "dem/dem_model.hpp"
#include "dem/forces.hpp"

namespace riprap::dem {

// Loads signature:  ParticleLoad loads(std::size_t i, const Vec3& x, const Vec3& v, double t)
// Dry gravity-only mode: see gravity_loads() below.
template <class F>
concept LoadFunction = requires(F f, std::size_t i, const Vec3& x, const Vec3& v, double t) {
  { f(i, x, v, t) } -> std::convertible_to<ParticleLoad>;
};

/// Dry mode: gravity on every stone, no fluid.
struct GravityLoads {
  const Particles* p;
  Vec3 g;
  ParticleLoad operator()(std::size_t i, const Vec3&, const Vec3&, double) const {
    ParticleLoad l;
    l.force = p->mass[i] * g;
    return l;
  }
};
inline GravityLoads gravity_loads(const Particles& p, const Vec3& g) {
  return {&p, g};
}

/// Moves every active stone from state.t to state.t + dt_outer (see the algorithm above) and
/// sets state.t to the end time (set state.t before the first call if the run does not start
/// at 0). The statistics include the work of a rolled-back attempt.
template <LoadFunction Loads>
AdvanceStats advance(const DemModel& m, DemState& st, Particles& p, double dt_outer, Loads&& loads);

/// Free flight of one stone that joins the DEM between two outer-step times (the run loop's
/// water entry or release inside an outer step): stone i (p.active[i] == 0; p.x[i], p.v[i] its
/// state at time t) is moved alone over dt on the free-flight sub-steps of advance() (step 4,
/// with its load evaluated at t first), without any contact search. Returns its reach: the
/// largest distance of its centre from the start, over the sub-step ends (the path is straight
/// between them). The caller has to make sure that nothing could meet the stone within that
/// reach (wall_gap, and the other stones); then activating it at t + dt gives the same state as
/// a join at t followed by free flight. Adds its steps to s.
template <LoadFunction Loads>
double fly_alone(const DemModel& m, DemState& st, Particles& p, std::size_t i, double t, double dt,
                 Loads&& loads, AdvanceStats& s);

// dem::wall_gap (dem/forces.hpp): the gap between a stone and the bed or a side wall.

}  // namespace riprap::dem

#include "dem/advance_impl.hpp"
