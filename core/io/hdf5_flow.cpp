#include "io/hdf5_flow.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fluid/solver_state.hpp"
#include "io/flow_files.hpp"
#include "io/hdf5_detail.hpp"

namespace riprap::io {

using namespace h5;

namespace {

/// Chunk length along the frame axis for rows of `row_bytes`: about 256 KiB per chunk, as
/// /history.
hsize_t frames_per_chunk(std::size_t row_bytes) {
  return std::clamp<std::size_t>((256u << 10) / std::max<std::size_t>(row_bytes, 1), 1, 1024);
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + std::size_t(c)] = v[i][c];
  return out;
}

/// The four datasets of one plane, grown frame by frame.
struct PlaneSet {
  int normal = 1;
  double position = 0.0;  ///< fixed planes; the stone plane moves
  bool moving = false;
  std::string name;
  Id group, velocity, pressure, fraction, solid;
  std::optional<Id> y;  ///< stone plane: its y per frame
};

PlaneSet make_plane(hid_t flow, const char* name, int normal, double position, bool moving,
                    const fluid::Grid& g) {
  const hsize_t na = hsize_t(g.n[0]), nb = hsize_t(normal == 1 ? g.n[2] : g.n[1]);
  const hsize_t c = frames_per_chunk(std::size_t(na * nb * 24));
  Id grp(H5Gcreate2(flow, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
         std::string("create /flow/") + name);
  std::optional<Id> y;
  if (moving) {
    y.emplace(extensible(grp, "y", H5T_NATIVE_DOUBLE, {}, 1024, "m"));
  } else {
    attr_scalar<double>(grp, normal == 1 ? "y" : "z", H5T_NATIVE_DOUBLE, position);
  }
  Id vel = extensible(grp, "velocity", H5T_NATIVE_DOUBLE, {nb, na, 3}, c, "m s-1");
  Id p = extensible(grp, "pressure", H5T_NATIVE_DOUBLE, {nb, na}, c, "Pa");
  Id a = extensible(grp, "fluid_fraction", H5T_NATIVE_DOUBLE, {nb, na}, c, "1");
  Id s = extensible(grp, "solid_velocity", H5T_NATIVE_DOUBLE, {nb, na, 3}, c, "m s-1");
  return PlaneSet{normal,         position,     moving,       name,         std::move(grp),
                  std::move(vel), std::move(p), std::move(a), std::move(s), std::move(y)};
}

/// A full 3-D field [nz, ny, nx(, 3)], chunked by layers of about 256 KiB, shuffled, deflated.
void full_dataset(hid_t loc, const char* name, const fluid::Grid& g, int components,
                  const std::vector<double>& data, const char* units) {
  std::vector<hsize_t> dims{hsize_t(g.n[2]), hsize_t(g.n[1]), hsize_t(g.n[0])};
  if (components > 1) dims.push_back(hsize_t(components));
  const std::size_t layer = std::size_t(g.n[0]) * std::size_t(g.n[1]) * std::size_t(components);
  std::vector<hsize_t> chunk = dims;
  chunk[0] = std::min<hsize_t>(dims[0], frames_per_chunk(8 * layer));
  Id space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose,
           "create a dataspace");
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create a dataset property list");
  check(H5Pset_chunk(dcpl, int(chunk.size()), chunk.data()), "set the chunk size");
  check(H5Pset_shuffle(dcpl), "set the shuffle filter");
  check(H5Pset_deflate(dcpl, 1), "set the deflate filter");
  Id d(H5Dcreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
       std::string("create dataset /flow/last/") + name);
  check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
        std::string("write /flow/last/") + name);
  attr_string(d, "units", units);
}

}  // namespace

struct FlowHistoryWriter::Impl {
  fluid::Grid grid;
  Id group, time;
  std::vector<PlaneSet> planes;
};

