#include "render/run_data.hpp"

#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace riprap::render {

namespace {

using Json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double num_or_nan(const Json& v) {
  return v.is_number() ? v.get<double>() : kNaN;
}

P3 point_or_nan(const Json& v) {
  if (!v.is_array() || v.size() != 3) return {kNaN, kNaN, kNaN};
  return {num_or_nan(v[0]), num_or_nan(v[1]), num_or_nan(v[2])};
}

// Closes an HDF5 handle on scope exit.
struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

template <class T>
std::vector<T> read_dataset(hid_t file, const char* path, hid_t type, std::vector<hsize_t>& dims,
                            const std::filesystem::path& name) {
  H5Handle d{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  if (d.id < 0) throw std::runtime_error(name.string() + ": no dataset " + path);
  H5Handle space{H5Dget_space(d.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  dims.assign(static_cast<std::size_t>(std::max(rank, 0)), 0);
  H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  std::size_t count = 1;
  for (hsize_t x : dims) count *= static_cast<std::size_t>(x);
  std::vector<T> out(count);
  if (count > 0 && H5Dread(d.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    throw std::runtime_error(name.string() + ": cannot read " + path);
  }
  return out;
}

History read_history(const std::filesystem::path& file, std::size_t n) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions below, not stderr
  H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw std::runtime_error(file.string() + ": not a readable HDF5 file");
  History h;
  std::vector<hsize_t> dt, dp, ds;
  h.time = read_dataset<double>(f.id, "/history/time", H5T_NATIVE_DOUBLE, dt, file);
  h.position = read_dataset<double>(f.id, "/history/position", H5T_NATIVE_DOUBLE, dp, file);
  h.status = read_dataset<std::uint8_t>(f.id, "/history/status", H5T_NATIVE_UINT8, ds, file);
  const std::size_t nf = h.time.size();
  if (dp.size() != 3 || dp[0] != nf || dp[1] != n || dp[2] != 3 || ds.size() != 2 || ds[0] != nf ||
      ds[1] != n) {
    throw std::runtime_error(file.string() + ": history shape does not match summary.json's " +
                             std::to_string(n) + " stones");
  }
  h.stones = n;
  return h;
}

template <class T>
std::vector<T> read_attribute(hid_t file, const char* obj, const char* name, hid_t type,
                              std::size_t n, const std::filesystem::path& fname) {
  std::vector<T> v(n);
  H5Handle a{H5Aopen_by_name(file, obj, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Aread(a.id, type, v.data()) < 0)
    throw std::runtime_error(fname.string() + ": cannot read attribute " + name + " of " + obj);
  return v;
}

// |u| of the plane group `group` ([nf, nb, na, 3] velocity) as slices.
std::vector<FlowSlice> read_slices(hid_t f, const std::string& group, double a0, double b0,
                                   double da, double db, const std::vector<double>& position,
                                   const std::filesystem::path& file) {
  std::vector<hsize_t> dims;
  const auto v =
      read_dataset<double>(f, (group + "/velocity").c_str(), H5T_NATIVE_DOUBLE, dims, file);
  if (dims.size() != 4 || dims[3] != 3 || dims[0] != position.size())
    throw std::runtime_error(file.string() + ": " + group + "/velocity has an unexpected shape");
  std::vector<FlowSlice> out(dims[0]);
  const std::size_t per = std::size_t(dims[1] * dims[2]);
  for (std::size_t k = 0; k < out.size(); ++k) {
    FlowSlice& s = out[k];
    s.a0 = a0, s.b0 = b0, s.da = da, s.db = db;
    s.na = int(dims[2]), s.nb = int(dims[1]);
    s.position = position[k];
    s.speed.resize(per);
    for (std::size_t q = 0; q < per; ++q) {
      const double* u = &v[3 * (k * per + q)];
      s.speed[q] = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    }
  }
  return out;
}

std::optional<FlowHistory> read_flow(const std::filesystem::path& file, std::size_t nf) {
  H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw std::runtime_error(file.string() + ": not a readable HDF5 file");
  if (H5Lexists(f.id, "flow", H5P_DEFAULT) <= 0) return std::nullopt;
  const auto o = read_attribute<double>(f.id, "/flow", "origin", H5T_NATIVE_DOUBLE, 3, file);
  const auto h = read_attribute<double>(f.id, "/flow", "spacing", H5T_NATIVE_DOUBLE, 3, file);
  FlowHistory fh;
  std::vector<hsize_t> dims;
  fh.time = read_dataset<double>(f.id, "/flow/time", H5T_NATIVE_DOUBLE, dims, file);
  if (fh.time.size() != nf)
    throw std::runtime_error(file.string() + ": /flow/time does not match /history/time");
  const auto y = read_dataset<double>(f.id, "/flow/stone_plane/y", H5T_NATIVE_DOUBLE, dims, file);
  const double z =
      read_attribute<double>(f.id, "/flow/near_bed", "z", H5T_NATIVE_DOUBLE, 1, file)[0];
  fh.side = read_slices(f.id, "/flow/stone_plane", o[0], o[2], h[0], h[2], y, file);
  fh.plan =
      read_slices(f.id, "/flow/near_bed", o[0], o[1], h[0], h[1], std::vector<double>(nf, z), file);
  return fh;
}

}  // namespace

RunData load_run(const std::filesystem::path& dir) {
  const auto summary_file = dir / "summary.json";
  std::ifstream in(summary_file);
  if (!in) throw std::runtime_error(summary_file.string() + ": cannot open (is DIR a run folder?)");
  Json summary;
  try {
    summary = Json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_file.string() + ": not valid JSON (" + e.what() + ")");
  }
  return load_run(dir, std::move(summary));
}

RunData load_run(const std::filesystem::path& dir, Json summary) {
  RunData r;
  r.dir = dir;
  r.summary = std::move(summary);
  const auto summary_file = dir / "summary.json";
  try {
    const Json& sc = r.summary.at("scene");
    r.name = sc.at("name").get<std::string>();
    r.depth = sc.at("water").is_object() ? sc["water"].at("depth").get<double>() : 0.0;
    r.x0 = sc.at("domain").at("x")[0].get<double>();
    r.x1 = sc["domain"]["x"][1].get<double>();
    r.y0 = sc["domain"].at("y")[0].get<double>();
    r.y1 = sc["domain"]["y"][1].get<double>();
    r.release_position = point_or_nan(sc.at("release").at("position"));
    const Json& cur = sc.at("current");
    r.profile = cur.at("profile").get<std::string>();
    r.mean_speed = cur.at("depth_mean_speed").get<double>();
    r.direction_deg = cur.at("direction_deg").get<double>();
    if (cur.contains("profile_samples")) {
      r.profile_z = cur["profile_samples"].at("z").get<std::vector<double>>();
      r.profile_u = cur["profile_samples"].at("speed").get<std::vector<double>>();
    }
    if (sc.contains("design") && sc["design"].is_object()) {
      for (const auto& v : sc["design"].value("area", Json::array())) {
        r.design_area.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
      }
      r.design_thickness = num_or_nan(sc["design"].value("thickness", Json()));
      if (!std::isfinite(r.design_thickness)) r.design_thickness = 0.0;
      r.design_porosity = sc["design"].value("porosity", 0.4);
      const Json& cell = sc["design"].value("map_cell_size", Json("auto"));
      r.design_map_cell_size = cell.is_number() ? cell.get<double>() : 0.0;
    }
    for (const auto& c : r.summary.at("classes")) {
      r.classes.push_back({c.at("class").get<int>(), c.at("diameter").get<double>(),
                           c.at("mass").get<double>(), c.at("count").get<long>(),
                           c.at("landed").get<long>()});
    }
    for (const auto& s : r.summary.at("stones")) {
      StoneRecord st;
      st.id = s.at("id").get<long>();
      st.cls = s.at("class").get<int>();
      st.diameter = s.at("diameter").get<double>();
      st.mass = s.at("mass").get<double>();
      st.status = s.at("status").get<std::string>();
      st.release = point_or_nan(s.at("release_point"));
      st.entry = point_or_nan(s.at("water_entry_point"));
      st.landing = point_or_nan(s.at("landing_point"));
      st.final_position = point_or_nan(s.at("final_position"));
      st.release_time = num_or_nan(s.at("release_time"));
      st.entry_time = num_or_nan(s.at("water_entry_time"));
      st.landing_time = num_or_nan(s.at("landing_time"));
      st.settling_time = num_or_nan(s.at("settling_time"));
      st.drift_x = num_or_nan(s.at("drift_x"));
      st.drift = num_or_nan(s.at("drift"));
      r.stones.push_back(st);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_file.string() + ": not a riprap summary (" + e.what() + ")");
  }
  const auto h5 = dir / "results.h5";
  if (std::filesystem::exists(h5)) {
    r.history = read_history(h5, r.stones.size());
    r.flow = read_flow(h5, r.history->frames());
  } else {
    r.history_note =
        "results.h5 not in the run folder (output.hdf5 off or the run failed): "
        "figures drawn from the frame history are left out";
  }
  return r;
}

}  // namespace riprap::render
