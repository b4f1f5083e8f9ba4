// The riprap command line as a user meets it: exit codes, broken scenes, determinism, the
// samples' physics trends and the report.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shell.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

using Result = riprap::test::CommandResult;
using riprap::test::sh;
using riprap::test::slurp;
fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("riprap_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

const fs::path kSource = RIPRAP_SOURCE_DIR;

TEST(Cli, HelpVersionAndUsageErrors) {
  EXPECT_EQ(sh("--help").code, 0);
  const Result v = sh("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("riprap "), std::string::npos);
  EXPECT_EQ(sh("run --help").code, 0);
  EXPECT_EQ(sh("frobnicate").code, 2);
  EXPECT_EQ(sh("run " + (kSource / "samples/single-stone.json").string()).code, 2);  // no --out
  EXPECT_EQ(sh("check /nonexistent/scene.json").code, 2);
}

TEST(Cli, BrokenScenesExitTwoNamingTheKeyAndWriteNothing) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "tests/data/broken")) {
    const fs::path scene = entry.path();
    std::ifstream f(scene);
    std::string first;
    std::getline(f, first);
    ASSERT_EQ(first.rfind("// expect: ", 0), 0u) << scene;
    const std::string pointer = first.substr(11);
    const Result check = sh("check " + scene.string());
    EXPECT_EQ(check.code, 2) << scene << "\n" << check.output;
    EXPECT_NE(check.output.find(pointer + ":"), std::string::npos)
        << scene.filename() << " should name " << pointer << ", said: " << check.output;
    const fs::path out = scratch("broken");
    const Result run = sh("run " + scene.string() + " --out " + out.string());
    EXPECT_EQ(run.code, 2) << scene;
    EXPECT_FALSE(fs::exists(out)) << scene << " left files behind";
    ++n;
  }
  EXPECT_GE(n, 10);
}

TEST(Cli, SceneNestedOneHundredThousandLevelsIsAnInputErrorNotACrash) {
  // Found by hand: such a scene overflowed the stack in the JSON parser (exit 139). The depth
  // is now limited before parsing, in the file and in --set values alike.
  const fs::path dir = scratch("deep");
  fs::create_directories(dir);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const fs::path scene = dir / "deep.json";
  std::ofstream(scene) << "{\"water\": " << deep << "}";
  for (const std::string& cmd :
       {"check " + scene.string(), "run " + scene.string() + " --out " + (dir / "out").string(),
        "check " + (kSource / "samples/single-stone.json").string() +
            " --set 'water=" + std::string(100000, '[') + "'"}) {
    const Result r = sh(cmd);
    EXPECT_EQ(r.code, 2) << r.output.substr(0, 300);
    EXPECT_NE(r.output.find("nested deeper than 64 levels"), std::string::npos)
        << r.output.substr(0, 300);
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(Cli, SetValueThatIsNotUtf8IsAnInputError) {
  // Found by the fuzzer (tests/fuzz): a --set value that is not JSON becomes a string as given;
  // bytes that are not UTF-8 then made writing the scene back throw (internal failure, exit 1).
  const Result r = sh("check " + (kSource / "samples/single-stone.json").string() +
                      " --set \"name=$(printf 'caf\\351')\"");  // Latin-1 e-acute
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not UTF-8"), std::string::npos) << r.output;
}

TEST(Cli, OutputFolderThatIsAFileIsAUsageError) {
  // Found by hand: --out naming an existing file ended as "internal failure" (exit 1).
  const fs::path dir = scratch("outfile");
  fs::create_directories(dir);
  const fs::path file = dir / "a_file";
  std::ofstream(file) << "not a folder\n";
  const std::string scene = (kSource / "samples/single-stone.json").string();
  for (const fs::path& out : {file, file / "sub"}) {
    const Result r = sh("run " + scene + " --out " + out.string() + " --quiet");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--out: " + out.string()), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal failure"), std::string::npos) << r.output;
  }
  EXPECT_EQ(slurp(file), "not a folder\n");
  fs::remove_all(dir);
}

Json run_sample(const std::string& sample, const fs::path& out, const std::string& extra = "") {
  const Result r = sh("run " + (kSource / "samples" / sample).string() + " --out " + out.string() +
                      " --quiet " + extra);
  EXPECT_EQ(r.code, 0) << r.output;
  return Json::parse(slurp(out / "summary.json"));
}

