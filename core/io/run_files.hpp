#pragma once
// The files a run writes besides summary.json, as scene.output asks (layout in docs/outputs.md):
//   output.vtk:  DIR/vtk/stones.pvd, DIR/vtk/stones_NNNNNN.vtp (one per frame), DIR/vtk/bed.vtp;
//                two-way runs also DIR/vtk/flow.pvd, DIR/vtk/flow_NNNNNN.vti (flow_files.hpp)
//   output.hdf5: DIR/results.h5 (with /flow for two-way runs)
// A two-way run passes where its grid-flow snapshots are (io::FlowFrameSource, one per recorded
// stone frame, same index and time); the writer reads each once, when its frame is new (the .vti
// and the planes of results.h5), so the run can drop it afterwards
// (the simulation's release_flow_frames): flow output is streamed, never held for the whole
// run. Only the latest snapshot is read again, at finish() (/flow/last).
// Each file is written under a temporary name and renamed; the .pvd and results.h5 are completed
// last, so a collection never lists a frame that is not on disk and a results.h5 under its final
// name is always complete. Reads the run through its view (coupling::RunView), never changes it.
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "coupling/run_state.hpp"
#include "fluid/flow_snapshot.hpp"
#include "io/flow_files.hpp"
#include "io/hdf5_files.hpp"
#include "io/vtk_files.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// Writes the VTK series and/or results.h5 of a finished run. Returns the paths written (the
/// .pvd, the bed, results.h5; not every frame). Throws std::runtime_error naming the file on
/// failure. Same files as RunFileWriter fed after the run.
std::vector<std::filesystem::path> write_run_files(const std::filesystem::path& dir,
                                                   const scene::Scene& scene,
                                                   const coupling::RunView& view,
                                                   const FlowFrameSource& flow = {});

/// The same files written while the run goes, for long runs: construct before the loop, call
/// write_new_frames() after each advance_frame() (it writes the frames recorded since the last
/// call), finish() after the loop. Destroyed without finish() (the run threw), it leaves the
/// frames written so far but no stones.pvd and no results.h5 (their temporaries are removed).
class RunFileWriter {
 public:
  /// Whether the writer starts a run's files or continues them after a resume.
  enum class Start { fresh, resume };
  /// The simulation that `view` looks at must outlive the writer; its frames are read as the run
  /// records them, never changed. fresh: clears what an earlier run wrote into dir. resume (the
  /// run restored from a checkpoint with its frames): keeps the frame files on disk up to the
  /// frames it has (rewriting any that are missing), removes
  /// later ones and the temporaries of the interrupted run, and rebuilds results.h5 from the
  /// restored frames, so the finished files are those of an uninterrupted run.
  /// flow (two-way runs): the grid-flow snapshot of each frame, read when the frame is new. On
  /// resume the snapshots of the restored frames are gone: `restored` holds their planes (the
  /// checkpoint's frame log) for results.h5, and their .vti files are those on disk (written,
  /// and fsync'ed by sync_flow_files(), before the checkpoint was taken); one missing or empty
  /// cannot be rebuilt: it is left out of flow.pvd and listed in missing_flow_files().
  RunFileWriter(const std::filesystem::path& dir, const scene::Scene& scene,
                const coupling::RunView& view, Start start = Start::fresh,
                FlowFrameSource flow = {}, const std::vector<FlowFramePlanes>* restored = nullptr);
  ~RunFileWriter();
  RunFileWriter(const RunFileWriter&) = delete;
  RunFileWriter& operator=(const RunFileWriter&) = delete;

  void write_new_frames();
  /// fsync's the flow files written since the last call (before a checkpoint: a resume cannot
  /// rebuild them from the frame log, which keeps only their planes).
  void sync_flow_files();
  /// Resume: flow frames of the restored frames that were not on disk (left out of flow.pvd).
  const std::vector<std::string>& missing_flow_files() const { return missing_; }
  /// Frames written to the VTK series so far (all of them are on disk).
  std::size_t frames_written() const { return written_; }
  /// Writes the rest: remaining frames, bed.vtp, stones.pvd (flow.pvd), /run, /stones (and
  /// /flow/last) of results.h5.
  /// Returns the paths as write_run_files does.
  std::vector<std::filesystem::path> finish();

 private:
  /// The snapshot of frame k; throws std::logic_error if the source does not hold it.
  const fluid::FlowSnapshot& flow(std::size_t k) const;

  std::filesystem::path dir_;
  const scene::Scene& scene_;
  const coupling::RunView view_;
  FlowFrameSource flow_;
  std::vector<FlowFramePlanes> planes_;  ///< of frames not yet in results.h5 (from h5_->frames())
  std::vector<std::filesystem::path> unsynced_;  ///< flow files not yet fsync'ed
  std::vector<std::string> missing_;
  std::vector<PvdEntry> pvd_, flow_pvd_;
  std::unique_ptr<ResultsFile> h5_;
  std::size_t written_ = 0;
};

}  // namespace riprap::io
