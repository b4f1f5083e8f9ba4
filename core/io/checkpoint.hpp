#pragma once
// Checkpoints of a run, for `riprap run SCENE --out DIR --checkpoint-every 5s` and `riprap resume
// DIR` (layout and guarantees: docs/outputs.md "Checkpoint and restart"). In DIR/checkpoint/:
//   checkpoint_NNNNNN.rrck  the run state at a frame boundary: riprap version, the scene as run,
//                           accumulated wall times, the simulation's save_state(), and a footer
//                           with the length and CRC-32 of everything before it. The newest two
//                           are kept; each is written as NAME.tmp, fsync'ed, renamed, and the
//                           folder fsync'ed, so a reader never sees a half-written one under its
//                           final name, and one cut short anyway (a disk that lied) fails its
//                           footer and the previous one is used.
//   frames.rrfl             append-only log of every recorded frame (the history that results.h5
//                           and the VTK series are rebuilt from on resume), each followed, in a
//                           two-way run, by the planes of its grid flow that results.h5 keeps
//                           (io::FlowFramePlanes; the full field of each frame is its .vti, on
//                           disk before the checkpoint); frames are logged as they are recorded
//                           (log_frames) and the log is fdatasync'ed at each checkpoint, which
//                           records the log's length and CRC-32 at that point; a resume cuts the
//                           log back to that length.
// Checkpoints are taken only between frames (after advance_frame() and the frame files), so the
// state saved does not depend on when the wall clock asked for it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/run_state.hpp"
#include "fluid/flow_snapshot.hpp"
#include "io/flow_files.hpp"
#include "io/summary.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// How often a run writes a checkpoint (`--checkpoint-every`).
struct CheckpointCadence {
  double wall_seconds = -1.0;  ///< >= 0: first frame boundary after this much wall time
  std::int64_t frames = 0;     ///< > 0: every this many recorded frames (simulated-time cadence)
  std::string text;            ///< as given on the command line
};

/// Parses "5s", "2.5min", "1h" (wall clock; "0s" = every frame) or "20frames" / "1frame".
/// Throws InputError naming --checkpoint-every.
CheckpointCadence parse_checkpoint_every(const std::string& text);

/// A checkpoint read back by load_checkpoint().
struct LoadedCheckpoint {
  std::filesystem::path file;
  std::uint64_t sequence = 0;
  std::string version;           ///< riprap version that wrote it
  std::string scene_json;        ///< the scene as run (scene::Scene::resolved_json)
  std::string cadence;           ///< --checkpoint-every of the run
  WallTimes wall;                ///< wall time spent up to the checkpoint, over all segments
  double checkpoint_wall = 0.0;  ///< of which writing checkpoints [s]
  std::uint64_t log_bytes = 0;
  std::uint32_t log_crc = 0;
  std::vector<coupling::Frame> frames;  ///< every frame recorded up to the checkpoint
  bool has_flow = false;                ///< the run logged its flow planes with each frame
  std::vector<FlowFramePlanes> flow;    ///< then one per frame, else empty
  std::string state;                    ///< coupling::RunView::save_state() bytes
  std::vector<std::string> rejected;    ///< newer checkpoints that could not be used, and why
};

/// True if DIR/checkpoint holds at least one checkpoint file (usable or not).
bool has_checkpoint(const std::filesystem::path& dir);

/// The newest usable checkpoint of DIR (a newer one that fails its checks, or whose frame log
/// does not match, is skipped and listed in `rejected`). Throws CheckpointError if none is
/// usable.
LoadedCheckpoint load_checkpoint(const std::filesystem::path& dir);

/// Writes checkpoints of one run segment.
class Checkpointer {
 public:
  /// Fresh run: empties DIR/checkpoint.
  Checkpointer(const std::filesystem::path& dir, CheckpointCadence cadence);
  /// Resumed run: continues the sequence and frame log of `from` (the log is cut back to it).
  Checkpointer(const std::filesystem::path& dir, CheckpointCadence cadence,
               const LoadedCheckpoint& from);
  ~Checkpointer();
  Checkpointer(const Checkpointer&) = delete;
  Checkpointer& operator=(const Checkpointer&) = delete;

  /// Whether a checkpoint is due now, with this many frames recorded.
  bool due(std::size_t frames) const;
  /// Appends the frames recorded since the last call to the frame log (not synced), with the
  /// planes of their flow snapshots (two-way runs: flow, every call of one run passes it or
  /// none does); call after every frame, while the snapshots are held.
  void log_frames(const coupling::RunView& view, const FlowFrameSource& flow = {});
  /// Writes one (the frame log first, logging any frames not yet logged, synced; then the state
  /// file); returns its path. wall: the times so far (all segments), checkpoint_wall: of which
  /// checkpoints.
  std::filesystem::path write(const scene::Scene& scene, const coupling::RunView& view,
                              const WallTimes& wall, double checkpoint_wall,
                              const FlowFrameSource& flow = {});
  /// The run finished: removes DIR/checkpoint.
  void remove();

 private:
  std::filesystem::path folder_;
  CheckpointCadence cadence_;
  int log_fd_ = -1;
  std::uint64_t log_bytes_ = 0;
  std::uint32_t log_crc_ = 0;
  std::size_t logged_frames_ = 0;
  int has_flow_ = -1;  ///< -1: no frame logged yet; else whether flow planes are logged
  std::uint64_t sequence_ = 0;
  double last_wall_ = 0.0;
  std::size_t last_frames_ = 0;
};

/// Exclusive lock on an output folder for the life of the object (flock on DIR/.riprap.lock,
/// released by the kernel even when the process is killed). Throws InputError if another riprap
/// holds it.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace riprap::io
