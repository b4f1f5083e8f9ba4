// Stress suite (issue 15): extreme but valid scenes run through the CLI, every output checked.
//   no NaN or Inf in summary.json, results.h5 or the VTK frames (beyond the values documented
//   as "does not exist"), no stone through the bed, no energy rise without a source, mass and
//   momentum bookkeeping closed, a DEM step above the stability limit refused, guards named.
// Energy: in dry scenes E = sum(m v^2 / 2 + I w^2 / 2 + m g z), I = m d^2 / 10 (solid sphere),
// only contacts act besides gravity, and they dissipate (restitution 0.3, friction, rolling
// resistance): E may not rise from frame to frame. The elastic energy stored in contacts at a
// frame is not in the outputs, so a rise up to kElasticShare of the energy turned over in the run
// is allowed (Hertz: stored energy 2/5 F delta per contact, tiny against the fall energy).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "stress_outputs.hpp"

#include "shell.hpp"

namespace riprap::stress {
namespace {

namespace fs = std::filesystem;
const fs::path kScenes = fs::path(RIPRAP_SOURCE_DIR) / "tests/stress/scenes";
constexpr double kG = 9.81;
constexpr double kElasticShare = 1e-3;

struct RunOutput {
  int code = -1;
  std::string output;
  fs::path dir;
  Json summary;
  History h;
  std::vector<std::string> bad;  ///< non-finite values found, by place
  int vtk_files = 0;
};

using riprap::test::slurp;

RunOutput run_scene(const std::string& scene, const std::string& extra = "") {
  RunOutput r;
  r.dir = fs::temp_directory_path() /
          ("riprap_stress_" + fs::path(scene).stem().string() + "_" + std::to_string(getpid()));
  fs::remove_all(r.dir);
  const auto run = riprap::test::sh("run " + (kScenes / scene).string() + " --out " +
                                    r.dir.string() + " --quiet " + extra);
  r.code = run.code;
  r.output = run.output;
  if (r.code != 0) return r;
  r.summary = Json::parse(slurp(r.dir / "summary.json"));
  scan_summary(r.summary, r.bad);
  r.h = read_history(r.dir / "results.h5", r.bad);
  r.vtk_files = scan_vtk(r.dir / "vtk", r.bad);
  return r;
}

std::string first(const std::vector<std::string>& v, std::size_t n = 8) {
  std::string s;
  for (std::size_t i = 0; i < std::min(n, v.size()); ++i) s += "\n  " + v[i];
  return s;
}

void expect_finite_outputs(const RunOutput& r) {
  EXPECT_TRUE(r.bad.empty()) << r.bad.size() << " non-finite values:" << first(r.bad);
  EXPECT_GT(r.h.frames, 1u);
  EXPECT_EQ(r.vtk_files, static_cast<int>(r.h.frames) + 1);  // the frames and bed.vtp
}

// Flat bed at z = 0: the lowest point of a stone may sink in by at most the contact overlap.
void expect_above_bed(const History& h, double overlap_share) {
  double worst = 1e300;
  std::size_t wf = 0, wi = 0;
  for (std::size_t f = 0; f < h.frames; ++f)
    for (std::size_t i = 0; i < h.stones; ++i) {
      const double r = 0.5 * h.diameter[i];
      const double gap = (h.at(h.position, f, i, 2) - r) / r;
      if (gap < worst) worst = gap, wf = f, wi = i;
    }
  EXPECT_GE(worst, -overlap_share)
      << "stone " << wi << " at frame " << wf << " is " << -worst << " of its radius into the bed";
}

std::vector<double> dry_energy(const History& h) {
  std::vector<double> e(h.frames, 0.0);
  for (std::size_t f = 0; f < h.frames; ++f)
    for (std::size_t i = 0; i < h.stones; ++i) {
      const double m = h.mass[i], inertia = 0.1 * m * h.diameter[i] * h.diameter[i];
      double v2 = 0.0, w2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        v2 += std::pow(h.at(h.velocity, f, i, c), 2);
        w2 += std::pow(h.at(h.spin, f, i, c), 2);
      }
      e[f] += 0.5 * m * v2 + 0.5 * inertia * w2 + m * kG * h.at(h.position, f, i, 2);
    }
  return e;
}

void expect_energy_never_rises(const std::vector<double>& e) {
  const double turned_over =
      *std::max_element(e.begin(), e.end()) - *std::min_element(e.begin(), e.end());
  ASSERT_GT(turned_over, 0.0);
  for (std::size_t f = 1; f < e.size(); ++f) {
    EXPECT_LE(e[f] - e[f - 1], kElasticShare * turned_over)
        << "energy rose by " << (e[f] - e[f - 1]) / turned_over << " of " << turned_over
        << " J between frames " << f - 1 << " and " << f;
  }
  EXPECT_LT(e.back(), e.front());
}

// Every stone is accounted for, in the summary and results.h5 alike, with the same masses.
void expect_stone_bookkeeping(const RunOutput& r) {
  const Json& run = r.summary["run"];
  const std::size_t n = run["stones"].get<std::size_t>();
  EXPECT_EQ(run["landed"].get<std::size_t>() + run["exited"].get<std::size_t>() +
                run["in_flight"].get<std::size_t>(),
            n);
  ASSERT_EQ(r.summary["stones"].size(), n);
  ASSERT_EQ(r.h.stones, n);
  double m_summary = 0.0, m_h5 = 0.0, m_classes = 0.0;
  for (const auto& st : r.summary["stones"]) m_summary += st["mass"].get<double>();
  for (double m : r.h.mass) m_h5 += m;
  std::size_t counted = 0;
  for (const auto& c : r.summary["classes"]) {
    m_classes += c["count"].get<double>() * c["mass"].get<double>();
    counted += c["count"].get<std::size_t>();
  }
  EXPECT_EQ(counted, n);
  EXPECT_NEAR(m_h5, m_summary, 1e-9 * m_summary);
  EXPECT_NEAR(m_classes, m_summary, 1e-9 * m_summary);
}

TEST(Stress, DenseGrabLoadReleasedAtOnce) {
  // 2025 stones (0.10 and 0.14 m) from a 3 m^3 grab opened in 0.01 s, dry, onto the bed: they
  // end as one pile in which every stone touches others (max_contact_mode = all stones).
  const RunOutput r = run_scene("grab_dense_dry.json");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_finite_outputs(r);
  expect_stone_bookkeeping(r);
  EXPECT_GE(r.h.stones, 2000u);
  const Json& ts = r.summary["run"]["time_stepping"];
  EXPECT_EQ(ts["max_contact_mode"].get<std::size_t>(), r.h.stones);
  EXPECT_GE(ts["max_contacts"].get<std::size_t>(), r.h.stones);  // at least one per stone
  // Solid rock = capacity (1 - porosity) x density = 3.0 x 0.6 x 2650 kg, each class rounded
  // to whole stones (at most half a stone per class off).
  double mass = 0.0;
  for (double m : r.h.mass) mass += m;
  EXPECT_NEAR(mass, 3.0 * 0.6 * 2650.0, 0.5 * (1.387 + 3.807));
  expect_above_bed(r.h, 0.02);
  expect_energy_never_rises(dry_energy(r.h));
  fs::remove_all(r.dir);
}

TEST(Stress, ImpactsAtTenMetresPerSecondConserveMomentumWithoutGravity) {
  const RunOutput r = run_scene("impacts_zero_g.json");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_finite_outputs(r);
  expect_stone_bookkeeping(r);
  const History& h = r.h;
  std::array<double, 3> p0{0, 0, 0};
  double scale = 0.0;  // sum of |m v| at the start
  for (std::size_t i = 0; i < h.stones; ++i) {
    double v = 0.0;
    for (int c = 0; c < 3; ++c) {
      p0[c] += h.mass[i] * h.at(h.velocity, 0, i, c);
      v += std::pow(h.at(h.velocity, 0, i, c), 2);
    }
    scale += h.mass[i] * std::sqrt(v);
  }
  for (std::size_t f = 1; f < h.frames; ++f)
    for (int c = 0; c < 3; ++c) {
      double p = 0.0;
      for (std::size_t i = 0; i < h.stones; ++i) p += h.mass[i] * h.at(h.velocity, f, i, c);
      EXPECT_NEAR(p, p0[c], 1e-9 * scale) << "momentum component " << c << " at frame " << f;
    }
  // No gravity: the energy is kinetic only; contacts only take it away.
  std::vector<double> e = dry_energy(h);
  for (std::size_t f = 0; f < h.frames; ++f)
    for (std::size_t i = 0; i < h.stones; ++i) e[f] -= h.mass[i] * kG * h.at(h.position, f, i, 2);
  expect_energy_never_rises(e);
  fs::remove_all(r.dir);
}

TEST(Stress, BedImpactsAtTenMetresPerSecond) {
  const RunOutput r = run_scene("bed_impact_10ms.json");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_finite_outputs(r);
  expect_stone_bookkeeping(r);
  expect_above_bed(r.h, 0.05);
  expect_energy_never_rises(dry_energy(r.h));
  fs::remove_all(r.dir);
}

TEST(Stress, DemStepAboveTheStabilityLimitIsRefusedAndJustBelowItRunsOrStopsNamed) {
  const std::string scene = (kScenes / "bed_impact_10ms.json").string();
  RunOutput above = run_scene("bed_impact_10ms.json", "--set time.dem_step=0.01");
  EXPECT_EQ(above.code, 2) << above.output;
  EXPECT_NE(above.output.find("/time/dem_step: 0.01"), std::string::npos) << above.output;
  EXPECT_FALSE(fs::exists(above.dir)) << "a refused run wrote files";
  // The limit is in the message: "<= L s (Rayleigh time of the smallest stone ...)".
  std::smatch m;
  ASSERT_TRUE(std::regex_search(above.output, m, std::regex("<= ([0-9.e+-]+) s \\(Rayleigh")))
      << above.output;
  const double limit = std::stod(m[1]);
  char step[32];
  std::snprintf(step, sizeof step, "%.6g", 0.95 * limit);
  RunOutput near = run_scene("bed_impact_10ms.json", std::string("--set time.dem_step=") + step);
  EXPECT_NE(near.code, 2) << near.output;  // below the limit: accepted
  if (near.code == 0) {                    // stable: then the same physics checks hold
    expect_finite_outputs(near);
    expect_above_bed(near.h, 0.05);
    expect_energy_never_rises(dry_energy(near.h));
  } else {  // stopped by a guard, which names itself and the stone
    EXPECT_EQ(near.code, 1) << near.output;
    const std::string status = slurp(near.dir / "status.json");
    EXPECT_NE(status.find("\"failed\""), std::string::npos) << status;
    EXPECT_NE(status.find("numerical guard '"), std::string::npos) << status;
    EXPECT_NE(status.find("stone "), std::string::npos) << status;
  }
  fs::remove_all(near.dir);
}

TEST(Stress, ARunThatNeverSettlesIsStoppedByAGuardThatNamesItselfAndTheStone) {
  const RunOutput r = run_scene("rolling_forever.json");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("numerical guard 'time cap'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fastest: stone "), std::string::npos) << r.output;
  const std::string status = slurp(r.dir / "status.json");
  EXPECT_NE(status.find("\"failed\""), std::string::npos) << status;
  EXPECT_NE(status.find("time cap"), std::string::npos) << status;
  // Nothing half-written under a final name (docs/outputs.md).
  EXPECT_FALSE(fs::exists(r.dir / "summary.json"));
  EXPECT_FALSE(fs::exists(r.dir / "results.h5"));
  fs::remove_all(r.dir);
}

