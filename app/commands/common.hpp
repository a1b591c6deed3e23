#pragma once
// Pieces the headless commands share.
#include <string>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "biped2d/params.hpp"
#include "control/controller.hpp"
#include "trial/batch.hpp"
#include "trial/trial2d.hpp"

namespace walklab::app {

biped2d::Params load_model_params(const std::string& path_or_empty);
/// The trial configuration the options ask for: the topology's budget unless given.
trial::TrialConfig trial_config(const CommonTrialOptions& options, const control::Controller& controller);
/// The result of one trial as the JSON keys of DESIGN.md.
nlohmann::json to_json(const trial::TrialResult& r);
/// The runner that spreads trials over MPI ranks when walklab runs with --mpi, else null
/// (commands then use their own threads).
trial::BatchRunner* cluster_runner();
void set_cluster_runner(trial::BatchRunner* runner);

/// Prints a JSON object as one line on stdout.
void print_json(const nlohmann::json& j);

/// A progress bar on stderr, redrawn in place; silent when stderr is not a terminal except for
/// a line every 10 %.
class ProgressBar {
 public:
  ProgressBar(std::string label, int total, bool enabled = true);
  void update(int done);
  void finish();

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool tty_;
  int last_decile_ = -1;
  double start_;
};

}  // namespace walklab::app
