// summary.json run.placement of a run whose deposit is known by construction: four stones of
// d = 0.2 m set down 1 mm above the bed in still water, two at the centres of two map cells
// inside a 2 m x 2 m design area and two outside it. The expected figures follow from the
// stones' volumes and the definitions of analysis/placement.hpp alone.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

constexpr const char* kScene = R"({
  "name": "placement-check", "water": {"depth": 2.0},
  "current": {"profile": "uniform", "mean_speed": 0.0},
  "domain": {"x": [-2, 6], "y": [-2, 2]},
  "contact": {"model": "none"},
  "release": {"preset": "explicit", "stones": [
    {"position": [0.25, 0.25, 0.101], "diameter": 0.2},
    {"position": [0.75, 0.25, 0.101], "diameter": 0.2},
    {"position": [3.25, 0.25, 0.101], "diameter": 0.2},
    {"position": [4.25, 0.25, 0.101], "diameter": 0.2}]},
  "design": {"area": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "thickness": 0.02,
             "map_cell_size": 0.5},
  "output": {"vtk": false, "hdf5": false, "report": false}
})";

TEST(Placement, SummaryReportsTheConstructedDeposit) {
  const fs::path dir = fs::temp_directory_path() / ("riprap_placement_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << kScene;
  const std::string cmd = std::string(RIPRAP_BINARY) + " run " + (dir / "scene.json").string() +
                          " --out " + (dir / "out").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir / "out" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  const auto& p = s.at("run").at("placement");
  const double pi = 3.14159265358979323846, v = pi * 0.2 * 0.2 * 0.2 / 6.0;
  // Accurate: half the stones inside; resting centroid x = mean(0.25, 0.75, 3.25, 4.25).
  EXPECT_DOUBLE_EQ(p["accurate"]["share_inside"].get<double>(), 0.5);
  EXPECT_NEAR(p["accurate"]["along_current"].get<double>(), 2.125, 1e-6);
  EXPECT_NEAR(p["accurate"]["cross_current"].get<double>(), 0.25, 1e-6);
  // Sufficient: 16 cells inside, two hold one stone each: V / ((1 - 0.4) 0.25 m^2) = 0.0279 m
  // >= 0.02 m; the other 14 are bare.
  const double t = v / (0.6 * 0.25);
  ASSERT_GE(t, 0.02);
  EXPECT_EQ(p["map"]["cells_inside"].get<int>(), 16);
  EXPECT_DOUBLE_EQ(p["sufficient"]["coverage"].get<double>(), 2.0 / 16.0);
  EXPECT_NEAR(p["sufficient"]["mean_thickness_inside"].get<double>(), 2.0 * t / 16.0, 1e-12);
  EXPECT_NEAR(p["sufficient"]["rock_volume"].get<double>(), 4 * v, 1e-12);
  EXPECT_NEAR(p["sufficient"]["rock_volume_wasted"].get<double>(), 2 * v, 1e-12);
  // Uniform: CV of a two-valued field (t on 2 of 16 cells): sqrt(q (1 - q)) / q, q = 1/8; the
  // bare 14 cells are one patch.
  EXPECT_NEAR(p["uniform"]["thickness_cv"].get<double>(), std::sqrt(0.125 * 0.875) / 0.125, 1e-9);
  EXPECT_EQ(p["uniform"]["largest_thin_patch"]["cells"].get<int>(), 14);
  fs::remove_all(dir);
}

}  // namespace
