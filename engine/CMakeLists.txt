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

add_library(walklab_io STATIC
  io/json_fields.cpp
  io/biped2d_json.cpp
  io/controller_json.cpp
)
target_link_libraries(walklab_io PUBLIC walklab_core walklab_biped2d walklab_control nlohmann_json::nlohmann_json)

add_library(walklab_control STATIC
  control/controller.cpp
  control/biped2d_inputs.cpp
  control/renormalise.cpp
)
target_link_libraries(walklab_control PUBLIC walklab_biped2d)

add_library(walklab_trial STATIC
  trial/trial2d.cpp
  trial/evaluate.cpp
  trial/calibrate.cpp
)
target_link_libraries(walklab_trial PUBLIC walklab_control Threads::Threads)

add_library(walklab_evolution STATIC
  evolution/operators.cpp
  evolution/strategy.cpp
  evolution/run_folder.cpp
  io/run_json.cpp
)
target_link_libraries(walklab_evolution PUBLIC walklab_trial walklab_io)
