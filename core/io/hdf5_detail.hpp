#pragma once
// HDF5 building blocks shared by the writers of results.h5 (hdf5_files.cpp, hdf5_flow.cpp):
// an owning id, checked calls, attributes, small datasets and extensible (chunked, shuffled,
// deflated) datasets grown along their first axis. Internal to core/io.
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace riprap::io::h5 {

/// Owns one HDF5 id and closes it with the matching H5?close.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

inline void check(herr_t r, const std::string& what) {
  if (r < 0) throw std::runtime_error("HDF5: cannot " + what);
}

inline Id string_type() {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose, "copy the string type");
  check(H5Tset_size(t, H5T_VARIABLE), "make a variable-length string type");
  check(H5Tset_cset(t, H5T_CSET_UTF8), "set UTF-8");
  return t;
}

inline void attr_string(hid_t obj, const char* name, const std::string& value) {
  Id t = string_type();
  Id space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar space");
  Id a(H5Acreate2(obj, name, t, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       std::string("create attribute ") + name);
  const char* s = value.c_str();
  check(H5Awrite(a, t, &s), std::string("write attribute ") + name);
}

template <class T>
inline void attr_scalar(hid_t obj, const char* name, hid_t mem_type, T value) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar space");
  Id a(H5Acreate2(obj, name, mem_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       std::string("create attribute ") + name);
  check(H5Awrite(a, mem_type, &value), std::string("write attribute ") + name);
}

/// A one-dimensional attribute of n values.
template <class T>
inline void attr_array(hid_t obj, const char* name, hid_t mem_type, const std::vector<T>& v) {
  const hsize_t n = v.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose, "create an attribute space");
  Id a(H5Acreate2(obj, name, mem_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       std::string("create attribute ") + name);
  check(H5Awrite(a, mem_type, v.data()), std::string("write attribute ") + name);
}

/// A small contiguous dataset written in one go; file type = memory type (native, little-endian
/// on every platform we build for).
template <class T>
inline void dataset(hid_t loc, const char* name, hid_t type, const std::vector<hsize_t>& dims,
                    const std::vector<T>& data, const char* units = nullptr) {
  Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
           "create a dataspace");
  Id d(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
       std::string("create dataset ") + name);
  if (!data.empty())
    check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          std::string("write dataset ") + name);
  if (units) attr_string(d, "units", units);
}

/// A chunked, shuffled, deflated dataset of shape [0, tail...], unlimited along axis 0.
inline Id extensible(hid_t loc, const char* name, hid_t type, std::vector<hsize_t> tail,
                     hsize_t frames_per_chunk, const char* units) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{frames_per_chunk};
  for (hsize_t t : tail) {
    dims.push_back(t);
    maxdims.push_back(t);
    chunk.push_back(std::max<hsize_t>(t, 1));
  }
  Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()), H5Sclose,
           "create an extensible dataspace");
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create a dataset property list");
  check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), "set the chunk size");
  check(H5Pset_shuffle(dcpl), "set the shuffle filter");
  check(H5Pset_deflate(dcpl, 1), "set the deflate filter");
  Id d(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
       std::string("create dataset ") + name);
  if (units) attr_string(d, "units", units);
  return d;
}

/// Grows d (rank <= 4) by k frames along axis 0 and writes data (k x row values) into the new rows.
inline void append_rows(hid_t d, hid_t type, hsize_t k, const void* data, const char* what) {
  Id old_space(H5Dget_space(d), H5Sclose, "get a dataspace");
  const int rank = H5Sget_simple_extent_ndims(old_space);
  std::array<hsize_t, 4> dims{}, start{}, count{};  // rank <= 4
  check(H5Sget_simple_extent_dims(old_space, dims.data(), nullptr), "read dataset dims");
  const hsize_t nf = dims[0];
  dims[0] = nf + k;
  check(H5Dset_extent(d, dims.data()), std::string("extend ") + what);
  Id space(H5Dget_space(d), H5Sclose, "get a dataspace");
  count = dims;
  count[0] = k;
  start[0] = nf;
  check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "select rows");
  Id mem(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, "create a memory space");
  check(H5Dwrite(d, type, mem, space, H5P_DEFAULT, data), std::string("write ") + what);
}

}  // namespace riprap::io::h5
