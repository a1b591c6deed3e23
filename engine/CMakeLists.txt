# The engine: std, Eigen and ODE only. OpenCV appears in walklab_render alone, Qt nowhere.

add_library(walklab_core INTERFACE)
target_include_directories(walklab_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(walklab_core INTERFACE Eigen3::Eigen)

add_library(walklab_terrain STATIC terrain/terrain2d.cpp)
target_link_libraries(walklab_terrain PUBLIC walklab_core)

add_library(walklab_biped2d STATIC
  biped2d/kinematics.cpp
  biped2d/dynamics.cpp
  biped2d/walker.cpp
)
target_link_libraries(walklab_biped2d PUBLIC walklab_core walklab_terrain)

# The 3D terrain (paper Appendix A) and the nine-link walker in ODE (SPEC §2.2, §3).
add_library(walklab_terrain3d STATIC terrain/terrain3d.cpp)
target_link_libraries(walklab_terrain3d PUBLIC walklab_core)

pkg_check_modules(ODE REQUIRED IMPORTED_TARGET GLOBAL ode>=0.16)
add_library(walklab_biped3d STATIC
  biped3d/ode_runtime.cpp
  biped3d/kinematics.cpp
  biped3d/heightfield.cpp
  biped3d/world.cpp
  biped3d/scene3d.cpp
)
target_link_libraries(walklab_biped3d PUBLIC walklab_core walklab_terrain3d PRIVATE PkgConfig::ODE)

add_library(walklab_io STATIC
  io/json_fields.cpp
  io/biped2d_json.cpp
  io/controller_json.cpp
  io/biped3d_json.cpp
)
target_link_libraries(walklab_io PUBLIC walklab_core walklab_biped2d walklab_control nlohmann_json::nlohmann_json)
walklab_precompile(walklab_io <nlohmann/json.hpp> <Eigen/Core> <string> <vector>)
# libFuzzer's coverage (tests/fuzz) only where the fuzzer looks, the loaders: on every target,
# its call at each comparison (trace-cmp) nearly doubled the ASan tests of the physics and
# evolution (measured: 101 s to 55 s of the test command's ASan step on 2 cores). The few
# name parsers the loader calls in walklab_control (topology_from_string and its like) lose
# their coverage with it (10 s of fuzzing: 1355 features covered instead of 1413).
if(WALKLAB_FUZZ)
  target_compile_options(walklab_io PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_library(walklab_control STATIC
  control/controller.cpp
  control/biped2d_inputs.cpp
  control/biped3d_inputs.cpp
  control/renormalise.cpp
)
target_link_libraries(walklab_control PUBLIC walklab_biped2d)

add_library(walklab_trial STATIC
  trial/trial2d.cpp
  trial/evaluate.cpp
  trial/calibrate.cpp
  trial/batch.cpp
)
target_link_libraries(walklab_trial PUBLIC walklab_control Threads::Threads)

# The 3D fitness trial (ODE through walklab_biped3d).
add_library(walklab_trial3d STATIC trial/trial3d.cpp)
target_link_libraries(walklab_trial3d PUBLIC walklab_trial walklab_biped3d)

add_library(walklab_evolution STATIC
  evolution/cmaes.cpp
  evolution/operators.cpp
  evolution/strategy.cpp
  evolution/tournament.cpp
  evolution/run_folder.cpp
  io/run_json.cpp
)
target_link_libraries(walklab_evolution PUBLIC walklab_trial walklab_io)

# Gait analysis: strides, kinematic density maps, step-to-step transitions, run logs, survival
# tables. No OpenCV.
add_library(walklab_analysis STATIC
  analysis/run_log.cpp
  analysis/strides.cpp
  analysis/density_map.cpp
  analysis/survival.cpp
  analysis/transitions.cpp
  analysis/roughness_sweep.cpp
  analysis/push_recovery.cpp
)
target_link_libraries(walklab_analysis PUBLIC walklab_trial nlohmann_json::nlohmann_json)

# The 3D walker's strides (Figure 8): ODE through walklab_trial3d, kept out of walklab_analysis.
add_library(walklab_analysis3d STATIC analysis/strides3d.cpp analysis/push_recovery3d.cpp)
target_link_libraries(walklab_analysis3d PUBLIC walklab_analysis walklab_trial3d)

# Drawing (OpenCV) and video: the only engine targets that see OpenCV.
# Image and video files go through a module that the first file loads (render/media_module.cpp
# says why), built beside the walklab executable, where render/media.cpp looks first; its path
# in this build is compiled in for the test executables elsewhere.
add_library(walklab_media MODULE render/media_module.cpp)
target_link_libraries(walklab_media PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
target_include_directories(walklab_media PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(walklab_media SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# One symbol exported, walklab_media_api (its source marks it); nothing else leaks from the module.
set_target_properties(walklab_media PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app
                                               CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(walklab_render STATIC
  render/scene2d.cpp
  render/draw2d.cpp
  render/draw3d.cpp
  render/overlay.cpp
  render/hershey.cpp
  render/video_writer.cpp
  render/media.cpp
  render/strip2d.cpp
  render/plot.cpp
  render/figures.cpp
)
target_link_libraries(walklab_render PUBLIC walklab_trial walklab_analysis opencv_core opencv_imgproc PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(walklab_render PRIVATE WALKLAB_MEDIA_MODULE="$<TARGET_FILE:walklab_media>")
add_dependencies(walklab_render walklab_media)
target_include_directories(walklab_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
