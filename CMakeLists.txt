cmake_minimum_required(VERSION 3.25)
project(WalkLab VERSION 0.1.0 DESCRIPTION "Linear reactive control of bipedal walkers" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(WALKLAB_BUILD_GUI "Build the Qt desktop application" ON)
option(WALKLAB_BUILD_TESTS "Build the tests and benchmarks" ON)
option(WALKLAB_FUZZ "Build the libFuzzer targets (clang)" OFF)
set(WALKLAB_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
option(WALKLAB_PCH "Precompile the heavy headers that the files of the big targets share" ON)

# Parsing gtest, Eigen, OpenCV and nlohmann-json again in every file was most of a fresh build
# (measured: 2.4 s of a 7.3 s test file), and the test command builds three times. Not for Qt:
# a QtWidgets header costs more to precompile (30 to 44 s) than its few files save.
function(walklab_precompile target)
  if(WALKLAB_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# A test file's time goes into the engine it calls, built as configured; the file itself is
# compiled at -O1, which builds template-heavy test code (gtest, Eigen) much faster than -O3.
function(walklab_test_target target)
  target_compile_options(${target} PRIVATE -O1)
endfunction()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(WALKLAB_SANITIZE)
  add_compile_options(-fsanitize=${WALKLAB_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${WALKLAB_SANITIZE})
  add_compile_definitions(WALKLAB_SANITIZED=1)
endif()
# Debug builds start every Eigen value as NaN, so a value read before it is written shows up.
add_compile_definitions($<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc videoio imgcodecs)
find_package(CLI11 REQUIRED)
# Evolution across machines (issue 9): with MPI when it is found, unless switched off.
find_package(MPI COMPONENTS CXX QUIET)
option(WALKLAB_WITH_MPI "Build the --mpi mode (OpenMPI)" ${MPI_CXX_FOUND})
if(WALKLAB_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "WALKLAB_WITH_MPI is on but no MPI was found (apt-get install libopenmpi-dev)")
endif()
if(WALKLAB_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts Test)
endif()

# Where the bundled assets live when running from the build tree.
set(WALKLAB_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(engine)
if(WALKLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(WALKLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
