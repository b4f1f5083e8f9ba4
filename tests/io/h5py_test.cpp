// results.h5 as a Python user sees it: h5py (Debian's python3-h5py under /usr/bin/python3) opens
// the file, reads the scene JSON, the history arrays with their shapes and units, and the status
// enum; the values must equal the run's. Skipped, loudly, where h5py is not installed.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/vtk_files.hpp"
#include "io_test_run.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

const char* kScript = R"(import json, sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    h = f["history"]
    enum = h5py.check_enum_dtype(h["status"].dtype)
    out = {
        "scene_json": f.attrs["scene_json"],
        "layout_version": int(f.attrs["layout_version"]),
        "steps": int(f["run"].attrs["steps"]),
        "time": [float(t) for t in h["time"][:]],
        "position_shape": list(h["position"].shape),
        "position_last": [[float(c) for c in x] for x in h["position"][-1]],
        "status_last": [int(s) for s in h["status"][-1]],
        "status_enum": {k: int(v) for k, v in enum.items()},
        "units": {k: h[k].attrs["units"] for k in ("time", "position", "velocity")},
        "landing_time": [None if t != t else float(t) for t in f["stones/landing_time"][:]],
        "maxshape": list(h["position"].maxshape[:1]),
    }
with open(sys.argv[2], "w") as g:
    json.dump(out, g)
)";

TEST(H5py, ReadsTheFileAsDocumented) {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0) {
    std::cerr << "\n*** h5py test SKIPPED: /usr/bin/python3 has no h5py "
                 "(apt-get install python3-h5py). ***\n\n";
    GTEST_SKIP() << "h5py not installed: apt-get install python3-h5py";
  }
  io_test::Run r = io_test::make_run("h5py", {"output.vtk=false"});
  const fs::path script = r.dir / "read.py", out = r.dir / "read.json";
  std::ofstream(script) << kScript;
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" +
                          (r.dir / "results.h5").string() + "' '" + out.string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  ASSERT_TRUE(in);
  const auto j = nlohmann::json::parse(in);

  const auto& sim = *r.sim;
  const auto& frames = sim.frames();
  const std::size_t n = sim.particles().size();
  EXPECT_EQ(j["scene_json"].get<std::string>(), r.scene.resolved_json);
  EXPECT_EQ(j["layout_version"].get<int>(), 1);
  EXPECT_EQ(j["steps"].get<std::int64_t>(), sim.steps());
  ASSERT_EQ(j["time"].size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k)
    EXPECT_EQ(j["time"][k].get<double>(), frames[k].time);  // Python's repr round-trips
  EXPECT_EQ(j["position_shape"], nlohmann::json::array({frames.size(), n, 3}));
  EXPECT_EQ(j["maxshape"], nlohmann::json::array({nullptr}));  // unlimited frame axis
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(j["position_last"][i][c].get<double>(), frames.back().x[i][c]);
    EXPECT_EQ(j["status_last"][i].get<int>(), io::status_code(frames.back().status[i]));
    const auto& t = sim.tracks()[i];
    if (t.status == coupling::StoneStatus::landed)
      EXPECT_EQ(j["landing_time"][i].get<double>(), t.landing_time);
    else
      EXPECT_TRUE(j["landing_time"][i].is_null()) << "NaN for stone " << i;
  }
  EXPECT_EQ(j["status_enum"],
            (nlohmann::json{{"pending", 0}, {"in_flight", 1}, {"landed", 2}, {"exited", 3}}));
  EXPECT_EQ(j["units"], (nlohmann::json{{"time", "s"}, {"position", "m"}, {"velocity", "m s-1"}}));
  fs::remove_all(r.dir);
}

}  // namespace
