// The coupled step of two_way.hpp.
#include "coupling/two_way.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "coupling/events.hpp"
#include "coupling/joins.hpp"
#include "coupling/run_state.hpp"
#include "dem/advance.hpp"

namespace riprap::coupling {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// R(Re_sigma) of the regularised Oseenlet (research note 2.2 table; -> 0.532 Re for Re << 1,
// -> 1 for Re >> 1), interpolated in log Re.
double oseen_factor(double re) {
  static constexpr double kRe[] = {1.0, 3.0, 10.0, 30.0, 100.0, 1000.0};
  static constexpr double kR[] = {0.36, 0.64, 0.86, 0.95, 0.98, 1.0};
  if (!(re > 0.0)) return 0.0;
  if (re <= 1.0) return std::min(0.36, 0.532 * re);
  if (re >= 1000.0) return 1.0;
  int k = 0;
  while (re > kRe[k + 1]) ++k;
  const double s = std::log(re / kRe[k]) / std::log(kRe[k + 1] / kRe[k]);
  return kR[k] + s * (kR[k + 1] - kR[k]);
}

void add_stats(dem::AdvanceStats& sum, const dem::AdvanceStats& s) {
  sum.contact_substeps += s.contact_substeps;
  sum.free_substeps += s.free_substeps;
  sum.particle_steps += s.particle_steps;
  sum.load_evaluations += s.load_evaluations;
  if (s.dt_max > 0.0) {
    sum.dt_min = sum.dt_max > 0.0 ? std::min(sum.dt_min, s.dt_min) : s.dt_min;
    sum.dt_max = std::max(sum.dt_max, s.dt_max);
  }
  sum.chunks += s.chunks;
  sum.contact_mode = std::max(sum.contact_mode, s.contact_mode);
  sum.free_mode = s.free_mode;
  sum.max_contacts = std::max(sum.max_contacts, s.max_contacts);
  sum.contacts = s.contacts;
  sum.fallbacks += s.fallbacks;
  sum.rebuilds += s.rebuilds;
  sum.sleeps += s.sleeps;
  sum.wakes += s.wakes;
  sum.sleeping = s.sleeping;
}

// turb (issue 13): the grid as a FlowSource, the flow a stone of this step's mapping row sees.
// A stone without a row (a joiner flying alone to the step's end before it is mapped, joins.hpp)
// sees the grid at its centre through the weights it would have there.
class GridSource final : public FlowSource {
 public:
  GridSource(const GridFlow& flow, const SolidMap& map, const std::vector<std::int32_t>& row,
             const fluid::Grid& grid, const MapSpec& spec, const std::vector<double>& diameter)
      : flow_(flow), map_(map), row_(row), grid_(grid), spec_(spec), diameter_(diameter) {}
  FlowSample sample(std::size_t stone, const Vec3& x, double /*t*/) const override {
    if (stone < row_.size() && row_[stone] >= 0)
      return flow_.sample(map_, static_cast<std::size_t>(row_[stone]));
    return flow_.sample_at(grid_, spec_, x, diameter_[stone]);
  }

 private:
  const GridFlow& flow_;
  const SolidMap& map_;
  const std::vector<std::int32_t>& row_;
  const fluid::Grid& grid_;
  const MapSpec& spec_;
  const std::vector<double>& diameter_;
};

}  // namespace

void TwoWayCoupler::set_flow_perturbation(std::shared_ptr<FlowPerturbation> perturbation) {
  perturbation_ = std::move(perturbation);
  source_ = std::make_shared<GridSource>(flow_, map_, row_, solver_->grid(), setup_.map, diameter_);
  if (perturbation_) source_ = std::make_shared<PerturbedFlow>(source_, perturbation_);
}

