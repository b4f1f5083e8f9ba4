#pragma once
// Landing, deposit landing, exit and rest of the stones in the DEM, read off after each advance:
// one tracker for the coupled loop (two_way.hpp). The contact path of the one-way loop
// (contact_run.cpp) applies the same rules inline; it is to be folded onto this one.
//  - landing: first bed contact located by the DEM (DemState::landing_time / position);
//  - deposit landing: a moving stone touching a landed one lands at the end of the step (the
//    deposit is part of the bed it builds);
//  - exit: the centre leaves the domain box; the exit point is traced back along the velocity;
//  - rest: a landed stone slower than its rest speed (1 % of its settling velocity, SPEC.md);
//    rest_time is the last time it moved faster.
#include <vector>

#include "coupling/one_way.hpp"
#include "dem/dem_model.hpp"

namespace riprap::coupling {

void update_events(const Box2& domain, dem::Particles& p, const dem::DemState& st,
                   std::vector<StoneTrack>& tracks, const std::vector<double>& rest_speed,
                   double t);

}  // namespace riprap::coupling
