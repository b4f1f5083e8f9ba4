#include "fluid/grid.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace riprap::fluid {

Grid::Grid(const GridSpec& spec) : origin(spec.origin) {
  if (!(spec.cell_size > 0.0) || !std::isfinite(spec.cell_size))
    throw InputError("/fluid/cell_size", std::to_string(spec.cell_size), "a positive length in m");
  const char* axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const double len = spec.length[d];
    if (!(len > 0.0) || !std::isfinite(len))
      throw InputError(std::string("/domain/") + axis[d], std::to_string(len),
                       "a positive extent in m");
    const double cells = std::max(1.0, std::round(len / spec.cell_size));
    if (cells > 1.0e4)
      throw InputError("/fluid/cell_size", std::to_string(spec.cell_size),
                       "at most 10000 cells along " + std::string(axis[d]));
    n[d] = int(cells);
    h[d] = len / cells;
  }
}

}  // namespace riprap::fluid