TEST(Cli, SameSceneAndSeedGiveIdenticalSummary) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  // Pinned to one-way: two two-way runs would add 40 s to the suite; Determinism (tests/stress)
  // compares two two-way runs of the sample.
  const std::string one_way = "--set fluid.coupling=one_way";
  Json ja = run_sample("paper-2.00.json", a, one_way),
       jb = run_sample("paper-2.00.json", b, one_way);
  ASSERT_TRUE(ja.contains("wall_time"));
  ja.erase("wall_time");  // the one place that holds wall-clock figures
  jb.erase("wall_time");
  EXPECT_EQ(ja.dump(2), jb.dump(2));
  // The file itself differs only inside "wall_time": cut it out textually and compare bytes.
  const auto cut = [](std::string s) { return s.substr(0, s.find("\"wall_time\"")); };
  EXPECT_EQ(cut(slurp(a / "summary.json")), cut(slurp(b / "summary.json")));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Cli, PaperSampleReproducesTheStudysTrends) {
  // The sample runs with contacts ("contact.model": "auto" picks hertz_mindlin for a group),
  // pinned to one-way: the drift band below is the one-way physics of single stones in the
  // prescribed current (auto runs this sample two-way; two-way's shift: TwoWayRun,
  // tests/regression).
  const fs::path out = scratch("paper");
  const Json s = run_sample("paper-2.00.json", out, "--set fluid.coupling=one_way");
  EXPECT_EQ(s["run"]["stones"], 277);
  EXPECT_EQ(s["run"]["landed"].get<int>() + s["run"]["exited"].get<int>(), 277);
  EXPECT_LE(s["run"]["exited"].get<int>(), 3);  // landed stones stay (bed layer, rolling friction)
  EXPECT_EQ(s["run"]["fidelity"]["coupling"], "one_way");
  EXPECT_TRUE(s["run"]["fidelity"]["contacts"].get<std::string>().starts_with("hertz_mindlin"));
  const auto& cls = s["classes"];
  ASSERT_EQ(cls.size(), 5u);
  const double counts[] = {39, 100, 100, 23, 15};
  const auto mean = [&](std::size_t i, const char* k) { return cls[i][k]["mean"].get<double>(); };
  for (std::size_t i = 0; i < cls.size(); ++i) {
    EXPECT_EQ(cls[i]["count"], counts[i]);
    if (i == 0) continue;
    // "In the same current, finer stones drift farther and take longer to settle." With
    // collisions the two coarsest classes (0.52 and 0.59 m, "little drift") drift and settle
    // within a few per cent of each other; their order is not resolved, so within 5 %.
    const double slack = i == 4 ? 1.05 : 1.0;
    EXPECT_LT(mean(i, "drift_x"), slack * mean(i - 1, "drift_x")) << "class " << i;
    EXPECT_LT(mean(i, "settling_time"), slack * mean(i - 1, "settling_time")) << "class " << i;
  }
  // Each class's mean drift lies below the quasi-steady U H / w_s of its stones' fall heights
  // (spin-up lag) and above 60 % of it, as for single stones (point particles: every stone; see
  // the sweep test). "The landed group is irregular ... front stones are pushed forward by those
  // behind": with collisions single stones scatter to both sides of that band.
  std::vector<double> ratio_sum(5, 0.0);
  std::vector<int> n(5, 0);
  int pushed = 0, held = 0;
  for (const auto& st : s["stones"]) {
    if (st["status"] != "landed") continue;
    const double fall =
        st["water_entry_point"][2].get<double>() - 0.5 * st["diameter"].get<double>();
    const double limit = 2.0 * fall / st["terminal_speed"].get<double>();
    const double ratio = st["drift_x"].get<double>() / limit;
    const int c = st["class"].get<int>();
    ratio_sum[c] += ratio;
    ++n[c];
    // A stone lands at its first contact with the bed or the deposit (docs/dem.md), so being
    // pushed forward by those behind shows where it comes to rest, not in its landing drift.
    const double rest_x =
        st["final_position"][0].get<double>() - st["water_entry_point"][0].get<double>();
    pushed += rest_x / limit > 1.0;
    held += ratio < 0.6;
  }
  for (int c = 0; c < 5; ++c) {
    EXPECT_LT(ratio_sum[c] / n[c], 1.0) << "class " << c;
    EXPECT_GT(ratio_sum[c] / n[c], 0.6) << "class " << c;
  }
  EXPECT_GT(pushed, 0);
  EXPECT_GT(held, 0);
  // The report is complete: no unfilled placeholder, one table row per class, closed document.
  const std::string html = slurp(out / "report.html");
  EXPECT_EQ(html.find("{{"), std::string::npos);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  EXPECT_NE(html.find("Bush et al. 2003"), std::string::npos);
  // `riprap report DIR` rebuilds the same report from summary.json alone.
  fs::remove(out / "report.html");
  EXPECT_EQ(sh("report " + out.string()).code, 0);
  EXPECT_EQ(slurp(out / "report.html"), html);
  EXPECT_EQ(Json::parse(slurp(out / "status.json"))["state"], "done");
  fs::remove_all(out);
}

