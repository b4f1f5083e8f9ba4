#pragma once
// VTK data arrays from riprap's vectors, shared by the stone frames (vtk_files.cpp) and the
// flow frames (flow_files.cpp). Private to core/io.
#include <vector>

#include <vtkDoubleArray.h>
#include <vtkNew.h>

#include "common/vec3.hpp"

namespace riprap::io {

/// A 3-component double array named `name` holding v.
inline vtkNew<vtkDoubleArray> vec3_array(const char* name, const std::vector<Vec3>& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  double* d = a->GetPointer(0);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c) d[3 * i + std::size_t(c)] = v[i][c];
  return a;
}

}  // namespace riprap::io
