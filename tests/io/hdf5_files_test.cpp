// results.h5 read back with the HDF5 C API must equal what was written (bit for bit, NaN where a
// value does not exist), the history datasets must be chunked, compressed and extensible, and
// h5dump must list exactly the layout documented in docs/outputs.md.
#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "io/hdf5_files.hpp"
#include "io/vtk_files.hpp"
#include "io_test_flow.hpp"
#include "io_test_run.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

class Hdf5Files : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = new io_test::Run(io_test::make_run("h5")); }
  static void TearDownTestSuite() {
    fs::remove_all(run_->dir);
    delete run_;
  }
  void SetUp() override {
    file_ = H5Fopen((run().dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
  }
  static const io_test::Run& run() { return *run_; }
  hid_t file_ = -1;

 private:
  static io_test::Run* run_;
};
io_test::Run* Hdf5Files::run_ = nullptr;

std::vector<hsize_t> dims_of(hid_t d) {
  hid_t s = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  H5Sclose(s);
  return dims;
}

template <class T>
std::vector<T> read_all(hid_t file, const char* path, hid_t mem_type, std::vector<hsize_t>* dims) {
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  if (d < 0) return {};
  *dims = dims_of(d);
  std::size_t count = 1;
  for (hsize_t x : *dims) count *= x;
  std::vector<T> out(count);
  EXPECT_GE(H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << path;
  H5Dclose(d);
  return out;
}

std::vector<double> read_doubles(hid_t file, const char* path, std::vector<hsize_t>* dims) {
  return read_all<double>(file, path, H5T_NATIVE_DOUBLE, dims);
}

std::string read_string_attr(hid_t obj, const char* name) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  if (a < 0) return {};
  hid_t t = H5Aget_type(a);
  EXPECT_TRUE(H5Tis_variable_str(t) > 0) << name;
  EXPECT_EQ(H5Tget_cset(t), H5T_CSET_UTF8) << name;
  char* s = nullptr;
  EXPECT_GE(H5Aread(a, t, &s), 0) << name;
  std::string out = s ? s : "";
  H5free_memory(s);
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

template <class T>
T read_scalar_attr(hid_t obj, const char* name, hid_t mem_type) {
  T v{};
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  if (a < 0) return v;
  EXPECT_GE(H5Aread(a, mem_type, &v), 0) << name;
  H5Aclose(a);
  return v;
}

/// Equal bit for bit, and NaN where the writer says "none".
void expect_same(double got, double want, const std::string& what) {
  if (std::isnan(want))
    EXPECT_TRUE(std::isnan(got)) << what << ": want NaN, got " << got;
  else
    EXPECT_EQ(got, want) << what;
}

TEST_F(Hdf5Files, RootAndRunMetadata) {
  EXPECT_EQ(read_string_attr(file_, "scene_json"), run().scene.resolved_json);
  EXPECT_FALSE(run().scene.resolved_json.empty());
  EXPECT_EQ(read_string_attr(file_, "scene_name"), "io-test");
  EXPECT_EQ(read_string_attr(file_, "riprap_version"), RIPRAP_VERSION);
  EXPECT_EQ(read_scalar_attr<int>(file_, "layout_version", H5T_NATIVE_INT),
            io::kResultsLayoutVersion);
  hid_t g = H5Gopen2(file_, "run", H5P_DEFAULT);
  ASSERT_GE(g, 0);
  const auto& sim = *run().sim;
  EXPECT_EQ(read_string_attr(g, "version"), RIPRAP_VERSION);
  EXPECT_EQ(read_scalar_attr<std::int64_t>(g, "steps", H5T_NATIVE_INT64), sim.steps());
  EXPECT_EQ(read_scalar_attr<double>(g, "simulated_time", H5T_NATIVE_DOUBLE), sim.time());
  EXPECT_EQ(read_scalar_attr<std::int64_t>(g, "frames", H5T_NATIVE_INT64),
            static_cast<std::int64_t>(sim.frames().size()));
  EXPECT_EQ(read_scalar_attr<std::int64_t>(g, "stones", H5T_NATIVE_INT64), 3);
  EXPECT_EQ(read_scalar_attr<double>(g, "frame_interval", H5T_NATIVE_DOUBLE), 0.1);
  EXPECT_EQ(read_string_attr(g, "end"), "auto");
  EXPECT_EQ(read_string_attr(g, "finished"), "yes");
  H5Gclose(g);
}

TEST_F(Hdf5Files, PerStoneDataRoundTrips) {
  const auto& p = run().sim->particles();
  const auto& tr = run().sim->tracks();
  const std::size_t n = p.size();
  std::vector<hsize_t> dims;
  EXPECT_EQ(read_all<std::int64_t>(file_, "/stones/id", H5T_NATIVE_INT64, &dims), p.id);
  EXPECT_EQ(read_all<int>(file_, "/stones/class", H5T_NATIVE_INT, &dims), p.cls);
  EXPECT_EQ(read_doubles(file_, "/stones/mass", &dims), p.mass);
  const auto diameter = read_doubles(file_, "/stones/diameter", &dims);
  const auto status = read_all<std::uint8_t>(file_, "/stones/status", H5T_NATIVE_UINT8, &dims);
  const auto landing_t = read_doubles(file_, "/stones/landing_time", &dims);
  const auto entry_t = read_doubles(file_, "/stones/entry_time", &dims);
  const auto exit_t = read_doubles(file_, "/stones/exit_time", &dims);
  const auto landing_x = read_doubles(file_, "/stones/landing_point", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{n, 3}));
  const auto entry_x = read_doubles(file_, "/stones/entry_point", &dims);
  const auto exit_x = read_doubles(file_, "/stones/exit_point", &dims);
  const auto release_x = read_doubles(file_, "/stones/release_point", &dims);
  const double nan = std::nan("");
  std::set<int> statuses;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = tr[i];
    const bool landed = t.status == coupling::StoneStatus::landed;
    const bool exited = t.status == coupling::StoneStatus::exited;
    statuses.insert(status[i]);
    EXPECT_EQ(diameter[i], 2.0 * p.radius[i]);
    EXPECT_EQ(status[i], io::status_code(t.status));
    expect_same(landing_t[i], landed ? t.landing_time : nan, "landing_time");
    expect_same(entry_t[i], t.entered ? t.entry_time : nan, "entry_time");
    expect_same(exit_t[i], exited ? t.exit_time : nan, "exit_time");
    for (int c = 0; c < 3; ++c) {
      expect_same(landing_x[3 * i + c], landed ? t.landing_point[c] : nan, "landing_point");
      expect_same(entry_x[3 * i + c], t.entered ? t.entry_point[c] : nan, "entry_point");
      expect_same(exit_x[3 * i + c], exited ? t.exit_point[c] : nan, "exit_point");
      expect_same(release_x[3 * i + c], t.release_point[c], "release_point");
    }
  }
  // The test run has a landed and an exited stone, and one that entered from the air.
  EXPECT_EQ(statuses, (std::set<int>{2, 3}));
  EXPECT_TRUE(tr[0].entered);
}