TwoWayCoupler::TwoWayCoupler(const TwoWaySetup& setup, const OneWayModel& model) : setup_(setup) {
  fluid::FluidSpec& fs = setup_.fluid;
  fs.ddt_fluid_fraction = true;  // continuity with d(alpha_f)/dt (CFDEM useDDTvoidfraction)
  solver_ = std::make_unique<fluid::FluidSolver>(fs);
  const fluid::Grid& g = solver_->grid();
  for (int a = 0; a < 3; ++a)
    if (g.n[a] < 2)
      throw InputError("/fluid/cell_size", std::to_string(fs.grid.cell_size),
                       "at least 2 cells along every direction of the grid box");
  load_params_.gravity = model.gravity;
  load_params_.density = model.water.density;
  load_params_.viscosity = model.water.viscosity;
  load_params_.drag = model.drag;
  load_params_.added_mass = model.added_mass;
  load_params_.form = fs.model == fluid::CouplingModel::A ? LoadForm::model_a : LoadForm::model_b;
  solver_->set_velocity([&](const Vec3& x) { return current_velocity(model, x, 0.0); });
  const std::size_t nc = g.cell_count();
  k_stone_.assign(nc, 0.0);
  k_bed_.assign(nc, 0.0);
  rest_.assign(nc, Vec3::Zero());
  // Cells whose centre lies below the bed (a slope or a heightmap under the box) are solid.
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 c = g.cell_centre(i, j, k);
        if (c.z() < model.bed.height(c.x(), c.y())) {
          k_bed_[g.cell_index(i, j, k)] = setup_.bed_solid_k;
          ++totals_.bed_solid_cells;
        }
      }
  // wall layer below the first cell centres (two_way.hpp): a wall-function bed over a flat bed
  // at the grid's bottom face
  const fluid::FaceBc& bed = fs.boundary.face[4];
  bool flat = totals_.bed_solid_cells == 0;
  for (int k = 0; k <= 8 && flat; ++k)
    for (int j = 0; j <= 8 && flat; ++j) {
      const double x = g.origin.x() + g.n[0] * g.h[0] * k / 8.0;
      const double y = g.origin.y() + g.n[1] * g.h[1] * j / 8.0;
      flat = std::abs(model.bed.height(x, y) - g.origin.z()) < 1e-9 * (1.0 + g.h[2]);
    }
  if (bed.type == fluid::BcType::wall_function && flat) wall_z0_ = bed.roughness / 30.0;
  flow_.update(*solver_, 0.0);
  t_ = 0.0;
  set_flow_perturbation(nullptr);
}

void TwoWayCoupler::record_flow_frame() {
  flow_frames_.push_back(fluid::snapshot(*solver_));
}

const fluid::FlowSnapshot* TwoWayCoupler::flow_frame(std::size_t k) const {
  if (k < flow_base_ || k >= flow_frames_recorded()) return nullptr;
  return &flow_frames_[k - flow_base_];
}

void TwoWayCoupler::release_flow_frames(std::size_t k) {
  const std::size_t n = flow_frames_recorded();
  if (n == 0) return;
  const std::size_t keep_from = std::min(k, n - 1);  // the latest stays
  if (keep_from <= flow_base_) return;
  flow_frames_.erase(flow_frames_.begin(),
                     flow_frames_.begin() + static_cast<std::ptrdiff_t>(keep_from - flow_base_));
  flow_base_ = keep_from;
}

dem::AdvanceStats TwoWayCoupler::advance(CoupledRun& r, double t1) {
  dem::AdvanceStats sum;
  const OneWayModel& m = r.model;
  dem::Particles& p = r.state.particles;
  std::vector<StoneTrack>& tracks = r.state.tracks;
  const double eps = 1e-12 * std::max(1.0, t1);
  diameter_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) diameter_[i] = 2.0 * p.radius[i];
  std::vector<std::uint32_t> cand;
  while (t_ < t1 - eps) {
    // Equal steps to t1: a short last step before it would make the adaptive step crawl.
    const double span = t1 - t_;
    const double dt = span / std::ceil(span / solver_->next_dt() * (1.0 - 1e-9));
    const double t_end = t_ + dt;
    // Joins: a stone enters the DEM at its release under water or its exact water entry (it
    // falls ballistically through the air, as in contact_run.cpp). One due at the step's start
    // joins now and is mapped with the others; one due inside the step joins there in the DEM
    // part of the step (coupled_step): the fluid step is never cut for a join.
    cand.clear();
    for (std::size_t i = 0; i < p.size(); ++i) {
      StoneTrack& tr = tracks[i];
      if (!release_for_join(r.state, m, i, t_, eps)) continue;  // joined already
      if (tr.status == StoneStatus::moving && r.state.join_time[i] <= t_ + eps) {
        // placed on its ballistic path at the step boundary (exact in air)
        const double s = t_ - r.state.join_time[i];
        p.x[i] = r.state.join_x[i] + s * r.state.join_v[i] + 0.5 * s * s * m.gravity;
        p.v[i] = r.state.join_v[i] + s * m.gravity;
        p.active[i] = 1;
        entered_.push_back(static_cast<std::uint32_t>(i));
        tr.submerged = true;
        record_entry(tr, r.state.join_x[i], r.state.join_v[i], r.state.join_time[i]);
      } else {
        if (r.state.join_time[i] < t_end - eps) cand.push_back(static_cast<std::uint32_t>(i));
        if (tr.status == StoneStatus::moving) place_in_air(r.state, m.gravity, i, t_);
      }
    }
    coupled_step(r, dt, cand, sum);
    t_ += dt;
    r.state.dem.t = t_;
    update_events(m.domain, p, r.state.dem, tracks, r.state.rest_speed, t_);
  }
  return sum;
}

