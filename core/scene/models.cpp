// Scene -> the models and controls the run loop takes.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "coupling/turbulence/dispersion.hpp"
#include "coupling/turbulence/nezu_nakagawa.hpp"
#include "coupling/turbulence/subgrid.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {

coupling::OneWayModel make_one_way_model(const Scene& s) {
  coupling::OneWayModel m;
  m.gravity = s.gravity;
  m.water = s.water;
  m.current = s.water.present ? fluid::Current(s.current, s.water.depth)
                              : fluid::Current(fluid::CurrentSpec{}, 1.0);
  m.drag = s.fluid.drag;
  m.added_mass = s.fluid.added_mass;
  m.relaxation_fraction = s.time.relaxation_fraction;
  m.max_step = s.time.max_step;
  m.domain = s.domain;
  m.bed_z = 0.0;
  m.bed = s.bed.surface;
  if (s.water.present && s.bed_layer && s.current.profile == fluid::ProfileKind::uniform &&
      s.current.mean_speed > 0.0) {
    fluid::CurrentSpec bed = s.current;
    bed.profile = fluid::ProfileKind::log;
    m.bed_layer = fluid::Current(bed, s.water.depth);
    m.bed_layer_mean = coupling::bed_layer_depth_mean(m);
  }
  return m;
}

std::shared_ptr<coupling::FlowPerturbation> make_flow_perturbation(
    const Scene& s, const std::vector<coupling::StoneInit>& stones) {
  if (!s.water.present || !s.turbulence.enabled()) return nullptr;
  const fluid::Current current(s.current, s.water.depth);
  std::shared_ptr<const coupling::turbulence::TurbulenceStatistics> stats =
      coupling::turbulence::make_statistics(s.turbulence, s.water.depth, current.depth_mean(),
                                            s.current.bed_roughness);
  // Two-way: the walk carries the sub-grid part only (coupling/turbulence/subgrid.hpp; the
  // grid's mixing-length closure resolves no channel turbulence, k_resolved = 0).
  if (wants_two_way(s, stones))
    stats = std::make_shared<coupling::turbulence::SubgridTurbulence>(std::move(stats));
  std::vector<std::int64_t> ids;
  ids.reserve(stones.size());
  for (const auto& st : stones) ids.push_back(st.id);
  return std::make_shared<coupling::turbulence::TurbulentDispersion>(
      coupling::turbulence::StochasticVelocity(std::move(stats), s.seed, s.current.direction_deg,
                                               s.turbulence.time_step),
      ids, s.bed.surface, s.water.depth);
}

coupling::RunControls make_run_controls(const Scene& s) {
  coupling::RunControls rc;
  rc.auto_end = s.time.auto_end;
  rc.end_time = s.time.end;
  rc.frame_interval = 1.0 / s.output.frames_per_second;
  rc.outer_step = s.time.outer_step;
  return rc;
}

coupling::ContactSetup make_contact_setup(const Scene& s, std::size_t stone_count) {
  coupling::ContactSetup c;
  c.enabled = s.contact.enabled && (!s.contact.automatic || stone_count >= 2);
  c.spec = s.contact.dem;
  // The DEM's skin and cell size from the largest stone the gradation can give (the upper end of
  // the curve, the largest table class), not the largest one drawn: a campaign's later throw with
  // a larger stone then changes nothing in the throws before it (docs/planning.md).
  double d_bound = s.stones.continuous() ? s.stones.gradation.curve.d_max() : 0.0;
  for (const GradationClass& k : s.stones.classes) d_bound = std::max(d_bound, k.diameter);
  if (std::isfinite(d_bound)) c.spec.r_bound = 0.5 * d_bound;
  return c;
}

}  // namespace riprap::scene

