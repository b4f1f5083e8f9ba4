#pragma once
#include <algorithm>
#include <array>
// A scene as typed structs: what the physics receives instead of JSON (STYLE.md section 1).
// Keys, meanings and defaults: SPEC.md "Scene file: the core keys" and docs/scene.md.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "coupling/drag_laws.hpp"
#include "coupling/fidelity.hpp"
#include "coupling/flow_source.hpp"
#include "coupling/one_way.hpp"
#include "coupling/simulation.hpp"
#include "coupling/turbulence/statistics.hpp"
#include "dem/dem_model.hpp"
#include "fluid/current.hpp"
#include "scene/bed.hpp"
#include "scene/gradation.hpp"

namespace riprap::scene {

struct GradationClass {
  double diameter = 0.0;  ///< volume-equivalent diameter [m]
  int count = 0;          ///< stones in the class
  double density = 0.0;   ///< [kg/m^3]
};

/// Quarry rock when the scene names no shape: Wadell (1935) sphericity psi = pi^(1/3) (6 V)^(2/3)
/// / A of a blocky stone. A cube has psi = (pi/6)^(1/3) = 0.806, a 2:1:1 block 0.768; EN 13383-1
/// armourstone is blocky (most stones length/thickness LT <= 3, Rock Manual C683 section 3.4),
/// so 0.8. At psi = 0.8 Ganser (1993) gives C_D = 1.38 at Re = 1e5 (Haider & Levenspiel 1989:
/// 1.42), against 0.44 for a sphere.
inline constexpr double kQuarryRockSphericity = 0.8;

struct StonesSpec {
  double density = 2650.0;  ///< default stone density [kg/m^3]
  /// /stones/shape: "sphere" (rock = false) or {"rock": {"sphericity": s}} (default: quarry rock
  /// at kQuarryRockSphericity). The shape sets the default drag law only; contacts, volume, mass
  /// and added mass use the volume-equivalent sphere.
  bool rock = true;
  double sphericity = kQuarryRockSphericity;  ///< Wadell sphericity (1 for a sphere)
  std::vector<GradationClass> classes;        ///< table gradation; empty for a curve or explicit
  GradationSpec gradation;                    ///< kind table: see classes; else the curve sampled
  bool continuous() const { return gradation.kind != GradationKind::table; }
};

enum class Preset { point, bag, explicit_list, grab, side_dump, barge };
enum class ReleaseOrder { random, coarse_first, fine_first };

struct ReleaseSpec {
  Preset preset = Preset::point;
  Vec3 position = Vec3::Zero();  ///< release point (point) or cluster centre (bag) [m]
  Vec3 velocity = Vec3::Zero();  ///< initial velocity of every stone [m/s]
  double start_time = 0.0;       ///< first release [s]
  // point: stones leave the point one after another
  double interval = 0.0;  ///< [s] between releases
  ReleaseOrder order = ReleaseOrder::random;
  // bag: a packed cluster, all at once
  double solid_fraction = 0.35;  ///< of the random loose packing in the bag
  // grab: a clamshell bucket
  double capacity = 0.0;      ///< bulk volume of the load [m^3]
  double porosity = 0.4;      ///< bulk porosity of the rock in the bucket
  double opening_time = 1.0;  ///< [s] for the jaws to open: bottom stones leave first
  // side_dump: pushed over the deck edge of a (moving) vessel
  double heading_deg = 0.0;   ///< vessel heading, 0 = +x; the edge runs along it
  bool starboard = true;      ///< pushed over the starboard (right-hand) side, else port
  double edge_length = 10.0;  ///< [m]
  double push_speed = 0.5;    ///< [m/s] across the edge
  double vessel_speed = 0.0;  ///< [m/s] along the heading
  double duration = 30.0;     ///< [s] to push the whole load over
  // barge: split-hopper, load packed in the hold, released through the bottom doors
  double hold_length = 20.0, hold_width = 6.0, hold_height = 3.0;  ///< [m]
  double load_volume = 0.0;  ///< bulk volume of the load [m^3] (or from load_mass)
  double draft = 2.5;        ///< hold bottom (doors) at depth - draft [m]
  // explicit: each stone given
  std::vector<coupling::StoneInit> stones;
};

struct MaterialSpec {
  double youngs_modulus = 5.0e10;  ///< [Pa]
  double poisson_ratio = 0.45;
  double restitution = 0.3;
  double friction = 0.5;
  double rolling_friction = 0.1;
};

/// The "contact" section: stone-stone and stone-bed contact mechanics.
struct ContactSceneSpec {
  /// "model": "auto" (default: Hertz-Mindlin DEM contacts when the scene has two stones or more,
  /// else "none"), "none" (point particles, the bed stops a stone at first contact) or
  /// "hertz_mindlin" (DEM contacts). enabled: not "none"; automatic: "auto".
  bool enabled = true;
  bool automatic = true;
  dem::DemSpec dem;  ///< materials, laws, bed plane, steps and sleeping for the DEM
};

struct FluidSpec {
  coupling::CouplingRequest coupling = coupling::CouplingRequest::automatic;
  /// Default: follows the shape (Ganser 1993 at the stones' sphericity for rock,
  /// Schiller-Naumann for spheres); drag_given: the scene named a law.
  coupling::DragLaw drag = coupling::Ganser{kQuarryRockSphericity};
  bool drag_given = false;
  double added_mass = 0.5;  ///< C_a
  // Two-way coupling (coupling/two_way.hpp), keys under /fluid:
  double cell_size = 0.0;  ///< "cell_size": metres, or 0 = "auto" (make_two_way_setup)
  coupling::MapMode mapping = coupling::MapMode::kernel;  ///< "mapping": kernel | centre
  double kernel_width = 1.0;                              ///< "kernel_width": sigma / d
  fluid::CouplingModel model = fluid::CouplingModel::A;   ///< "model": A | B
  coupling::SlipCorrection slip_correction = coupling::SlipCorrection::none;  ///< none | oseen
  double alpha_min = 0.1;  ///< "alpha_min": lower clamp of the fluid fraction
  double dt_max = 0.025;   ///< "dt_max": longest coupled step [s]
};

struct TimeSpec {
  bool auto_end = true;
  double end = 0.0;                   ///< [s] when !auto_end
  double relaxation_fraction = 0.05;  ///< one-way step = fraction x drag relaxation time
  double max_step = 0.05;             ///< [s]
  /// Contacts: the DEM advances in steps of this length, never cut at frame times [s]
  double outer_step = 0.01;
};

struct OutputSpec {
  double frames_per_second = 20.0;
  bool vtk = true, hdf5 = true, report = true;
};

/// What the engineer designed the throw for: the area (plan polygon) the stones must land in and
/// the layer thickness. Only reported against, never changes the physics.
struct DesignSpec {
  std::vector<std::array<double, 2>> area;  ///< polygon vertices (x, y) [m]; empty: none given
  double thickness = 0.0;                   ///< design layer thickness [m]; 0: none given
  double porosity = 0.4;       ///< layer porosity of the placed rock (analysis/placement.hpp)
  double map_cell_size = 0.0;  ///< thickness map cell [m]; 0: auto (2 x median resting diameter)
  bool given = false;          ///< the scene has a "design" section
};

/// One throw of a campaign: where the vessel opens (after the positioning scatter) and its load.
struct CampaignThrow {
  double x = 0.0, y = 0.0;                  ///< release position in plan [m] (as thrown)
  double planned_x = 0.0, planned_y = 0.0;  ///< before the positioning scatter [m]
  double load_mass = 0.0;                   ///< barge load [kg]; 0: the release's own load
  std::string pointer;                      ///< the scene key that placed this throw (for errors)
};

/// The "campaign" section (scene/campaign.cpp, docs/scene.md): many throws of the scene's release
/// in the order the vessel works; each opens when the one before has come to rest, onto its
/// deposit (one run: resting stones stay in the DEM as the bed and sleep until touched).
struct CampaignSpec {
  std::string pattern;                ///< transect | grid | buoy | list; empty: no campaign
  std::vector<CampaignThrow> throws;  ///< in the order thrown
  double scatter = 0.0;               ///< positioning error, standard deviation per axis [m]
  double interval = 0.0;              ///< [s] between openings; 0: auto (campaign.cpp)
  bool enabled() const { return !throws.empty(); }
};

/// /uncertainty: what a Monte Carlo ensemble perturbs (riprap montecarlo; one run ignores it).
/// Each member m gets a derived seed (so a sampled gradation, the release order and packing and
/// the turbulence are drawn anew) and normal perturbations of the given standard deviations.
struct UncertaintySpec {
  int members = 16;                    ///< default ensemble size
  double position_error = 0.0;         ///< std of each horizontal release coordinate [m]
  double heading_error_deg = 0.0;      ///< std of the vessel heading (side_dump, barge) [deg]
  double current_speed = 0.0;          ///< std of the depth-mean current speed [m/s]
  double current_direction_deg = 0.0;  ///< std of the current direction [deg]
};

struct Scene {
  std::string name = "riprap scene";
  std::string description;
  std::uint64_t seed = 1;
  Vec3 gravity{0.0, 0.0, -9.81};
  coupling::WaterProps water;
  fluid::CurrentSpec current;
  /// /current/bed_layer: "log" (true, default): stones on the bed or the deposit in a uniform
  /// current feel the rough-bed log law of the same depth mean (coupling::near_bed_velocity).
  bool bed_layer = true;
  /// /current/turbulence: stochastic dispersion of the one-way tier (none by default).
  coupling::turbulence::TurbulenceSpec turbulence;
  coupling::Box2 domain;
  double bed_slope_deg = 0.0;  ///< kept for readers of the old field; see bed
  BedSpec bed;
  MaterialSpec material;
  StonesSpec stones;
  ReleaseSpec release;
  FluidSpec fluid;
  ContactSceneSpec contact;
  TimeSpec time;
  OutputSpec output;
  DesignSpec design;
  CampaignSpec campaign;
  UncertaintySpec uncertainty;
  std::filesystem::path base_dir;  ///< folder of the scene file: relative paths start there
  std::string resolved_json;       ///< the scene as run (overrides applied, comments stripped)
  /// JSON pointers of the settings with an automatic default that the scene (or a --set) gave
  /// itself (summary.json run.time_stepping.auto says which settings took the default).
  std::vector<std::string> given_settings;
  bool gave(const std::string& pointer) const {
    return std::find(given_settings.begin(), given_settings.end(), pointer) != given_settings.end();
  }
};

/// Reads a scene file (// and /* */ comments allowed), applies "key.path=value" overrides, and
/// validates everything. Throws InputError naming the JSON pointer, the value and what is allowed.
Scene load_scene_file(const std::filesystem::path& path,
                      const std::vector<std::string>& overrides = {});
/// Same, from text; relative file names in it (bed.file) start at base_dir.
Scene load_scene_text(const std::string& text, const std::vector<std::string>& overrides = {},
                      const std::filesystem::path& base_dir = ".");

/// Initial stones of the scene's release preset (ids 0..N-1 in class order); with a campaign,
/// every throw's stones in the order thrown (campaign_plan).
std::vector<coupling::StoneInit> make_stones(const Scene& s);

/// A campaign expanded into its throws: throw k is the scene's release at the throw's position
/// (and load), seeded per throw, opening at start_time + k x interval; its stones are
/// stones[first, first + count).
struct CampaignPlan {
  struct Throw {
    double x = 0.0, y = 0.0;  ///< release position [m]
    double open_time = 0.0;   ///< first release of the throw [s]
    double load_mass = 0.0;   ///< mass of its stones [kg]
    std::size_t first = 0, count = 0;
  };
  std::vector<Throw> throws;
  double interval = 0.0;  ///< [s] between openings (as given or auto)
  bool interval_auto = false;
  double first_throw_span = 0.0;  ///< auto: first release to last landing of throw 0, fast tier [s]
  std::vector<coupling::StoneInit> stones;
};
/// Bulk volume [m^3] of a barge load of `mass` [kg] of the scene's gradation at the release's
/// porosity (volume-weighted rock density).
double barge_load_volume(const Scene& s, double mass);
/// Throws InputError naming the campaign key of a throw whose release does not fit (a barge
/// track leaving the domain, a load larger than the hold).
CampaignPlan campaign_plan(const Scene& s);
/// The one-way model and run controls of the scene.
coupling::OneWayModel make_one_way_model(const Scene& s);
coupling::RunControls make_run_controls(const Scene& s);
/// What fluid.coupling resolves to for these stones. two_way: requested, or "auto" and the
/// cloud/plume criterion (coupling/fidelity.hpp) finds that collective effects change a class's
/// drift by more than its tolerance, and two-way can run (a bounded domain, a grid box of at
/// least 1.5 auto cells along each side). fallback: auto wanted two-way but cannot, and why.
struct CouplingDecision {
  bool two_way = false;
  std::string reason;    ///< two_way: "requested" or "auto: <the criterion's figures>"
  std::string fallback;  ///< auto and one-way runs although the criterion asks for two-way
};
CouplingDecision decide_coupling(const Scene& s, const std::vector<coupling::StoneInit>& stones);
/// decide_coupling(s, stones).two_way.
bool wants_two_way(const Scene& s, const std::vector<coupling::StoneInit>& stones);
/// The grid and coupling of a two-way run (enabled = wants_two_way). Grid box: the stone domain
/// (x, y) from the lowest bed point under it to the surface. Cell size "auto":
///   h = max(2 d50, (V_box / 60000)^(1/3)),  d50 = median stone diameter,
/// the study's cells of 2-3 diameters (Zhou et al. 2010), and at most ~60,000 cells so that a paper
/// sample runs in about a minute on two cores. Throws InputError (naming the key) for a domain
/// without bounds or a cell size that leaves fewer than 2 cells along a direction.
coupling::TwoWaySetup make_two_way_setup(const Scene& s,
                                         const std::vector<coupling::StoneInit>& stones);
/// The contact setup of the run loop: disabled for "contact": {"model": "none"}, and for "auto"
/// when the scene has fewer than two stones (stone_count: the stones make_stones gave).
coupling::ContactSetup make_contact_setup(const Scene& s, std::size_t stone_count);
/// The turbulent dispersion of /current/turbulence for these stones (coupling/turbulence/
/// dispersion.hpp), to install with Simulation::add_flow_perturbation; null for "none"
/// and dry runs.
std::shared_ptr<coupling::FlowPerturbation> make_flow_perturbation(
    const Scene& s, const std::vector<coupling::StoneInit>& stones);

}  // namespace riprap::scene