// With this seed the 2 m stone lands on a 0.1 m stone lying on the bed (rock holds on the bed:
// shape rolling resistance). Pinned between them, an elastic pebble's Hertz overlap under the
// boulder's momentum would be of order (15 m_boulder v^2 / (16 E* sqrt(R*)))^(2/5) ~ 0.1 r and
// more, past the overlap guard's 0.05 r; real rock breaks long before (docs/dem.md, "Crushed
// stones"), and the DEM crushes it (tests/dem/test_dem_crush.cpp). Before that rule this test
// was stopped by the guard ("overlap 0.0025 m with a wall", stone 10).
TEST(Stress, StonesFromTwoCentimetresToTwoMetresInAFourMetrePerSecondCurrent) {
  const RunOutput r = run_scene("mixed_sizes_current.json");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_finite_outputs(r);
  expect_stone_bookkeeping(r);
  expect_above_bed(r.h, 0.05);
  EXPECT_EQ(r.summary["run"]["in_flight"], 0);
  // Table classes: the masses are exactly the table's.
  double mass = 0.0;
  for (double m : r.h.mass) mass += m;
  const double want = 2650.0 * M_PI / 6.0 * (1 * 8.0 + 4 * 0.125 + 20 * 1e-3 + 40 * 8e-6);
  EXPECT_NEAR(mass, want, 1e-9 * want);
  // The current carries every class downstream; fine stones farther than the 2 m one.
  const auto& cls = r.summary["classes"];
  ASSERT_EQ(cls.size(), 4u);
  for (const auto& c : cls) EXPECT_GT(c["drift_x"]["mean"].get<double>(), 0.0);
  fs::remove_all(r.dir);
}