TEST(Cli, PaperSweepDriftGrowsWithCurrentSettlingBarelyChanges) {
  // The study: "drift of every size class increases with current speed" (reproduced, with and
  // without contacts) and "for a given size, settling time increases with current speed". For
  // stones settling individually the current changes settling time only through the quadratic
  // drag coupling, by under 1 % between 1 and 2 m/s (SPEC.md "Settling time vs current"); a
  // larger effect needs cloud effects. That claim is about single stones, so it is checked with
  // point particles ("contact.model": "none"), where every stone also stays within the single-
  // stone drift band; with contacts collisions change settling times by a few per cent either way.
  // Both pinned to one-way (the paper bag is a cloud, so auto takes two-way): these are claims
  // about stones in the prescribed current; the two-way trends are bench/ensemble's sweep.
  std::vector<Json> point, dem;
  for (const char* v : {"1.00", "1.25", "1.50", "2.00"}) {
    const fs::path out = scratch(std::string("sweep") + v);
    point.push_back(
        run_sample(std::string("paper-") + v + ".json", out,
                   "--set fluid.coupling=one_way --set contact.model=none --set output.vtk=false"));
    dem.push_back(
        run_sample(std::string("paper-") + v + ".json", out,
                   "--set fluid.coupling=one_way --set output.vtk=false --set output.hdf5=false"));
    fs::remove_all(out);
  }
  const auto mean = [](const Json& r, std::size_t c, const char* k) {
    return r["classes"][c][k]["mean"].get<double>();
  };
  for (std::size_t c = 0; c < 5; ++c) {
    for (std::size_t k = 1; k < point.size(); ++k) {
      EXPECT_GT(mean(point[k], c, "drift_x"), mean(point[k - 1], c, "drift_x")) << "class " << c;
      EXPECT_GT(mean(dem[k], c, "drift_x"), mean(dem[k - 1], c, "drift_x")) << "class " << c;
      EXPECT_GE(mean(point[k], c, "settling_time"), mean(point[k - 1], c, "settling_time"))
          << "class " << c;
    }
    const double t1 = mean(point.front(), c, "settling_time");
    const double t2 = mean(point.back(), c, "settling_time");
    EXPECT_LT(t2 / t1 - 1.0, 0.01) << "class " << c;
  }
  // Point particles at 2 m/s under Schiller-Naumann (the single-stone result of
  // tests/verification/one_way_test.cpp): each stone's drift lies below the quasi-steady
  // U H / w_s of its fall height (the horizontal spin-up lag outweighs the vertical one) and
  // above 60 % of it. Under the samples' KochHill (C_D ~ 1.09 down to low Re) the two lags
  // nearly cancel (one stone at 1.0007 of the bound), so the upper bound is no law there.
  const fs::path sn_out = scratch("sweep-sn");
  const Json sn = run_sample("paper-2.00.json", sn_out,
                             "--set fluid.coupling=one_way --set contact.model=none "
                             "--set output.vtk=false --set fluid.drag=schiller_naumann");
  fs::remove_all(sn_out);
  for (const auto& st : sn["stones"]) {
    if (st["status"] != "landed") continue;
    const double fall =
        st["water_entry_point"][2].get<double>() - 0.5 * st["diameter"].get<double>();
    const double limit = 2.0 * fall / st["terminal_speed"].get<double>();
    EXPECT_LT(st["drift_x"].get<double>(), limit) << "stone " << st["id"];
    EXPECT_GT(st["drift_x"].get<double>(), 0.6 * limit) << "stone " << st["id"];
  }
}

