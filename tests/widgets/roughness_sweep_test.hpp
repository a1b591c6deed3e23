#pragma once
#include <QObject>

namespace walklab::test {

class RoughnessSweepTest : public QObject {
  Q_OBJECT
 private slots:
  void sweep_from_gui_matches_the_engine_under_the_windows_rules();
  void cancel_stops_the_sweep();
  void changing_walker_drops_the_sweep();
  void three_d_sweeps_walk_appendix_a_scale();
  void both_charts_show_at_1280x720();
};

}  // namespace walklab::test
