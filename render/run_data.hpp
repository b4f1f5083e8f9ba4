#pragma once
// What the report and its figures need from a finished run, read back from the run folder:
// summary.json (per stone, per class, scene facts) and, when the run kept it, the frame history
// of results.h5 (docs/outputs.md). Reading from the files, not from memory, is what lets
// `riprap report DIR` rebuild the report without re-running.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace riprap::render {

using P3 = std::array<double, 3>;

struct StoneRecord {
  long id = 0;
  int cls = 0;
  double diameter = 0.0, mass = 0.0;
  std::string status;                                  ///< landed | exited | in_flight | pending
  P3 release{}, entry{}, landing{}, final_position{};  ///< landing NaN unless landed
  double release_time = 0.0, entry_time = 0.0, landing_time = 0.0, settling_time = 0.0;
  double drift_x = 0.0, drift = 0.0;  ///< NaN unless landed
  bool landed() const { return status == "landed"; }
};

struct ClassRecord {
  int cls = 0;
  double diameter = 0.0, mass = 0.0;
  long count = 0, landed = 0;
};

/// The frame history of results.h5: nf frames of n stones.
struct History {
  std::vector<double> time;          ///< [nf]
  std::vector<double> position;      ///< [nf][n][3]
  std::vector<std::uint8_t> status;  ///< [nf][n]: 0 pending, 1 in_flight, 2 landed, 3 exited
  std::size_t stones = 0;
  std::size_t frames() const { return time.size(); }
  P3 at(std::size_t f, std::size_t i) const {
    const std::size_t k = 3 * (f * stones + i);
    return {position[k], position[k + 1], position[k + 2]};
  }
  std::uint8_t status_at(std::size_t f, std::size_t i) const { return status[f * stones + i]; }
};

/// Flow speed on a plane of grid cells (results.h5 /flow, two-way runs): cell (a, b) covers
/// [a0 + a da, a0 + (a+1) da] x [b0 + b db, b0 + (b+1) db]; a is x, b is z (side) or y (plan).
struct FlowSlice {
  double a0 = 0.0, b0 = 0.0, da = 1.0, db = 1.0;  ///< [m]
  int na = 0, nb = 0;
  double position = 0.0;      ///< y of a side slice, z of a plan slice [m]
  std::vector<double> speed;  ///< |u| [m/s], index a + na * b
};

/// The grid flow of a two-way run at every frame (same frames as the History).
struct FlowHistory {
  std::vector<double> time;
  std::vector<FlowSlice> side;  ///< x-z through the stones' mean y (/flow/stone_plane)
  std::vector<FlowSlice> plan;  ///< x-y through the lowest cell layer (/flow/near_bed)
};

struct RunData {
  std::filesystem::path dir;
  nlohmann::ordered_json summary;
  std::vector<StoneRecord> stones;
  std::vector<ClassRecord> classes;
  std::string name;
  double depth = 0.0;  ///< 0 for a dry run
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  double mean_speed = 0.0, direction_deg = 0.0;
  std::string profile;
  P3 release_position{};  ///< the scene's release.position (vessel, grab or bag centre)
  std::vector<double> profile_z, profile_u;        ///< steady current, bed to surface
  std::vector<std::array<double, 2>> design_area;  ///< polygon (x, y); empty when none
  double design_thickness = 0.0;                   ///< design layer [m]; 0 when none
  double design_porosity = 0.4;  ///< scene design.porosity: the placement map and deposit profile
  double design_map_cell_size = 0.0;  ///< map cell [m]; 0: auto
  std::optional<History> history;
  std::optional<FlowHistory> flow;  ///< two-way runs: the grid flow the side views draw
  std::string history_note;         ///< why there is no history, when there is none
};

/// Reads DIR/summary.json and, when present, DIR/results.h5 (its /flow group too). Throws
/// std::runtime_error naming the file and what is wrong with it.
RunData load_run(const std::filesystem::path& dir);
/// The same from a summary already in memory (the run command, before summary.json is written)
/// and the results.h5 in DIR, when present.
RunData load_run(const std::filesystem::path& dir, nlohmann::ordered_json summary);

}  // namespace riprap::render
