// A real ParaView opens stones.pvd: pvbatch runs a small script that loads the series and prints
// the time steps, the point count at each, and the point array names; they must match the run.
// Needs pvbatch (scripts/setup-paraview); without it the test is skipped, loudly.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io_test_run.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

const char* kScript = R"(import json, sys
from paraview.simple import OpenDataFile, UpdatePipeline
reader = OpenDataFile(sys.argv[1])
times = reader.TimestepValues
times = list(times) if hasattr(times, '__len__') else [times]
points, bounds = [], []
for t in times:
    UpdatePipeline(time=t, proxy=reader)
    info = reader.GetDataInformation()
    points.append(info.GetNumberOfPoints())
    bounds.append(list(info.GetBounds()))
bed = OpenDataFile(sys.argv[2])
UpdatePipeline(proxy=bed)
out = {"times": times, "points": points, "bounds": bounds,
       "arrays": sorted(reader.PointData.keys()),
       "bed_points": bed.GetDataInformation().GetNumberOfPoints(),
       "bed_cells": bed.GetDataInformation().GetNumberOfCells()}
with open(sys.argv[3], "w") as f:
    json.dump(out, f)
)";

/// The PYTHONPATH that makes pvbatch find paraview.simple: $RIPRAP_PARAVIEW_PYTHONPATH, else the
/// python3-paraview extracted by scripts/setup-paraview, else none (an apt-installed module).
std::string paraview_pythonpath() {
  if (const char* env = std::getenv("RIPRAP_PARAVIEW_PYTHONPATH")) return env;
  const fs::path dist = fs::path(RIPRAP_PARAVIEW_CACHE) / "root/usr/lib/python3/dist-packages";
  return fs::exists(dist / "paraview") ? dist.string() : std::string();
}

TEST(ParaView, PvbatchOpensTheSeriesWithTheRunsTimesCountsAndArrays) {
  if (std::system("command -v pvbatch >/dev/null 2>&1") != 0) {
    std::cerr << "\n*** ParaView test SKIPPED: pvbatch not found. Run scripts/setup-paraview "
                 "(apt-get install paraview + python3-paraview extracted into .cache/). ***\n\n";
    GTEST_SKIP() << "pvbatch not found: run scripts/setup-paraview";
  }
  io_test::Run r = io_test::make_run("pv", {"output.hdf5=false"});
  const fs::path script = r.dir / "check_series.py", out = r.dir / "check_series.json";
  std::ofstream(script) << kScript;
  const std::string pp = paraview_pythonpath();
  const std::string cmd = (pp.empty() ? std::string() : "PYTHONPATH='" + pp + "' ") +
                          "pvbatch --force-offscreen-rendering '" + script.string() + "' '" +
                          (r.dir / "vtk/stones.pvd").string() + "' '" +
                          (r.dir / "vtk/bed.vtp").string() + "' '" + out.string() + "' > '" +
                          (r.dir / "pvbatch.log").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream log(r.dir / "pvbatch.log");
  std::stringstream log_text;
  log_text << log.rdbuf();
  ASSERT_EQ(rc, 0) << cmd << "\n"
                   << log_text.str()
                   << "\n(no paraview.simple? run scripts/setup-paraview, or set "
                      "RIPRAP_PARAVIEW_PYTHONPATH)";
  std::ifstream in(out);
  ASSERT_TRUE(in) << "pvbatch wrote no result\n" << log_text.str();
  const auto j = nlohmann::json::parse(in);

  const auto& frames = r.sim->frames();
  const std::size_t n = r.sim->particles().size();
  ASSERT_EQ(j["times"].size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(j["times"][k].get<double>(), frames[k].time) << "TimestepValues[" << k << "]";
    EXPECT_EQ(j["points"][k].get<std::size_t>(), n) << "points at frame " << k;
    double zmin = 1e300;
    for (const auto& x : frames[k].x) zmin = std::min(zmin, x.z());
    EXPECT_EQ(j["bounds"][k][4].get<double>(), zmin) << "the frame ParaView shows at t_" << k;
  }
  const std::vector<std::string> want{"angular_velocity", "class", "contact_force", "diameter",
                                      "fluid_force",      "id",    "mass",          "status",
                                      "velocity"};
  EXPECT_EQ(j["arrays"].get<std::vector<std::string>>(), want);
  EXPECT_EQ(j["bed_points"].get<int>(), 4);
  EXPECT_EQ(j["bed_cells"].get<int>(), 1);
  fs::remove_all(r.dir);
}

}  // namespace
