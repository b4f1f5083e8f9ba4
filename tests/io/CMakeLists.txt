# Output files (issue 5): VTK series read back with VTK's readers, results.h5 read back with the
# HDF5 C API, listed by h5dump and read by h5py, the series opened by a real ParaView (pvbatch).
# h5dump, h5py and pvbatch are optional: each test is skipped, with a message, without its tool.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)
enable_language(C)  # FindHDF5 probes with a C compile (as in core/io)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
riprap_add_test(test_io io
  SOURCES vtk_files_test.cpp hdf5_files_test.cpp h5py_test.cpp run_files_test.cpp
          paraview_test.cpp checkpoint_test.cpp restart_cli_test.cpp
          flow_files_test.cpp auto_settings_test.cpp
  LIBS riprap_io_files riprap_scene VTK::CommonCore VTK::CommonDataModel VTK::IOXML
       VTK::IOXMLParser HDF5::HDF5 nlohmann_json::nlohmann_json)
target_compile_definitions(test_io PRIVATE
  RIPRAP_PARAVIEW_CACHE="${PROJECT_SOURCE_DIR}/.cache/paraview")
vtk_module_autoinit(TARGETS test_io MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
