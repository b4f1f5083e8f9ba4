#pragma once
// results.h5: the record of a run (HDF5 1.10 C API, serial). Layout, names and units are the
// contract documented in docs/outputs.md; in short
//   /                 attributes riprap_version, layout_version, scene_name, scene_json
//   /run              attributes version, steps, simulated_time, frames, stones, frame_interval,
//                     end
//   /stones/*         per stone [n] or [n,3]: id, class, diameter, mass, density, status,
//                     release/entry/landing/rest/exit times and points (NaN where there is none)
//   /history/*        at frame cadence: time [nf], position/velocity/angular_velocity/
//                     fluid_force/contact_force [nf,n,3], status [nf,n]; chunked, shuffle +
//                     deflate (level 1), unlimited along the frame axis
//   /flow/*           two-way runs only: planes of the grid flow per frame and the full last
//                     frame (hdf5_flow.hpp)
// Status is an HDF5 enum over uint8 (pending 0, in_flight 1, landed 2, exited 3), the codes of
// io::status_code(). The file is written under a temporary name and renamed when complete.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "coupling/run_state.hpp"
#include "dem/particles.hpp"
#include "fluid/flow_snapshot.hpp"
#include "io/flow_files.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// Layout version stored in the root attribute layout_version; bump on any incompatible change.
inline constexpr int kResultsLayoutVersion = 1;

/// Writes results.h5-style output of a finished (or stopped) run to path; flows: one snapshot
/// per frame of the run (two-way), or none.
void write_results_h5(const std::filesystem::path& path, const scene::Scene& scene,
                      const coupling::RunView& view,
                      const std::vector<fluid::FlowSnapshot>& flows = {});

/// The /history group of an open file: datasets created empty (frame axis unlimited) and grown by
/// append(), so a run can stream frames as it goes. Holds HDF5 ids; not copyable.
class HistoryWriter {
 public:
  /// Creates /history in the file `file` (an HDF5 hid_t) for n stones. frames_per_chunk: chunk
  /// length along the frame axis (0: chosen for ~256 KiB chunks).
  HistoryWriter(std::int64_t file, std::size_t n, std::size_t frames_per_chunk = 0);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  /// Appends frames (each with one entry per stone) at the end of every dataset.
  void append(std::span<const coupling::Frame> frames);
  std::size_t frames() const { return nf_; }
  /// Chunk length along the frame axis: appends of whole chunks are compressed once each.
  std::size_t frames_per_chunk() const { return chunk_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t n_, nf_ = 0, chunk_ = 1;
};

/// results.h5 written as a run goes: created (under a temporary name) with the root attributes
/// and an empty /history, grown by append() as frames are produced, completed with /run and
/// /stones by finish(), which renames it to its final name. Destroyed unfinished (a run that
/// failed), it removes the temporary file: nothing half-written is left under the final name.
class ResultsFile {
 public:
  ResultsFile(const std::filesystem::path& path, const scene::Scene& scene, std::size_t n);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  /// Appends frames to /history and, when flows is not empty (the planes of each frame, two-way
  /// runs; io::flow_frame_planes), them to /flow (created at the first such call).
  void append(std::span<const coupling::Frame> frames, std::span<const FlowFramePlanes> flows = {});
  std::size_t frames() const;
  std::size_t frames_per_chunk() const;
  /// Writes /run and /stones from the finished run (whose frames must all have been appended),
  /// and /flow/last from last_flow when the file has /flow (then it is required), closes the
  /// file and renames it.
  void finish(const scene::Scene& scene, const coupling::RunView& view,
              const fluid::FlowSnapshot* last_flow = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace riprap::io