TEST_F(Hdf5Files, HistoryRoundTripsAtFrameCadence) {
  const auto& frames = run().sim->frames();
  const std::size_t nf = frames.size(), n = run().sim->particles().size();
  std::vector<hsize_t> dims;
  const auto time = read_doubles(file_, "/history/time", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{nf}));
  for (std::size_t f = 0; f < nf; ++f) EXPECT_EQ(time[f], frames[f].time);
  const std::pair<const char*, std::vector<Vec3> coupling::Frame::*> fields[] = {
      {"/history/position", &coupling::Frame::x},
      {"/history/velocity", &coupling::Frame::v},
      {"/history/angular_velocity", &coupling::Frame::omega},
      {"/history/fluid_force", &coupling::Frame::fluid_force},
      {"/history/contact_force", &coupling::Frame::contact_force}};
  for (const auto& [path, field] : fields) {
    const auto data = read_doubles(file_, path, &dims);
    ASSERT_EQ(dims, (std::vector<hsize_t>{nf, n, 3})) << path;
    for (std::size_t f = 0; f < nf; ++f)
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(data[(f * n + i) * 3 + c], (frames[f].*field)[i][c])
              << path << " frame " << f << " stone " << i;
  }
  const auto st = read_all<std::uint8_t>(file_, "/history/status", H5T_NATIVE_UINT8, &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{nf, n}));
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_EQ(st[f * n + i], io::status_code(frames[f].status[i]));
}

