// riprap plan: the planned release puts the load where it was asked to go, checked by running
// the planned scene as a user would; bad targets are refused with exit 2 naming --target.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "shell.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using Result = riprap::test::CommandResult;
using riprap::test::sh;
Json read_json(const fs::path& p) {
  std::ifstream in(p);
  return Json::parse(in);
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("riprap_plan_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

// Mass centroid of the landed stones where they came to rest, from a run's summary.json.
std::array<double, 2> resting_centroid(const Json& summary) {
  double m = 0.0, x = 0.0, y = 0.0;
  for (const auto& s : summary.at("stones")) {
    if (s.at("status") != "landed") continue;
    const double w = s.at("mass").get<double>();
    m += w;
    x += w * s.at("final_position")[0].get<double>();
    y += w * s.at("final_position")[1].get<double>();
  }
  return {x / m, y / m};
}

const fs::path kSource = RIPRAP_SOURCE_DIR;
// The planned scenes run on the tier the plan searched and confirmed on (one-way: docs/
// planning.md); the paper bag would take two-way under auto.
const std::string kQuietRun =
    " --set fluid.coupling=one_way --set output.vtk=false --set output.hdf5=false "
    "--set output.report=false -q";

TEST(Plan, SingleStoneOffsetIsItsSimulatedDrift) {
  const fs::path d = scratch("single");
  const std::string scene = (kSource / "samples/single-stone.json").string();
  ASSERT_EQ(sh("run " + scene + " --out " + (d / "run").string() + kQuietRun).code, 0);
  const Json run = read_json(d / "run" / "summary.json");
  const double drift = run["stones"][0]["drift"].get<double>();
  const double drift_x = run["stones"][0]["drift_x"].get<double>();
  ASSERT_GT(drift, 1.0);
  const Result r = sh("plan " + scene + " --target 20,1 --out " + (d / "plan").string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const Json plan = read_json(d / "plan" / "plan.json");
  EXPECT_TRUE(plan["converged"].get<bool>());
  // The planned offset (release to resting point) is the stone's own drift, to 1 % of it.
  EXPECT_NEAR(plan["offset"][0].get<double>(), drift_x, 0.01 * drift);
  EXPECT_NEAR(plan["offset"][1].get<double>(), 0.0, 0.01 * drift);
  EXPECT_NEAR(plan["release"][0].get<double>(), 20.0 - drift_x, 0.01 * drift);
  fs::remove_all(d);
}

TEST(Plan, PaperSamplePlannedSceneLandsOnTheTarget) {
  const fs::path d = scratch("paper");
  const Result r = sh("plan " + (kSource / "samples/paper-2.00.json").string() +
                      " --target 10,5 --out " + (d / "plan").string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const Json plan = read_json(d / "plan" / "plan.json");
  EXPECT_GE(plan["simulations"]["scene"].get<int>(), 1);  // confirmed at the scene's fidelity
  // Run the planned scene as written: its resting mass centroid is within 0.2 m of the target.
  ASSERT_EQ(sh("run " + (d / "plan" / "planned-scene.json").string() + " --out " +
               (d / "run").string() + kQuietRun)
                .code,
            0);
  const auto c = resting_centroid(read_json(d / "run" / "summary.json"));
  EXPECT_LT(std::hypot(c[0] - 10.0, c[1] - 5.0), 0.2) << c[0] << ", " << c[1];
  fs::remove_all(d);
}

TEST(Plan, BadTargetsExitTwoNamingTheTarget) {
  const std::string scene = (kSource / "samples/paper-2.00.json").string();
  const fs::path d = scratch("bad");
  for (const char* t : {"40,5", "10,-3", "ten,5", "10;5", "design"}) {
    const Result r = sh("plan " + scene + " --target '" + t + "' --out " + d.string() + " -q");
    EXPECT_EQ(r.code, 2) << t << ": " << r.output;
    EXPECT_NE(r.output.find("--target"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(d));  // refused before anything was written
}

}  // namespace
