#pragma once
// ParaView files of a run (VTK XML, written with VTK's own writers):
//   stones_NNNNNN.vtp  one per output frame: every stone as a point with a vertex cell, point
//                      arrays id, class, diameter, mass, velocity, angular_velocity,
//                      fluid_force, contact_force, status; field data TimeValue (the frame's
//                      simulated time, which ParaView shows as the time of a lone file)
//   stones.pvd         the collection, one <DataSet timestep="t" file="stones_NNNNNN.vtp"/> per
//                      frame, so ParaView plays the frames as a time series in simulated time
//   bed.vtp            the flat bed plane over the horizontal domain, one quad
// Every .vtp is LZ4-compressed appended raw binary with 64-bit block headers (LZ4, not zlib:
// bench/io measured zlib at several times the cost, for 20 % smaller files). Each file is
// written under a temporary name and renamed, so no reader sees a half-written file; the .pvd is
// written last, so a collection only ever lists complete frames.
// Every stone is in every frame (point count = stone count): stones not yet released sit at their
// release point with status 0 (pending). Status codes: see status_code().
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/bed_surface.hpp"
#include "coupling/run_state.hpp"
#include "dem/particles.hpp"

namespace riprap::io {

/// Integer status written to VTK and HDF5: 0 pending, 1 in_flight, 2 landed, 3 exited.
std::int32_t status_code(coupling::StoneStatus s);
/// Name of a status code as in summary.json ("pending", "in_flight", "landed", "exited").
const char* status_code_name(std::int32_t code);

struct PvdEntry {
  double time = 0.0;  ///< [s] simulated time of the frame
  std::string file;   ///< relative to the .pvd's folder
};

/// Writes one frame of the stones (static per-stone data from p, state from f) to path.
void write_stones_vtp(const std::filesystem::path& path, const dem::Particles& p,
                      const coupling::Frame& f);

/// Writes the bed surface over the domain with its upward normals: a plane (flat or sloped) as
/// one quad on the domain's corners, a heightmap as quads between its grid nodes (and the
/// domain's edges), heights and normals from the bed itself.
void write_bed_vtp(const std::filesystem::path& path, const coupling::Box2& domain,
                   const BedSurface& bed);

/// Writes a ParaView collection (.pvd) listing the entries in order. Times are printed with 17
/// significant digits, so they read back bit for bit.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

/// File name of frame k in the stones series ("stones_000042.vtp").
std::string stones_frame_name(std::size_t k);

}  // namespace riprap::io
