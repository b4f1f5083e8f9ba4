// Contact mechanics through the CLI (dry mode, "water": null): per-stone final state in
// summary.json checked against rigid-body collision theory, and a small wet pile on the bed.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "shell.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

Json run_scene(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("riprap_contact_" + name + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "scene.json") << text; }
  const auto r = riprap::test::sh("run " + (dir / "scene.json").string() + " --out " +
                                  (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  const std::string summary = riprap::test::slurp(dir / "out" / "summary.json");
  fs::remove_all(dir);
  return Json::parse(summary);
}

std::string head_on(double restitution) {
  // Two 0.2 m stones 0.3 m apart closing at 2 m/s, no gravity, well above the bed.
  return R"({"water": null, "gravity": [0, 0, 0], "time": {"end": 0.5},
    "contact": {"model": "hertz_mindlin", "rolling": "none"},
    "material": {"restitution": )" +
         std::to_string(restitution) + R"(, "friction": 0.0},
    "domain": {"x": [-5, 5], "y": [-5, 5]},
    "release": {"preset": "explicit", "stones": [
      {"position": [-0.15, 0, 2], "velocity": [1, 0, 0], "diameter": 0.2},
      {"position": [0.15, 0, 2], "velocity": [-1, 0, 0], "diameter": 0.2}]}})";
}

TEST(ContactCli, DryHeadOnCollisionRestitutionAndMomentum) {
  // Equal masses, central impact: v1' = -e v, v2' = +e v; total momentum stays 0.
  // The Hertz damping of Tsuji et al. (1992) gives e_out = e_in (limit_force off).
  for (double e : {1.0, 0.3}) {
    const Json s = run_scene("headon", head_on(e));
    const auto& a = s["stones"][0]["final_velocity"];
    const auto& b = s["stones"][1]["final_velocity"];
    EXPECT_NEAR(a[0].get<double>(), -e, 2e-3) << "e = " << e;
    EXPECT_NEAR(b[0].get<double>(), e, 2e-3) << "e = " << e;
    EXPECT_NEAR(a[0].get<double>() + b[0].get<double>(), 0.0, 1e-9);
    EXPECT_EQ(s["run"]["fidelity"]["contacts"].get<std::string>().rfind("hertz_mindlin", 0), 0u);
  }
}

TEST(ContactCli, WetGroupLandsPilesAndRests) {
  // 14 stones dropped as a bag into 1.5 m of still water come to rest: none below the bed, every
  // stone at rest (speed < 1 % of its terminal speed), some resting on others.
  const Json s = run_scene("pile", R"({"seed": 4, "water": {"depth": 1.5},
    "contact": {"model": "hertz_mindlin"},
    "material": {"rolling_friction": 0.5},
    "stones": {"gradation": {"table": [{"diameter": 0.25, "count": 10}, {"diameter": 0.4, "count": 4}]}},
    "release": {"preset": "bag", "position": [0, 0, 1.0], "solid_fraction": 0.3}})");
  EXPECT_EQ(s["run"]["landed"], 14);
  int stacked = 0;
  for (const auto& st : s["stones"]) {
    const double r = 0.5 * st["diameter"].get<double>();
    const double z = st["final_position"][2].get<double>();
    EXPECT_GT(z, r * (1.0 - 0.01)) << "stone " << st["id"] << " below the bed";
    EXPECT_TRUE(st["rest_time"].is_number()) << "stone " << st["id"] << " never came to rest";
    stacked += z > 1.5 * r;
  }
  EXPECT_GT(stacked, 0);
  EXPECT_GT(s["run"]["time_stepping"]["contact_substeps"].get<long>(), 0);
}

/// A reduced riprap throw: 32 stones in two classes dumped as a bag into 4 m of water flowing at
/// a uniform 1.5 m/s (contacts by the "auto" default, stones on the bed in the rough-bed layer;
/// the prescribed current, one-way: what is tested is the DEM deposit, not the cloud).
std::string small_throw(const std::string& end, bool sleep) {
  return R"({"seed": 3, "water": {"depth": 4.0},
    "current": {"profile": "uniform", "mean_speed": 1.5},
    "domain": {"x": [-2, 20], "y": [-5, 5]},
    "stones": {"shape": "sphere", "gradation": {"table": [{"diameter": 0.25, "count": 24},
                                       {"diameter": 0.4, "count": 8}]}},
    "release": {"preset": "bag", "position": [0, 0, 3.4], "solid_fraction": 0.3},
    "fluid": {"coupling": "one_way"}, "contact": {"sleep": )" +
         std::string(sleep ? "true" : "false") + R"(}, "time": {"end": )" + end + R"(},
    "output": {"vtk": false, "hdf5": false, "report": false}})";
}

