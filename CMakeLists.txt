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
