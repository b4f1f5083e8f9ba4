// Flow files of a two-way run (docs/outputs.md "Flow files"), from a synthetic snapshot series
// with an analytic field (io_test_flow.hpp): each flow_NNNNNN.vti read back with VTK's reader
// has the grid's geometry and, at the centre VTK computes for each cell, the analytic values;
// flow.pvd lists every frame at its time; the planes of results.h5 /flow equal the analytic
// field cut where the attributes say (interpolated as documented); /flow/last is the last
// snapshot bit for bit; the checkpoint's frame log returns the planes bit for bit; and a
// resume rebuilds results.h5 from them.
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>

#include "fluid/solver_state.hpp"
#include "io/checkpoint.hpp"
#include "io/flow_files.hpp"
#include "io_test_flow.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

class FlowFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = new io_test::FlowRun(io_test::make_flow_run("flow")); }
  static void TearDownTestSuite() {
    fs::remove_all(run_->run.dir);
    delete run_;
  }
  static const io_test::FlowRun& run() { return *run_; }
  static const fs::path& dir() { return run_->run.dir; }

 private:
  static io_test::FlowRun* run_;
};
io_test::FlowRun* FlowFiles::run_ = nullptr;

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<double> read_h5(hid_t file, const std::string& path, std::vector<hsize_t>* dims) {
  hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  if (d < 0) return {};
  hid_t s = H5Dget_space(d);
  dims->assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)), 0);
  H5Sget_simple_extent_dims(s, dims->data(), nullptr);
  H5Sclose(s);
  std::size_t n = 1;
  for (hsize_t x : *dims) n *= x;
  std::vector<double> v(n);
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  H5Dclose(d);
  return v;
}

template <class T>
std::vector<T> read_attr(hid_t file, const char* obj, const char* name, hid_t type, std::size_t n) {
  std::vector<T> v(n);
  hid_t a = H5Aopen_by_name(file, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << obj << " " << name;
  if (a < 0) return v;
  EXPECT_GE(H5Aread(a, type, v.data()), 0);
  H5Aclose(a);
  return v;
}

TEST_F(FlowFiles, EveryFrameHasASnapshotAndTheBlobMoves) {
  // Guards the test series: several frames, solids present, a field that changes in time.
  ASSERT_GE(run().flows.size(), 5u);
  ASSERT_EQ(run().flows.size(), run().run.sim->frames().size());
  const auto& last = run().flows.back().fluid_fraction;
  EXPECT_LT(*std::min_element(last.begin(), last.end()), 0.9);
  EXPECT_NE(run().flows.front().velocity[0].x(), run().flows.back().velocity[0].x());
}

TEST_F(FlowFiles, VtiHoldsTheGridAndTheAnalyticFieldAtEachCellCentre) {
  const fluid::Grid g = io_test::flow_grid();
  for (std::size_t k = 0; k < run().flows.size(); ++k) {
    const fluid::FlowSnapshot& s = run().flows[k];
    const fs::path path = dir() / "vtk" / io::flow_frame_name(k);
    EXPECT_NE(bytes_of(path).find("header_type=\"UInt64\""), std::string::npos) << path;
    vtkNew<vtkXMLImageDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    ASSERT_EQ(r->GetErrorCode(), 0u) << path;
    vtkImageData* img = r->GetOutput();
    int dims[3];
    img->GetDimensions(dims);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(dims[d], g.n[d] + 1) << "points along axis " << d;
      EXPECT_EQ(img->GetOrigin()[d], g.origin[d]);
      EXPECT_EQ(img->GetSpacing()[d], g.h[d]);
    }
    ASSERT_EQ(img->GetNumberOfCells(), static_cast<vtkIdType>(g.cell_count()));
    vtkCellData* cd = img->GetCellData();
    vtkDataArray* vel = cd->GetArray("velocity");
    vtkDataArray* p = cd->GetArray("pressure");
    vtkDataArray* a = cd->GetArray("fluid_fraction");
    vtkDataArray* us = cd->GetArray("solid_velocity");
    ASSERT_TRUE(vel && p && a && us) << path;
    ASSERT_EQ(vel->GetNumberOfComponents(), 3);
    ASSERT_EQ(us->GetNumberOfComponents(), 3);
    vtkDataArray* tv = img->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(tv, nullptr);
    EXPECT_EQ(tv->GetTuple1(0), s.time);
    for (int kk = 0; kk < g.n[2]; ++kk)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          int ijk[3] = {i, j, kk};
          const vtkIdType c = img->ComputeCellId(ijk);
          // Cell centre as VTK places the cell: its bounds from VTK's own geometry.
          double b[6];
          img->GetCellBounds(c, b);
          const Vec3 x(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
          const Vec3 u = io_test::flow_velocity(x, s.time);
          for (int d = 0; d < 3; ++d)
            ASSERT_NEAR(vel->GetComponent(c, d), u[d], 1e-13) << path << " cell " << i << j << kk;
          ASSERT_NEAR(p->GetTuple1(c), io_test::flow_pressure(x), 1e-11);
          ASSERT_NEAR(a->GetTuple1(c), io_test::flow_fraction(x, s.time), 1e-14);
          // and the stored bits are the snapshot's
          const std::size_t q = g.cell_index(i, j, kk);
          ASSERT_EQ(vel->GetComponent(c, 0), s.velocity[q].x());
          ASSERT_EQ(us->GetComponent(c, 2), s.solid_velocity[q].z());
          ASSERT_EQ(p->GetTuple1(c), s.pressure[q]);
        }
  }
}