void TwoWayCoupler::join_inside(CoupledRun& r, std::uint32_t i, double t_entry) {
  StoneTrack& tr = r.state.tracks[i];
  if (tr.status == StoneStatus::pending) tr.status = StoneStatus::moving;
  tr.submerged = true;
  r.state.particles.active[i] = 1;
  entered_.push_back(i);  // mapped from the next step on, as a joiner (map_solids)
  record_entry(tr, r.state.join_x[i], r.state.join_v[i], t_entry);
}

void TwoWayCoupler::set_join_flow(const dem::Particles& p, std::uint32_t i, double t_entry) {
  if (join_flow_.size() < p.size()) join_flow_.resize(p.size());
  source_->begin_step(i, p.x[i], p.v[i], t_entry);  // turb: the perturbation's state (if any)
  FlowSample f = source_->sample(i, p.x[i], t_entry);
  wall_layer(p.x[i], f);
  join_flow_[i] = f;
}

void TwoWayCoupler::dem_with_joins(CoupledRun& r, double dt, std::vector<std::uint32_t>& cand,
                                   dem::AdvanceStats& sum) {
  dem::Particles& p = r.state.particles;
  dem::DemState& st = r.state.dem;
  const double t0 = t_, t_end = t0 + dt, eps = 1e-12 * std::max(1.0, t_end);
  joined_.assign(p.size(), 0);
  const Vec3 g = load_params_.gravity;
  // Loads: a mapped stone's frozen load of step 3; a stone that joined inside this step has no
  // row yet (the fluid takes it from the next step on): the grid's flow at its entry point
  // (GridSource samples an unmapped stone at its centre), frozen over the rest of the step like
  // the others', with the drag at its own slip (no self-disturbance in the grid to correct).
  auto loads = [&](std::size_t i, const Vec3&, const Vec3& v, double) {
    if (row_[i] >= 0) return load_[i].load;
    if (joined_[i]) return fluid_load(load_params_, diameter_[i], p.mass[i], join_flow_[i], v).load;
    dem::ParticleLoad l;
    l.force = p.mass[i] * g;
    return l;
  };
  const FlyAlone fly = [&](std::uint32_t i, double t_entry, double span, dem::AdvanceStats& s) {
    set_join_flow(p, i, t_entry);
    joined_[i] = 1;
    return dem::fly_alone(r.dem, st, p, i, t_entry, span, loads, s);
  };
  std::vector<std::uint32_t> early;
  double t = t0;
  for (;;) {
    // a stone the last part was cut for joins at its entry, exactly
    for (const auto i : cand)
      if (p.active[i] == 0 && r.state.join_time[i] <= t + eps) {
        p.x[i] = r.state.join_x[i];
        p.v[i] = r.state.join_v[i];
        set_join_flow(p, i, t);
        joined_[i] = 1;
        join_inside(r, i, r.state.join_time[i]);
      }
    std::erase_if(cand, [&](std::uint32_t i) { return p.active[i] != 0; });
    if (!(t < t_end - eps)) break;
    // joins.hpp: one that nothing can meet before t_end flies alone to it and joins there
    dem::AdvanceStats pre;
    const double t_next = plan_joins(r.state, r.dem, g.norm(), t, t_end, cand, early, pre, fly);
    bool any_active = false;
    for (std::size_t i = 0; i < p.size() && !any_active; ++i) any_active = p.active[i] != 0;
    const double h = t == t0 && t_next >= t_end ? dt : t_next - t;  // no cut: dt itself
    if (any_active) {
      add_stats(sum, dem::advance(r.dem, st, p, h, loads));
    } else {
      st.t += h;
    }
    sum.free_substeps += pre.free_substeps;
    sum.particle_steps += pre.particle_steps;
    for (const auto i : early) join_inside(r, i, r.state.join_time[i]);
    t = t_next;
  }
}

