#pragma once
// Checkpoint records of the grid flow (common/archive.hpp): the grid description and the
// cell-centred FlowSnapshot that a checkpoint's frame log keeps per stone frame. The solver's
// own state is FluidSolver::save_state / restore_state (piso.hpp); all three live in
// solver_state.cpp.
#include "common/archive.hpp"
#include "fluid/flow_snapshot.hpp"
#include "fluid/grid.hpp"

namespace riprap::fluid {

inline constexpr std::uint32_t kFlowSnapshotLayout = 1;  ///< checkpoint layout of FlowSnapshot

void save(ArchiveWriter& ar, const Grid& g);
void restore(ArchiveReader& ar, Grid& g);
/// Throws CheckpointError if the arrays do not hold one entry per cell of the grid.
void save(ArchiveWriter& ar, const FlowSnapshot& s);
void restore(ArchiveReader& ar, FlowSnapshot& s);

/// Same cell counts, spacing and origin, bit for bit.
bool same_grid(const Grid& a, const Grid& b);

}  // namespace riprap::fluid
