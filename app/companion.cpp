// The one-way companion of a two-way run (companion.hpp).
#include "app/companion.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "common/timer.hpp"

namespace riprap::app {
namespace {

/// Mean landing point and settling time per size class of the stones that reached the bed (the
/// settling time of summary.json: landing minus water entry).
struct ClassLanding {
  std::vector<Vec3> point;
  std::vector<double> settling;
  std::vector<std::size_t> n;
};

ClassLanding class_landing(const coupling::RunView& run) {
  ClassLanding c;
  const auto& p = run.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const coupling::StoneTrack& tr = run.tracks()[i];
    if (!tr.reached_bed || !tr.entered) continue;
    const auto k = static_cast<std::size_t>(p.cls[i]);
    if (k >= c.n.size()) {
      c.point.resize(k + 1, Vec3::Zero());
      c.settling.resize(k + 1, 0.0);
      c.n.resize(k + 1, 0);
    }
    c.point[k] += tr.landing_point;
    c.settling[k] += tr.landing_time - tr.entry_time;
    ++c.n[k];
  }
  for (std::size_t k = 0; k < c.n.size(); ++k)
    if (c.n[k] > 0) {
      c.point[k] /= static_cast<double>(c.n[k]);
      c.settling[k] /= static_cast<double>(c.n[k]);
    }
  return c;
}

}  // namespace

OneWayCompanion::OneWayCompanion(std::unique_ptr<coupling::Simulation> sim)
    : sim_(std::move(sim)), thread_([this] {
        const double t0 = riprap::wall_seconds();
        try {
          while (!sim_->finished() && !stop_.load(std::memory_order_relaxed)) sim_->advance_frame();
        } catch (...) {
          error_ = std::current_exception();
        }
        wall_ = riprap::wall_seconds() - t0;
      }) {}

OneWayCompanion::~OneWayCompanion() {
  stop_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

const coupling::Simulation& OneWayCompanion::finish() {
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
  return *sim_;
}

io::OrderedJson landing_shift(const coupling::RunView& two, const coupling::RunView& one,
                              std::string& sentence) {
  const ClassLanding a = class_landing(two), b = class_landing(one);
  io::OrderedJson classes = io::OrderedJson::array();
  double lo = 1e300, hi = -1e300, slo = 1e300, shi = -1e300;
  for (std::size_t k = 0; k < std::max(a.n.size(), b.n.size()); ++k) {
    const bool ha = k < a.n.size() && a.n[k] > 0, hb = k < b.n.size() && b.n[k] > 0;
    io::OrderedJson c;
    c["class"] = k;
    c["landed_two_way"] = ha ? a.n[k] : 0;
    c["landed_one_way"] = hb ? b.n[k] : 0;
    const auto xy = [](const Vec3& v) { return io::OrderedJson::array({v.x(), v.y()}); };
    c["mean_landing_point_two_way"] = ha ? xy(a.point[k]) : io::OrderedJson(nullptr);
    c["mean_landing_point_one_way"] = hb ? xy(b.point[k]) : io::OrderedJson(nullptr);
    c["mean_settling_time_two_way"] = ha ? io::OrderedJson(a.settling[k]) : nullptr;
    c["mean_settling_time_one_way"] = hb ? io::OrderedJson(b.settling[k]) : nullptr;
    if (ha && hb) {
      const Vec3 d = a.point[k] - b.point[k];
      const double dist = std::hypot(d.x(), d.y()), ds = a.settling[k] - b.settling[k];
      c["landing_shift"] = xy(d);
      c["landing_shift_m"] = dist;
      c["settling_time_shift"] = ds;
      lo = std::min(lo, dist);
      hi = std::max(hi, dist);
      slo = std::min(slo, ds);
      shi = std::max(shi, ds);
    } else {
      c["landing_shift"] = nullptr;
      c["landing_shift_m"] = nullptr;
      c["settling_time_shift"] = nullptr;
    }
    classes.push_back(std::move(c));
  }
  if (hi >= lo)
    sentence = fmt::format(
        "; against its one-way companion (the same stones in the prescribed current) the mean "
        "landing point of a class moves by {:.3g}-{:.3g} m and its mean settling time by "
        "{:+.3g} to {:+.3g} s (summary.json landing_shift)",
        lo, hi, slo, shi);
  io::OrderedJson j;
  j["against"] = "one_way";
  j["description"] =
      "per size class: mean landing point (x, y) [m] and mean settling time (landing minus water "
      "entry) [s] of the stones that reached the bed, this two-way run and a one-way run of the "
      "same scene; shifts are two-way minus one-way";
  j["classes"] = std::move(classes);
  return j;
}

}  // namespace riprap::app
