// riprap plan --objective share (issue 14 item 2): the largest mass share resting inside the
// design area. On an L-shaped area the area's centroid lies outside the L; the share search
// must find a release whose confirmed share (at the scene's fidelity, and again by running the
// planned scene) is far above the centroid plan's. Bad input exits 2 naming the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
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
  return Json::parse(in, nullptr, true, true);
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("riprap_share_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

const fs::path kSource = RIPRAP_SOURCE_DIR;
const fs::path kScene = kSource / "tests/data/plan-share-L.json";

TEST(PlanShare, FindsTheReleaseThatPutsTheMostRockInside) {
  const fs::path d = scratch("L");
  const Result r = sh("plan " + kScene.string() + " --target design --objective share --out " +
                      (d / "plan").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const Json plan = read_json(d / "plan" / "plan.json");
  const Json& s = plan["share_search"];
  ASSERT_TRUE(s.is_object());
  const double at_centroid = s["scene"]["at_centroid_release"].get<double>();
  const double at_share = s["scene"]["at_share_release"].get<double>();
  EXPECT_EQ(s["chosen"], "share_release");
  EXPECT_LT(at_centroid, 0.5);  // the centroid of an L is outside it
  EXPECT_GT(at_share, at_centroid + 0.3) << r.output;
  EXPECT_TRUE(plan["converged"].get<bool>());
  EXPECT_GT(plan["simulations"]["fast"].get<int>(), 4);
  EXPECT_GT(plan["wall_time_s"]["total"].get<double>(), 0.0);
  // Running the planned scene on the plan's tier (one-way, docs/planning.md) gives the share
  // the plan reported.
  const Result run = sh("run " + (d / "plan" / "planned-scene.json").string() + " --out " +
                        (d / "run").string() + " --set fluid.coupling=one_way -q");
  ASSERT_EQ(run.code, 0) << run.output;
  const Json summary = read_json(d / "run" / "summary.json");
  EXPECT_NEAR(summary["run"]["placement"]["accurate"]["mass_share_inside"].get<double>(),
              plan["mass_share_inside"].get<double>(), 1e-9);
}

TEST(PlanShare, BadInputExits2NamingTheKey) {
  const fs::path d = scratch("bad");
  // share without a design area
  Result r = sh("plan " + (kSource / "samples/single-stone.json").string() +
                " --target 5,0 --objective share --out " + (d / "a").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--objective"), std::string::npos) << r.output;
  // a campaign is not one throw
  r = sh("plan " + (kSource / "tests/data/campaign-transect.json").string() +
         " --target design --out " + (d / "b").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/campaign"), std::string::npos) << r.output;
  // a target outside the domain
  r = sh("plan " + kScene.string() + " --target 100,0 --objective share --out " +
         (d / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--target"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "a" / "plan.json"));
  EXPECT_FALSE(fs::exists(d / "b" / "plan.json"));
}

}  // namespace
