// Determinism (issue 15): the same scene and seed give identical results with 1 and 2 OpenMP
// threads (OMP_NUM_THREADS), bit for bit: summary.json outside its wall-clock fields and every
// dataset of results.h5. The paper sample runs two-way (--set fluid.coupling=two_way), so the grid
// solver's threaded loops are in the run loop: their arithmetic depends on the loop size only,
// not on the thread count (core/fluid/parallel.hpp), and the thread count per step is chosen from
// wall times (core/fluid/thread_team.hpp) without touching a result.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shell.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

int run_with_threads(int threads, const fs::path& out, std::string& output) {
  const auto r = riprap::test::run_command(
      "OMP_NUM_THREADS=" + std::to_string(threads) + " " + std::string(RIPRAP_BINARY) + " run " +
      RIPRAP_SOURCE_DIR + "/samples/paper-2.00.json --out " + out.string() +
      " --quiet --set output.report=false --set fluid.coupling=two_way");
  output += r.output;
  return r.code;
}

using riprap::test::slurp;

struct Datasets {
  hid_t file;
  std::vector<std::pair<std::string, std::vector<char>>> sets;  // path, raw native bytes
};

herr_t read_set(hid_t, const char* name, const H5O_info_t* info, void* data) {
  auto* d = static_cast<Datasets*>(data);
  if (info->type != H5O_TYPE_DATASET) return 0;
  const hid_t ds = H5Dopen2(d->file, name, H5P_DEFAULT);
  const hid_t t = H5Dget_type(ds);
  const hid_t sp = H5Dget_space(ds);
  const H5T_class_t cls = H5Tget_class(t);
  std::vector<char> bytes;
  if (cls != H5T_STRING && cls != H5T_VLEN) {  // numbers and enums: compare the raw values
    const hid_t mem = H5Tget_native_type(t, H5T_DIR_ASCEND);
    bytes.resize(H5Tget_size(mem) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
    if (!bytes.empty()) H5Dread(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    H5Tclose(mem);
  }
  d->sets.emplace_back(std::string("/") + name, std::move(bytes));
  H5Sclose(sp);
  H5Tclose(t);
  H5Dclose(ds);
  return 0;
}

Datasets read_datasets(const fs::path& file) {
  Datasets d{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), {}};
  EXPECT_GE(d.file, 0) << file;
  if (d.file < 0) return d;
  H5Ovisit2(d.file, H5_INDEX_NAME, H5_ITER_NATIVE, read_set, &d, H5O_INFO_BASIC);
  H5Fclose(d.file);
  return d;
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
  // The paper sample at 2.00 m/s: 277 stones, contacts, sleeping, a current with a bed layer,
  // two-way on the 55 x 22 x 33 grid (above kParallelMinNodes: the threaded loops run).
  const fs::path base = fs::temp_directory_path() / ("riprap_det_" + std::to_string(getpid()));
  fs::remove_all(base);
  std::array<Json, 2> summary;
  std::array<Datasets, 2> h5;
  for (int t = 1; t <= 2; ++t) {
    const fs::path out = base / ("threads" + std::to_string(t));
    std::string output;
    ASSERT_EQ(run_with_threads(t, out, output), 0) << output;
    summary[t - 1] = Json::parse(slurp(out / "summary.json"));
    ASSERT_TRUE(summary[t - 1]["wall_time"].contains("fluid_s"));  // two-way's wall seconds
    summary[t - 1].erase("wall_time");  // every wall-clock figure, two-way's included
    ASSERT_EQ(summary[t - 1]["run"]["fidelity"]["coupling"], "two_way");
    h5[t - 1] = read_datasets(out / "results.h5");
  }
  EXPECT_EQ(summary[0].dump(1), summary[1].dump(1));
  ASSERT_EQ(h5[0].sets.size(), h5[1].sets.size());
  EXPECT_GE(h5[0].sets.size(), 20u);
  for (std::size_t k = 0; k < h5[0].sets.size(); ++k) {
    EXPECT_EQ(h5[0].sets[k].first, h5[1].sets[k].first);
    EXPECT_TRUE(h5[0].sets[k].second == h5[1].sets[k].second)
        << h5[0].sets[k].first << " differs between 1 and 2 threads";
  }
  fs::remove_all(base);
}

}  // namespace
