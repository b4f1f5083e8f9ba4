// Release presets: a few engineering numbers -> initial stones (SPEC.md "Throw presets").
//  point    stones leave one point one after another (a chute or a stone-by-stone throw). The
//           default interval lets each stone clear 1.5 of the largest diameter before the next
//           follows (s = v0 t + g' t^2 / 2 with the submerged gravity g' = g (1 - rho_w/rho_s)).
//  bag      a net bag: every stone at once, packed without overlap in a sphere whose size gives
//           the requested solid fraction (random sequential addition, largest first; RSA jams
//           near 0.38 in a sphere, hence solid_fraction <= 0.4).
//  grab     a clamshell bucket of given capacity: see grab_stones().
//  side_dump stones pushed over a moving vessel's deck edge: see side_dump_stones().
//  barge    a split-hopper barge's load through its bottom doors: see barge_stones().
//  explicit each stone as listed.
// Stones come from the gradation: a table's counts (grab and barge scale them to the load), or a
// stratified sample of a grading curve / Rosin-Rammler / EN 13383 class for the requested total
// mass or count (grab and barge: for the load), see gradation.hpp.
// Stone ids run 0..N-1 in gradation-class order, whatever the release order. Packing (bag,
// grab, barge) is random sequential addition on a hashed cell list of cell size d_max, so each
// trial checks 27 cells: 11 000 stones pack in about 0.2 s, 120 000 in about 3 s.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {

namespace {

// A continuous gradation sampled for `mass` [kg] or `count` stones (gradation.hpp), the stones
// grouped into the gradation's size classes; ids ascending in size, hence in class order.
std::vector<coupling::StoneInit> sampled_stones(const Scene& s, double mass, int count,
                                                const std::string& pointer) {
  const GradationSpec& g = s.stones.gradation;
  Rng rng(s.seed, "stones.gradation");
  const std::vector<double> d = sample_diameters(g, mass, count, rng, pointer);
  std::vector<coupling::StoneInit> out(d.size());
  const auto n_cls = static_cast<std::ptrdiff_t>(g.bin_names.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    coupling::StoneInit& st = out[i];
    st.id = static_cast<std::int64_t>(i);
    const auto k = std::upper_bound(g.bin_edges.begin() + 1, g.bin_edges.end() - 1, d[i]) -
                   (g.bin_edges.begin() + 1);
    st.cls = static_cast<int>(std::clamp<std::ptrdiff_t>(k, 0, n_cls - 1));
    st.diameter = d[i];
    st.density = g.density;
    st.position = s.release.position;
    st.velocity = s.release.velocity;
    st.release_time = s.release.start_time;
  }
  return out;
}

std::vector<coupling::StoneInit> stones_by_class(const Scene& s) {
  if (s.stones.continuous()) {
    return sampled_stones(s, s.stones.gradation.total_mass, s.stones.gradation.count,
                          "/stones/gradation/total_mass");
  }
  std::vector<coupling::StoneInit> out;
  for (std::size_t c = 0; c < s.stones.classes.size(); ++c) {
    const auto& g = s.stones.classes[c];
    for (int k = 0; k < g.count; ++k) {
      coupling::StoneInit st;
      st.id = static_cast<std::int64_t>(out.size());
      st.cls = static_cast<int>(c);
      st.diameter = g.diameter;
      st.density = g.density;
      st.position = s.release.position;
      st.velocity = s.release.velocity;
      st.release_time = s.release.start_time;
      out.push_back(st);
    }
  }
  return out;
}

double default_interval(const Scene& s, const std::vector<coupling::StoneInit>& st) {
  if (st.size() < 2) return 0.0;
  double d_max = 0.0, rho_min = 1e300;
  for (const auto& x : st) {
    d_max = std::max(d_max, x.diameter);
    rho_min = std::min(rho_min, x.density);
  }
  const double g = s.gravity.norm() * (s.water.present ? 1.0 - s.water.density / rho_min : 1.0);
  const double v = std::max(0.0, -s.release.velocity.z());
  return (-v + std::sqrt(v * v + 2.0 * g * 1.5 * d_max)) / g;
}

void release_point(const Scene& s, std::vector<coupling::StoneInit>& st) {
  std::vector<std::size_t> order(st.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (s.release.order == ReleaseOrder::random) {
    Rng rng(s.seed, "release.order");
    for (std::size_t i = order.size(); i > 1; --i) {  // Fisher-Yates
      const auto j = static_cast<std::size_t>(rng.uniform() * static_cast<double>(i));
      std::swap(order[i - 1], order[std::min(j, i - 1)]);
    }
  } else {
    const bool coarse = s.release.order == ReleaseOrder::coarse_first;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return coarse ? st[a].diameter > st[b].diameter : st[a].diameter < st[b].diameter;
    });
  }
  const double dt = s.release.interval >= 0.0 ? s.release.interval : default_interval(s, st);
  for (std::size_t k = 0; k < order.size(); ++k) {
    st[order[k]].release_time = s.release.start_time + static_cast<double>(k) * dt;
  }
}

