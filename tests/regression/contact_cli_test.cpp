// Contact mechanics through the CLI (dry mode, "water": null): per-stone final state in
// summary.json checked against rigid-body collision theory, and a small wet pile on the bed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

Json run_scene(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("riprap_contact_" + name + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "scene.json") << text; }
  const std::string cmd = std::string(RIPRAP_BINARY) + " run " + (dir / "scene.json").string() +
                          " --out " + (dir / "out").string() + " --quiet 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  std::ifstream f(dir / "out" / "summary.json");
  std::stringstream ss;
  ss << f.rdbuf();
  fs::remove_all(dir);
  return Json::parse(ss.str());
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
  // The Hertz damping of ORACLES.md 2.2 gives e_out = e_in (table 2.5, limit_force off).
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

}  // namespace
