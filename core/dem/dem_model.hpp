#pragma once
// DEM setup (typed spec the scene parser fills), the immutable model built from it, and the
// mutable solver state (contact history, neighbour list, events). The stepping algorithm is
// documented in dem/advance.hpp.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/bed_surface.hpp"
#include "dem/contact_law.hpp"
#include "dem/neighbor.hpp"
#include "dem/particles.hpp"

namespace riprap::dem {

/// The bed: an infinite plane through `point` with unit `normal` pointing into the water.
struct BedPlane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};
/// A bed through the origin descending downstream (+x) by slope_deg: z = -tan(slope) x.
BedPlane sloped_bed(double slope_deg);

/// Optional axis-aligned side walls (the domain's closed sides); unset = open.
struct SideWalls {
  std::optional<double> x_min, x_max, y_min, y_max;  ///< [m]
};

/// Wall slots of the per-particle wall history.
enum WallSlot : int { kBed = 0, kXMin = 1, kXMax = 2, kYMin = 3, kYMax = 4, kWallSlots = 5 };

/// Time stepping (keys under /time).
struct StepSpec {
  double dem_step = 0.0;           ///< /time/dem_step: fixed contact step [s]; 0 = automatic
  double rayleigh_fraction = 0.2;  ///< automatic contact step <= this x Rayleigh time
  double hertz_fraction = 0.05;    ///< ... and <= this x Hertz estimate at the current v_max
  double drag_fraction = 0.2;      ///< free-flight step <= this x (m + m_a) / beta
  bool free_flight = true;         ///< false: every active stone takes contact steps
  double reach_safety = 2.0;  ///< free-flight deviation bound = safety x |a| dt^2 / 2 + margin skin
  int max_chunks = 64;        ///< most classification chunks per outer step
  double margin = 0.5;        ///< deviation bound margin, x skin (room for an unaccelerated stone)
  /// Contact mode: 0 evaluates every stone's load at every substep; eps > 0 re-evaluates it only
  /// when the stone's velocity changed by more than eps x its slip, it moved more than eps x its
  /// radius, or drag_fraction x its drag relaxation time passed (dem/advance_impl.hpp,
  /// mark_load). For loads that depend on time, position and velocity only through the drag
  /// and the current (the coupling's); a load with other time dependence must keep 0.
  double load_tolerance = 0.0;
  double min_step = 1e-10;                 ///< guard: contact step below this is an error [s]
  std::int64_t max_substeps = 20'000'000;  ///< guard per advance() call
};

/// Sleeping of resting stones (dem/advance.hpp, "Sleeping"). Off by default in the DEM core; the
/// scene turns it on (/contact/sleep).
struct SleepSpec {
  bool enabled = false;
  /// Per stone [m/s]: a touching stone slower than this (centre and rim) may fall asleep; a stone
  /// touching a sleeper with a contact-point speed above it wakes the sleeper. The coupling uses
  /// 1 % of the still-water settling velocity (the rest speed of SPEC.md).
  std::vector<double> rest_speed;
  /// Force balance while resting: |F_contact + F_load| < force_fraction x |F_explicit| (the
  /// explicit load is the submerged weight in water, the weight in dry mode).
  double force_fraction = 0.05;
  /// A sleeper wakes when its load at zero velocity (F_explicit + beta u_f) has changed by more
  /// than load_fraction x |F_explicit| since it fell asleep (checked once per advance call).
  double load_fraction = 0.05;
  /// Rest window floor: the window over which the rest tests must hold is
  /// 2 (m + m_a) v_w / (force_fraction |F_explicit|), v_w the largest centre or rim speed seen
  /// in it but at least min_window x v_r (dem/advance.hpp, "Sleeping"). 1 (default) keeps the
  /// full window T_r of v_w = v_r; below 1 still stones sleep sooner with the same bound on
  /// their mean acceleration. The contact run sets 0.1 (barge-300t: 17 % fewer contact steps,
  /// 8 % less CPU once transitions stopped rebuilding the pair list; docs/dem.md, "Benchmark").
  double min_window = 1.0;
};

