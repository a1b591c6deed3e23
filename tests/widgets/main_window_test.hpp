#pragma once
#include <QObject>

namespace walklab::test {

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void scene_is_drawn_and_moves();
  void matrix_click_toggles_link_in_simulation();
  void weight_edit_changes_next_torque();
  void wheel_and_drag_change_weight_in_one_undo_step();
  void a_wheel_notch_turns_a_weight_by_a_share_of_its_row();
  void pd_tuner_changes_matrix_and_simulation();
  void stray_wheel_leaves_gains_and_undo_reaches_the_window();
  void closing_with_edits_asks_first();
  void opening_over_edits_asks_and_shipped_files_are_kept();
  void ended_trial_offers_a_restart();
  void terrain_controls_make_the_terrain_they_show();
  void matrix_shows_and_edits_the_initiation_weights();
  void comparison_marks_the_links_only_one_walker_keeps();
  void ghost_walks_beside_the_walker();
  void find_the_largest_push_reports_the_search();
  void a_narrow_matrix_goes_compact_and_shows_every_column();
  void the_matrix_least_height_never_grows_with_its_width();
  void the_wheel_scrolls_a_scrolling_panel_and_leaves_pruned_links();
  void matrix_cells_show_every_weight_readably();
  void kept_pushes_list_holds_six_rows_of_its_font();
  void push_changes_velocity();
  void mouse_drag_pulls_walker();
  void bad_file_changes_nothing();
  void divergence_pauses_and_says_so();
  void cost_tab_shows_where_the_budget_goes();
  void the_cost_page_borrows_for_its_lines_at_1280x720();
  void step_chart_plots_each_heel_strike();
  void step_chart_numbers_the_newest_steps();
  void step_chart_names_stand_whole_on_a_small_screen();
  void trial_rules_set_the_budget_and_the_falls();
  void window_fits_a_small_screen();
  void a_small_window_fits_the_side_panel_for_each_walker();
  void a_narrower_window_keeps_the_matrix_whole();
  void a_wider_window_gives_a_compact_matrix_its_names_back();
  void a_split_dragged_for_one_walker_is_not_the_others();
  void the_matrix_key_draws_its_marks_in_the_cells_colours();
  void a_split_dragged_far_left_leaves_history_and_tabs_whole();
  void a_walker_opened_mid_trial_walks_a_trial_of_its_own();
  void the_evolution_page_holds_still_as_its_lines_change();
  void a_two_line_result_fits_a_1280x720_screen();
  void the_evolution_panel_shows_whole_at_1280x720();
  void a_saved_geometry_is_fitted_to_a_smaller_screen();
  void the_status_bar_leaves_room_and_says_a_restart_is_coming();
};

}  // namespace walklab::test
