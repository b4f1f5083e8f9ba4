#pragma once
// Neighbour search: linked cells (cell edge = 2 r_max + skin, so any size ratio is correct: a
// small stone scans the 27 cells around it and finds every partner within r_i + r_j + skin)
// and a Verlet half list (i < j) in CSR form, rebuilt when any member has moved more than
// skin/2 since the last build. Each pair carries its ContactHistory; a rebuild copies the history
// of pairs that survive (Verlet 1967; Allen & Tildesley, Computer Simulation of Liquids, 5.3).
#include <cstdint>
#include <span>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/particles.hpp"

namespace riprap::dem {

/// Counting-sort cell grid over a set of particles.
struct CellGrid {
  Vec3 lo = Vec3::Zero();
  double h = 1.0;  ///< cell edge [m]
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> start;    ///< size cells + 1
  std::vector<std::uint32_t> sorted;   ///< particle indices by cell
  std::vector<std::uint32_t> cell_of;  ///< per member (same order as the members span)

  /// Bins `members` (particle indices) of p with cells of edge >= min_cell. The cell count is
  /// capped near 2 x members + 27 (the edge grows instead), so sparse clouds stay O(N).
  void build(const Particles& p, std::span<const std::uint32_t> members, double min_cell);
  int cell_index(const Vec3& x) const;
  /// Calls f(j) for every binned particle in the 27 cells around cell c.
  template <class F>
  void for_each_near(int c, F&& f) const {
    const int cz = c / (nx * ny), cy = (c / nx) % ny, cx = c % nx;
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx - 1); ++x) {
          const int k = (z * ny + y) * nx + x;
          for (std::uint32_t s = start[k]; s < start[k + 1]; ++s) f(sorted[s]);
        }
  }
};

/// Verlet half list with per-pair contact history. Rows are sorted by partner index, so the
/// order in which a stone's contact forces are summed depends on the listed pairs and their
/// owners only (not on the cells the last build saw): reown() and a rebuild at the same
/// positions give the same rows.
struct PairList {
  /// Size n + 1: row i starts at offset[i]; its storage ends at offset[i + 1]. After a rebuild
  /// (or restore) the rows are packed; reown() first re-lays them with room for every pair of
  /// the stone, so a pair can move to either of its stones' rows in place.
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> used;  ///< size n: row i = [offset[i], offset[i] + used[i])
  std::vector<std::uint32_t> partner;
  std::vector<ContactHistory> history;
  std::vector<Vec3> x_build;             ///< positions at the last build (all n)
  std::vector<std::uint32_t> built_for;  ///< the members of the last build
  double skin = 0.0;
  std::size_t builds = 0;
  std::size_t listed = 0;  ///< pairs listed
  std::size_t moved = 0;   ///< pairs whose owner reown() changed (statistics)
  /// Every listed partner of each stone (either row), for reown(); empty until it is needed.
  std::vector<std::uint32_t> near_offset, near;

  std::size_t pairs() const { return listed; }
  std::uint32_t row_end(std::uint32_t i) const { return offset[i] + used[i]; }
  /// Grows the rows to n stones (new ones empty).
  void grow(std::size_t n);
  /// Rebuilds over `members` (ascending particle indices), keeping the history of pairs that
  /// were already listed. A pair is listed once, under its lower index; with `asleep` (one flag
  /// per particle, or empty) a pair of one sleeping and one awake stone is listed under the
  /// awake one, so a loop over the awake stones' rows sees every pair that can change. A pair
  /// whose owner changes keeps its history with the sign of its shear and rolling parts flipped
  /// (both are stored as seen from the owner).
  /// With `lost`, sleepers of a touching pair (non-zero ContactHistory::force) that is no longer
  /// listed (its other stone left the set) are appended to it.
  void rebuild(const Particles& p, std::span<const std::uint32_t> members, double r_max,
               CellGrid& grid, std::span<const std::uint8_t> asleep = {},
               std::vector<std::uint32_t>* lost = nullptr);
  /// After the sleep flags of the stones in `changed` flipped: moves each listed pair of theirs
  /// to the row of the owner rebuild() would give it with the new flags (flipping its history
  /// as rebuild() does), keeping the rows sorted. Same rows as a rebuild at the positions of
  /// the last build; the pairs, x_build and the rebuild decision are untouched.
  void reown(std::span<const std::uint32_t> changed, std::span<const std::uint8_t> asleep);
  /// Packs the rows (no room between them), as rebuild() leaves them.
  void pack();
  /// True if a member moved more than skin/2 since the last build.
  bool needs_rebuild(const Particles& p, std::span<const std::uint32_t> members) const;
  /// History of pair (i, j) if listed, else nullptr.
  const ContactHistory* find(std::uint32_t i, std::uint32_t j) const;
};

/// Checkpoints of the neighbour data (common/archive.hpp). The list and its histories are
/// restored as they were, not rebuilt: the next rebuild decision and pair order stay the same.
void save(ArchiveWriter& ar, const CellGrid& g);
void restore(ArchiveReader& ar, CellGrid& g);
void save(ArchiveWriter& ar, const PairList& l);
void restore(ArchiveReader& ar, PairList& l);

}  // namespace riprap::dem
