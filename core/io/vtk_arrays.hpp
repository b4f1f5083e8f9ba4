#pragma once
// VTK data arrays from riprap's vectors and the XML file writer, shared by the stone frames
// (vtk_files.cpp) and the flow frames (flow_files.cpp). Private to core/io.
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkXMLWriter.h>

#include "common/text_file.hpp"
#include "common/vec3.hpp"
#include "io/vtk_sequential.hpp"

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

/// Writes the dataset given to `w` (SetInputData done) as compressed appended raw binary (LZ4),
/// 64-bit headers and ids. VTK writes into memory (its appended format seeks back to fill in
/// offsets, which on a file costs a flush and an lseek per array), then the bytes go to disk in
/// one write through a temporary name and a rename, so no reader ever sees half a file.
inline void write_vtk_xml(vtkXMLWriter* w, const std::filesystem::path& path) {
  w->WriteToOutputStringOn();
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToLZ4();
  w->SetHeaderTypeToUInt64();
  w->SetIdTypeToInt64();
  int ok = 0;
  run_vtk_sequential([&] { ok = w->Write(); });  // see io/vtk_sequential.hpp
  if (ok != 1 || w->GetErrorCode() != 0)
    throw std::runtime_error("cannot write " + path.string() + " (VTK XML writer failed)");
  write_text_atomic(path, w->GetOutputString());
}

}  // namespace riprap::io