/// Everything the DEM needs from a scene.
struct DemSpec {
  ElasticMaterial stone;          ///< /material (stones)
  ElasticMaterial bed_material;   ///< /bed/material (default: same rock as the stones)
  ElasticMaterial wall_material;  ///< side walls
  ContactSpec stone_stone;        ///< /contact
  ContactSpec stone_bed;          ///< /bed/contact
  ContactSpec stone_wall;
  std::optional<BedPlane> bed = BedPlane{};  ///< nullopt: no bed (or bed_surface)
  /// A heightmap bed (common/bed_surface.hpp); when set it is the bed and `bed` is unused.
  std::shared_ptr<const BedSurface> bed_surface;
  SideWalls walls;
  StepSpec time;
  SleepSpec sleep;
  double skin_fraction = 0.05;  ///< Verlet skin = this x largest diameter (2 r_max)
  /// Largest radius any stone of the run can have [m], known before the run (the scene's
  /// gradation upper bound over all loads). The skin and the neighbour cell size follow
  /// r_max = max(r_bound, largest stone given), so that adding stones (a later campaign throw)
  /// never changes the steps of the others. 0: the largest stone given.
  double r_bound = 0.0;
  double skin = 0.0;            ///< explicit skin [m] (overrides skin_fraction if > 0)
  double overlap_limit = 0.05;  ///< guard: overlap / smaller radius above this is an error
  /// Crushing (docs/dem.md, "Crushed stones"): uniaxial compressive strength sigma_c of the rock
  /// [Pa]; a stone squeezed between two bodies by a load above its crushing load
  /// P_c = crush_coeff r^2 (DemModel) breaks. 0: stones never crush.
  double crush_strength = 150e6;
};

/// Immutable after setup.
struct DemModel {
  ContactModel stone_stone, stone_bed, stone_wall;
  ElasticMaterial stone;
  std::optional<BedPlane> bed;
  std::shared_ptr<const BedSurface> bed_surface;  ///< heightmap bed, see DemSpec
  SideWalls walls;
  StepSpec time;
  SleepSpec sleep;
  double skin = 0.0;
  double r_max = 0.0, r_min = 0.0;
  double rayleigh_min = 0.0;  ///< smallest Rayleigh time over all stones [s]
  double overlap_limit = 0.05;
  /// Crushing load of a stone of radius r: P_c = crush_coeff r^2 [N] (0: never), from
  /// DemSpec::crush_strength (crush_coefficient).
  double crush_coeff = 0.0;
};

/// Coefficient c of the crushing load P_c = c r^2 of a rock sphere of radius r squeezed between
/// two rock surfaces (Hertz, effective modulus youngs_eff): the load at which the elastic energy
/// of its two contacts, 2 x (2/5) P delta, reaches the strain energy the stone holds at its
/// compressive strength, V sigma_c^2 / (2 E). 0 when sigma_c is 0.
double crush_coefficient(double sigma_c, double youngs, double youngs_eff);

/// Validates the spec against the stones (also the not-yet-active ones) and builds the model.
/// Throws InputError naming the key; a fixed dem_step above the Rayleigh time of the smallest
/// stone is refused with the computed limit.
DemModel make_dem_model(const DemSpec& spec, const Particles& p);

/// External (fluid) load on one particle at its current state, from the coupling layer.
struct ParticleLoad {
  Vec3 force = Vec3::Zero();           ///< explicit force: gravity, buoyancy, grad p, ... [N]
  double drag_coeff = 0.0;             ///< beta in drag = beta (u_f - v) [kg/s], >= 0
  Vec3 fluid_velocity = Vec3::Zero();  ///< u_f [m/s]
  double added_mass = 0.0;             ///< added to the translational inertia [kg]
  Vec3 torque = Vec3::Zero();          ///< explicit torque [N m]
};
inline constexpr std::uint32_t kParticleLoadLayout = 1;  ///< checkpoint layout of ParticleLoad
void save(ArchiveWriter& ar, const ParticleLoad& l);
void restore(ArchiveReader& ar, ParticleLoad& l);

/// Half-kick coefficients of one stone for its current load and half step (advance_impl.hpp).
struct KickCoeff {
  bool drag = false;
  double decay = 1.0, relax = 0.0, gain = 0.0;
};
/// State at the last load evaluation of a contact-mode stone (StepSpec::load_tolerance).
struct LoadRef {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  double dv2 = 0.0, dx2 = 0.0, t_next = 0.0;
};

/// Statistics of one advance() call.
struct AdvanceStats {
  std::int64_t contact_substeps = 0;  ///< contact-mode substeps (shared by the contact set)
  std::int64_t free_substeps = 0;     ///< per-particle free-flight steps, summed
  std::int64_t particle_steps = 0;    ///< particle-steps actually integrated
  double dt_min = 0.0, dt_max = 0.0;  ///< smallest / largest step used [s]
  int chunks = 0;                     ///< classification chunks the outer step was cut into
  std::size_t contact_mode = 0;       ///< most stones in contact mode in one chunk
  std::size_t free_mode = 0;          ///< stones that flew free in the last chunk
  std::size_t contacts = 0;           ///< touching pairs + wall contacts at the end
  std::size_t max_contacts = 0;       ///< largest count seen at any substep
  std::size_t rebuilds = 0;           ///< neighbour-list rebuilds
  int fallbacks = 0;         ///< free-flight assumption broken: step redone in contact mode
  std::size_t sleeps = 0;    ///< stones that fell asleep during the call
  std::size_t wakes = 0;     ///< sleepers woken (hit, pushed or load changed)
  std::size_t sleeping = 0;  ///< stones asleep at the end of the call (crushed ones not counted)
  std::size_t crushed = 0;   ///< stones crushed during the call
  std::int64_t load_evaluations = 0;  ///< loads evaluated in contact mode (after the first)
};

