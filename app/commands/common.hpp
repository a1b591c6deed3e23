#pragma once
// Pieces the headless commands share.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/transitions.hpp"
#include "app/commands.hpp"
#include "biped2d/params.hpp"
#include "control/controller.hpp"
#include "core/error.hpp"
#include "trial/batch.hpp"
#include "trial/trial2d.hpp"

namespace walklab::app {

biped2d::Params load_model_params(const std::string& path_or_empty);
/// The trial configuration the options ask for: the topology's budget unless given.
trial::TrialConfig trial_config(const CommonTrialOptions& options, const control::Controller& controller);
/// The result of one trial as the JSON keys of DESIGN.md.
nlohmann::json to_json(const trial::TrialResult& r);
/// simulate --json's energy ledger, both walkers: the energies, the net works and the ground's
/// work, in all and by contact point (`ground_by_point`, named by the caller's model).
nlohmann::json energy_json(const trial::EnergyLedger& e, nlohmann::json ground_by_point);
/// The step-to-step transitions' per-step means (analysis/transitions.hpp), as JSON and as one
/// line of text (nothing without a whole step).
nlohmann::json transitions_json(const analysis::TransitionSummary& t);
void print_transitions(const analysis::TransitionSummary& t);
/// Where the positive work went (trial::WorkDestination), in joules or per metre as Cmt: as JSON
/// (positive, ground_heels, ground_toes, ground_tangential, motors_braking, limits, rest) and in
/// words, each number followed by `unit` (" J", or "" for Cmt).
nlohmann::json work_destination_json(const trial::WorkDestination& w);
std::string describe_work_destination(const trial::WorkDestination& w, const std::string& unit);
/// The runner that spreads trials over MPI ranks when walklab runs with --mpi, else null
/// (commands then use their own threads).
trial::BatchRunner* cluster_runner();
void set_cluster_runner(trial::BatchRunner* runner);

/// One weight named on the command line, NETWORK.INPUT=VALUE (e.g. stance_ankle.inter_leg_angle=-150).
struct NamedWeight {
  int network = -1;
  int input = -1;
  double value = 0.0;
};
/// Parses `text` against the controller's network and input names; the link must be connected
/// in its topology. Errors name `flag`, what was wrong, and the names there are.
NamedWeight parse_named_weight(const control::Controller& c, const std::string& text, const std::string& flag);

/// Prints a JSON object as one line on stdout.
void print_json(const nlohmann::json& j);

/// A mean over trials, or null when there were none to take it over: a Cmt or speed of 0 for a
/// walker that fell in every trial would read as a perfect walker or a standing one.
inline nlohmann::json mean_or_null(bool defined, double value) {
  return defined ? nlohmann::json(value) : nlohmann::json();
}

/// The means over the trials that did not fall (Cmt, speed, step length, double stance), as the
/// keys of evaluate --json, each null when every trial fell; and the same as one line of text.
nlohmann::json walked_metrics_json(const trial::EvaluationSummary& s);
std::string describe_walked_metrics(const trial::EvaluationSummary& s);

/// From catch_interrupts() on, SIGINT (Ctrl-C) and SIGTERM set this flag instead of killing the
/// process: a long command (evolve, record) stops at a point where nothing is half written.
void catch_interrupts();
const std::atomic<bool>& interrupted();

/// For a command that writes its files at its end (evaluate, tournament, perturb, plot): Ctrl-C
/// or SIGTERM still stops it at once, as the signal does, but says `note` first ("walklab
/// evaluate: interrupted; nothing was written"). `note` must outlive the command.
void say_when_interrupted(const char* note);

/// Whether `path` names something that is written as it is, not replaced through a part file: a
/// device, a pipe, a link (/dev/stdout, /dev/fd/1).
bool writes_in_place(const std::filesystem::path& path);

/// "walk.part.csv" for "walk.csv", in the same folder: where a file is written until it is whole.
std::filesystem::path partial_path(const std::filesystem::path& path);

/// Steps `trial` to its end; when `path` is not empty, writes a CSV trajectory there: `header`,
/// then `row` every 1/rate simulated seconds and once at the end. `observe(trial)` sees the trial
/// before the first step and after each. simulate's loop, for any model. False when Ctrl-C
/// stopped it (said on stderr, the rows so far kept in the part file): exit with 130.
template <class Trial, class Header, class Row, class Observe = void (*)(const Trial&)>
bool run_writing_trajectory(Trial& trial, const std::string& path, double rate, double time_step, Header header,
                            Row row, Observe observe = [](const Trial&) {}) {
  // The rows go to NAME.part.csv and take the name once the trial is over: a file under the
  // name asked for is whole. Ctrl-C stops the trial and keeps the part file, said. A device, a
  // pipe or a link (/dev/stdout) takes the rows as they come.
  std::ofstream csv;
  const bool in_place = !path.empty() && writes_in_place(path);
  const std::filesystem::path part = in_place ? std::filesystem::path(path) : partial_path(path);
  if (!path.empty()) {
    catch_interrupts();
    csv.open(part);
    if (!csv) throw InputError(path + ": cannot write the trajectory");
    csv << std::setprecision(10);
    header(csv);
  }
  const long long every = std::max(1LL, static_cast<long long>(1.0 / (rate * time_step) + 0.5));
  observe(trial);
  for (long long n = 0; !trial.finished(); ++n) {
    if (csv.is_open() && n % every == 0) row(csv, trial);
    if (csv.is_open() && interrupted().load()) {
      csv.close();
      std::fprintf(stderr, "walklab simulate: interrupted at t = %.3f s; the trajectory so far is in %s\n",
                   trial.result().time, part.string().c_str());
      return false;
    }
    trial.step();
    observe(trial);
  }
  if (!csv.is_open()) return true;
  row(csv, trial);
  csv.close();
  if (!csv) throw InputError(part.string() + ": could not be written in full");
  if (in_place) return true;
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) throw InputError(path + ": cannot write the trajectory (it stays in " + part.string() + "): " + ec.message());
  return true;
}

/// A trial's Cmt as text, three decimals, or "none" where it has none (under
/// trial::kMinCostOfTransportDistance walked), as its JSON's null.
std::string cmt_text(const trial::TrialResult& r);

/// Σ ∫|τ| dt over the six motors [N m s] (paper eq. 4), whatever the trial's budget counted.
double motors_torque_cost(const trial::TrialResult& r);

/// "1 trial", "3 trials": a count with its noun (a regular plural).
inline std::string count_of(long long n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

/// Before any work: an output file (empty: none asked) that could not be written once the work
/// is done, its folder missing, not writable (a file is made there and removed again) or the
/// name a folder, is an InputError now.
void check_output_file(const std::string& path);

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
