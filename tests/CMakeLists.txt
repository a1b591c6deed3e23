include(GoogleTest)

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
  support/allocation_counter.cpp
)
target_include_directories(engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE walklab_evolution walklab_trial walklab_io GTest::gtest_main)
target_compile_definitions(engine_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)

# End-to-end tests of the walklab executable.
add_executable(cli_tests app/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE WALKLAB_BINARY="$<TARGET_FILE:walklab>" WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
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
target_compile_definitions(crash_tests PRIVATE WALKLAB_BINARY="$<TARGET_FILE:walklab>")
add_dependencies(crash_tests walklab)
gtest_discover_tests(crash_tests DISCOVERY_TIMEOUT 60)