// One coupled step; the numbers are those of two_way.hpp.
void TwoWayCoupler::coupled_step(CoupledRun& r, double dt, std::vector<std::uint32_t>& cand,
                                 dem::AdvanceStats& sum) {
  dem::Particles& p = r.state.particles;
  const auto t0 = std::chrono::steady_clock::now();
  // 1. solids to the grid, drag coefficients at the slip of the step start
  map_solids(r);
  // 2. fluid step with the implicit exchange and the explicit rest of the last step
  set_fluid_sources(dt);
  const fluid::StepStats fs = solver_->step(dt);
  Vec3 explicit_part;
  measured_exchange(dt, step_implicit_, explicit_part);
  if (pending_) {  // the audit of the previous step is complete with this explicit part
    audit_s_ = pending_s_;
    audit_f_ = pending_i_ + explicit_part;
    if (pending_scale_ > 0.0) {
      totals_.audit_max =
          std::max(totals_.audit_max, (audit_s_ + audit_f_).norm() / pending_scale_);
      ++totals_.audited_steps;
    }
  }
  flow_.update(*solver_, dt);
  totals_.wall_fluid += seconds_since(t0);
  ++totals_.fluid_steps;
  totals_.dt_min = totals_.fluid_steps == 1 ? dt : std::min(totals_.dt_min, dt);
  totals_.dt_max = std::max(totals_.dt_max, dt);
  totals_.pressure_iterations += fs.pressure_iterations;
  // 3. the flow at each stone, one sampling call; loads frozen over the step
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (row_[i] < 0) continue;
    const std::size_t k = static_cast<std::size_t>(row_[i]);
    FlowSample f = source_->sample(i, p.x[i], t_);  // turb: grid (+ perturbation)
    f.velocity -= correction_[i];  // the undisturbed-velocity correction of step 1 (if on)
    wall_layer(p.x[i], f);
    f = seen_flow(r, i, f, dt);
    StoneLoad l = fluid_load(load_params_, 2.0 * p.radius[i], p.mass[i], f, p.v[i]);
    l.load.drag_coeff = beta_[i];
    load_[i] = l;
    u_int_[i] = flow_.interior_velocity(map_, k);
  }
  // 4. DEM sub-steps over the fluid step, accumulating what the loads gave
  const auto t1 = std::chrono::steady_clock::now();
  dem::DemState& st = r.state.dem;
  st.resize(p);
  st.load_impulse.assign(p.size(), Vec3::Zero());
  st.load_time.assign(p.size(), 0.0);
  dem_with_joins(r, dt, cand, sum);
  totals_.wall_dem += seconds_since(t1);
  // 5. what the stones received goes back to the fluid
  exchange_bookkeeping(r, dt);
  st.load_impulse.clear();
  st.load_time.clear();
}

