// Run logs and their summary across runs (paper Figures 4 and 7).
#include "analysis/run_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace walklab::analysis {
namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("walklab-runlog-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path;
}

const char* kHeader =
    "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,"
    "connections,pruning\n";

TEST(RunLog, ReadsColumnsByName) {
  const auto path = write_file("a.csv", std::string(kHeader) +
                                            "0,1.5,0.5,0.4,0.3,1.5,90,150,0.2,18,0\n"
                                            "1,2.5,1.0,0.9,0.6,2.5,80,300,0.4,17,1\n");
  const RunLog log = read_run_log(path);
  ASSERT_EQ(log.rows.size(), 2u);
  EXPECT_EQ(log.rows[1].generation, 1);
  EXPECT_EQ(log.rows[1].best, 2.5);
  EXPECT_EQ(log.rows[1].mean, 1.0);
  EXPECT_EQ(log.rows[1].connections, 17);
  EXPECT_TRUE(log.rows[1].pruning);
  EXPECT_EQ(log.rows[0].evaluations, 150);
  // Columns in another order, only the required ones.
  const RunLog short_log = read_run_log(write_file("b.csv", "mean,generation,best\n2,7,3\n"));
  EXPECT_EQ(short_log.rows[0].generation, 7);
  EXPECT_EQ(short_log.rows[0].best, 3.0);
  EXPECT_EQ(short_log.rows[0].mean, 2.0);
}

// The roughness column (logs since the adaptive schedule): read by name, NaN where a log has
// none; the summary averages it over the runs that have it, and has none if no run does.
TEST(RunLog, RoughnessColumnIsOptional) {
  const RunLog with = read_run_log(write_file("r.csv", "generation,best,mean,roughness\n0,1,1,0.25\n1,2,2,0.5\n"));
  EXPECT_EQ(with.rows[1].roughness, 0.5);
  const RunLog without = read_run_log(write_file("n.csv", "generation,best,mean\n0,3,3\n1,4,4\n"));
  EXPECT_TRUE(std::isnan(without.rows[0].roughness));
  const FitnessCurves both = summarise_runs({with, without});
  ASSERT_EQ(both.roughness.size(), 2u);
  EXPECT_EQ(both.roughness[0], 0.25);
  EXPECT_EQ(both.best_mean[0], 2.0);
  EXPECT_TRUE(summarise_runs({without}).roughness.empty());
  // Two runs on fixed terrains of different roughness and length make no schedule.
  const RunLog smooth = read_run_log(write_file("s.csv", "generation,best,mean,roughness\n0,1,1,0.5\n1,1,1,0.5\n"));
  const RunLog rough = read_run_log(write_file("t.csv", "generation,best,mean,roughness\n0,1,1,1\n"));
  EXPECT_TRUE(summarise_runs({smooth, rough}).roughness.empty());
}

// Runs of 3 and 5 generations: the last two generations are one run's, and the spans say so,
// as the figure marks and `plot fitness` tells.
TEST(RunLog, RunCountSpansShowWhereRunsEnd) {
  const RunLog longer = read_run_log(write_file("l.csv", "generation,best,mean\n0,1,1\n1,2,2\n2,3,3\n3,4,4\n4,5,5\n"));
  const RunLog shorter = read_run_log(write_file("h.csv", "generation,best,mean\n0,3,3\n1,4,4\n2,5,5\n"));
  const FitnessCurves both = summarise_runs({longer, shorter});
  const std::vector<RunCountSpan> spans = run_count_spans(both);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].runs, 2);
  EXPECT_EQ(spans[0].first_generation, 0);
  EXPECT_EQ(spans[0].last_generation, 2);
  EXPECT_EQ(spans[1].runs, 1);
  EXPECT_EQ(spans[1].first_generation, 3);
  EXPECT_EQ(spans[1].last_generation, 4);
  EXPECT_EQ(both.best_mean[2], 4.0);  // (3 + 5) / 2
  EXPECT_EQ(both.best_mean[3], 4.0);  // the longer run's alone
  // The figure's marks: the dashed line between the two runs' last and the one run's first.
  const std::vector<PhaseSpan> marks = run_count_marks(both);
  ASSERT_EQ(marks.size(), 2u);
  EXPECT_EQ(marks[0].name, "2 runs");
  EXPECT_EQ(marks[1].name, "1 run");
  EXPECT_EQ(marks[1].start, 2.5);
  EXPECT_EQ(marks[1].end, 5.0);
  // Runs of one length: one span over them all.
  const std::vector<RunCountSpan> one = run_count_spans(summarise_runs({shorter, shorter}));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].runs, 2);
  EXPECT_EQ(one[0].last_generation, 2);
}

// Logs written every 10 generations, and a run that begins later (a continuation): each span
// ends on a generation the logs have, not on one before the next span's first.
TEST(RunLog, RunCountSpansFollowGappedAndLaterRuns) {
  const RunLog sparse = read_run_log(write_file("g.csv", "generation,best,mean\n0,1,1\n10,2,2\n20,3,3\n30,4,4\n"));
  const RunLog early = read_run_log(write_file("e2.csv", "generation,best,mean\n0,1,1\n10,2,2\n"));
  const RunLog later = read_run_log(write_file("k.csv", "generation,best,mean\n20,1,1\n30,2,2\n"));
  const std::vector<RunCountSpan> spans = run_count_spans(summarise_runs({sparse, early, later}));
  ASSERT_EQ(spans.size(), 1u);  // 0-10 by two runs, 20-30 by two others: the count stays 2
  EXPECT_EQ(spans[0].runs, 2);
  const std::vector<RunCountSpan> two = run_count_spans(summarise_runs({sparse, early}));
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].last_generation, 10);
  EXPECT_EQ(two[1].first_generation, 20);
  EXPECT_EQ(two[1].last_generation, 30);
  EXPECT_EQ(two[1].runs, 1);
}

