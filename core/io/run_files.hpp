#pragma once
// The files a run writes besides summary.json, as scene.output asks (layout in docs/outputs.md):
//   output.vtk:  DIR/vtk/stones.pvd, DIR/vtk/stones_NNNNNN.vtp (one per frame), DIR/vtk/bed.vtp;
//                two-way runs also DIR/vtk/flow.pvd, DIR/vtk/flow_NNNNNN.vti (flow_files.hpp)
//   output.hdf5: DIR/results.h5 (with /flow for two-way runs)
// A two-way run passes its grid-flow snapshots, one per recorded stone frame (same index, same
// time), as a vector that grows with sim.frames(); a one-way run passes none.
// Each file is written under a temporary name and renamed; the .pvd and results.h5 are completed
// last, so a collection never lists a frame that is not on disk and a results.h5 under its final
// name is always complete. Reads the simulation, never changes it.
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "coupling/simulation.hpp"
#include "fluid/flow_snapshot.hpp"
#include "io/hdf5_files.hpp"
#include "io/vtk_files.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// Writes the VTK series and/or results.h5 of a finished run. Returns the paths written (the
/// .pvd, the bed, results.h5; not every frame). Throws std::runtime_error naming the file on
/// failure. Same files as RunFileWriter fed after the run.
std::vector<std::filesystem::path> write_run_files(
    const std::filesystem::path& dir, const scene::Scene& scene,
    const coupling::OneWaySimulation& sim, const std::vector<fluid::FlowSnapshot>* flow = nullptr);

/// The same files written while the run goes, for long runs: construct before the loop, call
/// write_new_frames() after each advance_frame() (it writes the frames recorded since the last
/// call), finish() after the loop. Destroyed without finish() (the run threw), it leaves the
/// frames written so far but no stones.pvd and no results.h5 (their temporaries are removed).
class RunFileWriter {
 public:
  /// Whether the writer starts a run's files or continues them after a resume.
  enum class Start { fresh, resume };
  /// sim must outlive the writer; its frames are read, never changed. fresh: clears what an
  /// earlier run wrote into dir. resume (sim restored from a checkpoint with its frames): keeps
  /// the frame files on disk up to the frames sim has (rewriting any that are missing), removes
  /// later ones and the temporaries of the interrupted run, and rebuilds results.h5 from the
  /// restored frames, so the finished files are those of an uninterrupted run.
  /// flow (two-way runs; must outlive the writer): the grid-flow snapshot of each frame, read
  /// like the frames (on resume: restored with them from the checkpoint's frame log).
  RunFileWriter(const std::filesystem::path& dir, const scene::Scene& scene,
                const coupling::OneWaySimulation& sim, Start start = Start::fresh,
                const std::vector<fluid::FlowSnapshot>* flow = nullptr);
  ~RunFileWriter();
  RunFileWriter(const RunFileWriter&) = delete;
  RunFileWriter& operator=(const RunFileWriter&) = delete;

  void write_new_frames();
  /// Frames written to the VTK series so far (all of them are on disk).
  std::size_t frames_written() const { return written_; }
  /// Writes the rest: remaining frames, bed.vtp, stones.pvd (flow.pvd), /run, /stones (and
  /// /flow/last) of results.h5.
  /// Returns the paths as write_run_files does.
  std::vector<std::filesystem::path> finish();

 private:
  /// Frame k's flow file and pvd entry (two-way runs).
  void write_flow_frame(std::size_t k);
  /// The snapshots of frames [from, to) (empty span for a one-way run).
  std::span<const fluid::FlowSnapshot> flows(std::size_t from, std::size_t to) const;

  std::filesystem::path dir_;
  const scene::Scene& scene_;
  const coupling::OneWaySimulation& sim_;
  const std::vector<fluid::FlowSnapshot>* flow_;
  std::vector<PvdEntry> pvd_, flow_pvd_;
  std::unique_ptr<ResultsFile> h5_;
  std::size_t written_ = 0;
};

}  // namespace riprap::io
