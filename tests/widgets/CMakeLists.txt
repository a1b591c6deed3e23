# GUI tests: QTest on the offscreen platform, and a smoke test of the real application under
# xvfb-run that takes a screenshot.
add_executable(widgets_tests
  widgets_test_main.cpp
  main_window_test.cpp
  main_window3d_test.cpp
  evolution_test.cpp
  history_files_test.cpp
  roughness_sweep_test.cpp
)
set_target_properties(widgets_tests PROPERTIES AUTOMOC ON)
walklab_test_target(widgets_tests)
target_include_directories(widgets_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(widgets_tests PRIVATE walklab_gui Qt6::Test)
target_compile_definitions(widgets_tests PRIVATE WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")

foreach(test_class MainWindowTest MainWindow3DTest EvolutionTest HistoryFilesTest RoughnessSweepTest)
  add_test(NAME widgets.${test_class} COMMAND widgets_tests ${test_class})
  set_tests_properties(widgets.${test_class} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;WALKLAB_ASSETS=${WALKLAB_ASSET_DIR};XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg"
    TIMEOUT 120 LABELS gui)
endforeach()

# The real application under a virtual X server: it opens, walks, and a screenshot shows it.
find_program(XVFB_RUN xvfb-run)
find_program(IMPORT_TOOL import)
if(XVFB_RUN AND IMPORT_TOOL)
  add_test(NAME widgets.smoke_xvfb
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.sh $<TARGET_FILE:walklab>
                   ${CMAKE_CURRENT_BINARY_DIR}/smoke-main-window.png)
  set_tests_properties(widgets.smoke_xvfb PROPERTIES
    ENVIRONMENT "WALKLAB_ASSETS=${WALKLAB_ASSET_DIR};XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg"
    TIMEOUT 60 LABELS gui)
endif()
# Qt wants its runtime directory private.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/xdg DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
