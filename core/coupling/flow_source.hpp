#pragma once
// The flow the stones feel, for every fidelity: one sampling call per stone and point gives the
// velocity u, its material derivative Du/Dt, the pressure gradient (without the hydrostatic
// part) and the fluid fraction (FlowSample, fluid_load.hpp). Every run path integrates the one
// load equation of fluid_load.hpp on what the source returns:
//  - PrescribedFlow: the scene's current (one_way.hpp, current_velocity): an inviscid column
//    whose pressure gradient drives its acceleration, grad p = -rho Du/Dt, fluid fraction 1
//    (isolated stones);
//  - the grid of two-way coupling (grid_flow.hpp) samples over the stone's mapping row;
//  - PerturbedFlow: any source plus a per-stone velocity perturbation (FlowPerturbation), e.g. a
//    stochastic turbulent-dispersion model. It is stateful, seeded and saved with the run's
//    checkpoint, and the run loop calls it through the same two calls as any other source.
// The run calls, per stone step (point particles: every RK4 step of the stone; DEM paths: every
// outer step, for every stone in the DEM):
//   begin_step(i, x, v, t)   may change stone i's state only (called in parallel over stones);
//   sample(i, x, t)          const, any number of times inside the step (RK4 stages, DEM
//                            substeps), from several threads for different stones.
// So a perturbation is constant or a fixed function of t over a step, and renewed at step
// starts (eddy lifetimes round up to the stone's step, as in discrete random-walk models).
#include <cstddef>
#include <memory>

#include "common/archive.hpp"
#include "common/vec3.hpp"
#include "coupling/fluid_load.hpp"
#include "coupling/one_way.hpp"

namespace riprap::coupling {

class FlowSource {
 public:
  virtual ~FlowSource() = default;
  /// The flow stone i sees with its centre at x at time t.
  virtual FlowSample sample(std::size_t stone, const Vec3& x, double t) const = 0;
  /// Start of a step of stone i at state (x, v), time t: renews its per-stone state.
  virtual void begin_step(std::size_t /*stone*/, const Vec3& /*x*/, const Vec3& /*v*/,
                          double /*t*/) {}
  /// The source's mutable state, for checkpoints (nothing for a stateless source).
  virtual void save(ArchiveWriter& /*ar*/) const {}
  virtual void restore(ArchiveReader& /*ar*/) {}
};

/// The scene's prescribed current (one_way.hpp): u = current_velocity, Du/Dt =
/// current_acceleration, grad p = -rho Du/Dt, fluid fraction 1; `water` below the surface.
class PrescribedFlow final : public FlowSource {
 public:
  explicit PrescribedFlow(OneWayModel m) : m_(std::move(m)) {}
  FlowSample sample(std::size_t stone, const Vec3& x, double t) const override;

 private:
  OneWayModel m_;  ///< a copy (the drag-clamp counter stays shared)
};

/// A velocity perturbation per stone on top of a flow source (turbulent dispersion and the like).
class FlowPerturbation {
 public:
  virtual ~FlowPerturbation() = default;
  /// Start of a step of stone i at (x, v, t); `base` is the unperturbed flow there. Only stone
  /// i's state may change (the run calls this in parallel over stones).
  virtual void begin_step(std::size_t stone, const Vec3& x, const Vec3& v, double t,
                          const FlowSample& base) = 0;
  /// The fluctuation u' stone i sees at (x, t), added to the base velocity in the water. Const:
  /// a function of the state set by the last begin_step (and of x, t).
  virtual Vec3 velocity(std::size_t stone, const Vec3& x, double t) const = 0;
  /// Every mutable bit (random-number state included), so a resumed run is bit-identical.
  virtual void save(ArchiveWriter& ar) const = 0;
  virtual void restore(ArchiveReader& ar) = 0;
};

/// base + perturbation: the velocity gains u' in the water; Du/Dt, grad p and eps stay the
/// base's (the fluctuation is the flow seen along the stone's path, not a resolved field).
class PerturbedFlow final : public FlowSource {
 public:
  PerturbedFlow(std::shared_ptr<FlowSource> base, std::shared_ptr<FlowPerturbation> perturbation)
      : base_(std::move(base)), pert_(std::move(perturbation)) {}
  FlowSample sample(std::size_t stone, const Vec3& x, double t) const override;
  void begin_step(std::size_t stone, const Vec3& x, const Vec3& v, double t) override;
  void save(ArchiveWriter& ar) const override;
  void restore(ArchiveReader& ar) override;

 private:
  std::shared_ptr<FlowSource> base_;
  std::shared_ptr<FlowPerturbation> pert_;
};

/// The load parameters of the one-way model (gravity, water, drag law, C_a; model A, the
/// model's drag-clamp counter).
LoadParams load_params(const OneWayModel& m);

/// The force of the water on a stone [N] (drag, Archimedes, pressure-gradient and added-mass
/// terms of fluid_load.hpp (1)) from its load l at velocity v. moving: the stone accelerates
/// freely, m dv/dt - m g with dv/dt from (1) (added-mass reaction included); otherwise it is held
/// (on the bed or the deposit) and the added-mass reaction vanishes.
Vec3 water_force(const LoadParams& q, double diameter, double mass, const FlowSample& f,
                 const Vec3& v, bool moving);

/// dv/dt of a free stone under load l at velocity v, equation (1) of fluid_load.hpp.
inline Vec3 load_acceleration(const dem::ParticleLoad& l, double mass, const Vec3& v) {
  return (l.force + l.drag_coeff * (l.fluid_velocity - v)) / (mass + l.added_mass);
}

}  // namespace riprap::coupling
