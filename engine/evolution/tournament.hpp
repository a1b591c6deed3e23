#pragma once
// The paper's tournament (§2.7.3, SPEC §6): each remembered elite of a run (the last 50
// generations') walks `candidate_trials` new terrains, the best mean wins, and the winner walks
// `final_trials` new terrains for the reported figures. `walklab tournament` and the desktop
// application both call run_tournament, so they give the same winner for the same run.
//
// Seeds: the tournament seed is derive_seed(run seed, kTournamentStream); elite e walks the
// terrains of derive_seed(tournament seed, e + 1), the winner those of derive_seed(tournament
// seed, 0) (trial i of a spec seeded s walks terrain derive_seed(s, i), trial/evaluate.hpp).
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "biped2d/params.hpp"
#include "control/controller.hpp"
#include "evolution/strategy.hpp"
#include "trial/batch.hpp"
#include "trial/evaluate.hpp"

namespace walklab::evolution {

/// The tournament seed's purpose, derived from the run seed ("tour").
inline constexpr std::uint64_t kTournamentStream = 0x70757274ULL;

/// Which elite wins. The paper's is the best mean fitness (§2.7.3); on a fixed budget that
/// favours long fast steps over not falling (README), so a user may ask for the steadiest elite
/// instead: the fewest falls over its candidate terrains, ties to the better mean.
enum class TournamentPick { kBestMean, kFewestFalls };

struct TournamentSpec {
  int candidate_trials = 20;        ///< new terrains per elite (§2.7.3: 20)
  int final_trials = 1000;          ///< new terrains for the winner (§2.7.3: 1000)
  /// Terrain roughness; default the last step of the run's schedule that a generation walked and
  /// passed (roughness_at(config, roughness_step - 1)): the last generation's roughness, unless an
  /// adaptive schedule held it there, then one step gentler.
  std::optional<double> roughness;
  int threads = 0;                  ///< without a runner: this process's threads (0 = all cores)
  TournamentPick pick = TournamentPick::kBestMean;
};

enum class TournamentPhase { kCandidates, kWinner };

/// Progress: in kCandidates, trials done over every elite (total = elites × candidate_trials);
/// in kWinner, the winner's trials done (total = final_trials). Called from the worker threads,
/// one call at a time, with counts that only go up.
using TournamentProgress = std::function<void(TournamentPhase phase, int done, int total)>;

struct TournamentResult {
  int winner = 0;                   ///< index into RunState::elites
  double winner_mean = 0.0;         ///< [m] its mean fitness over candidate_trials terrains
  std::vector<double> candidate_means;  ///< [m] every elite's mean, in RunState::elites order
  std::vector<int> candidate_falls;     ///< every elite's falls over its candidate_trials terrains
  int candidate_trials = 0;
  double roughness = 1.0;           ///< the terrain roughness used
  /// The winning elite's controller (provenance as the elite's; the caller adds a note).
  control::Controller champion;
  std::vector<trial::TrialResult> final_results;  ///< the winner's final_trials trials
  trial::EvaluationSummary summary;               ///< summarise(final_results)
};

/// The winner among elites with these mean fitnesses and falls (equal sizes, not empty) by
/// `pick`: the best mean, or the fewest falls and then the best mean; ties go to the earlier
/// elite, and a NaN mean counts as the worst.
int pick_winner(const std::vector<double>& means, const std::vector<int>& falls, TournamentPick pick);

/// How the winner won, for its provenance note: "elite of generation G, mean fitness M m and F
/// falls over N terrains", and how it was picked if not by the paper's rule.
std::string describe_win(const TournamentResult& result, const TournamentSpec& spec, int generation);

/// Runs the tournament of `state`'s elites on `runner` (nullptr: spec.threads of this process).
/// Ties (of both criteria with kFewestFalls) go to the earlier elite. Returns nullopt if `cancel` became true (between or during
/// evaluations). Precondition: state.elites is not empty and both trial counts are ≥ 1
/// (std::invalid_argument otherwise). Call from any one thread; `state` must not change meanwhile.
std::optional<TournamentResult> run_tournament(const RunState& state, const biped2d::Params& params,
                                               const TournamentSpec& spec,
                                               trial::BatchRunner* runner = nullptr,
                                               const TournamentProgress& progress = {},
                                               const std::atomic<bool>* cancel = nullptr);

}  // namespace walklab::evolution
