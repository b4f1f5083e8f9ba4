#pragma once
// The grid as a flow source: cell-centred copies of the solver's flow after each fluid step, and
// the one sampling call that gives a stone the flow it sees (velocity, its time derivative,
// pressure gradient, fluid fraction) as the weighted mean over its mapping row (solid_map.hpp).
// Sampling with the deposit weights makes the coupling conservative: sum_p beta_p u_p =
// sum_cells K_c u_c exactly (two_way.hpp).
#include <vector>

#include "common/archive.hpp"
#include "common/vec3.hpp"
#include "coupling/fluid_load.hpp"
#include "coupling/solid_map.hpp"
#include "fluid/piso.hpp"

namespace riprap::coupling {

class GridFlow {
 public:
  /// Reads the solver's flow (call after every fluid step; the first call also sets the
  /// previous velocity, so Du/Dt starts at 0).
  void update(const fluid::FluidSolver& s, double dt);
  /// The flow a stone of mapping row k sees.
  FlowSample sample(const SolidMap& m, std::size_t k) const;
  /// The flow a stone of diameter d centred at x would see with the weights of spec (the same
  /// weighted mean as its row would give), for a stone not in the map.
  FlowSample sample_at(const fluid::Grid& g, const MapSpec& spec, const Vec3& x, double d) const;
  /// Cell velocity made of the interior faces only (boundary faces count 0): what the fluid's
  /// implicit exchange term acts on, for the momentum bookkeeping (two_way.cpp).
  Vec3 interior_velocity(const SolidMap& m, std::size_t k) const { return m.gather(k, u_int_); }
  /// Checkpoint of the copies (two_way_state.cpp).
  void save(ArchiveWriter& ar) const;
  void restore(ArchiveReader& ar);

 private:
  template <class T>
  static T mean(const CellWeight* b, const CellWeight* e, const std::vector<T>& field);
  FlowSample sample(const CellWeight* b, const CellWeight* e) const;

  std::vector<Vec3> u_, u_old_, u_int_, grad_p_;
  std::vector<double> alpha_;
  double dt_ = 0.0;
  bool primed_ = false;
};

}  // namespace riprap::coupling
