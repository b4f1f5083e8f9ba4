#pragma once
// summary.json: the output contract of SPEC.md ("Outputs"). Per stone (id, class, diameter,
// mass, release, water entry, landing, settling and rest time, drift x and horizontal magnitude,
// status, final state), per class aggregates, run facts. Every wall-clock figure lives in the
// single top-level object "wall_time", so two runs of one scene and seed are byte-identical
// everywhere else. Values that do not exist (landing of an exited stone) are null, never NaN.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/text_file.hpp"

#include "coupling/fidelity.hpp"
#include "coupling/run_state.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

using OrderedJson = nlohmann::ordered_json;

struct WallTimes {
  double total = 0.0, simulation = 0.0, output = 0.0;  ///< [s]
};

struct RunFacts {
  coupling::FidelityChoice fidelity;
  std::vector<std::string> warnings;
  WallTimes wall;
  double checkpoint_s = -1.0;         ///< [s] writing checkpoints; < 0: not reported
  double one_way_companion_s = -1.0;  ///< [s] two-way: the one-way companion run; < 0: none
};

/// The "wall_time" object: total_s, simulation_s, output_s, then checkpoint_s when reported;
/// for a two-way run also fluid_s and dem_s (the coupled steps' fluid and DEM parts of
/// simulation_s) and one_way_companion_s (the one-way run of landing_shift). Every wall-clock
/// figure of summary.json is here and nowhere else.
OrderedJson wall_time_json(const coupling::RunView& view, const RunFacts& facts);

OrderedJson make_summary(const scene::Scene& scene, const coupling::RunView& view,
                         const RunFacts& facts);

/// Whole-file atomic text write (common/text_file.hpp), for the io writers and the CLI.
using ::riprap::write_text_atomic;

}  // namespace riprap::io
