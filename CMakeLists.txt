cmake_minimum_required(VERSION 3.22)
project(riprap VERSION 0.1.0 LANGUAGES C CXX)

# riprap: CFD-DEM prediction of where dumped rock lands (see README.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(RIPRAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RIPRAP_BUILD_BENCH "Build the benchmarks in bench/" ON)
# Checking builds, off by default (scripts/sanitize, scripts/fuzz): AddressSanitizer +
# UndefinedBehaviorSanitizer on everything; RIPRAP_FUZZ adds libFuzzer coverage (clang only) and
# the fuzz_scene target (tests/fuzz).
option(RIPRAP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(RIPRAP_FUZZ "Build the libFuzzer targets (clang; implies RIPRAP_SANITIZE)" OFF)
if(RIPRAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RIPRAP_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang cmake ...")
  endif()
  set(RIPRAP_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(RIPRAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
# VTK once for the whole tree (a second find_package(VTK) in a subfolder trips over VTK's MPI
# target): XML writers for core/io, the OpenGL2 + OSMesa rendering stack and charts for render/.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML RenderingCore
             RenderingOpenGL2 RenderingFreeType RenderingContextOpenGL2 ChartsCore
             ViewsContext2D InteractionStyle IOImage IOXMLParser)
# What a target that renders passes to vtk_module_autoinit (render/, tests/images).
set(RIPRAP_VTK_RENDER_MODULES VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::ChartsCore
    VTK::ViewsContext2D VTK::InteractionStyle VTK::IOImage)

# Warnings are errors on the project's own code only (STYLE.md section 4, after pbrt_warnings).
add_library(riprap_warnings INTERFACE)
target_compile_options(riprap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion -Werror)
if(RIPRAP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 with -fsanitize=address reports -Wmaybe-uninitialized inside libstdc++'s <regex>
  # (std::function in _StateT; GCC bug 105562, a false positive of the instrumented code), so
  # the sanitizer build of core/io would not compile. Only that warning, only in that build.
  target_compile_options(riprap_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)
if(RIPRAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIPRAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install like a Debian tool (docs/install.md): the program in bin/, what it reads or shows the
# user under share/riprap/. The report templates are also compiled into the binary
# (render/CMakeLists.txt), so the installed program needs no source tree; the copies installed
# here are for reading and for the editor (scene.schema.json, written by `riprap schema`).
include(GNUInstallDirs)
install(TARGETS riprap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/riprap/templates)
install(DIRECTORY samples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/riprap/samples)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/riprap/docs)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/riprap/docs)
install(CODE "execute_process(COMMAND \"$<TARGET_FILE:riprap>\" schema
  OUTPUT_FILE \"${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json\" COMMAND_ERROR_IS_FATAL ANY)")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/riprap)

# `cpack` in the build folder makes riprap_VERSION_ARCH.deb; its Depends are the Debian runtime
# libraries the binary links (dpkg-shlibdeps), plus chromium for `riprap report --pdf`.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME riprap)
set(CPACK_PACKAGE_CONTACT "riprap maintainers <riprap@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "predicts where rock dumped from vessels lands under water")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "chromium")
include(CPack)
