# vca: axisymmetric magnetostatic FEA and design verification for cylindrical voice-coil actuators.
# Modules are built in dependency order; each folder declares its own library target:
#   common <- mesh <- graphics/ (raster, plot, render) ; mesh <- solver <- postproc;
#   design, dynamics on mesh and graphics/plot; uncertainty (tolerance analysis) on design;
#   casefile on all of them; app on casefile;
#   report (report.html from a run's files) on common only; parallel (MPI, optional) on common, used by app.
#   docs/architecture.md has the graph.
cmake_minimum_required(VERSION 3.20)

# CGAL is very slow without optimisation (NOTES-deps.md): default to Release before find_package.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

project(vca VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VCA_WERROR "Treat warnings in vca code as errors" OFF)
option(VCA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VCA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VCA_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(VCA_ASSERTS "Check internal invariants (VCA_ASSERT) in every build type, not only Debug" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VcaWarnings)

# VCA_ASSERT (common/include/vca/common/assert.hpp): on in Debug builds and with VCA_ASSERTS=ON,
# for every target alike (inline code must see one definition).
if(VCA_ASSERTS)
  add_compile_definitions(VCA_ENABLE_ASSERTS)
else()
  add_compile_definitions($<$<CONFIG:Debug>:VCA_ENABLE_ASSERTS>)
endif()

if(VCA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt CONFIG REQUIRED)  # design (front polishing), dynamics (identification)
# MPI (issue 18): optional, on by default when found (OpenMPI: libopenmpi-dev). Only
# parallel/ sees it; a build without it runs everything in one process.
find_package(MPI QUIET COMPONENTS C)
option(VCA_MPI "Build the MPI runner (mpirun -np N vca verify/tolerance)" ${MPI_C_FOUND})
if(VCA_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

add_subdirectory(common)
add_subdirectory(parallel)
add_subdirectory(report)
add_subdirectory(mesh)
add_subdirectory(graphics)
add_subdirectory(solver)
add_subdirectory(postproc)
add_subdirectory(design)
add_subdirectory(uncertainty)
add_subdirectory(dynamics)
add_subdirectory(casefile)
add_subdirectory(app)

if(VCA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(cases)
endif()

if(VCA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
