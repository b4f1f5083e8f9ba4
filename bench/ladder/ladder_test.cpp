// The ladder's error metrics against answers worked out by hand, and its page from a tiny scene
// run through the real program (bench_ladder --all on a few stones).
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "bench/ladder/ladder.hpp"
#include "bench/ladder/page.hpp"

namespace riprap::ladder {
namespace {

TEST(Ladder, WassersteinOfKnownSamples) {
  // Two-point samples one apart: every quantile differs by 1.
  EXPECT_DOUBLE_EQ(wasserstein1({0.0, 1.0}, {1.0, 2.0}), 1.0);
  // {0} against {0, 2}: half the mass moves by 2.
  EXPECT_DOUBLE_EQ(wasserstein1({0.0}, {2.0, 0.0}), 1.0);
  // Unequal sizes, by the CDF form W1 = integral |F - G| dx: on [1,2) |1/3 - 1/4|, on [2,3)
  // |2/3 - 1/2|, on [3,4) |1 - 3/4|: 1/12 + 1/6 + 1/4 = 1/2.
  EXPECT_NEAR(wasserstein1({3.0, 1.0, 2.0}, {1.0, 2.0, 3.0, 4.0}), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(wasserstein1({0.5, 0.5, 7.0}, {7.0, 0.5, 0.5}), 0.0);
  EXPECT_THROW(wasserstein1({}, {1.0}), std::invalid_argument);
}

TEST(Ladder, WassersteinOfAShiftIsTheShiftAndOfTwoNormalsTheirMeanGap) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> a(4000), b(5000), c;
  for (auto& x : a) x = n01(rng);
  for (auto& x : b) x = 0.3 + n01(rng);
  for (double x : a) c.push_back(x + 1.25);
  EXPECT_NEAR(wasserstein1(a, c), 1.25, 1e-12);
  // W1(N(0,1), N(0.3,1)) = 0.3; sampling error of the quantile functions about 1/sqrt(n).
  EXPECT_NEAR(wasserstein1(a, b), 0.3, 0.05);
}

Json stone(int cls, const char* status, double drift_x, double settling) {
  return {{"class", cls}, {"status", status}, {"drift_x", drift_x}, {"settling_time", settling}};
}

Json summary(std::vector<Json> stones, std::size_t classes, double design_share = -1.0) {
  Json s;
  s["classes"] = Json::array();
  for (std::size_t c = 0; c < classes; ++c)
    s["classes"].push_back({{"class", c}, {"diameter", 0.1 * static_cast<double>(c + 1)}});
  std::size_t landed = 0;
  for (const auto& st : stones) landed += st["status"] == "landed" ? 1 : 0;
  s["stones"] = stones;
  s["run"] = {{"stones", stones.size()}, {"landed", landed}};
  if (design_share >= 0.0) s["run"]["design"] = {{"share_inside", design_share}};
  return s;
}

TEST(Ladder, CompareGivesPerClassErrorsWorkedOutByHand) {
  const Json ref = summary({stone(0, "landed", 1.0, 2.0), stone(0, "landed", 1.0, 2.0),
                            stone(1, "landed", 4.0, 1.0), stone(1, "exited", 0.0, 0.0)},
                           2, 0.75);
  const Json run = summary({stone(0, "landed", 1.0, 2.0), stone(0, "landed", 2.0, 2.2),
                            stone(1, "landed", 4.2, 1.0), stone(1, "landed", 3.8, 1.0)},
                           2, 0.5);
  const RunError e = compare(run, ref);
  ASSERT_EQ(e.classes.size(), 2u);
  EXPECT_DOUBLE_EQ(e.classes[0].drift_ref, 1.0);
  EXPECT_DOUBLE_EQ(e.classes[0].drift, 1.5);
  EXPECT_DOUBLE_EQ(e.classes[0].drift_err, 0.5);
  EXPECT_NEAR(e.classes[0].settling_err, 0.05, 1e-12);  // 2.1 against 2.0
  EXPECT_DOUBLE_EQ(e.classes[0].wasserstein, 0.5);      // half the mass moved by 1
  // Class 1: mean 4.0 both (the exited stone does not count), W1 of {3.8, 4.2} vs {4}: 0.2.
  EXPECT_NEAR(e.classes[1].drift_err, 0.0, 1e-15);
  EXPECT_NEAR(e.classes[1].wasserstein, 0.2, 1e-12);
  EXPECT_NEAR(e.classes[1].wasserstein_rel, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(e.drift_err, 0.5);
  EXPECT_DOUBLE_EQ(e.wasserstein_rel, 0.5);
  EXPECT_DOUBLE_EQ(e.landed_share_diff, 0.25);  // 4/4 against 3/4
  ASSERT_TRUE(e.design_share_diff.has_value());
  EXPECT_DOUBLE_EQ(*e.design_share_diff, 0.25);
  EXPECT_FALSE(e.within_target());
  EXPECT_TRUE(compare(ref, ref).within_target());
  EXPECT_DOUBLE_EQ(compare(ref, ref).drift_err, 0.0);
}

TEST(Ladder, AClassLandingInOnlyOneRunIsAFullError) {
  const Json ref = summary({stone(0, "landed", 1.0, 2.0), stone(1, "landed", 2.0, 2.0)}, 2);
  const Json run = summary({stone(0, "landed", 1.0, 2.0), stone(1, "exited", 0.0, 0.0)}, 2);
  const RunError e = compare(run, ref);
  EXPECT_FALSE(e.classes[1].comparable);
  EXPECT_DOUBLE_EQ(e.drift_err, 1.0);
  EXPECT_THROW(compare(summary({}, 3), ref), std::runtime_error);
}

Result result(const std::string& name, const std::string& knob, double wall, double drift) {
  Result r;
  r.rung.name = name;
  r.rung.knob = knob;
  r.rung.reference = "ref";
  r.ran = true;
  r.wall_s = r.time_s = wall;
  r.error = RunError{};
  r.error->drift_err = drift;
  return r;
}

TEST(Ladder, ParetoFrontAndCheapestWithinTarget) {
  std::vector<Result> rs{result("ref", "reference", 100.0, 0.0), result("a", "k", 10.0, 0.01),
                         result("b", "k", 20.0, 0.03), result("c", "k", 5.0, 0.05),
                         result("d", "j", 30.0, 0.001)};
  rs[0].rung.reference.clear();
  const auto front = pareto_front(rs);
  // b is slower and worse than a; everything else is on the front.
  EXPECT_EQ(front, (std::vector<std::size_t>{0, 1, 3, 4}));
  EXPECT_EQ(cheapest_within_target(rs, "k"), 1);  // a: 1 % in 10 s; c is faster but 5 %
  EXPECT_EQ(cheapest_within_target(rs, "j"), 4);
  rs[1].rung.is_auto = true;  // auto competes in every knob
  EXPECT_EQ(cheapest_within_target(rs, "j"), 1);
}

TEST(Ladder, DefaultLadderHasAReferenceFinerThanEveryRung) {
  SceneFacts f;
  f.rayleigh_min = 1e-4;
  f.youngs_modulus = 5e10;
  const auto l = default_ladder(f);
  ASSERT_GE(l.size(), 10u);
  EXPECT_EQ(l[0].name, "reference");
  EXPECT_TRUE(l[0].reference.empty());
  int autos = 0;
  for (const auto& r : l) {
    autos += r.is_auto ? 1 : 0;
    for (const auto& s : r.sets) {
      if (s.rfind("time.dem_step=", 0) == 0) {
        EXPECT_LE(std::stod(s.substr(14)), 1e-4) << r.name;  // never above the Rayleigh time
        if (r.name != "reference") {
          EXPECT_GT(std::stod(s.substr(14)), 0.05e-4) << r.name;
        }
      }
    }
  }
  EXPECT_EQ(autos, 1);
  // Every rung pins the coupling (fluid.coupling auto is not this ladder's knob).
  for (const auto& r : l)
    EXPECT_NE(std::find(r.sets.begin(), r.sets.end(), "fluid.coupling=one_way"), r.sets.end())
        << r.name;
}

std::optional<double> set_value(const Rung& r, const std::string& key) {
  for (const auto& s : r.sets)
    if (s.rfind(key + "=", 0) == 0) return std::stod(s.substr(key.size() + 1));
  return std::nullopt;
}

TEST(Ladder, TwoWayLadderHasAReferenceFinerThanEveryRungAndPinsTheCoupling) {
  SceneFacts f;
  f.two_way = true;
  f.cell_size_auto = 0.4;
  f.dt_max = 0.025;
  const auto l = default_ladder(f);
  ASSERT_GE(l.size(), 10u);
  EXPECT_EQ(l[0].name, "two-way-reference");
  EXPECT_TRUE(l[0].reference.empty());
  const double h_ref = set_value(l[0], "fluid.cell_size").value();
  const double dt_ref = set_value(l[0], "fluid.dt_max").value();
  EXPECT_DOUBLE_EQ(h_ref, 0.2);
  EXPECT_DOUBLE_EQ(dt_ref, 0.00625);
  int autos = 0, one_way = 0, cells = 0;
  std::vector<double> hs;
  for (const auto& r : l) {
    autos += r.is_auto ? 1 : 0;
    if (!r.same_run_as.empty()) {  // compares two runs of the ladder, runs nothing itself
      EXPECT_TRUE(r.sets.empty()) << r.name;
      continue;
    }
    const bool tw = std::count(r.sets.begin(), r.sets.end(), "fluid.coupling=two_way") == 1;
    const bool ow = std::count(r.sets.begin(), r.sets.end(), "fluid.coupling=one_way") == 1;
    EXPECT_TRUE(tw != ow) << r.name << ": the coupling pinned exactly once";
    if (r.name != "two-way-reference") {
      EXPECT_EQ(r.reference, "two-way-reference") << r.name;
    }
    // The second-finest rung: the reference's cell at twice its step.
    if (r.check) {
      EXPECT_EQ(set_value(r, "fluid.cell_size").value(), h_ref);
      EXPECT_DOUBLE_EQ(set_value(r, "fluid.dt_max").value(), 2.0 * dt_ref);
    }
    // Never finer than the reference in either knob.
    EXPECT_GE(set_value(r, "fluid.cell_size").value_or(f.cell_size_auto), h_ref) << r.name;
    EXPECT_GE(set_value(r, "fluid.dt_max").value_or(f.dt_max), dt_ref) << r.name;
    EXPECT_NE(std::find(r.sets.begin(), r.sets.end(), "output.vtk=false"), r.sets.end());
    if (ow) {
      ++one_way;
      EXPECT_TRUE(r.companion.empty());
    } else {
      EXPECT_EQ(r.companion, "one-way") << r.name;
    }
    if (r.knob.rfind("fluid cell size", 0) == 0) {
      ++cells;
      hs.push_back(set_value(r, "fluid.cell_size").value());
    }
  }
  EXPECT_EQ(autos, 1);
  EXPECT_EQ(one_way, 1);
  EXPECT_EQ(cells, 4);
  // About 2 x coarser and 2 x finer than auto.
  EXPECT_DOUBLE_EQ(*std::min_element(hs.begin(), hs.end()), 0.5 * f.cell_size_auto);
  EXPECT_DOUBLE_EQ(*std::max_element(hs.begin(), hs.end()), 2.0 * f.cell_size_auto);
}

TEST(Ladder, TwoWayTimeIsCpuTimeLessTheOneWayCompanion) {
  std::vector<Result> rs(3);
  rs[0].rung.name = "one-way";
  rs[1].rung.name = "two-way-auto";
  rs[1].rung.companion = "one-way";
  rs[2].rung.name = "cell-2";
  rs[2].rung.companion = "one-way";
  for (auto& r : rs) r.ran = true;
  rs[0].cpu_s = 4.0;
  rs[0].wall_s = 9.0;
  rs[1].cpu_s = 30.0;
  rs[1].wall_s = 70.0;
  rs[2].cpu_s = 5.0;  // cheaper than its companion: noise, a tenth of its own is kept
  resolve_times(rs, TimeMeasure::cpu);
  EXPECT_DOUBLE_EQ(rs[0].time_s, 4.0);
  EXPECT_DOUBLE_EQ(rs[1].time_s, 26.0);
  EXPECT_DOUBLE_EQ(rs[1].companion_cpu_s, 4.0);
  EXPECT_DOUBLE_EQ(rs[2].time_s, 1.0);
  rs[0].failed = true;  // no companion measured: the whole run's CPU time
  resolve_times(rs, TimeMeasure::cpu);
  EXPECT_DOUBLE_EQ(rs[1].time_s, 30.0);
  resolve_times(rs, TimeMeasure::wall);
  EXPECT_DOUBLE_EQ(rs[1].time_s, 70.0);
}

std::string read(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The real program on a tiny scene: three stones in a bag, every rung, then the page. The
// output-cadence rungs must match auto exactly (output never changes a result).
TEST(Ladder, ProgramRunsATinySceneAndWritesThePage) {
  const auto out = std::filesystem::path(testing::TempDir()) / "riprap-ladder-test";
  std::filesystem::remove_all(out);
  const std::string scene = std::string(RIPRAP_SOURCE_DIR) + "/bench/ladder/tiny.json";
  const std::string cmd = std::string(RIPRAP_BENCH_LADDER) + " " + scene + " --out " +
                          out.string() + " --all > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(out.string() + ".log");
  const Json j = Json::parse(read(out / "ladder.json"));
  const std::string html = read(out / "ladder.html");
  EXPECT_NE(html.find("Run time against error"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"auto\">"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("not run yet"), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(out / "figures" / "pareto_drift.png"), 10000u);
  std::map<std::string, Json> by;
  for (const auto& r : j["rungs"]) by[r["name"].get<std::string>()] = r;
  ASSERT_TRUE(by.count("reference") && by.count("auto") && by.count("frames-100"));
  EXPECT_EQ(by["reference"]["error"]["drift_error"].get<double>(), 0.0);
  for (const auto& [name, r] : by) {
    EXPECT_TRUE(r["ran"].get<bool>()) << name;
    // A rung may fail only by a guard that names itself (E / 1000 overlaps more than the
    // overlap guard allows), never silently or by a crash.
    if (r["failed"].get<bool>()) {
      EXPECT_NE(r["failure"].get<std::string>().find("numerical guard"), std::string::npos)
          << name << ": " << r["failure"];
    }
  }
  EXPECT_FALSE(by["auto"]["failed"].get<bool>());
  // Auto earns its name on this scene: within the stated target of the finest setting, and
  // summary.json says which settings were automatic and against which target.
  EXPECT_TRUE(by["auto"]["error"]["within_target"].get<bool>()) << by["auto"]["error"];
  EXPECT_FALSE(by["reference"]["failed"].get<bool>());
  // Output cadence: the same stones land in the same places as with the scene's own cadence.
  const Json a = Json::parse(read(out / "rungs" / "auto" / "summary.json"));
  for (const char* f : {"frames-5", "frames-100"}) {
    const Json c = Json::parse(read(out / "rungs" / f / "summary.json"));
    EXPECT_EQ(compare(c, a).drift_err, 0.0) << f;
    EXPECT_EQ(compare(c, a).wasserstein_rel, 0.0) << f;
    EXPECT_EQ(c["stones"], a["stones"]) << f;
  }
  const Json& au = a["run"]["time_stepping"]["auto"];
  EXPECT_EQ(au["target"]["drift"].get<double>(), kTargetDrift);
  bool dem_step_auto = false;
  for (const auto& e : au["settings"])
    if (e["key"] == "/time/dem_step") dem_step_auto = e["automatic"].get<bool>();
  EXPECT_TRUE(dem_step_auto);
  const Json ref = Json::parse(read(out / "rungs" / "reference" / "summary.json"));
  for (const auto& e : ref["run"]["time_stepping"]["auto"]["settings"])
    if (e["key"] == "/time/dem_step") {
      EXPECT_FALSE(e["automatic"].get<bool>());
    }
  // A second invocation runs nothing: every rung is cached.
  const std::string again = std::string(RIPRAP_BENCH_LADDER) + " " + scene + " --out " +
                            out.string() + " > " + (out.string() + ".log2") + " 2>&1";
  ASSERT_EQ(std::system(again.c_str()), 0);
  EXPECT_NE(read(out.string() + ".log2").find("every rung is cached"), std::string::npos);
}

// The two-way ladder through the real program on the tiny scene: every rung ran on the grid it
// asked for, the one-way rung is the two-way runs' own companion (its class means are the
// reference's summary.json landing_shift one-way means), and its CPU time is what is subtracted.
TEST(Ladder, ProgramRunsTheTwoWayLadderOnATinyScene) {
  const auto out = std::filesystem::path(testing::TempDir()) / "riprap-ladder-two-way-test";
  std::filesystem::remove_all(out);
  const std::string scene = std::string(RIPRAP_SOURCE_DIR) + "/bench/ladder/tiny.json";
  const std::string cmd = std::string(RIPRAP_BENCH_LADDER) + " " + scene + " --out " +
                          out.string() + " --two-way --all > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(out.string() + ".log");
  const Json j = Json::parse(read(out / "ladder.json"));
  EXPECT_EQ(j["time_measure"], "cpu");
  const double h_auto = j["cell_size_auto"].get<double>();
  EXPECT_DOUBLE_EQ(h_auto, 0.5);  // max(2 d50, (V / 60000)^(1/3)) = max(0.5, 0.134) m
  const std::string html = read(out / "ladder.html");
  EXPECT_NE(html.find("<tr class=\"auto\">"), std::string::npos);
  EXPECT_EQ(html.find("not run yet"), std::string::npos);
  std::map<std::string, Json> by;
  for (const auto& r : j["rungs"]) by[r["name"].get<std::string>()] = r;
  ASSERT_TRUE(by.count("two-way-reference") && by.count("two-way-auto") && by.count("one-way"));
  const auto rungs = default_ladder([] {
    SceneFacts f;
    f.two_way = true;
    f.cell_size_auto = 0.5;
    f.dt_max = 0.025;
    return f;
  }());
  for (const auto& r : rungs) {
    const Json& q = by.at(r.name);
    ASSERT_TRUE(q["ran"].get<bool>() && !q["failed"].get<bool>()) << r.name << q.dump();
    if (!r.same_run_as.empty()) {  // a comparison of two runs of the ladder
      const Json a = Json::parse(read(out / "rungs" / r.same_run_as / "summary.json"));
      const Json b = Json::parse(read(out / "rungs" / r.reference / "summary.json"));
      EXPECT_EQ(q["error"]["drift_error"].get<double>(), compare(a, b).drift_err) << r.name;
      EXPECT_FALSE(q["pareto"].get<bool>()) << r.name;
      continue;
    }
    const Json s = Json::parse(read(out / "rungs" / r.name / "summary.json"));
    const std::string coupling = s["run"]["fidelity"]["coupling"].get<std::string>();
    if (r.name == "one-way") {
      EXPECT_EQ(coupling, "one_way");
      continue;
    }
    EXPECT_EQ(coupling, "two_way") << r.name;
    const Json& tw = q["two_way"];
    // The grid fits n = round(L / h) cells into the box: L / n is within h / (2 n) of h.
    const double h = set_value(r, "fluid.cell_size").value_or(h_auto);
    const double n = tw["grid_cells"][0].get<double>();
    EXPECT_NEAR(tw["cell_size"][0].get<double>(), h, 0.5 * h / n + 1e-12) << r.name;
    EXPECT_LE(tw["dt_max"].get<double>(), set_value(r, "fluid.dt_max").value_or(0.025) * 1.000001)
        << r.name;
    EXPECT_DOUBLE_EQ(q["companion_cpu_s"].get<double>(), by["one-way"]["cpu_s"].get<double>());
    EXPECT_NEAR(q["time_s"].get<double>(),
                std::max(q["cpu_s"].get<double>() - by["one-way"]["cpu_s"].get<double>(),
                         0.1 * q["cpu_s"].get<double>()),
                1e-12);
  }
  EXPECT_EQ(by["two-way-reference"]["error"]["drift_error"].get<double>(), 0.0);
  // summary.json says which grid settings were automatic: auto's cell is, the reference's is
  // the scene's (set), and a one-way run lists no grid settings; every run names its coupling.
  auto auto_entry = [&](const std::string& rung, const std::string& key) {
    const Json s = Json::parse(read(out / "rungs" / rung / "summary.json"));
    for (const auto& e : s["run"]["time_stepping"]["auto"]["settings"])
      if (e["key"] == key) return e;
    return Json();
  };
  EXPECT_TRUE(auto_entry("two-way-auto", "/fluid/cell_size")["automatic"].get<bool>());
  EXPECT_FALSE(auto_entry("two-way-reference", "/fluid/cell_size")["automatic"].get<bool>());
  EXPECT_DOUBLE_EQ(auto_entry("two-way-reference", "/fluid/cell_size")["value"].get<double>(),
                   0.25);
  EXPECT_TRUE(auto_entry("one-way", "/fluid/cell_size").is_null());
  EXPECT_EQ(auto_entry("two-way-auto", "/fluid/coupling")["value"], "two_way");
  EXPECT_EQ(auto_entry("one-way", "/fluid/coupling")["value"], "one_way");
  EXPECT_FALSE(auto_entry("one-way", "/fluid/coupling")["automatic"].get<bool>());
  // The one-way rung against the two-way reference: per class, its mean drift minus the
  // reference's is minus the reference's own landing_shift (two-way minus one-way companion).
  const Json ref = Json::parse(read(out / "rungs" / "two-way-reference" / "summary.json"));
  const Json& ow = by["one-way"]["error"]["classes"];
  ASSERT_EQ(ow.size(), 2u);
  for (std::size_t c = 0; c < ow.size(); ++c) {
    const Json& ls = ref["landing_shift"]["classes"][c];
    ASSERT_EQ(ls["landed_one_way"], ls["landed_two_way"]);  // all 3 land in both
    const double shift_x = ls["landing_shift"][0].get<double>();
    EXPECT_NEAR(ow[c]["drift_x_mean"].get<double>() - ow[c]["drift_x_mean_reference"].get<double>(),
                -shift_x, 1e-9)
        << c;
    EXPECT_GT(std::abs(shift_x), 1e-3) << "the cloud changes the landing at all";
  }
}

}  // namespace
}  // namespace riprap::ladder
