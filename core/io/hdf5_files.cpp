#include "io/hdf5_files.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "io/hdf5_detail.hpp"
#include "io/hdf5_flow.hpp"
#include "io/vtk_files.hpp"

namespace riprap::io {

static_assert(std::is_same_v<hid_t, std::int64_t>, "HistoryWriter passes hid_t as int64_t");

namespace fs = std::filesystem;
using namespace h5;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The status enum (uint8): the codes of io::status_code().
Id status_type() {
  Id t(H5Tenum_create(H5T_NATIVE_UINT8), H5Tclose, "create the status enum");
  for (std::int32_t c = 0; c <= 3; ++c) {
    const auto v = static_cast<std::uint8_t>(c);
    check(H5Tenum_insert(t, status_code_name(c), &v), "insert a status name");
  }
  return t;
}

void vec3_dataset(hid_t loc, const char* name, const std::vector<Vec3>& v, const char* units) {
  std::vector<double> flat;
  flat.reserve(3 * v.size());
  for (const Vec3& e : v) flat.insert(flat.end(), {e.x(), e.y(), e.z()});
  dataset(loc, name, H5T_NATIVE_DOUBLE, {v.size(), 3}, flat, units);
}

void write_stones(hid_t file, const coupling::RunView& view) {
  const dem::Particles& p = view.particles();
  const auto& tr = view.tracks();
  const std::size_t n = p.size();
  Id g(H5Gcreate2(file, "stones", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
       "create /stones");
  std::vector<double> diameter(n), density(n), release_t(n), entry_t(n), landing_t(n), rest_t(n),
      exit_t(n);
  std::vector<Vec3> release_x(n), entry_x(n), landing_x(n), landing_v(n), exit_x(n);
  std::vector<std::uint8_t> status(n);
  std::vector<std::int64_t> steps(n);
  const Vec3 none(kNaN, kNaN, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = tr[i];
    const bool landed = t.status == coupling::StoneStatus::landed;
    const bool exited = t.status == coupling::StoneStatus::exited;
    diameter[i] = 2.0 * p.radius[i];
    density[i] = p.mass[i] / (std::numbers::pi / 6.0 * diameter[i] * diameter[i] * diameter[i]);
    release_t[i] = t.release_time;
    release_x[i] = t.release_point;
    entry_t[i] = t.entered ? t.entry_time : kNaN;
    entry_x[i] = t.entered ? t.entry_point : none;
    landing_t[i] = landed ? t.landing_time : kNaN;
    landing_x[i] = landed ? t.landing_point : none;
    landing_v[i] = landed ? t.landing_velocity : none;
    rest_t[i] = landed ? t.rest_time : kNaN;
    exit_t[i] = exited ? t.exit_time : kNaN;
    exit_x[i] = exited ? t.exit_point : none;
    status[i] = static_cast<std::uint8_t>(status_code(t.status));
    steps[i] = t.steps;
  }
  const std::vector<hsize_t> dn{n};
  dataset(g, "id", H5T_NATIVE_INT64, dn, p.id);
  dataset(g, "class", H5T_NATIVE_INT, dn, p.cls);
  dataset(g, "diameter", H5T_NATIVE_DOUBLE, dn, diameter, "m");
  dataset(g, "mass", H5T_NATIVE_DOUBLE, dn, p.mass, "kg");
  dataset(g, "density", H5T_NATIVE_DOUBLE, dn, density, "kg m-3");
  dataset(g, "status", status_type(), dn, status);
  dataset(g, "steps", H5T_NATIVE_INT64, dn, steps);
  dataset(g, "release_time", H5T_NATIVE_DOUBLE, dn, release_t, "s");
  vec3_dataset(g, "release_point", release_x, "m");
  dataset(g, "entry_time", H5T_NATIVE_DOUBLE, dn, entry_t, "s");
  vec3_dataset(g, "entry_point", entry_x, "m");
  dataset(g, "landing_time", H5T_NATIVE_DOUBLE, dn, landing_t, "s");
  vec3_dataset(g, "landing_point", landing_x, "m");
  vec3_dataset(g, "landing_velocity", landing_v, "m s-1");
  dataset(g, "rest_time", H5T_NATIVE_DOUBLE, dn, rest_t, "s");
  dataset(g, "exit_time", H5T_NATIVE_DOUBLE, dn, exit_t, "s");
  vec3_dataset(g, "exit_point", exit_x, "m");
}

void write_run(hid_t file, const scene::Scene& sc, const coupling::RunView& view) {
  Id g(H5Gcreate2(file, "run", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /run");
  attr_string(g, "version", RIPRAP_VERSION);
  attr_scalar<std::int64_t>(g, "steps", H5T_NATIVE_INT64, view.steps());
  attr_scalar<double>(g, "simulated_time", H5T_NATIVE_DOUBLE, view.time());
  attr_scalar<std::int64_t>(g, "frames", H5T_NATIVE_INT64,
                            static_cast<std::int64_t>(view.frames().size()));
  attr_scalar<std::int64_t>(g, "stones", H5T_NATIVE_INT64,
                            static_cast<std::int64_t>(view.particles().size()));
  attr_scalar<double>(g, "frame_interval", H5T_NATIVE_DOUBLE, 1.0 / sc.output.frames_per_second);
  attr_string(g, "end", sc.time.auto_end ? "auto" : "fixed");
  attr_string(g, "finished", view.finished() ? "yes" : "no");
}

}  // namespace

// ---- HistoryWriter ----------------------------------------------------------------------------

struct HistoryWriter::Impl {
  Id group;
  Id time, position, velocity, angular_velocity, fluid_force, contact_force, status;
  Id status_t;
};

HistoryWriter::HistoryWriter(std::int64_t file, std::size_t n, std::size_t frames_per_chunk)
    : n_(n) {
  if (frames_per_chunk == 0)
    frames_per_chunk =
        std::clamp<std::size_t>((256u << 10) / (24 * std::max<std::size_t>(n, 1)), 1, 1024);
  chunk_ = frames_per_chunk;
  const auto c = static_cast<hsize_t>(frames_per_chunk);
  Id g(H5Gcreate2(file, "history", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
       "create /history");
  Id st = status_type();
  auto v3 = [&](const char* name, const char* units) {
    return extensible(g, name, H5T_NATIVE_DOUBLE, {n, 3}, c, units);
  };
  Id time = extensible(g, "time", H5T_NATIVE_DOUBLE, {}, c, "s");
  Id position = v3("position", "m"), velocity = v3("velocity", "m s-1");
  Id omega = v3("angular_velocity", "rad s-1");
  Id fluid = v3("fluid_force", "N"), contact = v3("contact_force", "N");
  Id status = extensible(g, "status", st, {n}, c, nullptr);
  impl_.reset(new Impl{std::move(g), std::move(time), std::move(position), std::move(velocity),
                       std::move(omega), std::move(fluid), std::move(contact), std::move(status),
                       std::move(st)});
}

HistoryWriter::~HistoryWriter() = default;

void HistoryWriter::append(std::span<const coupling::Frame> frames) {
  if (frames.empty()) return;
  const std::size_t k = frames.size();
  std::vector<double> t(k), buf(k * n_ * 3);
  std::vector<std::uint8_t> st(k * n_);
  for (std::size_t f = 0; f < k; ++f) {
    t[f] = frames[f].time;
    if (frames[f].x.size() != n_ || frames[f].status.size() != n_)
      throw std::logic_error("HistoryWriter: frame does not hold one entry per stone");
    for (std::size_t i = 0; i < n_; ++i)
      st[f * n_ + i] = static_cast<std::uint8_t>(status_code(frames[f].status[i]));
  }
  auto write_vec3 = [&](const Id& d, std::vector<Vec3> coupling::Frame::*field, const char* name) {
    for (std::size_t f = 0; f < k; ++f) {
      const std::vector<Vec3>& v = frames[f].*field;
      if (v.size() != n_) throw std::logic_error(std::string("HistoryWriter: bad ") + name);
      double* out = buf.data() + f * n_ * 3;
      for (std::size_t i = 0; i < n_; ++i) {
        out[3 * i + 0] = v[i].x();
        out[3 * i + 1] = v[i].y();
        out[3 * i + 2] = v[i].z();
      }
    }
    append_rows(d, H5T_NATIVE_DOUBLE, k, buf.data(), name);
  };
  append_rows(impl_->time, H5T_NATIVE_DOUBLE, k, t.data(), "time");
  write_vec3(impl_->position, &coupling::Frame::x, "position");
  write_vec3(impl_->velocity, &coupling::Frame::v, "velocity");
  write_vec3(impl_->angular_velocity, &coupling::Frame::omega, "angular_velocity");
  write_vec3(impl_->fluid_force, &coupling::Frame::fluid_force, "fluid_force");
  write_vec3(impl_->contact_force, &coupling::Frame::contact_force, "contact_force");
  append_rows(impl_->status, impl_->status_t, k, st.data(), "status");
  nf_ += k;
}

// ---- the whole file -----------------------------------------------------------------------------

struct ResultsFile::Impl {
  fs::path path, tmp;
  Id file;
  HistoryWriter history;
  std::unique_ptr<FlowHistoryWriter> flow;
};

ResultsFile::ResultsFile(const fs::path& path, const scene::Scene& sc, std::size_t n) {
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0)
    throw std::runtime_error("HDF5: this HDF5 library has no deflate filter");
  const fs::path tmp = path.string() + ".tmp";
  try {
    Id file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
            "create " + tmp.string());
    attr_string(file, "riprap_version", RIPRAP_VERSION);
    attr_scalar<int>(file, "layout_version", H5T_NATIVE_INT, kResultsLayoutVersion);
    attr_string(file, "scene_name", sc.name);
    attr_string(file, "scene_json", sc.resolved_json);
    const hid_t id = file;
    impl_.reset(new Impl{path, tmp, std::move(file), HistoryWriter(id, n), nullptr});
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

ResultsFile::~ResultsFile() {
  if (!impl_) return;  // finished (renamed) or moved from
  const fs::path tmp = impl_->tmp;
  impl_.reset();  // closes every id before the file goes
  std::error_code ec;
  fs::remove(tmp, ec);
}

void ResultsFile::append(std::span<const coupling::Frame> frames,
                         std::span<const FlowFramePlanes> flows) {
  if (!flows.empty() || impl_->flow) {
    if (flows.size() != frames.size())
      throw std::logic_error("ResultsFile::append: " + std::to_string(flows.size()) +
                             " flow frames for " + std::to_string(frames.size()) + " frames");
    if (!impl_->flow && !flows.empty()) {
      if (impl_->history.frames() != 0)
        throw std::logic_error("ResultsFile::append: flow frames start after frame 0");
      impl_->flow = std::make_unique<FlowHistoryWriter>(hid_t(impl_->file), flows.front().grid);
    }
    for (std::size_t k = 0; k < flows.size(); ++k)
      if (!(std::abs(flows[k].time - frames[k].time) <= 1e-6))
        throw std::logic_error("ResultsFile::append: flow at t = " + std::to_string(flows[k].time) +
                               " paired with the frame at t = " + std::to_string(frames[k].time));
    if (impl_->flow) impl_->flow->append(flows);
  }
  constexpr std::size_t kBlock = 64;  // frames per extent: bounded buffer
  for (std::size_t f = 0; f < frames.size(); f += kBlock)
    impl_->history.append(frames.subspan(f, std::min(kBlock, frames.size() - f)));
}

std::size_t ResultsFile::frames() const {
  return impl_->history.frames();
}

std::size_t ResultsFile::frames_per_chunk() const {
  return impl_->history.frames_per_chunk();
}

void ResultsFile::finish(const scene::Scene& sc, const coupling::RunView& view,
                         const fluid::FlowSnapshot* last_flow) {
  if (!impl_) throw std::logic_error("ResultsFile::finish called twice");
  if (impl_->history.frames() != view.frames().size())
    throw std::logic_error("ResultsFile::finish: " + std::to_string(impl_->history.frames()) +
                           " frames appended, the run has " + std::to_string(view.frames().size()));
  if (impl_->flow) {
    if (last_flow == nullptr)
      throw std::logic_error("ResultsFile::finish: the file has /flow but no last snapshot");
    impl_->flow->write_last(*last_flow);
    impl_->flow.reset();
  }
  write_run(impl_->file, sc, view);
  write_stones(impl_->file, view);
  check(H5Fflush(impl_->file, H5F_SCOPE_LOCAL), "flush " + impl_->tmp.string());
  const fs::path tmp = impl_->tmp, path = impl_->path;
  impl_.reset();
  fs::rename(tmp, path);
}

void write_results_h5(const fs::path& path, const scene::Scene& sc, const coupling::RunView& view,
                      const std::vector<fluid::FlowSnapshot>& flows) {
  ResultsFile f(path, sc, view.particles().size());
  std::vector<FlowFramePlanes> planes;
  planes.reserve(flows.size());
  for (std::size_t k = 0; k < flows.size() && k < view.frames().size(); ++k)
    planes.push_back(flow_frame_planes(view.frames()[k], flows[k]));
  f.append(view.frames(), planes);
  f.finish(sc, view, flows.empty() ? nullptr : &flows.back());
}

}  // namespace riprap::io