FlowHistoryWriter::FlowHistoryWriter(std::int64_t file, const fluid::Grid& g) {
  Id grp(H5Gcreate2(file, "flow", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /flow");
  attr_array(grp, "origin", H5T_NATIVE_DOUBLE,
             std::vector<double>{g.origin.x(), g.origin.y(), g.origin.z()});
  attr_array(grp, "spacing", H5T_NATIVE_DOUBLE, std::vector<double>(g.h.begin(), g.h.end()));
  attr_array(grp, "cells", H5T_NATIVE_INT, std::vector<int>(g.n.begin(), g.n.end()));
  Id time = extensible(grp, "time", H5T_NATIVE_DOUBLE, {}, 1024, "s");
  std::vector<PlaneSet> planes;  // the order of FlowFramePlanes::planes
  planes.push_back(make_plane(grp, kFlowPlaneNames[0], 2, grid_middle(g, 2), false, g));
  planes.push_back(make_plane(grp, kFlowPlaneNames[1], 2, g.origin.z() + 0.5 * g.h[2], false, g));
  planes.push_back(make_plane(grp, kFlowPlaneNames[2], 1, grid_middle(g, 1), false, g));
  planes.push_back(make_plane(grp, kFlowPlaneNames[3], 1, 0.0, true, g));
  impl_.reset(new Impl{g, std::move(grp), std::move(time), std::move(planes)});
}

FlowHistoryWriter::~FlowHistoryWriter() = default;

void FlowHistoryWriter::append(std::span<const FlowFramePlanes> flows) {
  for (const FlowFramePlanes& f : flows) {
    if (!fluid::same_grid(f.grid, impl_->grid))
      throw std::logic_error("FlowHistoryWriter: the flow at t = " + std::to_string(f.time) +
                             " is on another grid than the first one");
    append_rows(impl_->time, H5T_NATIVE_DOUBLE, 1, &f.time, "/flow/time");
    for (std::size_t m = 0; m < impl_->planes.size(); ++m) {
      PlaneSet& ps = impl_->planes[m];
      const FlowPlane& p = f.planes[m];
      const std::string where = "/flow/" + ps.name + "/";
      if (ps.y) append_rows(*ps.y, H5T_NATIVE_DOUBLE, 1, &p.position, (where + "y").c_str());
      append_rows(ps.velocity, H5T_NATIVE_DOUBLE, 1, flat(p.velocity).data(),
                  (where + "velocity").c_str());
      append_rows(ps.pressure, H5T_NATIVE_DOUBLE, 1, p.pressure.data(),
                  (where + "pressure").c_str());
      append_rows(ps.fraction, H5T_NATIVE_DOUBLE, 1, p.fluid_fraction.data(),
                  (where + "fluid_fraction").c_str());
      append_rows(ps.solid, H5T_NATIVE_DOUBLE, 1, flat(p.solid_velocity).data(),
                  (where + "solid_velocity").c_str());
    }
    ++nf_;
  }
}

void FlowHistoryWriter::write_last(const fluid::FlowSnapshot& s) {
  check_snapshot(s);
  const fluid::Grid& g = impl_->grid;
  if (!fluid::same_grid(s.grid, g))
    throw std::logic_error("FlowHistoryWriter: the last snapshot is on another grid");
  Id grp(H5Gcreate2(impl_->group, "last", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
         "create /flow/last");
  attr_scalar<double>(grp, "time", H5T_NATIVE_DOUBLE, s.time);
  attr_scalar<std::int64_t>(grp, "frame", H5T_NATIVE_INT64, static_cast<std::int64_t>(nf_) - 1);
  full_dataset(grp, "velocity", g, 3, flat(s.velocity), "m s-1");
  full_dataset(grp, "pressure", g, 1, s.pressure, "Pa");
  full_dataset(grp, "fluid_fraction", g, 1, s.fluid_fraction, "1");
  full_dataset(grp, "solid_velocity", g, 3, flat(s.solid_velocity), "m s-1");
}

}  // namespace riprap::io
