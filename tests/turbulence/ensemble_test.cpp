// Monte Carlo, sweeps and the Slurm scripts, through the riprap binary on a cheap scene (point
// particles, 20 stones): same seed, same aggregate bytes; the confidence band of the mean drift
// shrinks as 1/sqrt(N); the emitted Slurm scripts are valid bash and their commands, run here in
// place of srun, give the local run's aggregate; a sweep over the current speed finds drift
// growing with it; bad input exits 2 naming the key.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const fs::path kTmp = fs::temp_directory_path() / ("riprap-ensemble-" + std::to_string(::getpid()));

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

fs::path cheap_scene() {
  fs::create_directories(kTmp);
  const fs::path p = kTmp / "cheap.json";
  std::ofstream(p) << R"({"name": "cheap", "seed": 3, "water": {"depth": 10.0},
    "current": {"profile": "uniform", "mean_speed": 1.5, "turbulence": "nezu_nakagawa"},
    "domain": {"x": [-20, 60], "y": [-20, 20]},
    "stones": {"shape": "sphere", "gradation": {"table": [{"mass": 5, "count": 10},
                                                         {"mass": 50, "count": 10}]}},
    "release": {"preset": "point", "position": [0, 0, 9.5]},
    "contact": {"model": "none"},
    "design": {"area": [[2, -3], [12, -3], [12, 3], [2, 3]], "thickness": 0.2},
    "uncertainty": {"members": 8, "position_error": 0.5, "current_speed": 0.1},
    "output": {"frames_per_second": 2, "vtk": false, "hdf5": false, "report": false}})";
  return p;
}

std::string riprap() {
  return RIPRAP_BINARY;
}

nlohmann::json mc(const std::string& dir, int n, const std::string& extra = "") {
  const std::string out = (kTmp / dir).string();
  EXPECT_EQ(sh(riprap() + " montecarlo " + cheap_scene().string() + " --out " + out +
               " --members " + std::to_string(n) + " --jobs 2 --quiet " + extra),
            0);
  return nlohmann::json::parse(slurp(fs::path(out) / "montecarlo.json"));
}

TEST(MonteCarlo, SameSeedSameAggregateBytes) {
  mc("a", 8);
  mc("b", 8);
  EXPECT_EQ(slurp(kTmp / "a" / "montecarlo.json"), slurp(kTmp / "b" / "montecarlo.json"));
  EXPECT_EQ(slurp(kTmp / "a" / "landing_probability.csv"),
            slurp(kTmp / "b" / "landing_probability.csv"));
  EXPECT_TRUE(fs::exists(kTmp / "a" / "members" / "0007" / "summary.json"));
  const std::string html = slurp(kTmp / "a" / "montecarlo.html");
  EXPECT_NE(html.find("<polygon"), std::string::npos);  // the design area on the map
  // Another seed, another aggregate.
  mc("c", 8, "--set seed=4");
  EXPECT_NE(slurp(kTmp / "a" / "montecarlo.json"), slurp(kTmp / "c" / "montecarlo.json"));
}

TEST(MonteCarlo, BandShrinksAsOneOverSqrtN) {
  const nlohmann::json a = mc("n16", 16), b = mc("n64", 64);
  ASSERT_EQ(a["classes"].size(), b["classes"].size());
  double log_ratio = 0.0;
  for (std::size_t c = 0; c < a["classes"].size(); ++c) {
    const double r = a["classes"][c]["drift_x"]["ci95"].get<double>() /
                     b["classes"][c]["drift_x"]["ci95"].get<double>();
    std::printf("class %zu: ci95 N=16 %.4f m, N=64 %.4f m, ratio %.3f (1/sqrt(N): 2)\n", c,
                a["classes"][c]["drift_x"]["ci95"].get<double>(),
                b["classes"][c]["drift_x"]["ci95"].get<double>(), r);
    log_ratio += std::log(r) / static_cast<double>(a["classes"].size());
  }
  // sqrt(64/16) = 2; the spread between members is itself estimated from 16 members (about
  // +-18 % at one standard error), hence the band.
  EXPECT_GT(std::exp(log_ratio), 1.5);
  EXPECT_LT(std::exp(log_ratio), 2.7);
}

