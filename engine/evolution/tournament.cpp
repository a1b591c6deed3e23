#include "evolution/tournament.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "core/random.hpp"

namespace walklab::evolution {

int pick_winner(const std::vector<double>& means, const std::vector<int>& falls, TournamentPick pick) {
  const auto mean = [&](std::size_t e) { return std::isnan(means[e]) ? -std::numeric_limits<double>::infinity() : means[e]; };
  std::size_t winner = 0;
  for (std::size_t e = 1; e < means.size(); ++e) {
    if (pick == TournamentPick::kFewestFalls && falls[e] != falls[winner]) {
      if (falls[e] < falls[winner]) winner = e;
    } else if (mean(e) > mean(winner)) {
      winner = e;
    }
  }
  return static_cast<int>(winner);
}

std::string describe_win(const TournamentResult& result, const TournamentSpec& spec, int generation) {
  const auto winner = static_cast<std::size_t>(result.winner);
  const auto count = [](int n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); };
  return "elite of generation " + std::to_string(generation) + ", mean fitness " + std::to_string(result.winner_mean) +
         " m and " + count(result.candidate_falls[winner], "fall") + " over " + count(spec.candidate_trials, "terrain") +
         (spec.pick == TournamentPick::kFewestFalls ? " (picked for the fewest falls)" : "");
}

std::optional<TournamentResult> run_tournament(const RunState& state, const biped2d::Params& params,
                                               const TournamentSpec& spec, trial::BatchRunner* runner,
                                               const TournamentProgress& progress,
                                               const std::atomic<bool>* cancel) {
  if (state.elites.empty()) throw std::invalid_argument("run_tournament: the run has no elites");
  if (spec.candidate_trials < 1 || spec.final_trials < 1)
    throw std::invalid_argument("run_tournament: trial counts must be at least 1");
  const auto cancelled = [cancel] { return cancel && cancel->load(); };
  // The batch runners call progress from their threads, possibly out of order; hand it on one
  // call at a time, and only counts that went up.
  std::mutex progress_mutex;
  int reported[2] = {0, 0};
  const auto report = [&](TournamentPhase phase, int done, int total) {
    if (!progress) return;
    std::lock_guard lock(progress_mutex);
    int& last = reported[phase == TournamentPhase::kCandidates ? 0 : 1];
    if (done <= last) return;
    last = done;
    progress(phase, done, total);
  };

  const std::uint64_t tournament_seed = derive_seed(state.config.seed, kTournamentStream);
  trial::EvaluationSpec eval;
  eval.trials = spec.candidate_trials;
  eval.roughness = spec.roughness.value_or(roughness_at(state.config, std::max(0, state.roughness_step - 1)));
  eval.threads = spec.threads;
  eval.config = state.config.trial;

  // Each elite walks `candidate_trials` new terrains (§2.7.3); the best mean wins (or, when
  // asked, the fewest falls).
  TournamentResult result;
  result.candidate_trials = spec.candidate_trials;
  result.roughness = eval.roughness;
  const int candidates = static_cast<int>(state.elites.size());
  const int candidate_total = candidates * spec.candidate_trials;
  for (std::size_t e = 0; e < state.elites.size(); ++e) {
    eval.seed = derive_seed(tournament_seed, e + 1);
    const int before = static_cast<int>(e) * spec.candidate_trials;
    const auto results = trial::evaluate(params, state.elites[e].controller, eval, [&](int done, int) {
      report(TournamentPhase::kCandidates, before + done, candidate_total);
    }, cancel, runner);
    if (cancelled()) return std::nullopt;
    double mean = 0.0;
    int falls = 0;
    for (const auto& r : results) {
      mean += r.fitness;
      falls += r.fell();
    }
    result.candidate_means.push_back(mean / results.size());
    result.candidate_falls.push_back(falls);
  }
  result.winner = pick_winner(result.candidate_means, result.candidate_falls, spec.pick);
  result.winner_mean = result.candidate_means[static_cast<std::size_t>(result.winner)];

  // The winner walks `final_trials` newly generated terrains for the reported figures.
  result.champion = state.elites[static_cast<std::size_t>(result.winner)].controller;
  eval.trials = spec.final_trials;
  eval.seed = derive_seed(tournament_seed, 0);
  result.final_results = trial::evaluate(params, result.champion, eval, [&](int done, int total) {
    report(TournamentPhase::kWinner, done, total);
  }, cancel, runner);
  if (cancelled()) return std::nullopt;
  result.summary = trial::summarise(result.final_results);
  return result;
}

}  // namespace walklab::evolution
