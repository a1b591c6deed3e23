# Qt widgets, each a view of engine data (DESIGN.md). They know engine types and the renderer,
# never the simulation thread: app/gui wires them to it.
add_library(walklab_widgets STATIC
  controller_model.cpp
  chart_style.cpp
  evolution_panel.cpp
  fitness_chart.cpp
  form_fields.cpp
  connection_matrix.cpp
  history_bar.cpp
  image_view.cpp
  link_labels.cpp
  message_bar.cpp
  motor_cost_table.cpp
  network_diagram.cpp
  pd_tuner.cpp
  playback_bar.cpp
  push_panel.cpp
  roughness_panel.cpp
  scene_view.cpp
  scene_view3d.cpp
  step_chart.cpp
  telemetry_plot.cpp
  trial_rules_dialog.cpp
  widget_image.cpp
)
set_target_properties(walklab_widgets PROPERTIES AUTOMOC ON)
target_include_directories(walklab_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walklab_widgets PUBLIC walklab_render walklab_control walklab_trial Qt6::Widgets Qt6::Charts)
