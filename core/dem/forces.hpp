#pragma once
// Contact force evaluation of one DEM substep (internal to dem/advance.hpp).
#include "dem/dem_model.hpp"

namespace riprap::dem::detail {

/// Zeroes and fills st.force / st.torque of the contact-mode members (st.members) with every
/// pair and wall contact; updates contact histories, st.touching, st.contacts and the landing
/// events (first bed contact, stamped with time t). dt is the step that led to this state.
/// Throws NumericalError (naming the stone ids) if an overlap exceeds overlap_limit x the
/// smaller radius or two centres coincide.
void contact_forces(const DemModel& m, DemState& st, const Particles& p, double dt, double t);

/// Contact step for the current contact set: the fixed /time/dem_step, or the smaller of
/// rayleigh_fraction x Rayleigh time of its smallest stone and hertz_fraction x the Hertz
/// estimate at relative speed v_max. Throws NumericalError below time.min_step.
double contact_step(const DemModel& m, const DemState& st, const Particles& p, double v_max);

/// Splits the active stones into contact mode (st.members, st.contact_mode = 1) and free flight.
/// reach[i] bounds how far stone i can travel during the outer step; a stone whose reach sphere
/// can touch another's, or a wall, takes contact steps. For contact-mode stones near a free one,
/// st.slack[i] is the distance it may travel before the free-flight guarantee breaks (else inf).
void classify(const DemModel& m, DemState& st, const Particles& p, const std::vector<double>& reach,
              bool all_contact);

}  // namespace riprap::dem::detail