TEST_F(FlowFiles, PvdListsEveryFlowFrameAtTheStoneFrameTimes) {
  vtkNew<vtkXMLDataParser> parser;
  const fs::path pvd = dir() / "vtk" / "flow.pvd";
  parser->SetFileName(pvd.c_str());
  ASSERT_EQ(parser->Parse(), 1) << pvd;
  vtkXMLDataElement* coll = parser->GetRootElement()->FindNestedElementWithName("Collection");
  ASSERT_NE(coll, nullptr);
  const auto& frames = run().run.sim->frames();
  ASSERT_EQ(coll->GetNumberOfNestedElements(), static_cast<int>(frames.size()));
  for (int e = 0; e < coll->GetNumberOfNestedElements(); ++e) {
    vtkXMLDataElement* ds = coll->GetNestedElement(e);
    EXPECT_EQ(std::stod(ds->GetAttribute("timestep")), frames[std::size_t(e)].time);
    EXPECT_EQ(std::string(ds->GetAttribute("file")), io::flow_frame_name(std::size_t(e)));
    EXPECT_TRUE(fs::exists(dir() / "vtk" / ds->GetAttribute("file")));
  }
}

class FlowH5 : public FlowFiles {
 protected:
  void SetUp() override {
    file_ = H5Fopen((dir() / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
  }
  hid_t file_ = -1;
};

TEST_F(FlowH5, GridAttributesAndTimes) {
  const fluid::Grid g = io_test::flow_grid();
  const auto o = read_attr<double>(file_, "/flow", "origin", H5T_NATIVE_DOUBLE, 3);
  const auto h = read_attr<double>(file_, "/flow", "spacing", H5T_NATIVE_DOUBLE, 3);
  const auto n = read_attr<int>(file_, "/flow", "cells", H5T_NATIVE_INT, 3);
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(o[std::size_t(d)], g.origin[d]);
    EXPECT_EQ(h[std::size_t(d)], g.h[std::size_t(d)]);
    EXPECT_EQ(n[std::size_t(d)], g.n[std::size_t(d)]);
  }
  std::vector<hsize_t> dims;
  const auto t = read_h5(file_, "/flow/time", &dims);
  const auto& frames = run().run.sim->frames();
  ASSERT_EQ(t.size(), frames.size());
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t[k], frames[k].time);
}