void TwoWayCoupler::map_solids(CoupledRun& r) {
  const dem::Particles& p = r.state.particles;
  const fluid::Grid& g = solver_->grid();
  const std::size_t n = p.size();
  map_.reset(g);
  row_.assign(n, -1);
  beta_.assign(n, 0.0);
  load_.resize(n);
  u_int_.assign(n, Vec3::Zero());
  correction_.assign(n, Vec3::Zero());
  force_.assign(n, Vec3::Zero());
  seen_.resize(n);
  tau_.resize(n, -1.0);
  asleep_.assign(n, 0);
  const dem::DemState& st = r.state.dem;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.active[i] == 0) continue;
    asleep_[i] = i < st.sleeping.size() && st.sleeping[i] != 0;
    const double d = 2.0 * p.radius[i];
    row_[i] = static_cast<std::int32_t>(map_.add(g, setup_.map, p.x[i], d, sphere_volume(d)));
  }
  map_.finish(g, setup_.map);
  // Stones that joined at this step's start were not mapped before: their volume appears in
  // the grid at once. It is no displacement flow: a stone released under water was displacing
  // that water already (in the hold or the grab, outside the DEM), and the water a stone
  // displaces as it crosses the surface raises the free surface, which the rigid lid cannot. As
  // a continuity source d(alpha_f)/dt (eq. 2 of piso.hpp) it would act over one step, often a
  // short one cut at the join, so its pressure pulse grows as 1 / dt and kicks the joining
  // stone and its neighbours through -V grad p and added mass (barge preset: 0.8 m/s in one
  // 0.45 ms step). So the step's previous fluid fraction holds them too: alpha_f changes only
  // where stones move. (The first step has no previous alpha: the solver takes alpha itself.)
  if (!entered_.empty() && totals_.fluid_steps > 0) {
    fluid::CellSources& s = solver_->sources();
    std::vector<double> prev = s.alpha;  // the last step's alpha_f (set_fluid_sources)
    const double rv = 1.0 / g.cell_volume();
    for (const std::uint32_t i : entered_) {
      if (row_[i] < 0) continue;
      const std::size_t k = static_cast<std::size_t>(row_[i]);
      const double vol = sphere_volume(2.0 * p.radius[i]);
      for (std::uint32_t e = map_.offset[k]; e < map_.offset[k + 1]; ++e)
        prev[map_.entry[e].cell] -= map_.entry[e].w * vol * rv;
    }
    for (double& a : prev) a = std::max(a, setup_.map.alpha_min);  // the map's clamp
    s.alpha_previous = std::move(prev);
  }
  entered_.clear();
  totals_.clamped_cell_steps += static_cast<std::int64_t>(map_.clamped_cells);
  totals_.max_clamped_cells = std::max(totals_.max_clamped_cells, map_.clamped_cells);
  totals_.clamped_volume_max = std::max(totals_.clamped_volume_max, map_.clamped_volume);
  // drag coefficients at the slip of the step start (the flow of the last step at the stone)
  std::fill(k_stone_.begin(), k_stone_.end(), 0.0);
  const double rv = 1.0 / (load_params_.density * g.cell_volume());
  double h2 = 0.0;
  for (int a = 0; a < 3; ++a) h2 += g.h[a] * g.h[a] / 3.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (row_[i] < 0) continue;
    const std::size_t k = static_cast<std::size_t>(row_[i]);
    const double d = 2.0 * p.radius[i];
    // a sleeper's drag coefficient from the flow it has been seeing (filtered)
    FlowSample f = seen_[i];
    source_->begin_step(i, p.x[i], p.v[i], t_);  // turb: renews the perturbation (if any)
    if (!asleep_[i]) {
      f = source_->sample(i, p.x[i], t_);
      wall_layer(p.x[i], f);
    }
    StoneLoad l = fluid_load(load_params_, d, p.mass[i], f, p.v[i]);
    if (!asleep_[i] && setup_.correction == SlipCorrection::oseen) {
      // the stone's own disturbance, taken out along the slip (two_way.hpp, SlipCorrection)
      const Vec3 ur = p.v[i] - f.velocity;
      const double sr = ur.norm();
      if (sr > 0.0) {
        const double sigma = setup_.map.mode == MapMode::kernel ? setup_.map.kernel_width * d : 0.0;
        const double s2 = sigma * sigma + h2 / 12.0;
        const double re = sr * std::sqrt(s2) / load_params_.viscosity;
        const double du = std::min(0.3 * sr, l.load.drag_coeff * oseen_factor(re) /
                                                 (8.0 * kPi * load_params_.density * s2));
        correction_[i] = du * ur / sr;
        f.velocity -= correction_[i];
        l = fluid_load(load_params_, d, p.mass[i], f, p.v[i]);
      }
    }
    load_[i] = l;
    beta_[i] = l.load.drag_coeff;
    for (std::uint32_t e = map_.offset[k]; e < map_.offset[k + 1]; ++e)
      k_stone_[map_.entry[e].cell] += map_.entry[e].w * beta_[i] * rv;
  }
}

void TwoWayCoupler::wall_layer(const Vec3& x, FlowSample& f) const {
  if (!(wall_z0_ > 0.0)) return;
  const fluid::Grid& g = solver_->grid();
  const double zp = 0.5 * g.h[2], z = x.z() - g.origin.z();
  if (!(z < zp)) return;
  const double s = std::max(0.0, std::log(z / wall_z0_)) / std::log(zp / wall_z0_);
  f.velocity.x() *= s;
  f.velocity.y() *= s;
}

FlowSample TwoWayCoupler::seen_flow(const CoupledRun& r, std::size_t i, const FlowSample& f,
                                    double dt) {
  if (!asleep_[i]) return seen_[i] = f;
  if (tau_[i] < 0.0) {  // tau_p = (m + m_a) w_s / (2 W'), two_way.hpp
    const dem::Particles& p = r.state.particles;
    const double d = 2.0 * p.radius[i], vol = sphere_volume(d), rho = load_params_.density;
    const double w_s = terminal_speed(r.model, {d, p.mass[i]});
    const double weight = (p.mass[i] - rho * vol) * load_params_.gravity.norm();
    tau_[i] = weight > 0.0 && w_s > 0.0
                  ? (p.mass[i] + load_params_.added_mass * rho * vol) * w_s / (2.0 * weight)
                  : 0.0;
  }
  const double a = tau_[i] > 0.0 ? -std::expm1(-dt / tau_[i]) : 1.0;
  FlowSample& s = seen_[i];
  s.velocity += a * (f.velocity - s.velocity);
  s.acceleration += a * (f.acceleration - s.acceleration);
  s.pressure_gradient += a * (f.pressure_gradient - s.pressure_gradient);
  s.fluid_fraction += a * (f.fluid_fraction - s.fluid_fraction);
  s.water = f.water;
  return s;
}