double distance(const Json& a, const Json& b) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) d2 += std::pow(a[k].get<double>() - b[k].get<double>(), 2);
  return std::sqrt(d2);
}

TEST(ContactCli, RiprapDepositLandsStaysAndSleepingDoesNotMoveIt) {
  const Json s8 = run_scene("throw8", small_throw("8", true));
  const Json s10 = run_scene("throw10", small_throw("10", true));
  const Json n8 = run_scene("throw8n", small_throw("8", false));
  EXPECT_TRUE(s8["run"]["fidelity"]["contacts"].get<std::string>().starts_with("hertz_mindlin"));
  EXPECT_EQ(s8["run"]["landed"], 32);
  EXPECT_EQ(s8["run"]["exited"], 0);
  const auto& st8 = s8["stones"];
  double drift_sleep = 0, drift_awake = 0, worst_pair = 0, moved_sum = 0, moved_max = 0;
  double sleep_sum = 0, sleep_max = 0;
  for (std::size_t i = 0; i < st8.size(); ++i) {
    const Json& a = st8[i];
    const double r = 0.5 * a["diameter"].get<double>();
    // Physics: on the bed (never below it), at rest (speed below 1 % of the terminal speed).
    EXPECT_GT(a["final_position"][2].get<double>(), r * (1.0 - 0.01)) << "stone " << a["id"];
    EXPECT_TRUE(a["rest_time"].is_number()) << "stone " << a["id"];
    for (std::size_t j = i + 1; j < st8.size(); ++j) {
      const double rj = 0.5 * st8[j]["diameter"].get<double>();
      const double overlap = r + rj - distance(a["final_position"], st8[j]["final_position"]);
      worst_pair = std::max(worst_pair, overlap / std::min(r, rj));
    }
    // The deposit stays put: two more seconds of current move no stone.
    const double moved = distance(a["final_position"], s10["stones"][i]["final_position"]);
    moved_sum += moved;
    moved_max = std::max(moved_max, moved);
    // Sleeping does not change the answer: the landing points are the same and the resting
    // positions agree with a run that integrates every stone to the end.
    drift_sleep += a["drift_x"].get<double>();
    drift_awake += n8["stones"][i]["drift_x"].get<double>();
    const double d = distance(a["final_position"], n8["stones"][i]["final_position"]);
    sleep_sum += d;
    sleep_max = std::max(sleep_max, d);
  }
  const double n = static_cast<double>(st8.size());
  std::printf(
      "small throw: worst overlap %.4f %% of r_min, T -> T + 2 s moved mean %.2e max %.2e m, "
      "sleep vs no sleep: drift %.4f / %.4f m, final positions differ mean %.2e max %.2e m, "
      "contact particle-steps %lld / %lld\n",
      100 * worst_pair, moved_sum / n, moved_max, drift_sleep / n, drift_awake / n, sleep_sum / n,
      sleep_max, s8["run"]["time_stepping"]["contact_particle_steps"].get<long long>(),
      n8["run"]["time_stepping"]["contact_particle_steps"].get<long long>());
  EXPECT_LT(worst_pair, 0.01);
  EXPECT_LT(moved_sum / n, 1e-4);
  EXPECT_LT(moved_max, 1e-3);
  EXPECT_NEAR(drift_sleep / n, drift_awake / n, 1e-3 * std::abs(drift_awake / n));
  EXPECT_LT(sleep_sum / n, 0.01 * 0.25);  // 1 % of the smaller diameter, on average
  EXPECT_LT(sleep_max, 0.1 * 0.25);       // 10 % of it for any stone
  const auto& sl = s8["run"]["time_stepping"]["sleep"];
  EXPECT_EQ(sl["asleep_at_end"], 32);
  EXPECT_GE(sl["fell_asleep"].get<int>(), 32);
  // The point of sleeping: the resting deposit costs (almost) nothing.
  EXPECT_LT(s10["run"]["time_stepping"]["contact_particle_steps"].get<double>(),
            1.05 * s8["run"]["time_stepping"]["contact_particle_steps"].get<double>());
  EXPECT_LT(s8["run"]["time_stepping"]["contact_particle_steps"].get<double>(),
            0.6 * n8["run"]["time_stepping"]["contact_particle_steps"].get<double>());
}

