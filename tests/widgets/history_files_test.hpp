#pragma once
#include <QObject>

namespace walklab::test {

class HistoryFilesTest : public QObject {
  Q_OBJECT
 private slots:
  void telemetry_plots_recorded_history();
  void telemetry_exports_the_whole_trial_as_csv();
  void telemetry_channels_are_told_apart();
  void a_narrow_telemetry_shortens_its_legend_not_its_list();
  void the_telemetry_legend_reads_in_the_lists_order();
  void scrub_then_branch_with_edited_weight();
  void live_and_branch_run_on_a_trial_that_ran();
  void network_diagram_widths_follow_contributions();
  void network_diagram_labels_stay_readable_in_a_short_diagram();
  void record_writes_video();
  void run_folder_browser_loads_controller();
  void save_then_open_round_trip();
  void saving_an_edited_walker_says_what_changed();
  void pushes_save_load_and_replay();
};

}  // namespace walklab::test
