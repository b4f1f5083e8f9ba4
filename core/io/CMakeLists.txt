# I/O: summary.json and its spreadsheet copies (stones.csv, classes.csv); VTK, HDF5 and checkpoints with the outputs work. Reads state, never
# mutates it.
add_library(riprap_io STATIC summary.cpp auto_settings.cpp checkpoint.cpp tables.cpp
                             campaign_summary.cpp turbulence_json.cpp)
target_link_libraries(riprap_io PUBLIC riprap_scene riprap_analysis nlohmann_json::nlohmann_json PRIVATE riprap_warnings fmt::fmt)

# The VTK time series and results.h5 (docs/outputs.md). A library of its own so that binaries
# that never write these files (most test binaries, the scene checker) neither link VTK and HDF5
# nor pay VTK's start-up; only the run command and the io tests link it.
find_package(HDF5 REQUIRED COMPONENTS C CXX)
add_library(riprap_io_files STATIC run_files.cpp vtk_files.cpp vtk_sequential.cpp hdf5_files.cpp
            flow_files.cpp hdf5_flow.cpp)
# vtkSMPTools.h of VTK 9.1 is not valid C++20 (CWG 2237); this one file includes it as C++17.
set_source_files_properties(vtk_sequential.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(riprap_io_files PUBLIC riprap_io
                      PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML HDF5::HDF5
                              riprap_warnings)
vtk_module_autoinit(TARGETS riprap_io_files MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
