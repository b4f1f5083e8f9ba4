#include "stress_outputs.hpp"

#include <hdf5.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <set>

namespace riprap::stress {

namespace fs = std::filesystem;

namespace {

std::vector<double> read_doubles(hid_t file, const std::string& path, std::vector<hsize_t>& dims) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t sp = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(sp);
  dims.assign(static_cast<std::size_t>(rank), 0);
  H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  std::size_t n = 1;
  for (hsize_t x : dims) n *= x;
  std::vector<double> out(n);
  if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(sp);
  H5Dclose(d);
  return out;
}

struct Visit {
  hid_t file;
  std::vector<std::string> float_sets;
};

herr_t collect(hid_t, const char* name, const H5O_info_t* info, void* data) {
  auto* v = static_cast<Visit*>(data);
  if (info->type != H5O_TYPE_DATASET) return 0;
  const hid_t d = H5Dopen2(v->file, name, H5P_DEFAULT);
  const hid_t t = H5Dget_type(d);
  if (H5Tget_class(t) == H5T_FLOAT) v->float_sets.push_back(std::string("/") + name);
  H5Tclose(t);
  H5Dclose(d);
  return 0;
}

// docs/outputs.md: NaN where the value does not exist, by the stone's final status.
bool may_be_nan(const std::string& path, int status) {
  if (path.rfind("/stones/landing_", 0) == 0 || path == "/stones/rest_time") return status != 2;
  if (path.rfind("/stones/exit_", 0) == 0) return status != 3;
  if (path.rfind("/stones/entry_", 0) == 0) return status == 0;
  return false;
}

}  // namespace

History read_history(const fs::path& file, std::vector<std::string>& bad) {
  History h;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    bad.push_back(file.string() + ": cannot open");
    return h;
  }
  std::vector<hsize_t> dims;
  h.mass = read_doubles(f, "/stones/mass", dims);
  h.diameter = read_doubles(f, "/stones/diameter", dims);
  h.stones = h.mass.size();
  {
    const hid_t d = H5Dopen2(f, "/stones/status", H5P_DEFAULT);
    h.status.assign(h.stones, -1);
    if (d >= 0) {
      H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, h.status.data());
      H5Dclose(d);
    }
  }
  h.time = read_doubles(f, "/history/time", dims);
  h.frames = h.time.size();
  h.position = read_doubles(f, "/history/position", dims);
  h.velocity = read_doubles(f, "/history/velocity", dims);
  h.spin = read_doubles(f, "/history/angular_velocity", dims);
  Visit v{f, {}};
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, collect, &v, H5O_INFO_BASIC);
  for (const std::string& path : v.float_sets) {
    const std::vector<double> a = read_doubles(f, path, dims);
    const std::size_t per_stone = path.rfind("/stones/", 0) == 0 && h.stones > 0
                                      ? std::max<std::size_t>(1, a.size() / h.stones)
                                      : 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (std::isfinite(a[k])) continue;
      const int status = per_stone ? h.status[k / per_stone] : -1;
      if (std::isnan(a[k]) && per_stone && may_be_nan(path, status)) continue;
      if (count++ < 3)
        bad.push_back(file.filename().string() + path + "[" + std::to_string(k) +
                      "] = " + std::to_string(a[k]));
    }
  }
  H5Fclose(f);
  if (h.position.size() != h.frames * h.stones * 3) bad.push_back("history shape");
  return h;
}

int scan_vtk(const fs::path& vtk_dir, std::vector<std::string>& bad) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(vtk_dir)) {
    if (e.path().extension() != ".vtp") continue;
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(e.path().c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    ++files;
    const std::string name = e.path().filename().string();
    if (!pd || !pd->GetPoints()) continue;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
      double x[3];
      pd->GetPoint(i, x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        bad.push_back(name + " point " + std::to_string(i));
    }
    vtkPointData* data = pd->GetPointData();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
      vtkDataArray* arr = data->GetArray(a);
      if (!arr) continue;
      for (vtkIdType t = 0; t < arr->GetNumberOfTuples(); ++t)
        for (int c = 0; c < arr->GetNumberOfComponents(); ++c)
          if (!std::isfinite(arr->GetComponent(t, c)))
            bad.push_back(name + " " + arr->GetName() + "[" + std::to_string(t) + "]");
    }
  }
  return files;
}

namespace {

void walk(const Json& j, const std::string& path, const std::set<std::string>& allowed,
          std::vector<std::string>& bad) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (v.is_null() && allowed.count(k)) continue;
      walk(v, path + "/" + k, allowed, bad);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      walk(j[i], path + "/" + std::to_string(i), allowed, bad);
  } else if (j.is_null()) {
    bad.push_back("summary.json" + path + " is null (NaN or Inf?)");
  } else if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    bad.push_back("summary.json" + path + " is not finite");
  }
}

}  // namespace

void scan_summary(const Json& s, std::vector<std::string>& bad) {
  // Null by contract: the stone's status decides (checked below), a dry run's water and speeds.
  const std::set<std::string> by_status = {"exit_time",     "exit_point",       "landing_time",
                                           "landing_point", "landing_velocity", "settling_time",
                                           "rest_time",     "drift_x",          "drift"};
  const bool dry = s["scene"].contains("water") && s["scene"]["water"].is_null();
  for (const auto& [k, v] : s.items()) {
    if (k == "stones" || k == "classes") continue;
    if (k == "gradation") {  // nothing requested (explicit stones) or no amount: null
      walk(v, "/gradation", {"requested", "requested_mass_share", "total_mass", "count"}, bad);
      continue;
    }
    if (k == "scene" && dry) {
      Json copy = v;
      copy.erase("water");
      walk(copy, "/scene", {}, bad);
      continue;
    }
    walk(v, "/" + k, {}, bad);
  }
  std::set<std::string> dry_keys = {"terminal_speed", "terminal_speed_schiller_naumann"};
  for (std::size_t i = 0; i < s["stones"].size(); ++i) {
    const Json& st = s["stones"][i];
    const std::string status = st["status"].get<std::string>();
    std::set<std::string> allowed = dry ? dry_keys : std::set<std::string>{};
    for (const auto& k : by_status) {
      const bool exists = k.rfind("exit_", 0) == 0 ? status == "exited"
                          : k == "rest_time"       ? status == "landed"
                                                   : status == "landed";
      if (!exists)
        allowed.insert(k);
      else if (k != "rest_time" && st.contains(k) && st[k].is_null())
        bad.push_back("summary.json /stones/" + std::to_string(i) + "/" + k + " null for a " +
                      status + " stone");
    }
    allowed.insert("rest_time");  // a landed stone may still be moving at a fixed end time
    walk(st, "/stones/" + std::to_string(i), allowed, bad);
  }
  for (std::size_t i = 0; i < s["classes"].size(); ++i) {
    std::set<std::string> allowed = dry ? dry_keys : std::set<std::string>{};
    // aggregates of a class without landed stones are null
    for (const char* k : {"drift_x", "drift", "settling_time", "rest_time"}) allowed.insert(k);
    allowed.insert("practice_k");  // null by contract without a current or a landed stone
    walk(s["classes"][i], "/classes/" + std::to_string(i), allowed, bad);
  }
}

}  // namespace riprap::stress
