#pragma once
// Joins inside an outer step, shared by the DEM paths (contact_run.cpp for one-way contacts,
// two_way.cpp for the coupled step): a stone that enters the water (or is released under it)
// between two grid times t and t1 and that nothing can meet before t1 flies alone from its exact
// entry state to t1 (dem::fly_alone, the DEM's own free-flight steps) and joins there, instead of
// cutting the outer step at its entry. Cutting at every entry made the number of steps, each
// O(N) (and in two-way one fluid step of the whole grid), grow with the number of stones.
#include <cstdint>
#include <functional>
#include <vector>

#include "coupling/run_state.hpp"
#include "dem/advance.hpp"

namespace riprap::coupling {

/// Flies stone i alone from its entry state (already in the particles) at t_entry over dt with
/// the loads of its path; returns its reach (dem::fly_alone) and adds the steps to `s`.
using FlyAlone =
    std::function<double(std::uint32_t i, double t_entry, double dt, dem::AdvanceStats& s)>;

/// "Nothing can meet it": its reach R (the path's largest distance from the entry point) stays
/// below its gap to the bed and walls, below its gap to every active stone (at t) minus that
/// stone's bound E = (2 v_max + 2 |g| dt) dt + skin (v_max: the fastest awake stone at t; a hit
/// gives a stone at most the closing speed of two stones, and gravity adds |g| dt), and below
/// its gap to every other joiner minus that joiner's reach. Otherwise the step is cut at that
/// stone's entry (the stone at fault joins exactly there) and the earlier ones are tried again.
/// With no active stone yet the step is cut at the first entry.
/// cand: stones that have still to join with a join time in (t, t1); returns t_next <= t1;
/// `early` gets the stones that flew alone to t_next (the caller activates them there and records
/// their entry where it was), `pre` their steps. Every other candidate is put back as it was.
double plan_joins(RunState& s, const dem::DemModel& dm, double gravity, double t, double t1,
                  const std::vector<std::uint32_t>& cand, std::vector<std::uint32_t>& early,
                  dem::AdvanceStats& pre, const FlyAlone& fly);

}  // namespace riprap::coupling
