// The "campaign" section: a day of throws of the scene's release (docs/scene.md "campaign").
// The section only places the throws; each throw is the scene's release preset moved to the
// throw's position (with its load), and campaign_plan() lays them one after the other in time,
// each opening when the one before has come to rest, so that one run builds the whole layer:
// throw k lands on the deposit of throws 0..k-1, whose resting stones the DEM keeps as the bed
// (asleep, at no cost until a stone of a later throw touches them; dem/advance.hpp "Sleeping").
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "scene/sections.hpp"

namespace riprap::scene {

namespace {

// A plan point [x, y], or none when the key is not given (the caller reports the missing keys
// after reading the given ones, so that an error names the key at fault).
std::optional<std::array<double, 2>> plan_point(const ObjectReader& r, const std::string& key) {
  schema_hint(r.ptr(key), point_schema("a plan point [x, y] [m]"));
  if (!r.given(key)) return std::nullopt;
  const Json& p = r.at(key);
  if (!p.is_array() || p.size() != 2)
    throw InputError(r.ptr(key), render(p), "a plan point [x, y] of two numbers in metres");
  return std::array<double, 2>{read_number(p[0], r.ptr(key) + "/0", limits::coordinate()),
                               read_number(p[1], r.ptr(key) + "/1", limits::coordinate())};
}

std::array<double, 2> required(const ObjectReader& r, const std::string& key,
                               const std::optional<std::array<double, 2>>& p) {
  if (!p) r.missing(key);
  return *p;
}

bool in_domain(const Scene& s, double x, double y) {
  return x >= s.domain.x0 && x <= s.domain.x1 && y >= s.domain.y0 && y <= s.domain.y1;
}

std::string domain_text(const Scene& s) {
  return fmt::format("a release inside the domain x in [{:g}, {:g}], y in [{:g}, {:g}] m",
                     s.domain.x0, s.domain.x1, s.domain.y0, s.domain.y1);
}

void check_point(const Scene& s, const std::string& ptr, double x, double y,
                 const std::string& what = "") {
  if (!in_domain(s, x, y))
    throw InputError(ptr, fmt::format("{}({:g}, {:g})", what, x, y), domain_text(s));
}

// Which pattern reads which key (any other use is an error naming the key).
struct PatternKeys {
  const char* key;
  std::vector<std::string> patterns;
};
const std::vector<PatternKeys>& pattern_keys() {
  static const std::vector<PatternKeys> keys = {
      {"from", {"transect"}},    {"to", {"transect"}},  {"throws", {"transect", "buoy"}},
      {"origin", {"grid"}},      {"spacing", {"grid"}}, {"counts", {"grid"}},
      {"heading_deg", {"grid"}}, {"buoy", {"buoy"}},    {"radius", {"buoy"}},
      {"points", {"list"}}};
  return keys;
}

}  // namespace

void read_campaign(const ObjectReader& top, Scene& s) {
  if (!top.given("campaign")) return;
  std::vector<std::string> allowed = {"pattern", "load_mass", "scatter", "interval"};
  for (const auto& k : pattern_keys()) allowed.emplace_back(k.key);
  const ObjectReader r(top.at("campaign"), top.ptr("campaign"), allowed);
  CampaignSpec& c = s.campaign;
  c.pattern = r.choice("pattern", "transect", {"transect", "grid", "buoy", "list"});
  for (const auto& k : pattern_keys()) {
    if (!r.given(k.key)) continue;
    if (std::find(k.patterns.begin(), k.patterns.end(), c.pattern) != k.patterns.end()) continue;
    std::string with;
    for (const auto& p : k.patterns) with += (with.empty() ? "\"" : ", \"") + p + "\"";
    throw InputError(r.ptr(k.key), render(r.at(k.key)),
                     "not with pattern \"" + c.pattern + "\"; only with " + with);
  }
  if (s.release.preset == Preset::explicit_list)
    throw InputError(r.pointer(), "a campaign with an explicit release",
                     "a release preset (point, bag, grab, side_dump, barge): each throw is the "
                     "preset moved to the throw's position");
  // The keys of every pattern first, so that an error names the key at fault.
  c.scatter = r.number("scatter", 0.0, Range::closed(0.0, 100.0, "m"));
  // "auto": twice the time throw 0 takes from its first release to its last stone on the bed
  // (campaign_plan); or seconds.
  schema_hint(
      r.ptr("interval"),
      {{"anyOf",
        {{{"const", "auto"}}, {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1e5}}}}});
  if (r.given("interval") && !(r.at("interval").is_string() && r.at("interval") == "auto")) {
    c.interval =
        read_number(r.at("interval"), r.ptr("interval"), Range{0.0, 1e5, true, false, "s"});
  }
  if (r.given("load_mass") && s.release.preset != Preset::barge)
    throw InputError(r.ptr("load_mass"), render(r.at("load_mass")),
                     "only with a barge release (other presets repeat the release's load)");
  std::vector<CampaignThrow>& t = c.throws;
  const auto add = [&](double x, double y, const std::string& ptr) {
    CampaignThrow th;
    th.x = th.planned_x = x;
    th.y = th.planned_y = y;
    th.pointer = ptr;
    t.push_back(th);
  };
  if (c.pattern == "transect") {
    // N release points evenly from "from" to "to", both ends included, worked in that order.
    const int n = r.integer("throws", 10, 1, 1000);
    const auto pa = plan_point(r, "from"), pb = plan_point(r, "to");
    const auto a = required(r, "from", pa), b = required(r, "to", pb);
    check_point(s, r.ptr("from"), a[0], a[1]);
    check_point(s, r.ptr("to"), b[0], b[1]);
    for (int k = 0; k < n; ++k) {
      const double f = n > 1 ? double(k) / double(n - 1) : 0.0;
      add(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), r.ptr("throws"));
    }
  } else if (c.pattern == "grid") {
    // nx x ny points, rows along the heading, worked lane by lane with the direction alternating
    // (the vessel turns at the end of each lane).
    const auto po = plan_point(r, "origin"), ps = plan_point(r, "spacing");
    const double h =
        r.number("heading_deg", 0.0, Range::closed(-360.0, 360.0, "deg")) * kPi / 180.0;
    if (ps)
      for (std::size_t i = 0; i < 2; ++i)
        if (!((*ps)[i] > 0.0 && (*ps)[i] <= 1000.0))
          throw InputError(r.ptr("spacing") + "/" + std::to_string(i),
                           fmt::format("{:g}", (*ps)[i]), "a spacing in (0, 1000] m");
    schema_hint(r.ptr("counts"),
                {{"type", "array"},
                 {"items", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100}}},
                 {"minItems", 2},
                 {"maxItems", 2}});
    int nx = 0, ny = 0;
    if (r.given("counts")) {
      const Json& cn = r.at("counts");
      if (!cn.is_array() || cn.size() != 2 || !cn[0].is_number_integer() ||
          !cn[1].is_number_integer() || cn[0].get<long>() < 1 || cn[1].get<long>() < 1 ||
          cn[0].get<long>() > 100 || cn[1].get<long>() > 100)
        throw InputError(r.ptr("counts"), render(cn),
                         "[nx, ny]: throws along and across the heading, integers 1-100");
      nx = cn[0].get<int>(), ny = cn[1].get<int>();
    }
    const auto o = required(r, "origin", po), sp = required(r, "spacing", ps);
    if (!r.given("counts")) r.missing("counts");
    check_point(s, r.ptr("origin"), o[0], o[1]);
    for (int j = 0; j < ny; ++j)
      for (int i0 = 0; i0 < nx; ++i0) {
        const int i = j % 2 == 0 ? i0 : nx - 1 - i0;
        const double a = i * sp[0], b = j * sp[1];
        const double x = o[0] + a * std::cos(h) - b * std::sin(h);
        const double y = o[1] + a * std::sin(h) + b * std::cos(h);
        check_point(s, r.ptr("counts"), x, y, fmt::format("grid point {} x {} at ", i, j));
        add(x, y, r.ptr("counts"));
      }
  } else if (c.pattern == "buoy") {
    // N throws aimed at random points within R of a buoy (uniform over the disk, seeded).
    const int n = r.integer("throws", 10, 1, 1000);
    const double rad = r.number("radius", 0.0, Range::closed(0.0, 1000.0, "m"));
    const auto b = required(r, "buoy", plan_point(r, "buoy"));
    if (!r.given("radius")) r.missing("radius");
    check_point(s, r.ptr("buoy"), b[0], b[1]);
    Rng rng(s.seed, "campaign.buoy");
    for (int k = 0; k < n; ++k) {
      const double q = rad * std::sqrt(rng.uniform()), phi = 2.0 * kPi * rng.uniform();
      const double x = b[0] + q * std::cos(phi), y = b[1] + q * std::sin(phi);
      check_point(s, r.ptr("radius"), x, y, fmt::format("throw {} at ", k));
      add(x, y, r.ptr("radius"));
    }
  } else {
    schema_hint(r.ptr("points"),
                point_list_schema(1, "release points [x, y] [m] in the order thrown"));
    if (!r.given("points")) r.missing("points");
    const Json& pts = r.at("points");
    if (!pts.is_array() || pts.empty() || pts.size() > 1000)
      throw InputError(r.ptr("points"), render(pts), "an array of 1-1000 points [x, y] in metres");
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const std::string pk = r.ptr("points") + "/" + std::to_string(k);
      if (!pts[k].is_array() || pts[k].size() != 2 || !pts[k][0].is_number() ||
          !pts[k][1].is_number())
        throw InputError(pk, render(pts[k]), "a point [x, y] of two numbers in metres");
      const double x = read_number(pts[k][0], pk + "/0", limits::coordinate());
      const double y = read_number(pts[k][1], pk + "/1", limits::coordinate());
      check_point(s, pk, x, y);
      add(x, y, pk);
    }
  }
  // Positioning scatter: each throw lands its vessel off the planned point by a Gaussian error
  // per axis (DGPS and the skipper's hold on station; seeded).
  if (c.scatter > 0.0) {
    Rng rng(s.seed, "campaign.scatter");
    for (std::size_t k = 0; k < t.size(); ++k) {
      t[k].x += c.scatter * rng.normal();
      t[k].y += c.scatter * rng.normal();
      check_point(s, r.ptr("scatter"), t[k].x, t[k].y, fmt::format("throw {} scattered to ", k));
    }
  }
  // Loads: one for all throws or one per throw (barge only; other presets repeat their load).
  schema_hint(r.ptr("load_mass"),
              {{"anyOf",
                {{{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1e7}},
                 {{"type", "array"},
                  {"items", {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1e7}}}}}},
               {"description", "barge load per throw [kg]: one number, or one per throw"}});
  if (r.given("load_mass")) {
    const Json& lm = r.at("load_mass");
    const Range mass{0.0, 1e7, true, false, "kg"};
    if (lm.is_array()) {
      if (lm.size() != t.size())
        throw InputError(r.ptr("load_mass"), fmt::format("{} loads", lm.size()),
                         fmt::format("one load per throw ({} throws), or one number", t.size()));
      for (std::size_t k = 0; k < t.size(); ++k)
        t[k].load_mass = read_number(lm[k], r.ptr("load_mass") + "/" + std::to_string(k), mass);
    } else {
      const double m = read_number(lm, r.ptr("load_mass"), mass);
      for (auto& th : t) th.load_mass = m;
    }
    const ReleaseSpec& rel = s.release;
    const double hold = rel.hold_length * rel.hold_width * rel.hold_height;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double v = barge_load_volume(s, t[k].load_mass);
      if (v > hold)
        throw InputError(
            lm.is_array() ? r.ptr("load_mass") + "/" + std::to_string(k) : r.ptr("load_mass"),
            fmt::format("{:g} kg ({:.4g} m^3 of bulk rock)", t[k].load_mass, v),
            fmt::format("a load that fits the hold ({:.4g} m^3)", hold));
    }
  }
}

