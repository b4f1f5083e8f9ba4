// A campaign run as a user runs it (issue 14 item 3): ten barge throws along a transect build a
// layer whose thickness maps are in the report; the placed mass is the sum of the loads (to one
// stone per throw); the suggested next throw, appended to the campaign and run, raises the
// coverage of the design area; bad campaigns exit 2 naming the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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

using Result = riprap::test::CommandResult;
using riprap::test::sh;

Json read_json(const fs::path& p, bool comments = false) {
  std::ifstream in(p);
  return Json::parse(in, nullptr, true, comments);
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("riprap_campaign_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const fs::path kScene = fs::path(RIPRAP_SOURCE_DIR) / "tests/data/campaign-transect.json";

// The transect campaign, run once for the whole suite (about 10 s on one core).
const Json& transect_summary() {
  static const Json s = [] {
    const fs::path d = scratch("transect");
    const Result r = sh("run " + kScene.string() + " --out " + (d / "run").string() + " -q");
    EXPECT_EQ(r.code, 0) << r.output;
    Json j = read_json(d / "run" / "summary.json");
    j["dir"] = (d / "run").string();
    return j;
  }();
  return s;
}

TEST(Campaign, PlacedMassIsTheSumOfTheLoads) {
  const Json& s = transect_summary();
  const Json& c = s["run"]["campaign"];
  ASSERT_EQ(c["throws"].size(), 10u);
  double requested = 0.0, generated = 0.0, placed = 0.0, tolerance = 0.0;
  for (const auto& t : c["throws"]) {
    requested += t["load_requested"].get<double>();
    const std::size_t first = t["stones"]["first"], count = t["stones"]["count"];
    double heaviest = 0.0;
    for (std::size_t i = first; i < first + count; ++i) {
      const Json& st = s["stones"][i];
      generated += st["mass"].get<double>();
      if (st["status"] == "landed") placed += st["mass"].get<double>();
      heaviest = std::max(heaviest, st["mass"].get<double>());
    }
    tolerance += heaviest;  // one stone per throw
    // at_rest_before_next is reported, not promised: interval auto (2 x one throw's span) does
    // not wait for rest, and on this scene a heap can slump after it (seen: throws 0-2 moving
    // at 0.03-0.15 m/s at t = 23.3 s, five seconds after throw 2 landed).
    EXPECT_TRUE(t["at_rest_before_next"].is_boolean()) << "throw " << t["throw"];
  }
  EXPECT_NEAR(requested, 40000.0, 1e-6);
  EXPECT_NEAR(placed, requested, tolerance);
  EXPECT_NEAR(c["mass_placed"].get<double>(), placed, 1e-6 * placed);
  EXPECT_NEAR(c["load_total"].get<double>(), generated, 1e-6 * generated);
  EXPECT_EQ(s["run"]["landed"], s["run"]["stones"]);
}

TEST(Campaign, LayerGrowsThrowByThrowAndTheReportShowsIt) {
  const Json& s = transect_summary();
  const Json& c = s["run"]["campaign"];
  // Each throw opens after the one before; the mean layer inside the area grows with every
  // throw that lands inside it, and the final layer is the last throw's.
  double last_mean = -1.0, last_open = -1.0;
  const Json& throws = c["throws"];
  for (std::size_t k = 0; k < throws.size(); ++k) {
    const Json& t = throws[k];
    EXPECT_GT(t["open_time"].get<double>(), last_open);
    last_open = t["open_time"].get<double>();
    // The layer after a throw is the one the next throw lands on: taken before it opens.
    EXPECT_GE(t["snapshot_time"].get<double>(), t["open_time"].get<double>());
    if (k + 1 < throws.size()) {
      EXPECT_LE(t["snapshot_time"].get<double>(), throws[k + 1]["open_time"].get<double>());
    }
    const double mean = t["layer"]["mean_thickness_inside"].get<double>();
    EXPECT_GT(mean, last_mean) << "throw " << t["throw"];
    last_mean = mean;
  }
  EXPECT_EQ(c["final"]["coverage"], c["throws"][9]["layer"]["coverage"]);
  // The layer's rock volume over the area is the map's: mean x area x (1 - n) = volume inside
  // (the map keeps every stone's volume; placement.hpp).
  const double inside = c["final"]["rock_volume_inside"].get<double>();
  EXPECT_GT(inside, 0.0);
  const fs::path dir = s["dir"].get<std::string>();
  std::ifstream in(dir / "report.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("Campaign"), std::string::npos);
  for (int k = 0; k < 10; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "campaign_throw_%02d.png", k);
    EXPECT_TRUE(fs::exists(dir / "figures" / name)) << name;
    EXPECT_NE(html.str().find(name), std::string::npos) << name;
  }
  EXPECT_TRUE(fs::exists(dir / "figures" / "campaign_next_throw.png"));
}

TEST(Campaign, SuggestedNextThrowRaisesCoverage) {
  const Json& s = transect_summary();
  const Json& c = s["run"]["campaign"];
  const Json& next = c["suggested_next_throw"];
  ASSERT_TRUE(next.is_object());
  ASSERT_TRUE(next["release_inside_domain"].get<bool>());
  const double before = c["final"]["coverage"].get<double>();
  ASSERT_LT(before, 1.0);
  // The same throws as a list (positions as thrown, loads as requested) plus the suggestion.
  Json scene = read_json(kScene, true);
  Json points = Json::array(), loads = Json::array();
  for (const auto& t : c["throws"]) {
    points.push_back(t["release"]);
    loads.push_back(t["load_requested"]);
  }
  points.push_back(next["release"]);
  const fs::path d = scratch("next");
  // Runs the ten throws plus the suggestion with its load times `factor`.
  const auto run_eleven = [&](double factor, const std::string& name) {
    Json l = loads;
    l.push_back(factor * next["load_mass"].get<double>());
    scene["campaign"] = {{"pattern", "list"}, {"points", points}, {"load_mass", l}};
    { std::ofstream(d / (name + ".json")) << scene.dump(2); }
    const Result r = sh("run " + (d / (name + ".json")).string() + " --out " + (d / name).string() +
                        " --set output.report=false --set output.hdf5=false -q");
    EXPECT_EQ(r.code, 0) << r.output;
    return read_json(d / name / "summary.json");
  };
  const Json suggested = run_eleven(1.0, "run");
  Json run2 = suggested;
  const Json& c2 = suggested["run"]["campaign"];
  ASSERT_EQ(c2["throws"].size(), 11u);
  // Adding a throw changes nothing before it opens: the first ten throws' layers and landings
  // are bit for bit the ten-throw run's, although the new throw's load (a different sample of
  // the gradation) holds a larger stone. The DEM's skin and cell size come from the gradation's
  // largest possible stone, not the largest drawn (docs/planning.md, "Campaigns"); before, they
  // followed the whole run's largest stone and throw 10's coverage went from 0.360 to 0.416.
  double d_max10 = 0.0, d_max11 = 0.0;
  std::size_t n10 = s["stones"].size();
  for (const auto& st : s["stones"]) d_max10 = std::max(d_max10, st["diameter"].get<double>());
  // The case this guards needs an eleventh throw holding a larger stone. Whether the suggested
  // load draws one is chance (its sample of the gradation); a larger load of the same throw
  // draws more stones, so try 1.5, 2 and 3 times it (the hold takes about 57 t) until one does.
  for (const double factor : {1.0, 1.5, 2.0, 3.0}) {
    if (factor > 1.0) run2 = run_eleven(factor, "run-x" + std::to_string(int(10 * factor)));
    d_max11 = 0.0;
    for (const auto& st : run2["stones"]) d_max11 = std::max(d_max11, st["diameter"].get<double>());
    std::printf("largest stone: ten throws %.4f m, with the eleventh (load x %.1f) %.4f m\n",
                d_max10, factor, d_max11);
    if (d_max11 > d_max10) break;
  }
  ASSERT_GT(d_max11, d_max10);  // the case this guards: the new throw holds a larger stone
  const Json& c11 = run2["run"]["campaign"];
  // (Throw 10's own layer is taken at the end of the ten-throw run but before the eleventh
  // opens in the other, so it is compared through its stones' landings only.)
  for (std::size_t k = 0; k < 9; ++k)
    EXPECT_EQ(c11["throws"][k]["layer"].dump(), c["throws"][k]["layer"].dump()) << "throw " << k;
  for (std::size_t i = 0; i < n10; ++i) {
    const Json &a = s["stones"][i], &b = run2["stones"][i];
    EXPECT_EQ(a["landing_point"].dump(), b["landing_point"].dump()) << "stone " << i;
    EXPECT_EQ(a["landing_time"].dump(), b["landing_time"].dump()) << "stone " << i;
  }
  // The eleventh throw raises the coverage: over the ten-throw campaign and over the same run's
  // layer just before it opened.
  const double before_same_run = c2["throws"][9]["layer"]["coverage"].get<double>();
  const double after = c2["final"]["coverage"].get<double>();
  EXPECT_GT(after, before + 0.05) << "before " << before << ", after " << after;
  EXPECT_GT(after, before_same_run + 0.05)
      << "before (same run) " << before_same_run << ", after " << after;
}

TEST(Campaign, BadCampaignsExit2NamingTheKey) {
  const std::string scene = kScene.string();
  const std::pair<std::string, std::string> cases[] = {
      {"campaign.to=[50,0]", "/campaign/to"},  // a throw outside the domain
      {"campaign.load_mass=0", "/campaign/load_mass"},
      {"campaign.load_mass=[4000,4000,4000,4000,4000,4000,4000,4000,4000,0]",
       "/campaign/load_mass/9"},
      {R"(campaign={"pattern":"list","points":[[0,0],[38.5,0]]})", "/campaign/points/1"},
      {R"(campaign={"pattern":"buoy","buoy":[5,0],"radius":40,"throws":5})", "/campaign/radius"},
      {"campaign.scatter=30", "/campaign/scatter"},
      {"campaign.radius=3", "/campaign/radius"},
      {"campaign.load_mass=90000", "/campaign/load_mass"}};
  for (const auto& [set, key] : cases) {
    for (const char* cmd : {"check ", "run "}) {
      const fs::path d = scratch("bad");
      const bool run = std::string(cmd) == "run ";
      const Result r = sh(std::string(cmd) + scene + " --set '" + set + "'" +
                          (run ? " --out " + (d / "out").string() : std::string()));
      EXPECT_EQ(r.code, 2) << cmd << set << ": " << r.output;
      EXPECT_NE(r.output.find(key), std::string::npos) << cmd << set << ": " << r.output;
      EXPECT_FALSE(fs::exists(d / "out" / "summary.json")) << set;
    }
  }
}

}  // namespace

namespace {

// Issue 14: the deposit profile's layer porosity is the scene's design.porosity (it was a fixed
// figure option of 0.4), also when the design section gives nothing else.
TEST(DepositProfile, PorosityFollowsTheScene) {
  const fs::path d = scratch("porosity");
  const std::string scene = (fs::path(RIPRAP_SOURCE_DIR) / "samples/single-stone.json").string();
  const Result r = sh("run " + scene + " --out " + (d / "run").string() +
                      " --set 'design={\"porosity\":0.3}' --set output.vtk=false -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_DOUBLE_EQ(
      read_json(d / "run" / "summary.json")["scene"]["design"]["porosity"].get<double>(), 0.3);
  std::ifstream in(d / "run" / "report.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("of porosity 0.30 over the strip"), std::string::npos);
}

}  // namespace
