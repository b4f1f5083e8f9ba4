#pragma once
// The /flow group of results.h5 (two-way runs only; docs/outputs.md "results.h5"):
//   /flow             attributes origin [3] m, spacing [3] m, cells [3] (nx, ny, nz)
//   /flow/time        [nf] s, the snapshots' times (the stone frames' times, within 1 us)
//   /flow/<plane>/    velocity [nf, nb, nx, 3] m/s, pressure [nf, nb, nx] Pa, fluid_fraction
//                     [nf, nb, nx], solid_velocity [nf, nb, nx, 3] m/s, per frame, for
//       mid_depth     z = middle of the water column (nb = ny), attribute z
//       near_bed      z = centres of the lowest cell layer (nb = ny), attribute z
//       centreline    y = middle of the grid (nb = nz), attribute y
//       stone_plane   y = the stones' mean y at each frame (nb = nz), dataset y [nf]
//   /flow/last/       the full field of the last frame: velocity [nz, ny, nx, 3], pressure,
//                     fluid_fraction [nz, ny, nx], solid_velocity [nz, ny, nx, 3];
//                     attributes time, frame
// Arrays are row-major with x fastest (Grid::cell_index order), chunked, shuffled and deflated
// like /history. Planes: io::flow_plane (flow_files.hpp).
#include <cstdint>
#include <memory>
#include <span>

#include "coupling/run_state.hpp"
#include "fluid/flow_snapshot.hpp"
#include "io/flow_files.hpp"

namespace riprap::io {

class FlowHistoryWriter {
 public:
  /// Creates /flow in `file` (an HDF5 hid_t) for snapshots on grid g.
  FlowHistoryWriter(std::int64_t file, const fluid::Grid& g);
  ~FlowHistoryWriter();
  FlowHistoryWriter(const FlowHistoryWriter&) = delete;
  FlowHistoryWriter& operator=(const FlowHistoryWriter&) = delete;

  /// Appends one row per frame's planes (io::flow_frame_planes). Throws std::logic_error if the
  /// grid does not match.
  void append(std::span<const FlowFramePlanes> flows);
  std::size_t frames() const { return nf_; }
  /// Writes /flow/last from the last snapshot appended (call once, at the end).
  void write_last(const fluid::FlowSnapshot& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t nf_ = 0;
};

}  // namespace riprap::io
