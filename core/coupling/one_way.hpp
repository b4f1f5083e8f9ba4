#pragma once
// One-way coupling: stones as point particles in a prescribed current (no grid). Each stone obeys
// the Maxey-Riley equation without the Basset history term, with the added-mass force in the
// Auton, Hunt & Prud'homme (1988) form:
//   (m + C_a rho V) dv/dt = (m - rho V) g + beta (u - v) + (1 + C_a) rho V Du/Dt        (1)
// m stone mass, V its volume, rho the water density (0 above the surface: air drag is below 0.1 %
// of the weight for stones over a few metres of fall and is neglected), beta the implicit drag
// coefficient of the chosen law at the current slip, u the current at the stone's centre and
// Du/Dt its material derivative (zero for a steady current; the profiles are functions of z).
// Buoyancy switches on when the centre crosses the surface; the step is cut exactly there.
// (1) is not written out here: every path evaluates the one load equation of fluid_load.hpp on
// the flow source of flow_source.hpp (PrescribedFlow: grad p = -rho Du/Dt, eps = 1, which is (1)).
//
// Integration: classical 4th-order Runge-Kutta per stone with its own step
//   h = min(f tau_p, h_max),  tau_p = (m + C_a rho V) / beta      (drag relaxation time)
// (f = relaxation_fraction). Stones do not interact here, so each advances independently
// (per-particle steps, OpenMP over stones). Events inside a step (water entry, first bed contact,
// leaving the domain) are located on the cubic Hermite interpolant of the step's end states and
// the step is redone to land exactly on the event, so event times do not depend on the step grid.
// First bed contact: the lowest point of the sphere reaches the bed (centre at distance r from the
// bed surface along its normal: z = r over a flat bed; for a heightmap the closest-point distance
// of common/bed_surface.hpp). Without contact mechanics the stone stops there (bed model "stop").
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "common/archive.hpp"
#include "common/bed_surface.hpp"
#include "common/vec3.hpp"
#include "coupling/drag_laws.hpp"
#include "coupling/fluid_load.hpp"
#include "fluid/current.hpp"