// Mid-depth z = 2 m lies between the cell layers at 1.75 and 2.25 m: the plane is their mean.
TEST_F(FlowH5, MidDepthPlaneIsTheAnalyticFieldInterpolatedToHalfDepth) {
  const fluid::Grid g = io_test::flow_grid();
  EXPECT_EQ(read_attr<double>(file_, "/flow/mid_depth", "z", H5T_NATIVE_DOUBLE, 1)[0], 2.0);
  std::vector<hsize_t> dims;
  const auto v = read_h5(file_, "/flow/mid_depth/velocity", &dims);
  const auto p = read_h5(file_, "/flow/mid_depth/pressure", &dims);
  const std::size_t nf = run().flows.size(), nx = std::size_t(g.n[0]), ny = std::size_t(g.n[1]);
  ASSERT_EQ(dims, (std::vector<hsize_t>{nf, ny, nx}));
  for (std::size_t f = 0; f < nf; ++f) {
    const double t = run().flows[f].time;
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 lo = g.cell_centre(i, j, 3), hi = g.cell_centre(i, j, 4);
        const Vec3 want = 0.5 * io_test::flow_velocity(lo, t) + 0.5 * io_test::flow_velocity(hi, t);
        const std::size_t q = (f * ny + std::size_t(j)) * nx + std::size_t(i);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(v[3 * q + std::size_t(c)], want[c], 1e-14);
        // linear in x, uniform in z: exact
        ASSERT_NEAR(p[q], io_test::flow_pressure(lo), 1e-12);
      }
  }
}

// The centreline y = 0 is the centre of cell row j = 2 (5 rows of 0.8 m from -2): that row.
TEST_F(FlowH5, CentrelineAndNearBedPlanesAreCellLayers) {
  const fluid::Grid g = io_test::flow_grid();
  EXPECT_EQ(read_attr<double>(file_, "/flow/centreline", "y", H5T_NATIVE_DOUBLE, 1)[0], 0.0);
  EXPECT_EQ(read_attr<double>(file_, "/flow/near_bed", "z", H5T_NATIVE_DOUBLE, 1)[0], 0.25);
  std::vector<hsize_t> dims;
  const auto v = read_h5(file_, "/flow/centreline/velocity", &dims);
  const auto a = read_h5(file_, "/flow/centreline/fluid_fraction", &dims);
  const std::size_t nf = run().flows.size(), nx = std::size_t(g.n[0]), nz = std::size_t(g.n[2]);
  ASSERT_EQ(dims, (std::vector<hsize_t>{nf, nz, nx}));
  const auto nb = read_h5(file_, "/flow/near_bed/solid_velocity", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{nf, std::size_t(g.n[1]), nx, 3}));
  for (std::size_t f = 0; f < nf; ++f) {
    const fluid::FlowSnapshot& s = run().flows[f];
    for (int k = 0; k < g.n[2]; ++k)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t q = (f * nz + std::size_t(k)) * nx + std::size_t(i);
        const std::size_t c = g.cell_index(i, 2, k);
        for (int d = 0; d < 3; ++d) ASSERT_EQ(v[3 * q + std::size_t(d)], s.velocity[c][d]);
        ASSERT_EQ(v[3 * q + 1], 0.0);  // v = 0.05 y
        ASSERT_EQ(a[q], s.fluid_fraction[c]);
      }
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t q = (f * std::size_t(g.n[1]) + std::size_t(j)) * nx + std::size_t(i);
        for (int d = 0; d < 3; ++d)
          ASSERT_EQ(nb[3 * q + std::size_t(d)], s.solid_velocity[g.cell_index(i, j, 0)][d]);
      }
  }
}

// The stone plane follows the mean y of the stones in flight; v = 0.05 y is linear in y, so the
// interpolated plane carries exactly v = 0.05 y_plane.
TEST_F(FlowH5, StonePlaneFollowsTheStonesMeanY) {
  std::vector<hsize_t> dims;
  const auto y = read_h5(file_, "/flow/stone_plane/y", &dims);
  const auto v = read_h5(file_, "/flow/stone_plane/velocity", &dims);
  const auto& frames = run().run.sim->frames();
  ASSERT_EQ(y.size(), frames.size());
  bool off_centre = false;
  const std::size_t per_frame = v.size() / frames.size();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < frames[f].x.size(); ++i)
      if (frames[f].status[i] == coupling::StoneStatus::moving) sum += frames[f].x[i].y(), ++n;
    if (n > 0) {
      EXPECT_NEAR(y[f], sum / n, 1e-15) << "frame " << f;
      off_centre = off_centre || std::abs(y[f]) > 0.05;
    }
    for (std::size_t q = 0; q < per_frame / 3; ++q)
      ASSERT_NEAR(v[f * per_frame + 3 * q + 1], 0.05 * y[f], 1e-15) << "frame " << f;
  }
  EXPECT_TRUE(off_centre) << "the test scene should move the plane off the centreline";
}

