#pragma once
#include <QObject>

namespace walklab::test {

// The main window with a 3D controller (issue 6: "for 3D an orbit camera").
class MainWindow3DTest : public QObject {
  Q_OBJECT
 private slots:
  void opening_3d_controller_shows_moving_3d_frame();
  void drag_orbits_wheel_zooms_double_click_resets();
  void drag_on_body_pulls_3d_walker();
  void opening_2d_controller_returns_to_2d_view();
  void matrix_click_toggles_link_in_3d_simulation();
  void record_writes_3d_video();
  void ghost_walks_beside_the_3d_walker();
  void find_the_largest_sideways_push();
  void comparing_keeps_the_matrix_and_diagram_in_view();
};

}  // namespace walklab::test
