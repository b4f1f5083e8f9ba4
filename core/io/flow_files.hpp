#pragma once
// Grid-flow outputs of a two-way run, from the cell-centred fluid::FlowSnapshot taken at each
// stone frame (layout and units in docs/outputs.md "Flow files"):
//   vtk/flow_NNNNNN.vti  ImageData over the fluid grid (origin and spacing of the grid, one VTK
//                        cell per fluid cell), cell arrays velocity [m/s], pressure [Pa, without
//                        its hydrostatic part], fluid_fraction [-], solid_velocity [m/s]; field
//                        data TimeValue [s]. LZ4-compressed appended raw binary with 64-bit
//                        headers, written to memory and renamed into place like the stone frames
//                        (vtk_files.hpp), so no reader sees a half-written file.
//   vtk/flow.pvd         its collection, at the stone frames' times (written with write_pvd).
// and the planes of results.h5 /flow (hdf5_flow.hpp): a plane is the field on a cut through the
// cell centres, linearly interpolated between the two cell layers around the cut.
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/archive.hpp"
#include "coupling/run_state.hpp"
#include "fluid/flow_snapshot.hpp"

namespace riprap::io {

/// File name of flow frame k ("flow_000042.vti"); k is the stone frame's index.
std::string flow_frame_name(std::size_t k);

/// Throws std::logic_error naming the array when s does not hold one value per grid cell.
void check_snapshot(const fluid::FlowSnapshot& s);

/// Writes one snapshot as VTK ImageData to path (temporary name, then rename).
void write_flow_vti(const std::filesystem::path& path, const fluid::FlowSnapshot& s);

/// The fields on a plane normal to y (an x-z plane) or to z (an x-y plane).
struct FlowPlane {
  int normal = 1;         ///< 1: plane y = position (x-z), 2: plane z = position (x-y)
  double position = 0.0;  ///< where the cut is, after clamping to the cell centres [m]
  int na = 0, nb = 0;     ///< values along x (a) and along z or y (b); index a + na * b
  std::vector<Vec3> velocity, solid_velocity;  ///< [m/s]
  std::vector<double> pressure;                ///< [Pa]
  std::vector<double> fluid_fraction;          ///< [-]
};

/// Cut of s normal to axis `normal` (1 or 2) at `position` [m]: between the centres of cell
/// layers m and m + 1 the value is (1 - w) v_m + w v_(m+1), w the fractional distance; a cut
/// outside the first or last centre takes that layer.
FlowPlane flow_plane(const fluid::FlowSnapshot& s, int normal, double position);

/// What results.h5 /flow keeps of one frame (hdf5_flow.hpp), and what a two-way checkpoint's
/// frame log keeps of it instead of the whole snapshot (the full field of every frame is on
/// disk as its .vti): the time, the grid and the four planes in the order mid_depth, near_bed,
/// centreline, stone_plane.
struct FlowFramePlanes {
  double time = 0.0;
  fluid::Grid grid;
  std::array<FlowPlane, 4> planes;
};
inline constexpr std::array<const char*, 4> kFlowPlaneNames = {"mid_depth", "near_bed",
                                                               "centreline", "stone_plane"};

/// The planes of snapshot s, the flow at stone frame f (the stone plane follows f's stones).
/// Throws std::logic_error if their times differ by more than 1 us.
FlowFramePlanes flow_frame_planes(const coupling::Frame& f, const fluid::FlowSnapshot& s);
void save(ArchiveWriter& ar, const FlowFramePlanes& p);
void restore(ArchiveReader& ar, FlowFramePlanes& p);

/// The grid-flow snapshot of stone frame k while the run holds it, null if it does not (a
/// two-way run streams them: coupling::RunView::flow_frame).
using FlowFrameSource = std::function<const fluid::FlowSnapshot*(std::size_t k)>;

/// Where the report's side view cuts the flow at this frame: the mean y of the stones in flight,
/// else of the landed stones, else the middle of the grid; clamped into the grid [m].
double stone_plane_y(const coupling::Frame& f, const fluid::Grid& g);

/// Middle of the grid along axis d [m].
double grid_middle(const fluid::Grid& g, int d);

}  // namespace riprap::io