// Random sequential addition in a sphere of radius R around the centre; cell list of size d_max
// so each trial checks only the 27 neighbouring cells.
// Container of the packing, centred on `centre`: a sphere of radius R (box == false) or an
// axis-aligned box of half extents h (box == true).
struct Container {
  bool box = false;
  double R = 0.0;
  Vec3 h = Vec3::Zero();
  double bound() const { return box ? h.maxCoeff() : R; }
  // A uniform random centre offset for a stone of radius r, or false when none fits.
  bool sample(double r, Rng& rng, Vec3& off) const {
    if (box) {
      const Vec3 room = h - Vec3::Constant(r);
      if (room.minCoeff() <= 0.0) return false;
      off = Vec3(rng.uniform(-room.x(), room.x()), rng.uniform(-room.y(), room.y()),
                 rng.uniform(-room.z(), room.z()));
      return true;
    }
    const double reach = R - r;
    if (reach <= 0.0) return false;
    off = Vec3(rng.uniform(-reach, reach), rng.uniform(-reach, reach), rng.uniform(-reach, reach));
    return off.squaredNorm() <= reach * reach;
  }
};

bool try_pack(std::vector<coupling::StoneInit>& st, const std::vector<std::size_t>& order,
              const Vec3& centre, const Container& box, double d_max, Rng& rng) {
  const double R = box.bound();
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  const auto key = [&](int i, int j, int k) {
    return (static_cast<std::int64_t>(i) * 4096 + j) * 4096 + k;
  };
  const auto cell = [&](double v) { return static_cast<int>(std::floor(v / d_max)) + 2048; };
  for (std::size_t idx : order) {
    auto& s = st[idx];
    const double r = 0.5 * s.diameter;
    bool placed = false;
    for (int attempt = 0; attempt < 3000 && !placed; ++attempt) {
      Vec3 off;
      if (!box.sample(r, rng, off)) continue;
      const Vec3 local = off + Vec3::Constant(R);
      const int ci = cell(local.x()), cj = cell(local.y()), ck = cell(local.z());
      bool clear = true;
      for (int a = -1; a <= 1 && clear; ++a)
        for (int b = -1; b <= 1 && clear; ++b)
          for (int c = -1; c <= 1 && clear; ++c) {
            const auto it = cells.find(key(ci + a, cj + b, ck + c));
            if (it == cells.end()) continue;
            for (std::size_t o : it->second) {
              const double gap = (st[o].position - centre - off).norm() - r - 0.5 * st[o].diameter;
              if (gap < 1e-6 * d_max) {
                clear = false;
                break;
              }
            }
          }
      if (!clear) continue;
      s.position = centre + off;
      cells[key(ci, cj, ck)].push_back(idx);
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

double max_diameter(const std::vector<coupling::StoneInit>& st) {
  double d = 0.0;
  for (const auto& x : st) d = std::max(d, x.diameter);
  return d;
}

double solid_volume(const std::vector<coupling::StoneInit>& st) {
  double v = 0.0;
  for (const auto& x : st) v += sphere_volume(x.diameter);
  return v;
}

// Packs the stones largest first into the container around `centre`; when random sequential
// addition jams, the container grows by 3 % and the packing restarts (at most 60 times, then an
// InputError at `pointer`). Returns the container used.
Container pack_growing(std::vector<coupling::StoneInit>& st, const Vec3& centre, Container c,
                       Rng& rng, const std::string& pointer, const std::string& value) {
  const double d_max = max_diameter(st);
  std::vector<std::size_t> order(st.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return st[a].diameter > st[b].diameter; });
  for (int tries = 0; !try_pack(st, order, centre, c, d_max, rng); ++tries) {
    if (tries >= 60) {
      throw InputError(pointer, value,
                       "a looser packing: the stones could not be placed without overlap");
    }
    c.R *= 1.03;
    c.h *= 1.03;
  }
  return c;
}

void release_bag(const Scene& s, std::vector<coupling::StoneInit>& st) {
  const double R0 =
      std::max(std::cbrt(3.0 * solid_volume(st) / (4.0 * kPi * s.release.solid_fraction)),
               0.5 * max_diameter(st));
  Rng rng(s.seed, "release.bag");
  const double R =
      pack_growing(st, s.release.position, Container{false, R0, Vec3::Zero()}, rng,
                   "/release/solid_fraction", fmt::format("{:g}", s.release.solid_fraction))
          .R;
  if (s.bed.surface.nearest(s.release.position).distance - R <= 0.0) {
    throw InputError(
        "/release/position", fmt::format("z = {:g} m", s.release.position.z()),
        fmt::format("a bag centre higher than its packed radius {:.3g} m above the bed", R));
  }
}

// Grab: the gradation's class counts are proportions; they are scaled so that the solid volume
// equals capacity (1 - porosity), each class rounded to whole stones (the total is then within
// one stone per class of the request). Stones are packed loose (solid fraction 0.35, what random
// sequential addition reaches) in a cube around the bucket centre, and leave as the jaws open:
// bottom first, linearly in height over the opening time.
// The gradation's class counts as proportions, scaled to a solid volume (each class rounded to
// whole stones: the total is within half a stone per class of the request).
std::vector<coupling::StoneInit> stones_for_volume(const Scene& s, double solid,
                                                   const char* pointer, double bulk) {
  if (s.stones.continuous()) {
    return sampled_stones(s, solid * s.stones.gradation.density, 0, pointer);
  }
  double per_unit = 0.0;  // solid volume of one "set" of the class counts
  for (const auto& c : s.stones.classes) per_unit += c.count * sphere_volume(c.diameter);
  Scene scaled = s;
  for (auto& c : scaled.stones.classes) {
    c.count = static_cast<int>(std::lround(c.count * solid / per_unit));
  }
  std::vector<coupling::StoneInit> st = stones_by_class(scaled);
  if (st.empty()) {
    throw InputError(pointer, fmt::format("{:g} m^3", bulk),
                     "a load of at least one stone of the gradation");
  }
  return st;
}

// Release times by height: bottom layers first, linearly over the opening time.
void release_bottom_first(std::vector<coupling::StoneInit>& st, double start, double opening) {
  double z_lo = 1e300, z_hi = -1e300;
  for (const auto& x : st) {
    z_lo = std::min(z_lo, x.position.z());
    z_hi = std::max(z_hi, x.position.z());
  }
  for (auto& x : st) {
    const double f = z_hi > z_lo ? (x.position.z() - z_lo) / (z_hi - z_lo) : 0.0;
    x.release_time = start + f * opening;
  }
}

std::vector<coupling::StoneInit> grab_stones(const Scene& s) {
  const ReleaseSpec& rel = s.release;
  std::vector<coupling::StoneInit> st =
      stones_for_volume(s, rel.capacity * (1.0 - rel.porosity), "/release/capacity", rel.capacity);
  const double h0 = std::max(0.5 * std::cbrt(solid_volume(st) / 0.35), 0.5 * max_diameter(st));
  Rng rng(s.seed, "release.grab");
  const double half = pack_growing(st, rel.position, Container{true, 0.0, Vec3::Constant(h0)}, rng,
                                   "/release/capacity", fmt::format("{:g} m^3", rel.capacity))
                          .h.x();
  if (s.bed.surface.nearest(rel.position).distance - half <= 0.0) {
    throw InputError(
        "/release/position", fmt::format("z = {:g} m", rel.position.z()),
        fmt::format("a grab at least {:.3g} m above the bed (half its load's height)", half));
  }
  release_bottom_first(st, rel.start_time, rel.opening_time);
  return st;
}

// Split-hopper barge: the load (bulk volume, porosity) fills the hold from its bottom doors at
// z = depth - draft, packed loose (solid fraction 0.35) over the hold's plan area, so the packed
// heap may stand higher than the hold's walls (random sequential addition cannot reach the 0.6
// of dumped rock; a dry DEM settle in the hold would). The doors open over opening_time and the
// stones fall out bottom layers first; the barge sails at vessel_speed along heading_deg meanwhile,
// so a stone leaves from where the hold is at its release time, with the vessel's velocity.
std::vector<coupling::StoneInit> barge_stones(const Scene& s) {
  const ReleaseSpec& rel = s.release;
  std::vector<coupling::StoneInit> st = stones_for_volume(s, rel.load_volume * (1.0 - rel.porosity),
                                                          "/release/load_volume", rel.load_volume);
  const double d_max = max_diameter(st);
  const double area = rel.hold_length * rel.hold_width;
  const double h_pack = std::max(solid_volume(st) / 0.35 / area, d_max);
  const Vec3 half(std::max(0.5 * rel.hold_length, 0.5 * d_max),
                  std::max(0.5 * rel.hold_width, 0.5 * d_max), 0.5 * h_pack);
  Rng rng(s.seed, "release.barge");
  const Container box =
      pack_growing(st, Vec3::Zero(), Container{true, 0.0, half}, rng, "/release/load_volume",
                   fmt::format("{:g} m^3", rel.load_volume));
  const double a = rel.heading_deg * kPi / 180.0;
  const Vec3 along(std::cos(a), std::sin(a), 0.0), across(-std::sin(a), std::cos(a), 0.0);
  for (auto& x : st) {  // local box -> world: rotate by the heading, doors at the bottom face
    const Vec3 l = x.position;
    x.position = rel.position + l.x() * along + l.y() * across + Vec3(0, 0, l.z() + box.h.z());
  }
  release_bottom_first(st, rel.start_time, rel.opening_time);
  for (auto& x : st) {
    const double t = x.release_time - rel.start_time;
    x.position += rel.vessel_speed * t * along;
    x.velocity = rel.vessel_speed * along;
    if (!s.domain.contains(x.position)) {
      throw InputError("/release/position",
                       fmt::format("[{:g}, {:g}]", rel.position.x(), rel.position.y()),
                       "a hold and vessel track inside the domain");
    }
  }
  return st;
}

// Side dump: the load is pushed over a deck edge of length L that runs along the vessel's
// heading, centred on `position` at t = start_time and moving with the vessel. Stones leave in
// rows: a row puts one stone in each of M = floor(L / (1.2 d_max)) slots along the edge (seeded
// order), rows follow each other evenly over the duration. Each stone starts just outside the edge
// with the push speed across it plus the vessel's speed along the heading. A row must clear the
// edge (1.5 d_max at the push speed) before the next one follows, so no stones start overlapping;
// a duration too short for that is refused with the shortest one that works.
std::vector<coupling::StoneInit> side_dump_stones(const Scene& s) {
  const ReleaseSpec& rel = s.release;
  std::vector<coupling::StoneInit> st = stones_by_class(s);
  const double d_max = max_diameter(st);
  const double a = rel.heading_deg * kPi / 180.0;
  const Vec3 along(std::cos(a), std::sin(a), 0.0);
  const Vec3 out =
      rel.starboard ? Vec3(std::sin(a), -std::cos(a), 0.0) : Vec3(-std::sin(a), std::cos(a), 0.0);
  const std::size_t slots =
      std::max<std::size_t>(1, static_cast<std::size_t>(rel.edge_length / (1.2 * d_max)));
  const std::size_t rows = (st.size() + slots - 1) / slots;
  const double gap = rows > 1 ? rel.duration / static_cast<double>(rows - 1) : 0.0;
  const double clear = 1.5 * d_max / rel.push_speed;
  if (rows > 1 && gap < clear) {
    throw InputError("/release/duration", fmt::format("{:g} s", rel.duration),
                     fmt::format("at least {:.3g} s to push {} stones over a {:g} m edge in rows "
                                 "that clear it ({} rows of {})",
                                 clear * static_cast<double>(rows - 1), st.size(), rel.edge_length,
                                 rows, slots));
  }
  std::vector<std::size_t> order(st.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  Rng rng(s.seed, "release.side_dump");
  for (std::size_t i = order.size(); i > 1; --i) {
    const auto j =
        std::min(static_cast<std::size_t>(rng.uniform() * static_cast<double>(i)), i - 1);
    std::swap(order[i - 1], order[j]);
  }
  const double pitch = rel.edge_length / static_cast<double>(slots);
  for (std::size_t k = 0; k < order.size(); ++k) {
    coupling::StoneInit& x = st[order[k]];
    const double t = static_cast<double>(k / slots) * gap;
    const double along_edge =
        -0.5 * rel.edge_length + (static_cast<double>(k % slots) + 0.5) * pitch;
    x.release_time = rel.start_time + t;
    x.position =
        rel.position + (rel.vessel_speed * t + along_edge) * along + (0.5 * x.diameter) * out;
    x.velocity = rel.push_speed * out + rel.vessel_speed * along;
    if (!s.domain.contains(x.position)) {
      throw InputError("/release/position",
                       fmt::format("[{:g}, {:g}]", rel.position.x(), rel.position.y()),
                       fmt::format("a vessel track inside the domain: stone {} would start at "
                                   "({:.2f}, {:.2f}) at t = {:.1f} s",
                                   x.id, x.position.x(), x.position.y(), x.release_time));
    }
  }
  return st;
}

}  // namespace

std::vector<coupling::StoneInit> make_stones(const Scene& s) {
  if (s.campaign.enabled()) return campaign_plan(s).stones;
  if (s.release.preset == Preset::grab) return grab_stones(s);
  if (s.release.preset == Preset::side_dump) return side_dump_stones(s);
  if (s.release.preset == Preset::barge) return barge_stones(s);
  if (s.release.preset == Preset::explicit_list) return s.release.stones;
  std::vector<coupling::StoneInit> st = stones_by_class(s);
  if (s.release.preset == Preset::point) {
    release_point(s, st);
  } else {
    release_bag(s, st);
  }
  return st;
}

}  // namespace riprap::scene
