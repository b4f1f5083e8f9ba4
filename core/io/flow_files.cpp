#include "io/flow_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include "common/error.hpp"
#include "common/text_file.hpp"
#include "fluid/solver_state.hpp"
#include "io/vtk_arrays.hpp"
#include "io/vtk_sequential.hpp"

namespace riprap::io {

namespace fs = std::filesystem;

namespace {

vtkNew<vtkDoubleArray> cell_scalar(const char* name, const std::vector<double>& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  return a;
}

}  // namespace

std::string flow_frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "flow_%06zu.vti", k);
  return buf;
}

void check_snapshot(const fluid::FlowSnapshot& s) {
  const std::size_t n = s.grid.cell_count();
  auto need = [&](std::size_t size, const char* what) {
    if (size != n)
      throw std::logic_error("flow snapshot at t = " + std::to_string(s.time) + ": " + what +
                             " holds " + std::to_string(size) + " values, the grid has " +
                             std::to_string(n) + " cells");
  };
  need(s.velocity.size(), "velocity");
  need(s.pressure.size(), "pressure");
  need(s.fluid_fraction.size(), "fluid_fraction");
  need(s.solid_velocity.size(), "solid_velocity");
}

void write_flow_vti(const fs::path& path, const fluid::FlowSnapshot& s) {
  check_snapshot(s);
  const fluid::Grid& g = s.grid;
  vtkNew<vtkImageData> img;
  img->SetDimensions(g.n[0] + 1, g.n[1] + 1, g.n[2] + 1);  // points; cells are the fluid cells
  img->SetOrigin(g.origin.x(), g.origin.y(), g.origin.z());
  img->SetSpacing(g.h[0], g.h[1], g.h[2]);
  // VTK numbers the cells of ImageData i fastest, then j, then k: Grid::cell_index order.
  vtkCellData* cd = img->GetCellData();
  cd->AddArray(vec3_array("velocity", s.velocity));
  cd->AddArray(cell_scalar("pressure", s.pressure));
  cd->AddArray(cell_scalar("fluid_fraction", s.fluid_fraction));
  cd->AddArray(vec3_array("solid_velocity", s.solid_velocity));
  cd->SetActiveVectors("velocity");
  cd->SetActiveScalars("pressure");
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(s.time);
  img->GetFieldData()->AddArray(time);

  vtkNew<vtkXMLImageDataWriter> w;
  w->SetInputData(img);
  write_vtk_xml(w, path);
}

double grid_middle(const fluid::Grid& g, int d) {
  return g.origin[d] + 0.5 * g.n[std::size_t(d)] * g.h[std::size_t(d)];
}

FlowPlane flow_plane(const fluid::FlowSnapshot& s, int normal, double position) {
  check_snapshot(s);
  if (normal != 1 && normal != 2) throw std::logic_error("flow_plane: normal must be 1 or 2");
  const fluid::Grid& g = s.grid;
  const auto d = std::size_t(normal);
  // Fractional layer index of the cut: centres sit at origin + (m + 1/2) h.
  const double at = std::clamp((position - g.origin[normal]) / g.h[d] - 0.5, 0.0,
                               static_cast<double>(g.n[d] - 1));
  const int m0 = std::min(static_cast<int>(std::floor(at)), g.n[d] - 1);
  const int m1 = std::min(m0 + 1, g.n[d] - 1);
  const double w = at - m0;
  FlowPlane p;
  p.normal = normal;
  p.position = g.origin[normal] + (at + 0.5) * g.h[d];
  p.na = g.n[0];
  p.nb = normal == 1 ? g.n[2] : g.n[1];
  const std::size_t np = std::size_t(p.na) * std::size_t(p.nb);
  p.velocity.resize(np);
  p.solid_velocity.resize(np);
  p.pressure.resize(np);
  p.fluid_fraction.resize(np);
  for (int b = 0; b < p.nb; ++b)
    for (int a = 0; a < p.na; ++a) {
      const std::size_t c0 = normal == 1 ? g.cell_index(a, m0, b) : g.cell_index(a, b, m0);
      const std::size_t c1 = normal == 1 ? g.cell_index(a, m1, b) : g.cell_index(a, b, m1);
      const std::size_t q = std::size_t(a) + std::size_t(p.na) * std::size_t(b);
      // w == 0 copies the layer exactly (no 0 * v rounding at a cut through the centres).
      auto mix = [&]<class T>(const std::vector<T>& v) -> T {
        if (w == 0.0) return v[c0];
        return (1.0 - w) * v[c0] + w * v[c1];
      };
      p.velocity[q] = mix(s.velocity);
      p.solid_velocity[q] = mix(s.solid_velocity);
      p.pressure[q] = mix(s.pressure);
      p.fluid_fraction[q] = mix(s.fluid_fraction);
    }
  return p;
}