void TwoWayCoupler::set_fluid_sources(double dt) {
  const fluid::Grid& g = solver_->grid();
  fluid::CellSources& s = solver_->sources();
  const double rv = 1.0 / (load_params_.density * g.cell_volume() * dt);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t c = g.cell_index(i, j, k);
        const std::array<int, 3> ijk{i, j, k};
        s.alpha[c] = map_.alpha[c];
        s.k_exchange[c] = k_stone_[c] + k_bed_[c];
        s.u_solid[c] = Vec3::Zero();  // U_s enters through the explicit rest (exact split)
        Vec3 f = -rv * rest_[c];
        // A cell on the box boundary along a gives its face-average half to the boundary face,
        // an identity row: the interior face takes all of it, so none is lost.
        for (int a = 0; a < 3; ++a)
          if (ijk[a] == 0 || ijk[a] + 1 == g.n[a]) f[a] *= 2.0;
        s.body_force[c] = f;
      }
  std::fill(rest_.begin(), rest_.end(), Vec3::Zero());
}

void TwoWayCoupler::measured_exchange(double dt, Vec3& implicit_part, Vec3& explicit_part) const {
  const fluid::Grid& g = solver_->grid();
  const fluid::FlowFields& f = solver_->fields();
  const double scale = load_params_.density * g.cell_volume() * dt;
  implicit_part.setZero();
  explicit_part.setZero();
  for (int a = 0; a < 3; ++a) {
    const fluid::Box L = g.lattice(a);
    double im = 0.0, ex = 0.0;
    for (int k = 0; k < L.n[2]; ++k)
      for (int j = 0; j < L.n[1]; ++j)
        for (int i = 0; i < L.n[0]; ++i) {
          const std::array<int, 3> ijk{i, j, k};
          if (ijk[a] == 0 || ijk[a] == g.n[a]) continue;  // boundary faces: identity rows
          const std::ptrdiff_t q = L.id(i, j, k);
          const std::size_t ca = g.cell_index(i, j, k);
          std::array<int, 3> b = ijk;
          b[a] -= 1;
          const std::size_t cb = g.cell_index(b[0], b[1], b[2]);
          const double k_bed = 0.5 * (k_bed_[ca] + k_bed_[cb]);
          im -= (f.k_f[a][q] - k_bed) * f.u[a][q];
          ex += f.src_f[a][q];
        }
    implicit_part[a] = scale * im;
    explicit_part[a] = scale * ex;
  }
}

void TwoWayCoupler::exchange_bookkeeping(CoupledRun& r, double dt) {
  const dem::Particles& p = r.state.particles;
  const dem::DemState& st = r.state.dem;
  Vec3 s_total = Vec3::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (row_[i] < 0) continue;
    const StoneLoad& l = load_[i];
    // exchange impulse: the load's, less the weight-and-pressure part it does not exchange
    const double t_kick = st.load_time[i];
    Vec3 j = st.load_impulse[i] - t_kick * l.held;
    // asleep for the rest of the step: a fixed solid (v = 0, no added-mass reaction)
    const double t_rest = std::max(0.0, dt - t_kick);
    j += t_rest * (l.load.drag_coeff * l.load.fluid_velocity + (l.load.force - l.held));
    s_total += j;
    scale += j.norm();
    force_[i] = j / dt + l.held - p.mass[i] * load_params_.gravity;
    const Vec3 rest = j - beta_[i] * dt * u_int_[i];
    const std::size_t k = static_cast<std::size_t>(row_[i]);
    for (std::uint32_t e = map_.offset[k]; e < map_.offset[k + 1]; ++e)
      rest_[map_.entry[e].cell] += map_.entry[e].w * rest;
  }
  pending_ = true;
  pending_s_ = s_total;
  pending_scale_ = scale;
  pending_i_ = step_implicit_;  // the fluid's implicit share, measured right after its solve
}

}  // namespace riprap::coupling