/// Three 0.2 m stones stacked on the bed in 5 m of still water (asleep by the time of the hit),
/// a fourth released beside the bottom one at 3 m/s hits it at t = 1.5 s (issue 11, defect 2).
std::string hanging_stack(bool sleep) {
  return R"({"water": {"depth": 5.0}, "current": {"mean_speed": 0.0},
    "domain": {"x": [-10, 10], "y": [-10, 10]}, "time": {"end": 8},
    "contact": {"model": "hertz_mindlin", "sleep": )" +
         std::string(sleep ? "true" : "false") + R"(}, "fluid": {"drag": "schiller_naumann"},
    "output": {"vtk": false, "hdf5": false, "report": false},
    "release": {"preset": "explicit", "stones": [
      {"position": [0, 0, 0.1001], "diameter": 0.2},
      {"position": [0, 0, 0.3003], "diameter": 0.2},
      {"position": [0, 0, 0.5005], "diameter": 0.2},
      {"position": [-0.201, 0, 0.1001], "diameter": 0.2, "velocity": [3, 0, 0],
       "release_time": 1.5}]}})";
}

TEST(ContactCli, KnockedStackFallsWithSleepingAsWithout) {
  // A sleeper must wake when it loses its support: the stone above a knocked-away one falls
  // (before: it stayed asleep at z = 0.5 m with nothing under it). Every stone ends on the bed
  // or on another stone, and where it rests agrees with the run without sleeping within the
  // tolerance of docs/dem.md ("Sleeping"): 10 % of its diameter plus 2 % of the distance it
  // travelled (a collision carries a perturbation along: the knocked stone rolls 1.4 m).
  const Json a = run_scene("stack_sleep", hanging_stack(true));
  const Json b = run_scene("stack_awake", hanging_stack(false));
  const auto& sa = a["stones"];
  ASSERT_EQ(sa.size(), 4u);
  double worst = 0.0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const double r = 0.5 * sa[i]["diameter"].get<double>();
    const auto& x = sa[i]["final_position"];
    bool supported = x[2].get<double>() < r * 1.01;  // on the bed
    for (std::size_t j = 0; j < sa.size(); ++j)
      if (j != i &&
          distance(x, sa[j]["final_position"]) <
              1.01 * (r + 0.5 * sa[j]["diameter"].get<double>()) &&
          sa[j]["final_position"][2].get<double>() < x[2].get<double>())
        supported = true;  // resting on a lower stone
    EXPECT_TRUE(supported) << "stone " << i << " hangs at z = " << x[2].get<double>();
    const double d = distance(x, b["stones"][i]["final_position"]);
    const double travel = distance(x, sa[i]["release_point"]);
    worst = std::max(worst, d / (0.1 * 2.0 * r + 0.02 * travel));
    std::printf(
        "stack stone %zu: z %.4f (no sleep %.4f), sleep vs no sleep %.2e m, travel %.3f m\n", i,
        x[2].get<double>(), b["stones"][i]["final_position"][2].get<double>(), d, travel);
  }
  EXPECT_LT(worst, 1.0);
  EXPECT_GE(a["run"]["time_stepping"]["sleep"]["woken"].get<int>(), 3);
}

/// One stone of diameter d resting on the flat bed in a uniform current of depth mean U.
std::string stone_on_bed(double u, const std::string& bed_layer) {
  return R"({"water": {"depth": 5.0},
    "current": {"profile": "uniform", "mean_speed": )" +
         std::to_string(u) + R"(, "bed_layer": ")" + bed_layer + R"("},
    "stones": {"shape": "sphere"},
    "domain": {"x": [-20, 20], "y": [-20, 20]}, "time": {"end": 4},
    "contact": {"model": "hertz_mindlin"},
    "output": {"vtk": false, "hdf5": false, "report": false},
    "release": {"preset": "explicit", "stones": [
      {"position": [0, 0, 0.1501], "diameter": 0.3}]}})";
}

