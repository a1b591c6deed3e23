// The tournament (paper §2.7.3) and the start of a pruning run (§2.7.5) as engine functions:
// the same winner and figures as `walklab tournament` computed before they moved here.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/random.hpp"
#include "evolution/operators.hpp"
#include "evolution/strategy.hpp"
#include "evolution/tournament.hpp"
#include "io/controller_json.hpp"
#include "support/biped2d_fixtures.hpp"
#include "trial/evaluate.hpp"

namespace walklab::evolution {
namespace {

using control::Controller;

biped2d::Params walker_params() { return {}; }

// A tiny LPD run with a handful of elites; short trials (bookkeeping, not walking).
RunState tiny_run(std::uint64_t seed, int generations) {
  RunConfig config;
  config.population = 6;
  config.generations = generations;
  config.seed = seed;
  config.trial.max_time = 1.0;
  RunState s = start_run(config);
  while (s.generation < s.config.generations) run_generation(s, walker_params(), 2);
  return s;
}

// The tournament as `walklab tournament` computed it before run_tournament existed.
struct Direct {
  int winner = 0;
  double winner_mean = -1e300;
  std::vector<double> means;
  trial::EvaluationSummary summary;
};
Direct direct_tournament(const RunState& state, int candidate_trials, int trials) {
  const std::uint64_t tournament_seed = derive_seed(state.config.seed, 0x70757274ULL);
  trial::EvaluationSpec spec;
  spec.trials = candidate_trials;
  spec.roughness = roughness_at(state.config, std::max(0, state.roughness_step - 1));
  spec.threads = 1;
  spec.config = state.config.trial;
  Direct d;
  for (std::size_t e = 0; e < state.elites.size(); ++e) {
    spec.seed = derive_seed(tournament_seed, e + 1);
    const auto results = trial::evaluate(walker_params(), state.elites[e].controller, spec);
    double mean = 0.0;
    for (const auto& r : results) mean += r.fitness;
    mean /= results.size();
    d.means.push_back(mean);
    if (mean > d.winner_mean) {
      d.winner_mean = mean;
      d.winner = static_cast<int>(e);
    }
  }
  spec.trials = trials;
  spec.seed = derive_seed(tournament_seed, 0);
  d.summary = trial::summarise(trial::evaluate(walker_params(), state.elites[static_cast<std::size_t>(d.winner)].controller, spec));
  return d;
}

TEST(Tournament, SameWinnerAndFiguresAsTheCommandComputedBefore) {
  const RunState state = tiny_run(11, 5);
  ASSERT_EQ(state.elites.size(), 5u);
  TournamentSpec spec;
  spec.candidate_trials = 3;
  spec.final_trials = 4;
  spec.threads = 2;
  int last_candidates = 0, last_winner = 0;
  const auto result = run_tournament(state, walker_params(), spec, nullptr, [&](TournamentPhase phase, int done, int total) {
    if (phase == TournamentPhase::kCandidates) {
      EXPECT_EQ(total, 15);
      last_candidates = std::max(last_candidates, done);
    } else {
      EXPECT_EQ(total, 4);
      last_winner = std::max(last_winner, done);
    }
  });
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(last_candidates, 15);
  EXPECT_EQ(last_winner, 4);

  const Direct d = direct_tournament(state, 3, 4);
  EXPECT_EQ(result->winner, d.winner);
  EXPECT_EQ(result->winner_mean, d.winner_mean);
  EXPECT_EQ(result->candidate_means, d.means);
  EXPECT_EQ(result->summary.fall_percent, d.summary.fall_percent);
  EXPECT_EQ(result->summary.distance_mean, d.summary.distance_mean);
  EXPECT_EQ(result->summary.cmt_mean, d.summary.cmt_mean);
  EXPECT_EQ(result->summary.speed_mean, d.summary.speed_mean);
  ASSERT_EQ(result->final_results.size(), 4u);
  EXPECT_EQ(trial::summarise(result->final_results).distance_mean, result->summary.distance_mean);

  // The winner is the best mean (the first of equals) and the champion is that elite.
  const auto best = std::max_element(result->candidate_means.begin(), result->candidate_means.end());
  EXPECT_EQ(result->winner, static_cast<int>(best - result->candidate_means.begin()));
  EXPECT_EQ(result->winner_mean, *best);
  EXPECT_EQ(io::to_json(result->champion), io::to_json(state.elites[static_cast<std::size_t>(result->winner)].controller));
}

// The pick rules on made-up standings: each criterion, its ties, and a NaN mean as the worst.
TEST(Tournament, PickWinnerRules) {
  using P = TournamentPick;
  EXPECT_EQ(pick_winner({5, 2, 3}, {1, 0, 0}, P::kBestMean), 0);
  EXPECT_EQ(pick_winner({5, 2, 3}, {1, 0, 0}, P::kFewestFalls), 2);  // equal falls: the better mean
  EXPECT_EQ(pick_winner({4, 4, 1}, {2, 2, 2}, P::kFewestFalls), 0);  // equal on both: the earlier
  EXPECT_EQ(pick_winner({4, 4, 1}, {2, 2, 2}, P::kBestMean), 0);
  EXPECT_EQ(pick_winner({1, 9, 3}, {3, 0, 1}, P::kFewestFalls), 1);  // fewer falls and a better mean
  EXPECT_EQ(pick_winner({1, 2, 9}, {0, 5, 5}, P::kFewestFalls), 0);  // fewest falls beats the best mean
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pick_winner({nan, -3.0}, {0, 0}, P::kBestMean), 1);
  EXPECT_EQ(pick_winner({7.0}, {20}, P::kFewestFalls), 0);
}

// --pick falls: on the same candidate trials the elite with the fewest falls wins, ties to the
// better mean. A field of three: the bootstrap walker, which walks about a metre and falls; a
// walker holding its stance, which never falls and goes nowhere; and the bootstrap again.
TEST(Tournament, FewestFallsPickTakesTheSteadiestElite) {
  RunConfig config;
  config.trial.max_time = 3.0;
  RunState state = start_run(config);
  state.generation = 1;
  const Controller bootstrap = io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/lpd-bootstrap.json");
  state.elites = {{0, 0.0, bootstrap}, {0, 0.0, testing::standing_controller()}, {0, 0.0, bootstrap}};
  TournamentSpec spec;
  spec.candidate_trials = 3;
  spec.final_trials = 1;
  spec.threads = 2;
  const auto by_mean = run_tournament(state, walker_params(), spec);
  spec.pick = TournamentPick::kFewestFalls;
  const auto by_falls = run_tournament(state, walker_params(), spec);
  ASSERT_TRUE(by_mean && by_falls);
  EXPECT_EQ(by_mean->candidate_means, by_falls->candidate_means);
  EXPECT_EQ(by_mean->candidate_falls, by_falls->candidate_falls);
  ASSERT_EQ(by_falls->candidate_falls.size(), 3u);
  EXPECT_EQ(by_falls->candidate_falls[0], 3);
  EXPECT_EQ(by_falls->candidate_falls[1], 0);
  EXPECT_NE(by_mean->winner, 1);  // the walker that walks somewhere has the better mean
  EXPECT_EQ(by_falls->winner, 1);
  EXPECT_EQ(by_falls->winner_mean, by_falls->candidate_means[1]);
  EXPECT_EQ(by_falls->final_results.front().fell(), false);
}

// Without --roughness the tournament walks the last step of the run's schedule that a
// generation passed: after three generations of which one held the schedule, step 1 (0.25 on a
// ramp from 0 to 1 over 4), not the last generation's 0.5.
TEST(Tournament, DefaultRoughnessIsTheLastScheduleStepPassed) {
  RunConfig config;
  config.trial.max_time = 1.5;  // enough terrain under the walker to tell two roughnesses apart
  config.roughness = 0.0;
  config.roughness_end = 1.0;
  config.roughness_generations = 4;
  config.roughness_max_falls = 50.0;
  RunState state = start_run(config);
  state.generation = 3;
  state.roughness_step = 2;
  const Controller bootstrap = io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/lpd-bootstrap.json");
  state.elites = {{2, 0.0, bootstrap}};
  TournamentSpec spec;
  spec.candidate_trials = 4;
  spec.final_trials = 4;
  spec.threads = 2;
  const auto by_default = run_tournament(state, walker_params(), spec);
  spec.roughness = 0.25;
  const auto at_step = run_tournament(state, walker_params(), spec);
  spec.roughness = 0.5;
  const auto at_last_generation = run_tournament(state, walker_params(), spec);
  ASSERT_TRUE(by_default && at_step && at_last_generation);
  EXPECT_EQ(by_default->candidate_means, at_step->candidate_means);
  EXPECT_NE(by_default->candidate_means, at_last_generation->candidate_means);
}

TEST(Tournament, CancelReturnsNothingAndEmptyRunsAreRefused) {
  const RunState state = tiny_run(12, 2);
  std::atomic<bool> cancel{true};
  TournamentSpec spec;
  spec.candidate_trials = 2;
  spec.final_trials = 2;
  EXPECT_FALSE(run_tournament(state, walker_params(), spec, nullptr, {}, &cancel).has_value());
  RunState empty = start_run(state.config);
  EXPECT_THROW(run_tournament(empty, walker_params(), spec), std::invalid_argument);
}

TEST(Pruning, BeginPruningTakesTheMedianOfTheLastFiftyElitesAndSwitchesToSil) {
  RunState s = start_run(RunConfig{});
  s.config.topology = control::Topology::kFIL;
  s.generation = 60;
  for (int g = 0; g < 60; ++g) s.elite_history.push_back(std::sin(g * 1.7) * 10.0 + g * 0.1);
  // The reference exactly as `walklab prune` computed it before begin_pruning existed.
  std::vector<double> last(s.elite_history.end() - 50, s.elite_history.end());
  std::nth_element(last.begin(), last.begin() + 25, last.end());
  const double expected = 0.5 * (last[25] + *std::max_element(last.begin(), last.begin() + 25));

  PruningStart start;
  start.after_generations = 30;
  start.max_generations = 400;
  start.command = "prune test";
  EXPECT_EQ(pruning_refusal(s), "");
  begin_pruning(s, start);
  EXPECT_EQ(s.config.pruning.reference_median, expected);
  EXPECT_TRUE(s.config.pruning.enabled);
  EXPECT_TRUE(s.pruning_active);
  EXPECT_EQ(s.pruning_stopped_at, -1);
  EXPECT_EQ(s.config.topology, control::Topology::kSIL);
  EXPECT_EQ(s.config.generations, 490);  // 60 + the cap + the generations after it
  EXPECT_EQ(s.config.pruning.after_generations, 30);
  EXPECT_EQ(s.config.pruning.started_at, 60);
  EXPECT_EQ(s.config.pruning.max_generations, 400);
  EXPECT_EQ(s.config.command, "prune test");
  // Pruned once: the pruning run is not pruned again (its reference would be the pruned
  // walker's, not the FIL's).
  EXPECT_NE(pruning_refusal(s).find("a pruning run already"), std::string::npos);
}

TEST(Pruning, RefusesShortRunsOtherTopologiesAndTheThreeDWalker) {
  RunState s = start_run(RunConfig{});
  s.config.topology = control::Topology::kFIL;
  s.elite_history.assign(49, 1.0);
  EXPECT_NE(pruning_refusal(s).find("at least 50 generations"), std::string::npos);
  EXPECT_THROW(begin_pruning(s, {}), InputError);
  // A shorter window, for small runs.
  EXPECT_EQ(pruning_refusal(s, 20), "");
  PruningStart start;
  start.reference_generations = 20;
  begin_pruning(s, start);
  EXPECT_EQ(s.config.pruning.reference_median, 1.0);

  RunState lpd = start_run(RunConfig{});
  lpd.elite_history.assign(60, 1.0);
  EXPECT_NE(pruning_refusal(lpd).find("FIL run; this one is LPD"), std::string::npos);
  lpd.config.model = "3d";
  EXPECT_NE(pruning_refusal(lpd).find("3D"), std::string::npos);
}

}  // namespace
}  // namespace walklab::evolution
