# The headless commands, as a library the tests can call, and the walklab executable.
add_library(walklab_commands STATIC
  cli.cpp
  commands/common.cpp
  commands/simulate.cpp
  commands/evaluate.cpp
  commands/controller.cpp
  commands/bench.cpp
  commands/evolve.cpp
)
target_include_directories(walklab_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walklab_commands PUBLIC walklab_trial walklab_evolution walklab_io CLI11::CLI11)
target_compile_definitions(walklab_commands PRIVATE WALKLAB_VERSION="${PROJECT_VERSION}"
                                                    WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")

add_executable(walklab main.cpp)
target_link_libraries(walklab PRIVATE walklab_commands)