/// One-line summary of an advance() call for the run log ("which steps were used").
std::string describe(const AdvanceStats& s);

/// Mutable DEM state kept between advance() calls (size follows the particles).
struct DemState {
  PairList pairs;
  CellGrid grid;
  std::vector<std::array<ContactHistory, kWallSlots>> wall_history;
  std::vector<std::uint8_t> wall_touch;       ///< bit s: wall slot s has live history
  std::vector<Vec3> force, torque;            ///< contact force / torque of the last substep
  std::vector<double> inv_mass, inv_inertia;  ///< 1/m, 1/I (filled by resize)
  std::vector<ParticleLoad> load;             ///< external load at the current state
  /// Landing: first contact with the bed or with a stone that had landed before (the deposit)
  /// [s], located inside the substep where that contact begins; NaN until it happens.
  std::vector<double> landing_time;
  std::vector<Vec3> landing_position;      ///< centre at landing [m]
  std::vector<std::uint8_t> touching;      ///< 1 if the stone touched anything at the last substep
  std::vector<std::uint8_t> contact_mode;  ///< 1 if the stone took contact steps last call
  /// Height of a landed stone's centre above the local surface it rests on [m]: the largest
  /// vertical distance from its centre down to a contact point with the bed (the bed distance)
  /// or with a landed stone below its centre, (r_i - overlap/2) n_z, at the last substep. So a
  /// stone on the flat bed gets r, one on top of a deposit its height above the stones under it,
  /// not above the original bed. NaN while it rests on nothing landed (sinking, free flight);
  /// frozen while asleep. The coupling measures the bed layer of the current from it.
  std::vector<double> support_height;
  // Sleeping (only with DemModel::sleep.enabled):
  std::vector<std::uint8_t> sleeping;  ///< 1: at rest, frozen (v = w = 0), an obstacle for others
  std::vector<double> still_time;      ///< how long the rest criterion has held [s]
  std::vector<double> window_speed;    ///< largest centre or rim speed over that time [m/s]
  std::vector<Vec3> sleep_load;        ///< load at zero velocity when it fell asleep [N]
  /// 1: crushed between two bodies (docs/dem.md, "Crushed stones"): frozen where it broke
  /// (also sleeping = 1), landed there, out of every contact and step for the rest of the run.
  std::vector<std::uint8_t> crushed;
  // Load impulse (two-way coupling only: on when load_impulse has one slot per stone; the
  // caller zeroes both at the start of each coupling step, so they are not checkpointed):
  // sum over the half-kicks of m dv - (h/2) F_contact, i.e. what the load (gravity, fluid and the
  // added-mass reaction) gave the stone, and the time it was integrated (not asleep) [s].
  std::vector<Vec3> load_impulse;
  std::vector<double> load_time;
  // Scratch (rebuilt every call; need not be saved):
  std::vector<std::uint32_t> members;       ///< scratch: awake indices in contact mode
  std::vector<std::uint32_t> list_set;      ///< scratch: members and sleepers (the pair list's)
  std::vector<std::uint32_t> woken;         ///< scratch: sleepers to wake after this substep
  std::vector<std::uint8_t> wake_flag;      ///< scratch: 1 while listed in `woken`
  std::vector<std::uint8_t> landed_now;     ///< scratch: landed in the current contact pass
  std::vector<std::uint32_t> new_landings;  ///< scratch: those stones (cleared after the pass)
  std::vector<double> load_abs;  ///< scratch: sum of |contact force| on a member, last substep
  std::vector<std::uint32_t> to_crush;  ///< scratch: members the last contact pass crushed
  std::vector<KickCoeff> kick;          ///< scratch: half-kick coefficients (contact mode)
  std::vector<LoadRef> load_ref;        ///< scratch: last load evaluation (contact mode)
  bool pairs_dirty = false;             ///< scratch: a stone left the list (crushed), rebuild it
  std::vector<double> slack;            ///< scratch: free-flight guarantee per particle [m]
  std::size_t contacts = 0;             ///< touching pairs + wall contacts at the last substep
  double t = 0.0;                       ///< current time [s]
  /// Velocity at landing [m/s] (with landing_time): the velocity the stone approached with over
  /// the substep in which the contact began (the one its landing position is traced back
  /// along), before that contact's force acts; NaN until it lands.
  std::vector<Vec3> landing_velocity;

  /// Grows every per-particle array to p.size() (new stones start without history).
  void resize(const Particles& p);
};

/// Checkpoint of every field of DemState, scratch included (common/archive.hpp). A new field
/// goes into both functions and bumps the version in them.
void save(ArchiveWriter& ar, const DemState& s);
void restore(ArchiveReader& ar, DemState& s);

}  // namespace riprap::dem