TEST(ContactCli, StoneOnTheBedRollsOnlyAboveTheRollingResistanceThreshold) {
  // Statics of a sphere on a plane with EPSD rolling resistance (Ai et al. 2011): the limiting
  // torque mu_r r F_n holds the drag's moment F_D r about the contact while F_D <= mu_r W',
  // W' = (rho_s - rho) g V. The stone sits in the bed layer: u = (u*/kappa) ln(r/z0) with
  // z0 = k_s/30 and u* from the depth mean, U = (u*/kappa)(ln(H/z0) - 1 + z0/H) (Keulegan 1938
  // form; fluid/current.hpp), and F_D = 1/2 rho C_D pi r^2 u^2 with C_D = 0.44 (Re ~ 3e5).
  const double d = 0.3, r = 0.15, rho = 1000, rho_s = 2650, g = 9.81, mu_r = 0.1;
  const double H = 5.0, z0 = 0.1 / 30.0, kPi = 3.14159265358979;
  const double w = (rho_s - rho) * g * kPi * d * d * d / 6.0;
  const double u_c = std::sqrt(mu_r * w / (0.5 * rho * 0.44 * kPi * r * r));
  // Every stone feels one field: the uniform speed above the wall layer, min(U, u_log), scaled
  // by 1/f to keep the depth mean U, where f = (1/H) integral_0^H min(1, ln(z/z0)/A) dz
  // = 1 - z0 e^A / (A H), A = ln(H/z0) - 1 + z0/H (closed form of the integral).
  const double a = std::log(H / z0) - 1.0 + z0 / H;
  const double f = 1.0 - z0 * std::exp(a) / (a * H);
  const double U_c = u_c * f * a / std::log(r / z0);  // 1.90 m/s
  const auto travel = [&](double u, const char* layer) {
    const Json s = run_scene("bed", stone_on_bed(u, layer));
    EXPECT_EQ(s["run"]["exited"], 0);
    const auto& x = s["stones"][0]["final_position"];
    return std::hypot(x[0].get<double>(), x[1].get<double>());
  };
  const double below = travel(0.85 * U_c, "log"), above = travel(1.3 * U_c, "log");
  // Without the bed layer the stone feels the full uniform speed and rolls well below U_c.
  const double uniform = travel(0.85 * U_c, "none");
  std::printf(
      "U_c = %.3f m/s: travel %.2e m at 0.85 U_c, %.3f m at 1.3 U_c, %.3f m at 0.85 U_c "
      "without the bed layer\n",
      U_c, below, above, uniform);
  EXPECT_LT(below, 1e-3);
  EXPECT_GT(above, 0.3);
  EXPECT_GT(uniform, 0.3);
}

/// Ganser (1993) C_D at sphericity psi (isometric particles, Ganser 1993 eqs. 18-19).
double ganser_cd(double re, double psi) {
  const double k1 = 3.0 / (1.0 + 2.0 / std::sqrt(psi));
  const double k2 = std::pow(10.0, 1.8148 * std::pow(-std::log10(psi), 0.5743));
  const double rk = re * k1 * k2;
  return k2 * (24.0 / rk * (1.0 + 0.1118 * std::pow(rk, 0.6567)) + 0.4305 / (1.0 + 3305.0 / rk));
}