TEST_F(FlowH5, LastFrameIsTheFullLastSnapshotBitForBit) {
  const fluid::FlowSnapshot& s = run().flows.back();
  const fluid::Grid& g = s.grid;
  std::vector<hsize_t> dims;
  const auto v = read_h5(file_, "/flow/last/velocity", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{hsize_t(g.n[2]), hsize_t(g.n[1]), hsize_t(g.n[0]), 3}));
  ASSERT_EQ(v.size(), 3 * g.cell_count());
  EXPECT_EQ(std::memcmp(v.data(), s.velocity.data(), v.size() * sizeof(double)), 0);
  const auto p = read_h5(file_, "/flow/last/pressure", &dims);
  EXPECT_EQ(p, s.pressure);
  EXPECT_EQ(read_h5(file_, "/flow/last/fluid_fraction", &dims), s.fluid_fraction);
  const auto us = read_h5(file_, "/flow/last/solid_velocity", &dims);
  ASSERT_EQ(us.size(), 3 * g.cell_count());
  EXPECT_EQ(std::memcmp(us.data(), s.solid_velocity.data(), us.size() * sizeof(double)), 0);
  EXPECT_EQ(read_attr<double>(file_, "/flow/last", "time", H5T_NATIVE_DOUBLE, 1)[0], s.time);
  EXPECT_EQ(read_attr<std::int64_t>(file_, "/flow/last", "frame", H5T_NATIVE_INT64, 1)[0],
            static_cast<std::int64_t>(run().flows.size()) - 1);
}

io::FlowFrameSource all_of(const std::vector<fluid::FlowSnapshot>& flows) {
  return [&flows](std::size_t k) { return k < flows.size() ? &flows[k] : nullptr; };
}

bool same_plane(const io::FlowPlane& a, const io::FlowPlane& b) {
  auto bits = [](const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), 24 * x.size()) == 0;
  };
  return a.normal == b.normal && a.position == b.position && a.na == b.na && a.nb == b.nb &&
         bits(a.velocity, b.velocity) && bits(a.solid_velocity, b.solid_velocity) &&
         a.pressure == b.pressure && a.fluid_fraction == b.fluid_fraction;
}

// The frame log keeps, per frame, the planes results.h5 is rebuilt from (not the whole field:
// that is the frame's .vti, on disk before the checkpoint).
TEST_F(FlowFiles, CheckpointFrameLogReturnsThePlanesBitForBit) {
  const fs::path d = dir() / "ck";
  io::CheckpointCadence every;
  every.frames = 1;
  every.text = "1frame";
  {
    io::Checkpointer ck(d, every);
    ck.write(run().run.scene, run().run.sim->view(), io::WallTimes{}, 0.0, all_of(run().flows));
  }
  const io::LoadedCheckpoint c = io::load_checkpoint(d);
  ASSERT_TRUE(c.has_flow);
  ASSERT_EQ(c.flow.size(), run().flows.size());
  for (std::size_t k = 0; k < c.flow.size(); ++k) {
    const io::FlowFramePlanes want =
        io::flow_frame_planes(run().run.sim->frames()[k], run().flows[k]);
    EXPECT_EQ(c.flow[k].time, want.time);
    EXPECT_TRUE(fluid::same_grid(c.flow[k].grid, want.grid));
    for (std::size_t m = 0; m < want.planes.size(); ++m)
      EXPECT_TRUE(same_plane(c.flow[k].planes[m], want.planes[m]))
          << "frame " << k << " plane " << io::kFlowPlaneNames[m];
  }
  fs::remove_all(d);
}

