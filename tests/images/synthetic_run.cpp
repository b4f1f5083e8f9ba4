#include "synthetic_run.hpp"

#include <cmath>

namespace riprap::test {

namespace {

double u_log(double z) {
  return 0.1 / 0.41 * std::log(std::max(30.0 * z / 0.1, 1.0));
}

render::FlowHistory synthetic_flow(const render::RunData& r) {
  const render::History& h = *r.history;
  render::FlowHistory fh;
  fh.time = h.time;
  for (std::size_t f = 0; f < h.frames(); ++f) {
    // The cloud: mean position of the stones in flight and in the water.
    double cx = 0.0, cy = 0.0, cz = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < h.stones; ++i) {
      const render::P3 p = h.at(f, i);
      if (h.status_at(f, i) != 1 || p[2] > r.depth) continue;
      cx += p[0], cy += p[1], cz += p[2], ++n;
    }
    if (n > 0) cx /= n, cy /= n, cz /= n;
    render::FlowSlice side{r.x0, 0.0, 0.5, 0.5, 60, 24, n > 0 ? cy : 0.0, {}};
    for (int b = 0; b < side.nb; ++b)
      for (int a = 0; a < side.na; ++a) {
        const double x = side.a0 + (a + 0.5) * side.da, z = (b + 0.5) * side.db;
        const double g =
            n > 0 ? std::exp(-((x - cx) * (x - cx) + (z - cz) * (z - cz)) / (2 * 1.5 * 1.5)) : 0.0;
        side.speed.push_back(std::hypot(u_log(z) * (1.0 - 0.5 * g), 1.2 * g));
      }
    render::FlowSlice plan{r.x0, r.y0, 0.5, 0.5, 60, 24, 0.25, {}};
    const double near = n > 0 ? std::exp(-cz / 3.0) : 0.0;  // the cloud reaches the bed
    for (int b = 0; b < plan.nb; ++b)
      for (int a = 0; a < plan.na; ++a) {
        const double x = plan.a0 + (a + 0.5) * plan.da, y = plan.b0 + (b + 0.5) * plan.db;
        const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        // radial outflow: zero at the impact point, strongest on a ring of 2 m
        plan.speed.push_back(u_log(0.25) + 0.9 * near * (r2 / 4.0) * std::exp(1.0 - r2 / 4.0));
      }
    fh.side.push_back(std::move(side));
    fh.plan.push_back(std::move(plan));
  }
  return fh;
}

}  // namespace

render::RunData synthetic_run(const SyntheticOptions& o) {
  render::RunData r;
  r.name = "synthetic";
  r.depth = 12.0;
  r.x0 = 0.0;
  r.x1 = 30.0;
  r.y0 = -6.0;
  r.y1 = 6.0;
  r.mean_speed = 1.5;
  r.profile = "log";
  r.release_position = {3.0, -2.0, 13.0};
  for (int k = 0; k <= 40; ++k) {
    const double z = r.depth * k / 40.0;
    r.profile_z.push_back(z);
    // u*/kappa ln(30 z / k_s) with k_s = 0.1 m, u* = 0.1 m/s, clamped near the bed
    r.profile_u.push_back(std::max(0.0, 0.1 / 0.41 * std::log(std::max(30.0 * z / 0.1, 1.0))));
  }
  if (o.design_area) r.design_area = {{8.0, -4.0}, {22.0, -4.0}, {22.0, 4.0}, {8.0, 4.0}};
  r.design_thickness = 0.4;
  const double diam[] = {0.15, 0.3, 0.5};
  const double mass[] = {4.7, 37.5, 173.4};
  const long count[] = {40, 30, 12};
  long id = 0;
  for (int c = 0; c < 3; ++c) {
    r.classes.push_back({c, diam[c], mass[c], count[c], count[c]});
    for (long j = 0; j < count[c]; ++j, ++id) {
      render::StoneRecord s;
      s.id = id;
      s.cls = c;
      s.diameter = diam[c];
      s.mass = mass[c];
      s.status = "landed";
      // a deterministic spread: golden-angle spiral around each class's landing centre
      const double a = 2.39996323 * static_cast<double>(j);
      const double rad = 0.35 * std::sqrt(static_cast<double>(j) + 0.5);
      const double cx = 18.0 - 4.0 * c + o.landing_shift_x, cy = -1.0 + 0.5 * c;
      s.release_time = 0.05 * static_cast<double>(id);
      s.release = {3.0 + 0.1 * static_cast<double>(id), -2.0 + 0.02 * static_cast<double>(id),
                   13.0};
      s.entry = {s.release[0], s.release[1], r.depth};
      s.entry_time = s.release_time + 0.3;
      s.landing = {cx + 1.6 * rad * std::cos(a), cy + rad * std::sin(a), 0.5 * diam[c]};
      s.final_position = s.landing;
      if (c == 2 && j % 3 == 0) s.final_position[2] += diam[1];  // some rest on the layer
      s.final_position[0] += 0.6 * (2 - c);  // the finer ones rolled on downstream
      s.settling_time = 7.0 - 1.5 * c + 0.01 * static_cast<double>(j);
      s.landing_time = s.entry_time + s.settling_time;
      s.drift_x = s.landing[0] - s.entry[0];
      s.drift = std::hypot(s.drift_x, s.landing[1] - s.entry[1]);
      r.stones.push_back(s);
    }
  }
  render::History h;
  h.stones = r.stones.size();
  constexpr int kFrames = 24;
  for (int f = 0; f < kFrames; ++f) {
    const double t = 0.5 * f;
    h.time.push_back(t);
    for (const auto& s : r.stones) {
      std::uint8_t st = 0;
      render::P3 p = s.release;
      if (t >= s.landing_time) {
        st = 2;
        p = s.final_position;
      } else if (t >= s.release_time) {
        st = 1;
        if (t < s.entry_time) {
          p = s.release;
        } else {
          const double f01 = (t - s.entry_time) / s.settling_time;
          for (int k = 0; k < 3; ++k)
            p[static_cast<std::size_t>(k)] = s.entry[static_cast<std::size_t>(k)] +
                                             f01 * (s.landing[static_cast<std::size_t>(k)] -
                                                    s.entry[static_cast<std::size_t>(k)]);
        }
      }
      h.position.insert(h.position.end(), p.begin(), p.end());
      h.status.push_back(st);
    }
  }
  r.history = h;
  if (o.grid_flow) r.flow = synthetic_flow(r);
  return r;
}

}  // namespace riprap::test
