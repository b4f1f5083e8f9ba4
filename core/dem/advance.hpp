#pragma once
// DEM time stepping over one outer (fluid / coupling) step.
//
// Algorithm of advance(model, state, particles, dt_outer, loads):
//  1. Loads. `loads(i, x, v, t)` gives the external load of stone i at its current state
//     (ParticleLoad, dem/dem_model.hpp). It is evaluated once per substep per stone, after the
//     drift, and reused by the next first half-kick.
//  2. Sub-cycling split (classify). Each active stone gets a reach: reach_safety x (|v| dt +
//     1/2 |a| dt^2) + skin, a from its load at the start. Stones whose reach spheres can meet
//     (gap < reach_i + reach_j) or reach a wall / the bed are in *contact mode*; the others fly
//     free. Two sets that cannot meet within dt_outer evolve independently.
//  3. Contact mode: all contact-mode stones share substeps h = dt_outer / ceil(dt_outer / dt_c),
//     dt_c = /time/dem_step if set, else min(rayleigh_fraction x Rayleigh time of the smallest
//     stone in the set, hertz_fraction x Hertz estimate at v_max = 2 max(|v| + |a| dt_outer)),
//     ORACLES 2.6. Each substep is velocity Verlet (LAMMPS `Verlet::run` order): half-kick,
//     drift (x += h v, quaternion q += h/2 (0, w) q, renormalised), neighbour check / rebuild
//     (skin/2 displacement), contact forces (pairs, bed, side walls), loads, half-kick.
//  4. Free flight: each free stone sub-cycles on its own with h_i = dt_outer / ceil(dt_outer /
//     (drag_fraction (m + m_a) / beta)) (one step if beta = 0: gravity alone is exact in
//     velocity Verlet). No contact search at all.
//  5. Guarantee check. A free stone that travelled farther than its reach, or a contact-mode
//     stone farther than its slack (room before it could meet a free stone's reach sphere),
//     breaks the assumption of step 2: the outer step is rolled back and redone with every stone
//     in contact mode (AdvanceStats::fallbacks counts this). So no contact is ever missed.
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
// Events: state.landing_time / landing_position (first bed contact, stamped at the substep
// end), state.touching (touches anything at the last substep). Inactive stones (active == 0)
// are skipped entirely. Guards (NumericalError naming the stone id): non-finite state or load,
// overlap > overlap_limit x smaller radius, contact step below min_step, too many substeps.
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

}  // namespace riprap::dem

#include "dem/advance_impl.hpp"