TEST(RunLog, BadFilesNameTheProblem) {
  EXPECT_THROW(read_run_log("/nonexistent/log.csv"), InputError);
  try {
    read_run_log(write_file("c.csv", "generation,mean\n0,1\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"best\""), std::string::npos) << e.what();
  }
  try {
    read_run_log(write_file(
        "d.csv", std::string(kHeader) + "0,1,1,1,1,1,1,1,1,1,0\n1,x,1,1,1,1,1,1,1,1,0\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: best"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_run_log(write_file("e.csv", kHeader)), InputError);  // no generations
  // A last row that a crash cut short (no end of line) is dropped, as a resume drops it; the
  // same row finished, or cut in the middle of the log, is refused.
  const std::string whole = std::string(kHeader) + "0,1,1,1,1,1,1,1,1,1,0\n";
  EXPECT_EQ(read_run_log(write_file("f.csv", whole + "1,2,1,1,1")).rows.size(), 1u);
  EXPECT_THROW(read_run_log(write_file("g.csv", whole + "1,2,1,1,1\n")), InputError);
  EXPECT_THROW(read_run_log(write_file("h.csv", whole + "1,2,1,1,1\n2,1,1,1,1,1,1,1,1,1,0\n")), InputError);
}

TEST(SummariseRuns, MeanAndSdAcrossRunsPerGeneration) {
  RunLog a, b;
  a.rows = {{0, 2.0, 1.0}, {1, 4.0, 2.0}, {2, 6.0, 3.0}};
  b.rows = {{0, 4.0, 1.0}, {1, 8.0, 4.0}};
  const FitnessCurves c = summarise_runs({a, b});
  EXPECT_EQ(c.run_count, 2);
  ASSERT_EQ(c.generation.size(), 3u);
  EXPECT_EQ(c.generation[2], 2.0);
  EXPECT_DOUBLE_EQ(c.best_mean[0], 3.0);
  EXPECT_DOUBLE_EQ(c.best_sd[0], std::sqrt(2.0));  // sample sd of {2, 4}
  EXPECT_DOUBLE_EQ(c.best_mean[1], 6.0);
  EXPECT_DOUBLE_EQ(c.mean_mean[1], 3.0);
  EXPECT_DOUBLE_EQ(c.mean_sd[1], std::sqrt(2.0));
  EXPECT_EQ(c.runs[1], 2);
  // Generation 2 only in run a: its values, no spread.
  EXPECT_EQ(c.runs[2], 1);
  EXPECT_DOUBLE_EQ(c.best_mean[2], 6.0);
  EXPECT_EQ(c.best_sd[2], 0.0);
}

RunLog ramp(int generations, double first_best, double last_best, int first_generation = 0) {
  RunLog log;
  log.source = "ramp";
  for (int i = 0; i < generations; ++i) {
    const double f = generations == 1 ? 0.0 : static_cast<double>(i) / (generations - 1);
    log.rows.push_back({first_generation + i, first_best + f * (last_best - first_best), 1.0});
  }
  return log;
}

TEST(StitchPhases, PhasesFollowOneAnotherAtTheirMeanLength) {
  // LPD: 10 generations scaled by 1/3; pruning: runs of 20 and 40 generations (mean 30), each
  // a ramp from 30 to 0, starting at their own generation numbers (a prune run continues the count).
  const StitchedCurves s = stitch_phases({{"LPD", {ramp(10, 0.0, 30.0)}, 1.0 / 3.0},
                                          {"pruning", {ramp(20, 30.0, 0.0, 3000), ramp(40, 30.0, 0.0, 5000)}, 1.0}});
  ASSERT_EQ(s.phases.size(), 2u);
  EXPECT_EQ(s.phases[0].start, 0.0);
  EXPECT_EQ(s.phases[0].end, 10.0);
  EXPECT_EQ(s.phases[1].start, 10.0);
  EXPECT_EQ(s.phases[1].end, 40.0);
  ASSERT_EQ(s.curves.generation.size(), 40u);
  EXPECT_EQ(s.curves.generation[10], 10.0);
  EXPECT_DOUBLE_EQ(s.curves.best_mean[9], 10.0);  // 30 scaled by 1/3
  // Both pruning runs resampled to 30 points: identical ramps, so no spread, the ends kept.
  EXPECT_NEAR(s.curves.best_mean[10], 30.0, 1e-12);
  EXPECT_NEAR(s.curves.best_mean[39], 0.0, 1e-12);
  EXPECT_NEAR(s.curves.best_mean[25], 30.0 * (1.0 - 15.0 / 29.0), 1e-9);
  EXPECT_NEAR(s.curves.best_sd[25], 0.0, 1e-9);
  EXPECT_EQ(s.curves.runs[25], 2);
  EXPECT_THROW(stitch_phases({{"FIL", {}, 1.0}}), InputError);
}

TEST(SplitPruningRuns, AtTheLastGenerationThatPruned) {
  RunLog run = ramp(30, 10.0, 5.0, 3000);
  for (int i = 0; i <= 20; i += 10) run.rows[static_cast<std::size_t>(i)].pruning = true;
  const auto [pruning, after] = split_pruning_runs({run});
  ASSERT_EQ(pruning.size(), 1u);
  EXPECT_EQ(pruning[0].rows.size(), 21u);
  EXPECT_EQ(pruning[0].rows.back().generation, 3020);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].rows.front().generation, 3021);
  EXPECT_THROW(split_pruning_runs({ramp(5, 1.0, 2.0)}), InputError);  // never pruned
}

}  // namespace
}  // namespace walklab::analysis