TEST(ContactCli, QuarryRockOnTheBedHoldsWhereASphereRollsAndMovesNearIsbash) {
  // Rock does not roll like a sphere: a block must tip over an edge, tan(pivot) = 1.02 at
  // sphericity 0.8 (dem::shape_rolling_resistance), above the friction 0.5, so a quarry-rock
  // stone on the flat bed first slides, once F_D > mu W'. Its depth-mean threshold follows as in
  // the sphere test above, with C_D from Ganser (1993) at psi = 0.8 (the rock default drag),
  // and lies near Isbash's (1936) U_c = 0.86 sqrt(2 g Delta d) for exposed stones.
  const double d = 0.3, r = 0.15, rho = 1000, rho_s = 2650, g = 9.81, mu = 0.5;
  const double H = 5.0, z0 = 0.1 / 30.0, kPi = 3.14159265358979;
  const double w = (rho_s - rho) * g * kPi * d * d * d / 6.0;
  const double a = std::log(H / z0) - 1.0 + z0 / H;
  const double f = 1.0 - z0 * std::exp(a) / (a * H);
  double u_c = 1.5;  // near-bed speed at the threshold, C_D at its own Re (fixed point)
  for (int k = 0; k < 50; ++k)
    u_c = std::sqrt(mu * w / (0.5 * rho * ganser_cd(u_c * d / 1e-6, 0.8) * kPi * r * r));
  const double U_c = u_c * f * a / std::log(r / z0);
  const double isbash = 0.86 * std::sqrt(2.0 * g * (rho_s / rho - 1.0) * d);
  const auto travel = [&](double u, const char* shape) {
    std::string scene = stone_on_bed(u, "log");
    scene.replace(scene.find(R"("shape": "sphere")"), 17, shape);
    // Statics only: no sleeping (a sphere just above its threshold can fall asleep while it
    // starts to roll; see the note of session 4).
    const std::string c = R"("model": "hertz_mindlin")";
    scene.replace(scene.find(c), c.size(), c + R"(, "sleep": false)");
    const Json s = run_scene("rock", scene);
    EXPECT_EQ(s["run"]["exited"], 0);
    const auto& x = s["stones"][0]["final_position"];
    return std::hypot(x[0].get<double>(), x[1].get<double>());
  };
  const char* rock = R"("shape": {"rock": {"sphericity": 0.8}})";
  const char* sphere = R"("shape": "sphere")";
  const double rock_below = travel(0.9 * U_c, rock), rock_above = travel(1.25 * U_c, rock);
  const double sphere_below = travel(0.9 * U_c, sphere);
  std::printf(
      "rock U_c = %.3f m/s (Isbash exposed %.3f): travel %.2e m at 0.9 U_c, %.3f m at 1.25 U_c; "
      "a sphere at 0.9 U_c: %.3f m\n",
      U_c, isbash, rock_below, rock_above, sphere_below);
  EXPECT_LT(rock_below, 1e-3);
  EXPECT_GT(rock_above, 0.3);
  EXPECT_GT(sphere_below, 0.3);  // the sphere's own threshold is 1.90 m/s (test above)
  EXPECT_NEAR(U_c / isbash, 1.0, 0.15);
}

}  // namespace

TEST(ContactCli, AStoneReleasedBetweenTwoOuterStepsMeetsTheStoneBelowItAtOnce) {
  // The run loop joins a stone released inside an outer step at the next grid time, flown alone
  // from its release state, only where nothing can meet it before then (contact_run.cpp,
  // plan_joins). Here it cannot: a 0.1 m stone released at t = 0.255 s (half-way between two
  // 0.01 s outer steps) 1.1 mm above another resting on the bed (centre at r = 0.05 m, static
  // overlap about 1 um), at 1 m/s downwards, touches it after 1.1 mm / 1 m/s = 1.1 ms (gravity
  // and drag change that by under 1 %). Flown alone to 0.26 s it would overlap it by about
  // 4 mm, beyond the overlap guard (5 % of r = 2.5 mm), or miss the contact's start.
  const Json s = run_scene("join_cut", R"({"water": {"depth": 5.0}, "current": {"mean_speed": 0.0},
    "domain": {"x": [-5, 5], "y": [-5, 5]}, "time": {"end": 0.5},
    "contact": {"model": "hertz_mindlin"},
    "output": {"vtk": false, "hdf5": false, "report": false},
    "release": {"preset": "explicit", "stones": [
      {"position": [0, 0, 0.0501], "diameter": 0.1},
      {"position": [0, 0, 0.1511], "diameter": 0.1, "velocity": [0, 0, -1],
       "release_time": 0.255}]}})");
  const auto& b = s["stones"][1];
  ASSERT_TRUE(b["settling_time"].is_number()) << b.dump();
  EXPECT_NEAR(b["settling_time"].get<double>(), 1.1e-3, 0.02e-3);
  // It bounced off the stone below and rests on it, not in it.
  EXPECT_GT(b["final_position"][2].get<double>(), 0.1501 - 0.05 * 0.05);
}