TEST(Cli, DragOverrideChangesSettlingAsTheLawsTerminalSpeeds) {
  // --set fluid.drag=koch_hill_cfdem: the study's law settles each stone slower; settling
  // times scale close to the ratio of terminal speeds (from the C_D correlation: 1.918 vs 1.221 m/s
  // for a 0.075 m sphere, i.e. 1.57).
  const fs::path a = scratch("sn"), b = scratch("kh");
  const Json sn = run_sample("single-stone.json", a);
  const Json kh = run_sample("single-stone.json", b, "--set fluid.drag=koch_hill_cfdem");
  EXPECT_EQ(kh["scene"]["drag"], "koch_hill_cfdem");
  const double w_ratio = sn["classes"][0]["terminal_speed"].get<double>() /
                         kh["classes"][0]["terminal_speed"].get<double>();
  const double t_ratio = kh["classes"][0]["settling_time"]["mean"].get<double>() /
                         sn["classes"][0]["settling_time"]["mean"].get<double>();
  EXPECT_NEAR(w_ratio, 1.918 / 1.221, 0.01);  // C_D 1.086 vs 0.44, at any size in Newton's regime
  EXPECT_NEAR(t_ratio / w_ratio, 1.0, 0.1);
  EXPECT_GT(kh["stones"][0]["drift_x"].get<double>(), sn["stones"][0]["drift_x"].get<double>());
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace

namespace {

// The practice formula L = k V H / W^(1/6) (V depth-mean current, H depth, W stone mass in kg),
// with k = 0.74-0.9 from site practice for quarry rock, against a quarry-rock scene at 2 m/s:
// single stones (no contacts) of 5, 50 and 279 kg from just under the surface of 15 m of water.
// For a stone settling at w_s the quasi-steady drift is V h / w_s (h its fall height), so
// k <= k_qs = h W^(1/6) / (H w_s); the spin-up lag keeps it above 0.6 k_qs (as for the paper
// samples). In the Newton regime
// w_s = 1.391 W^(1/6) / C_D^(1/2) m/s (s = 2.65), so k_qs = (h / H) C_D^(1/2) / 1.391: practice's
// 0.74-0.9 asks for C_D ~ 1.1-1.6, what shape-aware laws give at sphericity 0.8 (Ganser 1993:
// 1.38) and spheres (C_D 0.44, k ~ 0.48) do not.
std::vector<double> practice_k(const std::string& set) {
  const fs::path dir = scratch("practice_k");
  fs::create_directories(dir);
  std::ofstream(dir / "rock.json") << R"({"water": {"depth": 15.0},
    "current": {"profile": "uniform", "mean_speed": 2.0, "bed_layer": "none"},
    "stones": {"gradation": {"table": [{"mass": 5, "count": 2}, {"mass": 50, "count": 2},
                                       {"mass": 279, "count": 2}]}},
    "release": {"preset": "point", "position": [0, 0, 14.8]},
    "contact": {"model": "none"}, "fluid": {"coupling": "one_way"},
    "output": {"vtk": false, "hdf5": false, "report": false}})";
  const Result r = sh("run " + (dir / "rock.json").string() + " --out " + (dir / "out").string() +
                      " --quiet " + set);
  EXPECT_EQ(r.code, 0) << r.output;
  const Json s = Json::parse(slurp(dir / "out/summary.json"));
  std::vector<double> k;
  for (const auto& c : s["classes"]) {
    const double kc = c["practice_k"].get<double>();
    const double h = 14.8 - 0.5 * c["diameter"].get<double>();
    const double k_qs = h * std::pow(c["mass"].get<double>(), 1.0 / 6.0) /
                        (15.0 * c["terminal_speed"].get<double>());
    EXPECT_LT(kc, k_qs) << "class " << c["class"];
    EXPECT_GT(kc, 0.6 * k_qs) << "class " << c["class"];
    std::printf("class %d: k = %.3f, k_qs = %.3f, w_s = %.3f m/s\n", c["class"].get<int>(), kc,
                k_qs, c["terminal_speed"].get<double>());
    k.push_back(kc);
  }
  fs::remove_all(dir);
  return k;
}

}  // namespace

TEST(Cli, QuarryRockDriftMatchesThePracticeFormula) {
  // Default shape (quarry rock, Ganser drag): k within practice's 0.74-0.9 widened by 20 %.
  for (const double k : practice_k("")) {
    EXPECT_GT(k, 0.8 * 0.74);
    EXPECT_LT(k, 1.2 * 0.9);
  }
  // Spheres under Schiller-Naumann drift about half as far: below the band.
  for (const double k : practice_k("--set stones.shape=sphere")) EXPECT_LT(k, 0.8 * 0.74);
}
