#pragma once
// The stones' events, one tracker for every run path (SPEC.md conventions; StoneTrack in
// one_way.hpp):
//  - water entry: the centre crosses the surface (released under water: the release point);
//  - landing: first contact with the bed, or with a stone that has landed (the deposit is part of
//    the bed it builds). Point particles locate it on their path (one_way.cpp); the DEM stamps it
//    inside its substeps, traced back to zero overlap (DemState::landing_time / position /
//    velocity);
//  - exit: the centre leaves the domain box; the DEM paths trace the exit point back along the
//    velocity;
//  - rest: a landed stone slower than its rest speed (1 % of its settling velocity, SPEC.md);
//    rest_time is the last time it moved faster. Point particles stop at landing (at rest then).
// The DEM paths (one-way with contacts, two-way) read the events off after each advance with
// update_events; point particles record them where they locate them with the record_* calls.
#include <vector>

#include "coupling/one_way.hpp"
#include "dem/dem_model.hpp"

namespace riprap::coupling {

/// Water entry at x with velocity v, time t (status and `submerged` are the caller's).
void record_entry(StoneTrack& tr, const Vec3& x, const Vec3& v, double t);
/// Landing (first contact) with the centre at x and velocity v at time t; rest_time starts there.
void record_landing(StoneTrack& tr, const Vec3& x, const Vec3& v, double t);
/// Exit from the domain with the centre at x at time t.
void record_exit(StoneTrack& tr, const Vec3& x, double t);

/// DEM paths, after an advance to time t: landing from the DEM's stamps, exit (the stone leaves
/// the DEM: active = 0), rest of landed stones (rest_speed per stone).
void update_events(const Box2& domain, dem::Particles& p, const dem::DemState& st,
                   std::vector<StoneTrack>& tracks, const std::vector<double>& rest_speed,
                   double t);

}  // namespace riprap::coupling