// A resume holds no snapshot of the restored frames: results.h5 /flow is rebuilt from the
// logged planes (the same bytes), the flow frames on disk are kept, flow.pvd is rebuilt; one
// missing from disk cannot be rebuilt, is reported and left out of flow.pvd.
TEST_F(FlowFiles, ResumeRebuildsResultsFromTheLoggedPlanesAndReportsAMissingFlowFrame) {
  io_test::FlowRun r = io_test::make_flow_run("flow_resume");
  const fs::path vtk = r.run.dir / "vtk";
  const std::string frame1 = bytes_of(vtk / io::flow_frame_name(1));
  const std::string pvd = bytes_of(vtk / "flow.pvd");
  std::vector<hsize_t> dims;
  hid_t f = H5Fopen((r.run.dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const auto plane = read_h5(f, "/flow/stone_plane/velocity", &dims);
  const auto mid = read_h5(f, "/flow/mid_depth/pressure", &dims);
  H5Fclose(f);
  std::vector<io::FlowFramePlanes> logged;
  for (std::size_t k = 0; k < r.flows.size(); ++k)
    logged.push_back(io::flow_frame_planes(r.run.sim->frames()[k], r.flows[k]));
  fs::remove(vtk / io::flow_frame_name(2));
  fs::remove(vtk / "flow.pvd");
  {
    // only the latest snapshot is held (for /flow/last), as after a resumed run's last frame
    const io::FlowFrameSource last = [&r](std::size_t k) {
      return k + 1 == r.flows.size() ? &r.flows[k] : nullptr;
    };
    io::RunFileWriter w(r.run.dir, r.run.scene, r.run.sim->view(), io::RunFileWriter::Start::resume,
                        last, &logged);
    ASSERT_EQ(w.missing_flow_files(), std::vector<std::string>{io::flow_frame_name(2)});
    w.finish();
  }
  EXPECT_FALSE(fs::exists(vtk / io::flow_frame_name(2)));
  EXPECT_EQ(bytes_of(vtk / io::flow_frame_name(1)), frame1);
  const std::string now = bytes_of(vtk / "flow.pvd");
  EXPECT_EQ(now.find(io::flow_frame_name(2)), std::string::npos);
  EXPECT_NE(now.find(io::flow_frame_name(3)), std::string::npos);
  EXPECT_EQ(std::count(now.begin(), now.end(), '\n') + 1, std::count(pvd.begin(), pvd.end(), '\n'));
  f = H5Fopen((r.run.dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_h5(f, "/flow/stone_plane/velocity", &dims), plane);
  EXPECT_EQ(read_h5(f, "/flow/mid_depth/pressure", &dims), mid);
  H5Fclose(f);
  // without the logged planes a resumed two-way run cannot rebuild results.h5
  EXPECT_THROW(io::RunFileWriter(r.run.dir, r.run.scene, r.run.sim->view(),
                                 io::RunFileWriter::Start::resume, all_of(r.flows), nullptr),
               std::logic_error);
  fs::remove_all(r.run.dir);
}

TEST(FlowFilesErrors, MissingSnapshotIsALogicErrorNotAShortFile) {
  io_test::Run r;
  r.scene = scene::load_scene_text(io_test::kSceneText, {});
  r.sim = std::make_unique<coupling::Simulation>(scene::make_one_way_model(r.scene),
                                                 scene::make_stones(r.scene),
                                                 scene::make_run_controls(r.scene));
  r.sim->advance_frame();
  r.sim->advance_frame();
  std::vector<fluid::FlowSnapshot> flows{io_test::flow_snapshot_at(r.sim->frames()[0].time)};
  const fs::path d = fs::temp_directory_path() / ("riprap_io_flow_err_" + std::to_string(getpid()));
  {
    io::RunFileWriter w(d, r.scene, r.sim->view(), io::RunFileWriter::Start::fresh, all_of(flows));
    EXPECT_THROW(w.write_new_frames(), std::logic_error);
  }
  EXPECT_FALSE(fs::exists(d / "results.h5"));
  EXPECT_FALSE(fs::exists(d / "vtk" / "flow.pvd"));
  fluid::FlowSnapshot bad = flows[0];
  bad.fluid_fraction.pop_back();
  EXPECT_THROW(io::write_flow_vti(d / "bad.vti", bad), std::logic_error);
  fs::remove_all(d);
}

}  // namespace