TEST(Stress, StonesReleasedAtTheBedAndAtTheSurface) {
  const RunOutput r = run_scene("bed_and_surface.json");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_finite_outputs(r);
  expect_stone_bookkeeping(r);
  expect_above_bed(r.h, 0.05);
  const auto& st = r.summary["stones"];
  for (const auto& s : st) {
    EXPECT_TRUE(s["status"] == "landed" || s["status"] == "exited") << s.dump();
    EXPECT_LE(s["water_entry_point"][2].get<double>(), 5.0 + 1e-9) << s.dump();
  }
  // Released touching the bed: landed at once (settling time about zero).
  EXPECT_EQ(st[0]["status"], "landed");
  EXPECT_LT(st[0]["settling_time"].get<double>(), 0.05);
  EXPECT_EQ(st[4]["status"], "landed");
  // Released above the surface: enters the water where its centre crosses it.
  EXPECT_NEAR(st[2]["water_entry_point"][2].get<double>(), 5.0, 1e-6);
  fs::remove_all(r.dir);
}

TEST(Stress, AMillionContactStepsLeaveRestingStonesAtRest) {
  const RunOutput r = run_scene("long_contact.json");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_finite_outputs(r);
  const Json& ts = r.summary["run"]["time_stepping"];
  EXPECT_GE(ts["contact_substeps"].get<double>(), 1e6);
  expect_above_bed(r.h, 0.01);
  const std::size_t last = r.h.frames - 1;
  for (std::size_t i = 0; i < r.h.stones; ++i) {
    double moved = 0.0, speed = 0.0;
    for (int c = 0; c < 3; ++c) {
      moved += std::pow(r.h.at(r.h.position, last, i, c) - r.h.at(r.h.position, 0, i, c), 2);
      speed += std::pow(r.h.at(r.h.velocity, last, i, c), 2);
    }
    EXPECT_LT(std::sqrt(moved), 1e-3) << "stone " << i << " crept";
    EXPECT_LT(std::sqrt(speed), 1e-3) << "stone " << i;
  }
  // Resting stones: the energy turned over is the settling into the contacts only; it may not
  // grow over 10^6 steps (a slow instability would).
  const std::vector<double> e = dry_energy(r.h);
  EXPECT_LE(e.back(), e.front() + 1e-9 * std::abs(e.front()));
  fs::remove_all(r.dir);
}

}  // namespace
}  // namespace riprap::stress