namespace {

// The scene of throw k: the release moved to the throw (x, y), its load, its own seed (so that
// the throws are not copies of one packing) and its opening time.
Scene throw_scene(const Scene& s, std::size_t k, double open_time) {
  Scene t = s;
  t.campaign = {};
  const CampaignThrow& th = s.campaign.throws[k];
  t.seed = Rng(s.seed, fmt::format("campaign.throw.{}", k)).next();
  t.release.position = Vec3(th.x, th.y, s.release.position.z());
  if (th.load_mass > 0.0) t.release.load_volume = barge_load_volume(s, th.load_mass);
  t.release.start_time = open_time;
  return t;
}

// Throw 0 alone on the fast tier (point particles, no contacts: each stone stops at its first
// bed contact): the time from its first release until its last stone reached the bed (or left
// the domain).
double first_throw_span(const Scene& t, const std::vector<coupling::StoneInit>& stones) {
  coupling::RunControls rc = make_run_controls(t);
  rc.auto_end = true;
  coupling::Simulation sim(make_one_way_model(t), stones, rc, coupling::ContactSetup{});
  while (!sim.finished()) sim.advance_frame();
  double first = std::numeric_limits<double>::infinity(), last = 0.0;
  for (const auto& tr : sim.tracks()) {
    first = std::min(first, tr.release_time);
    if (tr.reached_bed) last = std::max(last, tr.landing_time);
    if (tr.status == coupling::StoneStatus::exited) last = std::max(last, tr.exit_time);
  }
  return std::max(0.0, last - first);
}

}  // namespace

