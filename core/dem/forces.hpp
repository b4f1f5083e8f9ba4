#pragma once
// Contact force evaluation of one DEM substep (internal to dem/advance.hpp).
#include "dem/dem_model.hpp"

namespace riprap::dem {

/// Smallest gap between stone i and the bed or a side wall [m] (inf if there is none).
double wall_gap(const DemModel& m, const Particles& p, std::uint32_t i);

}  // namespace riprap::dem

namespace riprap::dem::detail {

/// Zeroes and fills st.force / st.torque of the contact-mode members (st.members) with every
/// pair and wall contact; updates contact histories, st.touching, st.contacts and the landing
/// events (first contact with the bed or with a stone landed in an earlier pass, located at zero
/// overlap by going back along the approach speed, at most dt). dt is the step that led to this
/// state, t its end time.
/// Throws NumericalError (naming the stone ids) if an overlap exceeds overlap_limit x the
/// smaller radius or two centres coincide.
void contact_forces(const DemModel& m, DemState& st, const Particles& p, double dt, double t);

/// Contact step for the current contact set: the fixed /time/dem_step, or the smaller of
/// rayleigh_fraction x Rayleigh time of its smallest stone and hertz_fraction x the Hertz
/// estimate at relative speed v_max. Throws NumericalError below StepSpec::min_step.
double contact_step(const DemModel& m, const DemState& st, const Particles& p, double v_max);

/// Splits the awake active stones into contact mode (st.members, st.contact_mode = 1) and free
/// flight for a chunk of length dt; sleepers are obstacles (st.list_set = members + sleepers).
/// Over dt a stone stays within dev[i] of its straight line x + v t (predicted; checked while
/// stepping), so two stones can only meet if their gap is below |v_i - v_j| dt + dev_i + dev_j
/// (relative motion: a group sinking together stays free), and a wall if its gap is below
/// |v_i| dt + dev_i; such stones take contact steps. For a contact-mode stone or sleeper near a
/// free one, st.slack[i] is how far it may stray from its own straight line before the
/// free-flight guarantee breaks (else inf).
void classify(const DemModel& m, DemState& st, const Particles& p, const std::vector<double>& dev,
              double dt, bool all_contact);

}  // namespace riprap::dem::detail