namespace riprap::coupling {

struct WaterProps {
  bool present = true;
  double density = 1000.0;    ///< [kg/m^3]
  double viscosity = 1.0e-6;  ///< kinematic [m^2/s]
  double depth = 15.0;        ///< surface at z = depth [m]
};

struct Box2 {
  double x0 = -1e30, x1 = 1e30, y0 = -1e30, y1 = 1e30;  ///< horizontal extent [m]
  bool contains(const Vec3& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
};

struct OneWayModel {
  Vec3 gravity{0.0, 0.0, -9.81};
  WaterProps water;
  fluid::Current current;
  DragLaw drag = SchillerNaumann{};
  double added_mass = 0.5;            ///< C_a
  double relaxation_fraction = 0.05;  ///< f in h = f tau_p
  double max_step = 0.05;             ///< h_max [s]
  Box2 domain;
  double bed_z = 0.0;  ///< reference bed height (the flat bed; output files) [m]
  BedSurface bed;      ///< the bed the stones land on (flat z = 0 by default)
  /// Wall layer under a uniform current (see near_bed_velocity): the rough-bed log law of the
  /// same depth mean and bed roughness. Unset: the profile itself, down to the bed.
  std::optional<fluid::Current> bed_layer;
  /// Depth mean of min(1, u_log/U) over the column (bed_layer_depth_mean), so the field with
  /// the wall layer keeps the depth mean U; 1 without a bed layer.
  double bed_layer_mean = 1.0;
  /// Counts drag evaluations whose fluid fraction was clamped (drag_laws.hpp); shared by copies
  /// of the model. One-way stones are isolated (eps = 1), so it stays 0 until two-way passes
  /// grid values.
  std::shared_ptr<DragClamps> drag_clamps = std::make_shared<DragClamps>();
};

/// (1/H) integral_0^H min(1, u_log(z)/u_profile(z)) dz of m.bed_layer over the flat column
/// (midpoint rule on 4000 cells graded toward the bed; 1 without a bed layer).
double bed_layer_depth_mean(const OneWayModel& m);

/// The current at x over this model's bed, the one field every stone feels (sinking, landed or
/// rolling): the profile (a function of the height above the bed
/// over a column of depth H) is stretched over the local water column,
///   u(x, y, z) = u_profile(H (z - z_b) / (H_s - z_b)),  z_b = bed height under (x, y),
/// H_s = the surface height (water depth), H = the profile's depth (the same), so the depth mean
/// is U over every column and the profile starts at the local bed (sigma coordinates). Over a
/// flat bed at z = 0 this is the profile itself; where the bed is above the surface: no current.
/// With m.bed_layer (a uniform profile) the field is the uniform speed above the log law's wall
/// layer, scaled to keep the depth mean: u = U min(1, u_log(z)/U) / bed_layer_mean.
Vec3 current_velocity(const OneWayModel& m, const Vec3& x, double t);
/// Du/Dt of the same field (the ramp only; the profiles are steady in space along streamlines).
Vec3 current_acceleration(const OneWayModel& m, const Vec3& x, double t);

enum class StoneStatus : std::uint8_t { pending, moving, landed, exited };

/// Per-stone events, in the conventions of SPEC.md.
struct StoneTrack {
  StoneStatus status = StoneStatus::pending;
  double release_time = 0.0;
  Vec3 release_point = Vec3::Zero();
  Vec3 release_velocity = Vec3::Zero();
  bool submerged = false;  ///< centre below the surface (always true when released under water)
  bool entered = false;    ///< has a water-entry point
  double entry_time = 0.0;
  Vec3 entry_point = Vec3::Zero();
  Vec3 entry_velocity = Vec3::Zero();
  bool reached_bed = false;  ///< has a landing (first bed contact), even if it later left
  double landing_time = 0.0;
  Vec3 landing_point = Vec3::Zero();
  Vec3 landing_velocity = Vec3::Zero();
  double rest_time = 0.0;  ///< last time a landed stone moved faster than its rest speed [s]
  bool at_rest = false;    ///< landed and (still) below its rest speed
  double exit_time = 0.0;
  Vec3 exit_point = Vec3::Zero();
  std::int64_t steps = 0;
};
inline constexpr std::uint32_t kStoneTrackLayout = 1;  ///< checkpoint layout of StoneTrack
void save(ArchiveWriter& ar, const StoneTrack& t);
void restore(ArchiveReader& ar, StoneTrack& t);

struct StoneBody {
  double diameter;  ///< [m]
  double mass;      ///< [kg]
};

/// The wall layer of a uniform current (m.bed_layer). A uniform profile describes the flow above
/// the bed's wall layer; near the bed the velocity follows the law of the wall over a rough bed
/// (Nikuradse 1933; Keulegan 1938), with u* fixed by the depth mean U: u(z) = (u*/kappa)
/// ln(z/z0), z0 = k_s/30, U = (u*/kappa)(ln(H/z0) - 1 + z0/H) (fluid/current.hpp, profile "log").
/// Every stone, sinking or on the bed, feels the same field (current_velocity): the same point
/// never sees two velocities. This is that field (kept for callers that name the near-bed one).
Vec3 near_bed_velocity(const OneWayModel& m, const Vec3& x, double t);
/// Du/Dt of the same near-bed field (the ramp scales both alike).
Vec3 near_bed_acceleration(const OneWayModel& m, const Vec3& x, double t);

/// Right-hand side of (1): acceleration of a stone at state (x, v), time t.
Vec3 stone_acceleration(const OneWayModel& m, const StoneBody& b, bool submerged, const Vec3& x,
                        const Vec3& v, double t);
/// Force the water exerts on a submerged stone [N]: buoyancy + drag + the pressure-gradient and
/// added-mass terms of (1). For a moving stone this is m dv/dt - m g; for a stone held still
/// (landed, moving = false) the added-mass reaction vanishes.
/// near_bed: the stone touches the bed or the deposit (near_bed_velocity; held still formula).
Vec3 fluid_force(const OneWayModel& m, const StoneBody& b, bool moving, const Vec3& x,
                 const Vec3& v, double t, bool near_bed = false);
/// Drag relaxation time tau_p of (1) at state (x, v) [s]; +inf in air.
double relaxation_time(const OneWayModel& m, const StoneBody& b, bool submerged, const Vec3& x,
                       const Vec3& v, double t);
/// Terminal settling speed in still water from (1) at steady state, solved by bisection on the
/// drag law (not by time stepping) [m/s].
double terminal_speed(const OneWayModel& m, const StoneBody& b);

class FlowSource;

/// Advances one stone from t0 to t1 (or to its landing or exit, whichever first). x, v are
/// updated; track records events. Throws NumericalError on NaN or a collapsing step.
/// The stone feels the model's prescribed current.
void advance_stone(const OneWayModel& m, const StoneBody& b, std::int64_t id, double t0, double t1,
                   Vec3& x, Vec3& v, StoneTrack& track);
/// The same for stone `index` of a run in the flow of `flow` (flow_source.hpp: begin_step at
/// every step of the stone, sample at each RK4 stage) under the loads q (fluid_load.hpp).
void advance_stone(const OneWayModel& m, FlowSource& flow, const LoadParams& q, std::size_t index,
                   const StoneBody& b, std::int64_t id, double t0, double t1, Vec3& x, Vec3& v,
                   StoneTrack& track);

}  // namespace riprap::coupling