CampaignPlan campaign_plan(const Scene& s) {
  CampaignPlan plan;
  const std::size_t n = s.campaign.throws.size();
  const auto stones_of = [&](std::size_t k, double open) {
    try {
      return make_stones(throw_scene(s, k, open));
    } catch (const InputError& e) {  // the preset refuses the throw: name the campaign key
      const CampaignThrow& th = s.campaign.throws[k];
      throw InputError(th.pointer, fmt::format("throw {} at ({:g}, {:g})", k, th.x, th.y),
                       e.allowed() + " (" + e.pointer() + ")");
    }
  };
  std::vector<coupling::StoneInit> first = stones_of(0, s.release.start_time);
  plan.interval = s.campaign.interval;
  if (!(plan.interval > 0.0)) {
    // Auto: a throw takes T from its first release until its last stone is on the bed; the DEM
    // then lets the heap settle and the stones come to rest. Twice T leaves the settling as much
    // time again (the summary checks, per throw, that the deposit was at rest when the next one
    // opened: run.campaign.throws[k].at_rest_before_next).
    plan.interval_auto = true;
    plan.first_throw_span = first_throw_span(throw_scene(s, 0, s.release.start_time), first);
    plan.interval = std::max(2.0 * plan.first_throw_span, s.time.outer_step);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double open = s.release.start_time + static_cast<double>(k) * plan.interval;
    std::vector<coupling::StoneInit> st = k == 0 ? std::move(first) : stones_of(k, open);
    CampaignPlan::Throw th;
    th.x = s.campaign.throws[k].x;
    th.y = s.campaign.throws[k].y;
    th.open_time = open;
    th.first = plan.stones.size();
    th.count = st.size();
    for (auto& x : st) {
      x.id = static_cast<std::int64_t>(plan.stones.size());
      th.load_mass += x.density * sphere_volume(x.diameter);
      plan.stones.push_back(x);
    }
    plan.throws.push_back(th);
  }
  return plan;
}

}  // namespace riprap::scene
