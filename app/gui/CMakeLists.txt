# The desktop application: the simulation thread, the evolution runner and the main window.
# The simulation thread itself is walklab_live (app/CMakeLists.txt), built without Qt too.
add_library(walklab_gui STATIC
  evolution_runner.cpp
  roughness_runner.cpp
  push_recovery_runner.cpp
  run_browser.cpp
  main_window.cpp
  run_gui.cpp
)
set_target_properties(walklab_gui PROPERTIES AUTOMOC ON)
target_include_directories(walklab_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walklab_gui PUBLIC walklab_live walklab_widgets walklab_commands walklab_evolution walklab_render
                                         walklab_io Qt6::Widgets Qt6::Charts)
