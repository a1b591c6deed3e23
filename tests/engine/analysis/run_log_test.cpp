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

}  // namespace
}  // namespace walklab::analysis
