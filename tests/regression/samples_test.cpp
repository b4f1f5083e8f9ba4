// Samples are tests (STYLE.md section 4): every samples/*.json has a "description" and a
// "check" block, and runs here at the reduced size its "check.smoke" overrides give (--set),
// with assertions on summary.json: stone count, total mass (the request: within one stone),
// landed share, the sign of the mean downstream drift, and where the stones came to rest.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "shell.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using riprap::test::slurp;

int run(const std::string& args, std::string& out) {
  const auto r = riprap::test::sh(args);
  out += r.output;
  return r.code;
}

TEST(Samples, EverySampleRunsAtSmokeSizeAndPassesItsChecks) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(RIPRAP_SOURCE_DIR) / "samples")) {
    if (entry.path().extension() != ".json") continue;
    const fs::path sample = entry.path();
    SCOPED_TRACE(sample.filename().string());
    const Json scene = Json::parse(slurp(sample), nullptr, true, /*ignore_comments=*/true);
    ASSERT_TRUE(scene.contains("description") && !scene["description"].get<std::string>().empty());
    ASSERT_TRUE(scene.contains("check")) << "a sample needs a \"check\" block";
    const Json& check = scene["check"];
    std::string args = "run " + sample.string() + " --quiet";
    for (const auto& o : check.value("smoke", Json::array()))
      args += " --set " + o.get<std::string>();
    args += " --set output.vtk=false --set output.hdf5=false --set output.report=false";
    // The default sample (scripts/run-sample) runs as a user runs it: fluid.coupling auto, which
    // picks two-way there. The others run one-way here, to keep the suite short (their auto
    // choice is AutoCoupling's, tests/twoway; a two-way smoke run of each took 175 s in all).
    if (sample.stem() != "paper-2.00") args += " --set fluid.coupling=one_way";
    const fs::path out = fs::temp_directory_path() /
                         ("riprap_sample_" + sample.stem().string() + std::to_string(getpid()));
    fs::remove_all(out);
    std::string log;
    ASSERT_EQ(run(args + " --out " + out.string(), log), 0) << log;
    const Json s = Json::parse(slurp(out / "summary.json"));
    const std::size_t stones = s["run"]["stones"].get<std::size_t>();
    ASSERT_GT(stones, 0u);
    if (check.contains("stones")) {
      EXPECT_EQ(stones, check["stones"].get<std::size_t>());
    }
    double mass = 0.0, m_max = 0.0, drift = 0.0, y_min = 1e300;
    int with_drift = 0;
    for (const auto& st : s["stones"]) {
      mass += st["mass"].get<double>();
      m_max = std::max(m_max, st["mass"].get<double>());
      y_min = std::min(y_min, st["final_position"][1].get<double>());
      if (st["drift_x"].is_number()) {
        drift += st["drift_x"].get<double>();
        ++with_drift;
      }
    }
    if (check.contains("mass")) {
      EXPECT_NEAR(mass, check["mass"].get<double>(), m_max);
    }
    if (check.contains("landed_share")) {
      EXPECT_GE(s["run"]["landed"].get<double>() / static_cast<double>(stones),
                check["landed_share"].get<double>() - 1e-12);
    }
    if (check.contains("drift_x")) {
      ASSERT_GT(with_drift, 0);
      const std::string sign = check["drift_x"];
      EXPECT_TRUE(sign == "positive" ? drift > 0.0 : drift < 0.0) << "mean drift_x " << drift;
    }
    if (check.contains("final_y_min")) {
      EXPECT_GE(y_min, check["final_y_min"].get<double>());
    }
    // The realised gradation is reported against the request.
    EXPECT_TRUE(s["gradation"]["realised"]["d50"].is_number());
    fs::remove_all(out);
    ++n;
  }
  EXPECT_GE(n, 9);
}

}  // namespace
