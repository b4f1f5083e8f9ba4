#include "io/vtk_files.hpp"

#include <cmath>

#include <cstdio>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/summary.hpp"
#include "io/vtk_arrays.hpp"
#include "io/vtk_sequential.hpp"

namespace riprap::io {

namespace fs = std::filesystem;

namespace {

vtkNew<vtkDoubleArray> scalar_array(const char* name, std::size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

/// One vertex cell per point, 0..n-1.
vtkNew<vtkCellArray> vertex_cells(std::size_t n) {
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(n + 1));
  conn->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i <= n; ++i)
    offsets->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  for (std::size_t i = 0; i < n; ++i)
    conn->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  return cells;
}

void check_sizes(const dem::Particles& p, const coupling::Frame& f) {
  const std::size_t n = p.size();
  if (f.x.size() != n || f.v.size() != n || f.omega.size() != n || f.fluid_force.size() != n ||
      f.contact_force.size() != n || f.status.size() != n) {
    throw std::logic_error("write_stones_vtp: frame at t = " + std::to_string(f.time) +
                           " does not hold one entry per stone (" + std::to_string(n) + ")");
  }
}

void write_polydata(const fs::path& path, vtkPolyData* pd) {
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(pd);
  write_vtk_xml(w, path);
}

}  // namespace

std::int32_t status_code(coupling::StoneStatus s) {
  switch (s) {
    case coupling::StoneStatus::pending:
      return 0;
    case coupling::StoneStatus::moving:
      return 1;
    case coupling::StoneStatus::landed:
      return 2;
    case coupling::StoneStatus::exited:
      return 3;
  }
  throw std::logic_error("status_code: unknown StoneStatus");
}

const char* status_code_name(std::int32_t code) {
  static const char* const names[] = {"pending", "in_flight", "landed", "exited"};
  if (code < 0 || code > 3) throw std::logic_error("status_code_name: unknown code");
  return names[code];
}

std::string stones_frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "stones_%06zu.vtp", k);
  return buf;
}

void write_stones_vtp(const fs::path& path, const dem::Particles& p, const coupling::Frame& f) {
  check_sizes(p, f);
  const std::size_t n = p.size();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetData(vec3_array("position", f.x));

  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  id->SetNumberOfTuples(static_cast<vtkIdType>(n));
  vtkNew<vtkIntArray> cls, status;
  cls->SetName("class");
  cls->SetNumberOfTuples(static_cast<vtkIdType>(n));
  status->SetName("status");
  status->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto diameter = scalar_array("diameter", n);
  auto mass = scalar_array("mass", n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<vtkIdType>(i);
    id->SetValue(k, p.id[i]);
    cls->SetValue(k, p.cls[i]);
    status->SetValue(k, status_code(f.status[i]));
    diameter->SetValue(k, 2.0 * p.radius[i]);
    mass->SetValue(k, p.mass[i]);
  }

  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(vertex_cells(n));
  vtkPointData* pt = pd->GetPointData();
  pt->AddArray(id);
  pt->AddArray(cls);
  pt->AddArray(diameter);
  pt->AddArray(mass);
  pt->AddArray(vec3_array("velocity", f.v));
  pt->AddArray(vec3_array("angular_velocity", f.omega));
  pt->AddArray(vec3_array("fluid_force", f.fluid_force));
  pt->AddArray(vec3_array("contact_force", f.contact_force));
  pt->AddArray(status);
  pt->SetActiveScalars("diameter");
  pt->SetActiveVectors("velocity");

  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(f.time);
  pd->GetFieldData()->AddArray(time);
  write_polydata(path, pd);
}

void write_bed_vtp(const fs::path& path, const coupling::Box2& d, const BedSurface& bed) {
  // Node coordinates along one axis: the domain's ends, and for a heightmap every grid node
  // inside (so the bilinear surface is drawn exactly), at most 1024 of them.
  auto nodes = [&](double lo, double hi, double origin, double step) {
    std::vector<double> v{lo};
    if (bed.grid() != nullptr) {
      const double first = origin + std::ceil((lo - origin) / step) * step;
      for (double x = first; x < hi && v.size() < 1023; x += step) {
        if (x > lo) v.push_back(x);
      }
    }
    v.push_back(hi);
    return v;
  };
  const HeightGrid* g = bed.grid();
  const auto xs = nodes(d.x0, d.x1, g ? g->x0 : 0.0, g ? g->dx : 1.0);
  const auto ys = nodes(d.y0, d.y1, g ? g->y0 : 0.0, g ? g->dy : 1.0);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (double y : ys) {
    for (double x : xs) {
      pts->InsertNextPoint(x, y, bed.height(x, y));
      const Vec3 n = bed.normal_at(x, y);
      normals->InsertNextTuple3(n.x(), n.y(), n.z());
    }
  }
  vtkNew<vtkCellArray> quads;
  const auto nx = static_cast<vtkIdType>(xs.size());
  for (vtkIdType j = 0; j + 1 < static_cast<vtkIdType>(ys.size()); ++j) {
    for (vtkIdType i = 0; i + 1 < nx; ++i) {
      // counter-clockwise seen from above: the face normal points into the water
      const vtkIdType ids[4] = {j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i};
      quads->InsertNextCell(4, ids);
    }
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetNormals(normals);
  write_polydata(path, pd);
}

void write_pvd(const fs::path& path, const std::vector<PvdEntry>& entries) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <Collection>\n";
  char buf[64];
  for (const PvdEntry& e : entries) {
    std::snprintf(buf, sizeof buf, "%.17g", e.time);
    xml += "    <DataSet timestep=\"";
    xml += buf;
    xml += "\" part=\"0\" file=\"" + e.file + "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_text_atomic(path, xml);
}

}  // namespace riprap::io
