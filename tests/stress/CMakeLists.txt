# Stress suite (issue 15, `ctest -L stress`, also in CI): scenes in scenes/ run through the CLI;
# every output (summary.json, results.h5, the VTK frames) is checked for NaN/Inf, stones through
# the bed, energy rising without a source, and mass and momentum bookkeeping.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)
enable_language(C)  # FindHDF5 probes with a C compile (as in core/io)
find_package(HDF5 REQUIRED COMPONENTS C)
riprap_add_test(test_stress stress
  SOURCES stress_test.cpp stress_outputs.cpp determinism_test.cpp
  LIBS VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser HDF5::HDF5
       nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS test_stress MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