TEST_F(Hdf5Files, HistoryIsChunkedCompressedExtensibleAndStatusIsAnEnum) {
  for (const char* name : {"time", "position", "velocity", "angular_velocity", "fluid_force",
                           "contact_force", "status"}) {
    const std::string path = std::string("/history/") + name;
    hid_t d = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << path;
    hid_t s = H5Dget_space(d);
    std::array<hsize_t, 3> dims{}, maxdims{};
    H5Sget_simple_extent_dims(s, dims.data(), maxdims.data());
    EXPECT_EQ(maxdims[0], H5S_UNLIMITED) << path;
    hid_t dcpl = H5Dget_create_plist(d);
    EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED) << path;
    std::set<H5Z_filter_t> filters;
    for (int k = 0; k < H5Pget_nfilters(dcpl); ++k)
      filters.insert(H5Pget_filter2(dcpl, static_cast<unsigned>(k), nullptr, nullptr, nullptr, 0,
                                    nullptr, nullptr));
    EXPECT_TRUE(filters.count(H5Z_FILTER_DEFLATE) && filters.count(H5Z_FILTER_SHUFFLE)) << path;
    H5Pclose(dcpl);
    H5Sclose(s);
    H5Dclose(d);
  }
  hid_t d = H5Dopen2(file_, "/history/status", H5P_DEFAULT);
  hid_t t = H5Dget_type(d);
  ASSERT_EQ(H5Tget_class(t), H5T_ENUM);
  for (std::int32_t c = 0; c <= 3; ++c) {
    char name[32];
    const auto v = static_cast<std::uint8_t>(c);
    ASSERT_GE(H5Tenum_nameof(t, &v, name, sizeof name), 0);
    EXPECT_STREQ(name, io::status_code_name(c));
  }
  H5Tclose(t);
  H5Dclose(d);
}

TEST(Hdf5History, AppendingInPiecesEqualsTheFrames) {
  io_test::Run r = io_test::make_run("append", {"output.vtk=false", "output.hdf5=false"});
  const auto& frames = r.sim->frames();
  ASSERT_GE(frames.size(), 6u);
  const fs::path path = r.dir / "append.h5";
  fs::create_directories(r.dir);
  hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  {
    io::HistoryWriter w(file, r.sim->particles().size(), 2);  // chunks of 2 frames
    const std::span all(frames);
    w.append(all.subspan(0, 1));
    w.append(all.subspan(1, 0));
    w.append(all.subspan(1, 4));
    w.append(all.subspan(5));
    EXPECT_EQ(w.frames(), frames.size());
  }
  std::vector<hsize_t> dims;
  const auto time = read_doubles(file, "/history/time", &dims);
  ASSERT_EQ(time.size(), frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) EXPECT_EQ(time[f], frames[f].time);
  const auto v = read_doubles(file, "/history/velocity", &dims);
  const std::size_t n = r.sim->particles().size();
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(v[(f * n + i) * 3 + c], frames[f].v[i][c]);
  H5Fclose(file);
  fs::remove_all(r.dir);
}

