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

#include "io_test_flow.hpp"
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

// The grid series of a two-way run: per time step the cell count, the bounds, the cell arrays,
// and the range of the pressure (a check that ParaView decoded the values, not just the header).
const char* kFlowScript = R"(import json, sys
from paraview.simple import OpenDataFile, UpdatePipeline
reader = OpenDataFile(sys.argv[1])
times = reader.TimestepValues
times = list(times) if hasattr(times, '__len__') else [times]
cells, bounds, prange = [], [], []
for t in times:
    UpdatePipeline(time=t, proxy=reader)
    info = reader.GetDataInformation()
    cells.append(info.GetNumberOfCells())
    bounds.append(list(info.GetBounds()))
    prange.append(list(reader.CellData["pressure"].GetRange()))
out = {"times": times, "cells": cells, "bounds": bounds, "pressure_range": prange,
       "arrays": sorted(reader.CellData.keys()),
       "components": {k: reader.CellData[k].GetNumberOfComponents()
                      for k in reader.CellData.keys()}}
with open(sys.argv[2], "w") as f:
    json.dump(out, f)
)";

/// The PYTHONPATH that makes pvbatch find paraview.simple: $RIPRAP_PARAVIEW_PYTHONPATH, else the
/// python3-paraview extracted by scripts/setup-paraview, else none (an apt-installed module).
std::string paraview_pythonpath() {
  if (const char* env = std::getenv("RIPRAP_PARAVIEW_PYTHONPATH")) return env;
  const fs::path dist = fs::path(RIPRAP_PARAVIEW_CACHE) / "root/usr/lib/python3/dist-packages";
  return fs::exists(dist / "paraview") ? dist.string() : std::string();
}

bool have_pvbatch() {
  if (std::system("command -v pvbatch >/dev/null 2>&1") == 0) return true;
  std::cerr << "\n*** ParaView test SKIPPED: pvbatch not found. Run scripts/setup-paraview "
               "(apt-get install paraview + python3-paraview extracted into .cache/). ***\n\n";
  return false;
}

/// Runs pvbatch on script with args; returns its log (empty on success is not required).
int run_pvbatch(const fs::path& dir, const std::string& script_text,
                const std::vector<fs::path>& args, std::string* log) {
  const fs::path script = dir / "pv_script.py";
  std::ofstream(script) << script_text;
  const std::string pp = paraview_pythonpath();
  std::string cmd = (pp.empty() ? std::string() : "PYTHONPATH='" + pp + "' ") +
                    "pvbatch --force-offscreen-rendering '" + script.string() + "'";
  for (const auto& a : args) cmd += " '" + a.string() + "'";
  cmd += " > '" + (dir / "pvbatch.log").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(dir / "pvbatch.log");
  std::stringstream text;
  text << in.rdbuf();
  *log = cmd + "\n" + text.str();
  return rc;
}

TEST(ParaView, PvbatchOpensTheSeriesWithTheRunsTimesCountsAndArrays) {
  if (!have_pvbatch()) GTEST_SKIP() << "pvbatch not found: run scripts/setup-paraview";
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

TEST(ParaView, PvbatchOpensTheFlowSeriesWithItsTimesBoundsAndCellArrays) {
  if (!have_pvbatch()) GTEST_SKIP() << "pvbatch not found: run scripts/setup-paraview";
  const io_test::FlowRun r = io_test::make_flow_run("pvflow", {"output.hdf5=false"});
  const fs::path out = r.run.dir / "check_flow.json";
  std::string log;
  const int rc = run_pvbatch(r.run.dir, kFlowScript, {r.run.dir / "vtk/flow.pvd", out}, &log);
  ASSERT_EQ(rc, 0) << log;
  std::ifstream in(out);
  ASSERT_TRUE(in) << "pvbatch wrote no result\n" << log;
  const auto j = nlohmann::json::parse(in);
  const auto& flows = r.flows;
  const fluid::Grid g = io_test::flow_grid();
  ASSERT_EQ(j["times"].size(), flows.size());
  const std::vector<double> box{g.origin.x(), g.origin.x() + g.n[0] * g.h[0],
                                g.origin.y(), g.origin.y() + g.n[1] * g.h[1],
                                g.origin.z(), g.origin.z() + g.n[2] * g.h[2]};
  for (std::size_t k = 0; k < flows.size(); ++k) {
    EXPECT_EQ(j["times"][k].get<double>(), flows[k].time) << "TimestepValues[" << k << "]";
    EXPECT_EQ(j["cells"][k].get<std::size_t>(), g.cell_count()) << "cells at step " << k;
    for (int b = 0; b < 6; ++b)
      EXPECT_NEAR(j["bounds"][k][b].get<double>(), box[std::size_t(b)], 1e-12) << "bound " << b;
    const auto [lo, hi] = std::minmax_element(flows[k].pressure.begin(), flows[k].pressure.end());
    EXPECT_EQ(j["pressure_range"][k][0].get<double>(), *lo);
    EXPECT_EQ(j["pressure_range"][k][1].get<double>(), *hi);
  }
  const std::vector<std::string> want{"fluid_fraction", "pressure", "solid_velocity", "velocity"};
  EXPECT_EQ(j["arrays"].get<std::vector<std::string>>(), want);
  EXPECT_EQ(j["components"]["velocity"].get<int>(), 3);
  EXPECT_EQ(j["components"]["solid_velocity"].get<int>(), 3);
  EXPECT_EQ(j["components"]["pressure"].get<int>(), 1);
  fs::remove_all(r.run.dir);
}

}  // namespace