TEST(MonteCarlo, SlurmScriptRunsLocallyToTheSameAggregate) {
  mc("local", 8);
  const fs::path out = kTmp / "slurm";
  ASSERT_EQ(sh(riprap() + " montecarlo " + cheap_scene().string() + " --out " + out.string() +
               " --members 8 --emit slurm --quiet > /dev/null"),
            0);
  const fs::path arr = out / "montecarlo.sbatch", gather = out / "montecarlo-gather.sbatch";
  EXPECT_EQ(sh("bash -n " + arr.string()), 0);
  EXPECT_EQ(sh("bash -n " + gather.string()), 0);
  EXPECT_NE(slurp(arr).find("#SBATCH --array=0-7"), std::string::npos);
  for (int k = 0; k < 8; ++k)
    ASSERT_EQ(sh("SRUN= SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " bash " + arr.string()), 0);
  ASSERT_EQ(sh("bash " + gather.string() + " > /dev/null"), 0);
  EXPECT_EQ(slurp(kTmp / "local" / "montecarlo.json"), slurp(out / "montecarlo.json"));
}

TEST(Sweep, DriftGrowsWithTheCurrent) {
  const fs::path out = kTmp / "sweep";
  ASSERT_EQ(sh(riprap() + " sweep " + cheap_scene().string() + " --out " + out.string() +
               " --vary current.mean_speed=0.5,1.0,1.5 --jobs 2 --quiet 2> /dev/null"),
            0);
  const auto j = nlohmann::json::parse(slurp(out / "sweep.json"));
  ASSERT_EQ(j["runs"].size(), 3u);
  for (const auto& t : j["trends"]) EXPECT_EQ(t["drift_x_trend"], "increases") << t.dump();
  EXPECT_NE(slurp(out / "sweep.html").find("<svg"), std::string::npos);
  // Slurm for a sweep: one task per run.
  const fs::path s2 = kTmp / "sweep-slurm";
  ASSERT_EQ(sh(riprap() + " sweep " + cheap_scene().string() + " --out " + s2.string() +
               " --vary current.mean_speed=0.5,1.0,1.5 --emit slurm > /dev/null"),
            0);
  EXPECT_EQ(sh("bash -n " + (s2 / "sweep.sbatch").string()), 0);
  EXPECT_NE(slurp(s2 / "sweep.sbatch").find("#SBATCH --array=0-2"), std::string::npos);
}

// riprap plan with turbulence (app/plan.cpp): the search runs on the mean flow, so it finds
// the release of the same scene without turbulence, bit for bit; the turbulent ensemble at the
// planned release then scatters (identical inputs, other seeds) and its mean centroid stays on the
// target within the walk's 1 % bias of the offset plus the ensemble's own 95 % band.
TEST(Plan, TurbulentSceneSearchesOnTheMeanFlowAndConfirmsWithAnEnsemble) {
  const fs::path out = kTmp / "plan";
  ASSERT_EQ(sh(riprap() + " plan " + cheap_scene().string() + " --target 8,1 --out " +
               out.string() + " --ensemble 6 --quiet"),
            0);
  const auto j = nlohmann::json::parse(slurp(out / "plan.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  // The search saw the mean flow: the same release as the plan of the scene without turbulence.
  const fs::path calm = kTmp / "plan-calm";
  ASSERT_EQ(sh(riprap() + " plan " + cheap_scene().string() + " --target 8,1 --out " +
               calm.string() + " --set current.turbulence=none --quiet"),
            0);
  const auto c = nlohmann::json::parse(slurp(calm / "plan.json"));
  EXPECT_EQ(j["release"], c["release"]) << "the search tiers must see the mean flow";
  EXPECT_TRUE(c["turbulence"].is_null());
  const auto& t = j["turbulence"];
  ASSERT_TRUE(t.is_object()) << j.dump(2);
  EXPECT_EQ(t["members"], 6);
  EXPECT_EQ(t["members_landed"], 6);
  const double sd = std::hypot(t["centroid_sd_along_current"].get<double>(),
                               t["centroid_sd_across_current"].get<double>());
  EXPECT_GT(sd, 0.005);  // the members differ: the walk ran
  const double offset = std::abs(j["offset_along_current"].get<double>());
  EXPECT_LT(t["miss_of_mean"].get<double>(),
            0.05 + 0.01 * offset + t["ci95_of_mean"].get<double>());
  EXPECT_EQ(t["member_results"].size(), 6u);
}

TEST(Ensemble, BadInputExitsTwoNamingTheKey) {
  const std::string base = riprap() + " montecarlo " + cheap_scene().string() + " --out " +
                           (kTmp / "bad").string() + " --quiet ";
  EXPECT_EQ(sh(base + "--set uncertainty.position_error=-1 2> " + (kTmp / "e1").string()), 2);
  EXPECT_NE(slurp(kTmp / "e1").find("/uncertainty/position_error"), std::string::npos);
  EXPECT_EQ(
      sh(riprap() + " sweep " + cheap_scene().string() + " --out " + (kTmp / "bad2").string() +
         " --vary current.mean_speed=1,99 2> " + (kTmp / "e2").string()),
      2);
  EXPECT_NE(slurp(kTmp / "e2").find("/current/mean_speed"), std::string::npos);
}

}  // namespace
