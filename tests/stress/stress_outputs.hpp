#pragma once
// Reading a run folder back for the stress checks: summary.json, results.h5 (HDF5 C API) and the
// VTK frames (VTK's XML reader), with every non-finite number found reported by its place.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace riprap::stress {

using Json = nlohmann::ordered_json;

/// Per-frame state from results.h5 (stone-major inside a frame, as the file).
struct History {
  std::size_t frames = 0, stones = 0;
  std::vector<double> time;                      ///< [nf]
  std::vector<double> position, velocity, spin;  ///< [nf * n * 3]
  std::vector<double> mass, diameter;            ///< [n]
  std::vector<int> status;                       ///< final status code [n]
  double at(const std::vector<double>& a, std::size_t f, std::size_t i, int c) const {
    return a[(f * stones + i) * 3 + static_cast<std::size_t>(c)];
  }
};

/// Reads results.h5; every float dataset is scanned, and the places of non-finite values that
/// are not documented as "does not exist" (docs/outputs.md) are appended to `bad`.
History read_history(const std::filesystem::path& file, std::vector<std::string>& bad);

/// Non-finite points or point-array values in every DIR/vtk/*.vtp (appended to `bad`); returns
/// the number of files read.
int scan_vtk(const std::filesystem::path& vtk_dir, std::vector<std::string>& bad);

/// Nulls in summary.json (nlohmann writes NaN and Inf as null) outside the keys that are null by
/// contract for a stone's status (exit_* unless exited, landing_* unless landed, ...).
void scan_summary(const Json& summary, std::vector<std::string>& bad);

}  // namespace riprap::stress