FlowFramePlanes flow_frame_planes(const coupling::Frame& f, const fluid::FlowSnapshot& s) {
  // The fluid clock sums its own steps: allow it to differ from the frame time by rounding,
  // not by a step (frames are milliseconds apart at least).
  if (!(std::abs(s.time - f.time) <= 1e-6))
    throw std::logic_error("flow snapshot at t = " + std::to_string(s.time) +
                           " paired with the frame at t = " + std::to_string(f.time));
  const fluid::Grid& g = s.grid;
  FlowFramePlanes p;
  p.time = s.time;
  p.grid = g;
  p.planes[0] = flow_plane(s, 2, grid_middle(g, 2));
  p.planes[1] = flow_plane(s, 2, g.origin.z() + 0.5 * g.h[2]);
  p.planes[2] = flow_plane(s, 1, grid_middle(g, 1));
  p.planes[3] = flow_plane(s, 1, stone_plane_y(f, g));
  return p;
}

void save(ArchiveWriter& ar, const FlowFramePlanes& p) {
  ar.begin("io::FlowFramePlanes", 1);
  ar.put(p.time);
  fluid::save(ar, p.grid);
  for (const FlowPlane& q : p.planes) {
    ar.put(q.normal);
    ar.put(q.position);
    ar.put(q.na);
    ar.put(q.nb);
    ar.put(q.velocity);
    ar.put(q.solid_velocity);
    ar.put(q.pressure);
    ar.put(q.fluid_fraction);
  }
}

void restore(ArchiveReader& ar, FlowFramePlanes& p) {
  ar.begin("io::FlowFramePlanes", 1);
  ar.get(p.time);
  fluid::restore(ar, p.grid);
  for (std::size_t m = 0; m < p.planes.size(); ++m) {
    FlowPlane& q = p.planes[m];
    ar.get(q.normal);
    ar.get(q.position);
    ar.get(q.na);
    ar.get(q.nb);
    ar.get(q.velocity);
    ar.get(q.solid_velocity);
    ar.get(q.pressure);
    ar.get(q.fluid_fraction);
    const int nb = q.normal == 1 ? p.grid.n[2] : p.grid.n[1];
    const std::size_t np = std::size_t(q.na) * std::size_t(q.nb);
    if (q.normal != (m < 2 ? 2 : 1) || q.na != p.grid.n[0] || q.nb != nb ||
        q.velocity.size() != np || q.solid_velocity.size() != np || q.pressure.size() != np ||
        q.fluid_fraction.size() != np)
      throw CheckpointError(std::string("checkpoint corrupt: flow plane ") + kFlowPlaneNames[m] +
                            " does not fit its grid");
  }
}

double stone_plane_y(const coupling::Frame& f, const fluid::Grid& g) {
  double y = grid_middle(g, 1);
  for (auto want : {coupling::StoneStatus::moving, coupling::StoneStatus::landed}) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < f.status.size() && i < f.x.size(); ++i)
      if (f.status[i] == want) sum += f.x[i].y(), ++n;
    if (n > 0) {
      y = sum / static_cast<double>(n);
      break;
    }
  }
  return std::clamp(y, g.origin.y(), g.origin.y() + g.n[1] * g.h[1]);
}

}  // namespace riprap::io
