# The headless commands, as a library the tests can call, and the walklab executable.
add_library(walklab_commands STATIC
  cli.cpp
  commands/common.cpp
  commands/simulate.cpp
  commands/evaluate.cpp
  commands/perturb.cpp
  commands/controller.cpp
  commands/bench.cpp
  commands/evolve.cpp
  batch_codec.cpp
  commands/record.cpp
  commands/plot.cpp
  commands/model3d.cpp
)
target_include_directories(walklab_commands PUBLIC ${PROJECT_SOURCE_DIR})
walklab_precompile(walklab_commands <nlohmann/json.hpp> <Eigen/Core> <opencv2/core.hpp> <string> <vector>)
target_link_libraries(walklab_commands PUBLIC walklab_trial walklab_evolution walklab_io CLI11::CLI11)
target_link_libraries(walklab_commands PUBLIC walklab_render)
target_link_libraries(walklab_commands PUBLIC walklab_trial3d walklab_analysis3d)
target_compile_definitions(walklab_commands PRIVATE WALKLAB_VERSION="${PROJECT_VERSION}"
                                                    WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")

# MPI (issue 9): optional, on when found.
if(WALKLAB_WITH_MPI)
  target_sources(walklab_commands PRIVATE mpi_runner.cpp)
  target_link_libraries(walklab_commands PUBLIC MPI::MPI_CXX)
else()
  target_sources(walklab_commands PRIVATE mpi_stub.cpp)
endif()

add_executable(walklab main.cpp)
target_link_libraries(walklab PRIVATE walklab_commands)
# The desktop application's live simulation (app/gui/simulation_thread): plain C++, no Qt, so it
# is built (and tested under TSan, tests/app/simulation_thread_test.cpp) without the GUI too.
# The 3D walker's live simulation (gui/simulation_thread3d) is in it too, on walklab_trial3d.
add_library(walklab_live STATIC gui/simulation_thread.cpp gui/simulation_thread3d.cpp)
target_include_directories(walklab_live PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walklab_live PUBLIC walklab_trial walklab_trial3d walklab_render Threads::Threads)
# `walklab bench` measures the application's loop (the live simulation at 1x with 60 Hz redraws).
target_link_libraries(walklab_commands PUBLIC walklab_live)
# With the GUI built in, `walklab` with no command opens the main window (app/gui).
if(WALKLAB_BUILD_GUI)
  add_subdirectory(gui)
  target_link_libraries(walklab PRIVATE walklab_gui)
  target_compile_definitions(walklab PRIVATE WALKLAB_HAVE_GUI)
endif()
