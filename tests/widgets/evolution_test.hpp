#pragma once
#include <QObject>

namespace walklab::test {

class EvolutionTest : public QObject {
  Q_OBJECT
 private slots:
  void two_generations_from_gui_then_adopt_best();
  void cancel_stops_run();
  void resume_a_run_folder_from_gui();
  void resumed_pruning_run_shows_its_phases();
  void a_resumed_3d_run_leaves_the_2d_fields();
  void a_resumed_run_shows_its_64_bit_seed();
  void the_seed_field_takes_any_64_bit_seed();
  void fil_without_bootstrap_is_refused();
  void sil_run_from_gui_keeps_the_walkers_links();
  void cmaes_run_from_gui_then_no_pruning();
  void several_terrains_per_individual_from_gui();
  void topology_follows_the_walker_and_dropped_links_are_said();
  void runs_walk_the_windows_trial_rules();
  void pruning_and_tournament_need_a_suitable_run();
  void prune_a_fil_run_from_gui_removes_links();
  void tournament_from_gui_then_adopt_winner();
  void tournament_picks_the_fewest_falls_when_asked();
  void tournament_result_says_when_every_trial_fell();
  void fitness_chart_marks_phases();
  void three_d_run_from_gui_then_tournament_and_adopt();
};

}  // namespace walklab::test