/// Dataset and attribute paths documented in docs/outputs.md: table rows "| `/path` | ...";
/// the /flow group (two-way runs only) when with_flow.
std::set<std::string> documented_paths(bool with_flow = false) {
  std::ifstream f(RIPRAP_SOURCE_DIR "/docs/outputs.md");
  EXPECT_TRUE(f) << "docs/outputs.md";
  std::set<std::string> out;
  const std::regex row(R"(^\| `(/[A-Za-z0-9_/]*)` \|)");
  std::string line;
  std::smatch m;
  while (std::getline(f, line))
    if (std::regex_search(line, m, row) && (with_flow || m[1].str().rfind("/flow", 0) != 0))
      out.insert(m[1]);
  return out;
}

/// Datasets and attributes `h5dump -H` lists, as full paths ("/history/time", "/run/steps"; an
/// attribute of the root as "/scene_json").
std::set<std::string> h5dump_paths(const fs::path& file, bool* ran) {
  *ran = false;
  const std::string cmd = "h5dump -H '" + file.string() + "' 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {};
  std::string text;
  char buf[4096];
  while (std::size_t k = fread(buf, 1, sizeof buf, pipe)) text.append(buf, k);
  *ran = pclose(pipe) == 0;
  std::set<std::string> out;
  const std::regex open(
      R"re(^\s*(GROUP|DATASET|ATTRIBUTE|DATATYPE|DATASPACE)\s*("([^"]*)")?.*\{\s*$)re");
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> stack;  // one entry per open block: "G:name", "D:name" or ""
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, open)) {
      const std::string kind = m[1], name = m[3];
      std::string prefix;  // appends only: GCC 12 -Wrestrict misfires on "lit" + string
      for (const auto& s : stack) {
        if (s.rfind("G:", 0) == 0 && s != "G:/") prefix.append("/").append(s, 2);
      }
      const bool in_dataset = !stack.empty() && stack.back().rfind("D:", 0) == 0;
      std::string path = prefix;
      path.append("/").append(name);
      if (kind == "GROUP" && name != "/") out.insert(path);
      if ((kind == "DATASET" || kind == "ATTRIBUTE") && !in_dataset) out.insert(path);
      std::string entry = kind == "GROUP" ? "G:" : kind == "DATASET" ? "D:" : "";
      if (!entry.empty()) entry.append(name);
      stack.push_back(entry);
    } else if (line.find('}') != std::string::npos && line.find('{') == std::string::npos) {
      if (!stack.empty()) stack.pop_back();
    }
  }
  return out;
}

TEST_F(Hdf5Files, H5dumpListsExactlyTheDocumentedLayout) {
  if (std::system("command -v h5dump >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "h5dump not found (apt-get install hdf5-tools); layout not checked with it";
  bool ran = false;
  const auto listed = h5dump_paths(run().dir / "results.h5", &ran);
  ASSERT_TRUE(ran) << "h5dump -H failed";
  const auto documented = documented_paths();
  ASSERT_GE(documented.size(), 30u) << "docs/outputs.md lost its layout tables";
  for (const auto& p : documented) EXPECT_TRUE(listed.count(p)) << p << " documented, not in file";
  for (const auto& p : listed) EXPECT_TRUE(documented.count(p)) << p << " in file, not documented";
}

TEST(Hdf5FlowFiles, H5dumpListsExactlyTheDocumentedLayoutOfATwoWayRun) {
  if (std::system("command -v h5dump >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "h5dump not found (apt-get install hdf5-tools); layout not checked with it";
  const io_test::FlowRun r = io_test::make_flow_run("h5flow");
  bool ran = false;
  const auto listed = h5dump_paths(r.run.dir / "results.h5", &ran);
  ASSERT_TRUE(ran) << "h5dump -H failed";
  const auto documented = documented_paths(true);
  ASSERT_GE(documented.size(), 40u) << "docs/outputs.md lost its /flow table";
  for (const auto& p : documented) EXPECT_TRUE(listed.count(p)) << p << " documented, not in file";
  for (const auto& p : listed) EXPECT_TRUE(documented.count(p)) << p << " in file, not documented";
  fs::remove_all(r.run.dir);
}

}  // namespace
