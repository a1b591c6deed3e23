include(GoogleTest)

# GUI tests (QTest, offscreen; a smoke test under xvfb-run): only with the desktop application.
if(WALKLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()

# The replaced global operator new and delete stay in a translation unit of their own: in a unity
# build GCC sees them inlined next to the code that calls them and reports mismatched pairs.
set_source_files_properties(support/allocation_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Engine unit tests: one executable, files mirror engine/.
add_executable(engine_tests
  engine/terrain/terrain2d_test.cpp
  engine/biped2d/kinematics_test.cpp
  engine/biped2d/dynamics_test.cpp
  engine/biped2d/walker_test.cpp
  engine/biped2d/allocation_test.cpp
  engine/io/biped2d_json_test.cpp
  engine/io/controller_json_test.cpp
  engine/control/controller_test.cpp
  engine/trial/trial2d_test.cpp
  engine/evolution/evolution_test.cpp
  engine/evolution/cmaes_test.cpp
  engine/evolution/tournament_test.cpp
  support/allocation_counter.cpp
)
target_include_directories(engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE walklab_evolution walklab_trial walklab_io GTest::gtest_main)
target_compile_definitions(engine_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
walklab_precompile(engine_tests <gtest/gtest.h> <Eigen/Core> <nlohmann/json.hpp> <array> <cmath> <string> <vector>)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)

# The files of engine_tests that run trials on threads (parallel evaluation, the strategy, run
# folders), alone: the tsan preset builds this and live_tests rather than all of engine_tests,
# and only a ThreadSanitizer build registers its tests (elsewhere engine_tests has them).
add_executable(threaded_tests EXCLUDE_FROM_ALL
  engine/evolution/evolution_test.cpp
  engine/trial/trial2d_test.cpp
)
target_include_directories(threaded_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(threaded_tests PRIVATE walklab_evolution walklab_trial walklab_io GTest::gtest_main)
target_compile_definitions(threaded_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
if(WALKLAB_SANITIZE STREQUAL "thread")
  gtest_discover_tests(threaded_tests DISCOVERY_TIMEOUT 60)
endif()

# End-to-end tests of the walklab executable.
add_executable(cli_tests app/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                                        walklab_render)  # reads back recorded videos
target_compile_definitions(cli_tests PRIVATE WALKLAB_BINARY="$<TARGET_FILE:walklab>" WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}"
                                             WALKLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/engine/analysis/data")
add_dependencies(cli_tests walklab)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# Benchmarks (not tests): build/release/tests/walklab_benchmarks
add_executable(walklab_benchmarks bench/step_bench.cpp)
target_link_libraries(walklab_benchmarks PRIVATE walklab_trial benchmark::benchmark)

add_executable(bad_input_tests app/bad_input_test.cpp)
target_link_libraries(bad_input_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(bad_input_tests PRIVATE WALKLAB_BINARY="$<TARGET_FILE:walklab>" WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
add_dependencies(bad_input_tests walklab)
gtest_discover_tests(bad_input_tests DISCOVERY_TIMEOUT 60)

add_executable(crash_tests app/crash_test.cpp)
target_link_libraries(crash_tests PRIVATE GTest::gtest_main)
target_compile_definitions(crash_tests PRIVATE WALKLAB_BINARY="$<TARGET_FILE:walklab>" WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
add_dependencies(crash_tests walklab)
gtest_discover_tests(crash_tests DISCOVERY_TIMEOUT 60)

# Renderer, video, analysis and figures, and the record and plot commands (OpenCV): their own
# executable, so engine_tests stays OpenCV-free.
add_executable(render_tests
  engine/render/draw2d_test.cpp
  engine/render/draw3d_test.cpp
  engine/render/video_writer_test.cpp
  engine/render/figures_test.cpp
  engine/render/strip2d_test.cpp
  engine/analysis/strides_test.cpp
  engine/analysis/run_log_test.cpp
  engine/analysis/survival_test.cpp
  engine/analysis/transitions_test.cpp
  engine/analysis/roughness_sweep_test.cpp
  engine/analysis/push_recovery_test.cpp
  app/commands/record_test.cpp
  app/commands/plot_test.cpp
)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_tests PRIVATE walklab_render walklab_analysis walklab_io walklab_commands GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}"
                                                WALKLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/engine/analysis/data")
walklab_precompile(render_tests <gtest/gtest.h> <Eigen/Core> <opencv2/core.hpp> <string> <vector>)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# The 3D walker (ODE) and its terrain: their own executable, so engine_tests stays ODE-free.
add_executable(engine3d_tests
  engine/terrain/terrain3d_test.cpp
  engine/biped3d/world_test.cpp
  engine/biped3d/controller3d_test.cpp
  engine/biped3d/trial3d_test.cpp
  engine/analysis/strides3d_test.cpp
  engine/analysis/push_recovery3d_test.cpp
  support/allocation_counter.cpp
)
target_include_directories(engine3d_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine3d_tests PRIVATE walklab_trial3d walklab_analysis3d walklab_io PkgConfig::ODE GTest::gtest_main)
target_compile_definitions(engine3d_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
walklab_precompile(engine3d_tests <gtest/gtest.h> <Eigen/Core> <array> <cmath> <string> <vector>)
gtest_discover_tests(engine3d_tests DISCOVERY_TIMEOUT 60)

if(WALKLAB_WITH_MPI)
  add_test(NAME Mpi.TwoRanksEqualThreadsAndDeadRankResumes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/mpi_test.sh $<TARGET_FILE:walklab> ${WALKLAB_ASSET_DIR})
  set_tests_properties(Mpi.TwoRanksEqualThreadsAndDeadRankResumes PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The command layer's own units (no OpenCV, no MPI needed).
add_executable(app_tests app/batch_codec_test.cpp)
target_link_libraries(app_tests PRIVATE walklab_commands GTest::gtest_main)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)

# The GUI's simulation thread (walklab_live, no Qt): built with or without the GUI, so the tsan
# (and asan) presets run it; its ctest names all start with "LiveSim" ("LiveSim3D": the 3D walker).
add_executable(live_tests app/simulation_thread_test.cpp app/simulation_thread3d_test.cpp)
target_link_libraries(live_tests PRIVATE walklab_live walklab_io GTest::gtest_main)
target_compile_definitions(live_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
walklab_precompile(live_tests <gtest/gtest.h> <Eigen/Core> <opencv2/core.hpp> <string> <vector>)
# Two files with the same helpers for the 2D and 3D threads: a unity build would only collide them.
set_target_properties(live_tests PROPERTIES UNITY_BUILD OFF)
gtest_discover_tests(live_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# libFuzzer (clang only; the asan preset turns it on): tests/fuzz/run.sh runs it for a bounded time.
if(WALKLAB_FUZZ)
  add_executable(controller_fuzzer fuzz/controller_fuzzer.cpp)
  target_link_libraries(controller_fuzzer PRIVATE walklab_io)
  target_compile_options(controller_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(controller_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

foreach(test_target engine_tests threaded_tests cli_tests bad_input_tests crash_tests render_tests engine3d_tests
                    app_tests live_tests)
  walklab_test_target(${test_target})
endforeach()