namespace riprap::scene {

namespace {

// The grid box of a two-way run: the stone domain (x, y) from the lowest bed point under it to
// the surface, and its cell size (scene.hpp). Empty string: it fits; otherwise why not.
struct GridBox {
  Vec3 origin = Vec3::Zero(), length = Vec3::Zero();
  double h = 0.0;
};

bool bounded(const coupling::Box2& dom) {
  return dom.x1 - dom.x0 < 1e6 && dom.y1 - dom.y0 < 1e6;
}

GridBox grid_box(const Scene& s, const std::vector<coupling::StoneInit>& stones) {
  const coupling::Box2& dom = s.domain;
  // lowest bed point under the box (a slope or heightmap may go below z = 0)
  double z_low = 0.0;
  for (int i = 0; i <= 64; ++i)
    for (int j = 0; j <= 64; ++j) {
      const double x = dom.x0 + (dom.x1 - dom.x0) * i / 64.0;
      const double y = dom.y0 + (dom.y1 - dom.y0) * j / 64.0;
      z_low = std::min(z_low, s.bed.surface.height(x, y));
    }
  GridBox g;
  g.origin = Vec3(dom.x0, dom.y0, z_low);
  g.length = Vec3(dom.x1 - dom.x0, dom.y1 - dom.y0, s.water.depth - z_low);
  g.h = s.fluid.cell_size;
  if (g.h <= 0.0) {  // auto (scene.hpp)
    std::vector<double> d;
    for (const auto& st : stones) d.push_back(st.diameter);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    const double d50 = d[d.size() / 2];
    g.h = std::max(2.0 * d50, std::cbrt(g.length.x() * g.length.y() * g.length.z() / 60000.0));
  }
  return g;
}

bool too_few_cells(const GridBox& g) {
  for (int a = 0; a < 3; ++a)
    if (g.length[a] / g.h < 1.5) return true;
  return false;
}

}  // namespace

CouplingDecision decide_coupling(const Scene& s, const std::vector<coupling::StoneInit>& stones) {
  CouplingDecision d;
  if (!s.water.present || stones.empty()) return d;
  if (s.fluid.coupling == coupling::CouplingRequest::two_way) return {true, "requested", ""};
  if (s.fluid.coupling == coupling::CouplingRequest::one_way) return d;
  // auto: the cloud/plume criterion of the fidelity verdict (coupling/fidelity.hpp)
  const coupling::OneWayModel m = make_one_way_model(s);
  std::vector<double> w_s(stones.size());
  for (std::size_t i = 0; i < stones.size(); ++i) {
    const double dia = stones[i].diameter;
    w_s[i] = coupling::terminal_speed(m, {dia, stones[i].density * sphere_volume(dia)});
  }
  coupling::FidelityInput in;
  in.request = s.fluid.coupling;
  in.depth = s.water.depth;
  in.water_density = s.water.density;
  in.gravity = s.gravity.norm();
  const coupling::FidelityChoice c = coupling::choose_fidelity(in, stones, w_s);
  if (c.recommended != "two_way") return d;
  const std::string why =
      fmt::format("the criterion's largest drift change {:.2f} is above its tolerance {:.2f}",
                  c.max_drift_change, c.tolerance);
  // Where two-way cannot run, auto falls back to one-way and says why. Two-way's other refusals
  // are bad values the user typed (an explicit /fluid/cell_size too coarse for the box, bad
  // /fluid keys): those stay errors, as with two_way requested.
  if (!bounded(s.domain)) {
    d.fallback = why +
                 ", but the domain is unbounded (/domain without \"x\": [x0, x1], "
                 "\"y\": [y0, y1]) and two-way needs it for its grid box";
    return d;
  }
  const GridBox g = grid_box(s, stones);
  if (s.fluid.cell_size <= 0.0 && too_few_cells(g)) {
    d.fallback = fmt::format(
        "{}, but the grid box ({:.3g} x {:.3g} x {:.3g} m) is less than 1.5 cells of {:.3g} m "
        "(the auto cell size, 2 d50) along one side: too small for a grid",
        why, g.length.x(), g.length.y(), g.length.z(), g.h);
    return d;
  }
  return {true, "auto: " + why, ""};
}

bool wants_two_way(const Scene& s, const std::vector<coupling::StoneInit>& stones) {
  return decide_coupling(s, stones).two_way;
}

coupling::TwoWaySetup make_two_way_setup(const Scene& s,
                                         const std::vector<coupling::StoneInit>& stones) {
  coupling::TwoWaySetup tw;
  tw.enabled = wants_two_way(s, stones);
  if (!tw.enabled) return tw;
  const coupling::Box2& dom = s.domain;
  if (!bounded(dom))
    throw InputError("/domain", "unbounded",
                     "two-way coupling needs a bounded domain (\"x\": [x0, x1], \"y\": [y0, y1]) "
                     "for its grid box");
  const GridBox gb = grid_box(s, stones);
  const double h = gb.h;
  const Vec3 length = gb.length;
  if (too_few_cells(gb))
    throw InputError("/fluid/cell_size", std::to_string(h) + " m",
                     "a cell size that gives at least 2 cells along x, y and the depth");
  fluid::FluidSpec& fs = tw.fluid;
  fs.grid.origin = gb.origin;
  fs.grid.length = length;
  fs.grid.cell_size = h;
  fs.density = s.water.density;
  fs.kinematic_viscosity = s.water.viscosity;
  fs.model = s.fluid.model;
  fs.current = s.current;
  // The side faces follow the current's direction: inflow (the current's profile) through the
  // upstream faces, outflow (fixed pressure) through the downstream ones, slip where the current
  // runs along the face; slip surface, the bed a rough wall (log law over the current's k_s).
  // Still water keeps the x_min inlet (at zero speed) and the x_max outlet.
  const double dir = s.current.direction_deg * kPi / 180.0;
  const double dxy[2] = {std::cos(dir), std::sin(dir)};
  for (int a = 0; a < 2; ++a) {
    const double c = std::abs(dxy[a]) < 1e-9 ? 0.0 : dxy[a];
    using fluid::BcType;
    fs.boundary.face[2 * a] = fluid::FaceBc{c > 0.0   ? BcType::inlet
                                            : c < 0.0 ? BcType::outlet
                                                      : BcType::slip};
    fs.boundary.face[2 * a + 1] = fluid::FaceBc{c > 0.0   ? BcType::outlet
                                                : c < 0.0 ? BcType::inlet
                                                          : BcType::slip};
  }
  // turb (issue 13): with /current/turbulence the grid runs the channel's eddy viscosity
  // kappa u* z (1 - z/H) with the walk's u*, the walk its sub-grid part
  // (coupling/turbulence/subgrid.hpp).
  if (s.turbulence.enabled()) {
    fs.eddy_viscosity = fluid::EddyViscosity::channel;
    fs.friction_velocity = s.turbulence.friction_velocity > 0.0
                               ? s.turbulence.friction_velocity
                               : coupling::turbulence::log_law_friction_velocity(
                                     fluid::Current(s.current, s.water.depth).depth_mean(),
                                     s.water.depth, s.current.bed_roughness);
  }
  fs.boundary.face[4] = fluid::FaceBc{fluid::BcType::wall_function};
  fs.boundary.face[4].roughness = s.current.bed_roughness;
  fs.time.dt_max = s.fluid.dt_max;
  tw.map.mode = s.fluid.mapping;
  tw.map.kernel_width = s.fluid.kernel_width;
  tw.map.alpha_min = s.fluid.alpha_min;
  tw.correction = s.fluid.slip_correction;
  return tw;
}

}  // namespace riprap::scene
