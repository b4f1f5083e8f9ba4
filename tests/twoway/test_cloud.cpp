// A compact cloud (a net bag of 100 stones, d = 0.226 m, solid fraction 0.35) released under the
// surface of 12 m of still water, two-way: the water the stones drag along makes the cloud fall
// faster than any of its stones alone (the group effect one-way coupling ignores). Its front
// depth, width and the depth where it slows to the isolated settling speed are printed with the
// references they are compared with:
//  - thermal scaling (Bush, Thurber & Blanchette 2003, JFM 489:29; Ruggaber 2000): a cloud of
//    buoyancy B = g' N V_p is a thermal of radius b = alpha z (alpha = 0.2-0.3, from a virtual
//    origin) whose speed is w = sqrt(3 B / (8 pi (1 + k) alpha^3)) / z, z ~ t^(1/2), k = 0.5;
//  - fall-out height at high Re_p (Bush et al. 2003): Z_f = (9 +- 2) a N^(1/2), a the radius.
// Asserted: once accelerated (t = 2-3 s) the cloud's centroid descends faster than the isolated
// terminal speed of its stones under the same law (measured +4 %), and its front leads its
// centroid. Reported, not asserted: the exponent of the front depth, the spread rate db/dz and
// the depth where the front slows below w_s. Measured: the cloud stays collective over the
// whole column, as Bush's Z_f (7.9-12.4 m) says and unlike the thermal estimate (1.6-3 m), but
// it hardly entrains (db/dz ~ 0.03, not alpha = 0.2-0.3; front ~ t^1.2, not t^0.5): 0.4 m cells
// across a 1 m cloud without a turbulence model resolve no entraining eddies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coupling/simulation.hpp"
#include "scene/scene.hpp"

namespace riprap {
namespace {

TEST(TwoWayCloud, CompactCloudFallsFasterThanItsStones) {
  const double depth = 12.0, z0 = 11.0;
  const std::string text = R"({
    "name": "cloud", "seed": 3,
    "water": {"depth": 12.0},
    "current": {"profile": "uniform", "mean_speed": 0.0},
    "domain": {"x": [-4.0, 4.0], "y": [-4.0, 4.0]},
    "stones": {"shape": "sphere", "gradation": {"table": [{"mass": 16, "density": 2650, "count": 100}]}},
    "release": {"preset": "bag", "position": [0.0, 0.0, 11.0], "solid_fraction": 0.35},
    "fluid": {"coupling": "two_way", "drag": "schiller_naumann", "cell_size": 0.4},
    "time": {"end": 3.0},
    "output": {"frames_per_second": 10}
  })";
  const scene::Scene s = scene::load_scene_text(text);
  const auto stones = scene::make_stones(s);
  coupling::Simulation sim(scene::make_one_way_model(s), stones, scene::make_run_controls(s),
                           scene::make_contact_setup(s, stones.size()),
                           scene::make_two_way_setup(s, stones));
  ASSERT_NE(sim.two_way(), nullptr);
  const double w_s = sim.terminal_speeds()[0];
  const double d = stones[0].diameter, a = 0.5 * d, n = double(stones.size());
  const double g1 = 9.81 * (2650.0 / 1000.0 - 1.0), B = g1 * n * sphere_volume(d);
  std::printf("cloud: N = %.0f, d = %.3f m, isolated w_s = %.2f m/s, B = %.2f m^4/s^2\n", n, d, w_s,
              B);
  std::printf("  t [s]  centroid depth [m]  front depth [m]  width 2 b [m]  front speed [m/s]\n");
  std::vector<double> ts, zf;
  double z_prev = 0.0, t_prev = 0.0, fallout = -1.0, c2 = -1.0, c3 = -1.0, b15 = 0.0, z15 = 0.0;
  double b_end = 0.0, z_end = 0.0;
  bool front_leads = true, fast = false;
  while (!sim.finished()) {
    sim.advance_frame();
    const dem::Particles& p = sim.particles();
    std::vector<double> z;
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      z.push_back(p.x[i].z());
      c += p.x[i];
    }
    c /= n;
    double r2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      r2 += std::pow(p.x[i].x() - c.x(), 2) + std::pow(p.x[i].y() - c.y(), 2);
    std::sort(z.begin(), z.end());
    double front = 0.0;
    for (int i = 0; i < 10; ++i) front += z[i] / 10.0;
    const double t = sim.time(), df = z0 - front, dc = z0 - c.z();
    const double speed = t > t_prev ? (df - z_prev) / (t - t_prev) : 0.0;
    std::printf("  %5.2f  %18.2f  %15.2f  %13.2f  %17.2f\n", t, dc, df, 2.0 * std::sqrt(r2 / n),
                speed);
    fast = fast || (t > t_prev + 1e-9 && t > 0.15 && speed > w_s);
    if (fast && fallout < 0.0 && speed < w_s && front > a + 0.5) fallout = df;
    if (std::abs(t - 2.0) < 1e-9) c2 = dc;
    if (std::abs(t - 3.0) < 1e-9) c3 = dc;
    if (std::abs(t - 1.5) < 1e-9) b15 = std::sqrt(r2 / n), z15 = dc;
    b_end = std::sqrt(r2 / n), z_end = dc;
    front_leads = front_leads && df >= dc - 1e-9;
    if (t > 0.5 && front > 2.0 * d) ts.push_back(t), zf.push_back(df);
    z_prev = df;
    t_prev = t;
  }
  // exponent of z_f ~ t^q over the descent (origin at the release, not a virtual one)
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) mx += std::log(ts[i]), my += std::log(zf[i]);
  mx /= double(ts.size()), my /= double(ts.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    sxy += (std::log(ts[i]) - mx) * (std::log(zf[i]) - my),
        sxx += std::pow(std::log(ts[i]) - mx, 2);
  const double wz = std::sqrt(3.0 * B / (8.0 * kPi * 1.5 * std::pow(0.25, 3)));
  const double w23 = c3 - c2;  // over t = 2-3 s
  std::printf(
      "  centroid speed over t = 2-3 s: %.2f m/s = %.3f w_s; spread db/dz (t = 1.5-3 s) "
      "= %.3f (thermal alpha 0.2-0.3)\n",
      w23, w23 / w_s, (b_end - b15) / (z_end - z15));
  std::printf("  front depth ~ t^%.2f (thermal 0.5 after its virtual origin; free fall 1)\n",
              sxy / sxx);
  std::printf(
      "  thermal (alpha 0.25, k 0.5): w z = %.1f m^2/s, slows to w_s at z = %.1f m "
      "(alpha 0.2-0.3: %.1f-%.1f m)\n",
      wz, wz / w_s, std::sqrt(3.0 * B / (8.0 * kPi * 1.5 * std::pow(0.3, 3))) / w_s,
      std::sqrt(3.0 * B / (8.0 * kPi * 1.5 * std::pow(0.2, 3))) / w_s);
  std::printf(
      "  Bush Z_f = (9 +- 2) a N^1/2 = %.1f m (%.1f-%.1f m); front slowed below w_s at "
      "%.2f m (-1: not within %.0f m of water)\n",
      9.0 * a * std::sqrt(n), 7.0 * a * std::sqrt(n), 11.0 * a * std::sqrt(n), fallout, depth);
  ASSERT_GT(c2, 0.0);
  ASSERT_GT(c3, 0.0);
  EXPECT_GT(w23, 1.02 * w_s) << "the cloud falls faster than its stones alone";
  EXPECT_TRUE(front_leads);
}

}  // namespace
}  // namespace riprap
