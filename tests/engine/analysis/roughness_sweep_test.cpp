// Falls and cost against terrain roughness (analysis/roughness_sweep.hpp).
#include "analysis/roughness_sweep.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "analysis/csv.hpp"
#include "io/controller_json.hpp"

namespace walklab::analysis {
namespace {

trial::EvaluationSpec short_trials() {
  trial::EvaluationSpec spec;
  spec.trials = 3;
  spec.seed = 4;
  spec.threads = 1;
  spec.config.max_time = 4.0;  // a few steps: enough to tell the terrains apart
  return spec;
}

TEST(RoughnessSweep, EveryRoughnessWalksTheSameTerrainsScaled) {
  const control::Controller walker = io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
  const biped2d::Params model;
  int last_done = 0, last_total = 0;
  const RoughnessCurve curve =
      sweep_roughness(model, walker, {0.0, 0.5}, short_trials(), [&](int done, int total) {
        last_done = std::max(last_done, done);
        last_total = total;
      });
  ASSERT_EQ(curve.points.size(), 2u);
  EXPECT_EQ(curve.points[0].roughness, 0.0);
  // Roughness 0 scales every seed's terrain to the same flat ground: one trial, three times.
  EXPECT_EQ(curve.points[0].summary.distance_std, 0.0);
  EXPECT_GT(curve.points[0].summary.distance_mean, 2.0);
  // At 0.5 the seeds' profiles differ, and the point is the evaluation at that roughness.
  EXPECT_GT(curve.points[1].summary.distance_std, 0.0);
  trial::EvaluationSpec at_half = short_trials();
  at_half.roughness = 0.5;
  EXPECT_EQ(curve.points[1].summary.distance_mean,
            trial::summarise(trial::evaluate(model, walker, at_half)).distance_mean);
  // Progress counts the trials of the whole sweep.
  EXPECT_EQ(last_total, 6);
  EXPECT_EQ(last_done, 6);
}

TEST(RoughnessSweep, CsvHasARowPerWalkerAndRoughness) {
  RoughnessCurve a{"fil, flat", {}}, b{"lpd", {}};
  for (double r : {0.0, 1.0}) {
    RoughnessPoint p{r, {}};
    p.summary.trials = 10;
    p.summary.falls = static_cast<int>(r * 4);
    p.summary.fall_percent = 40.0 * r;
    p.summary.cmt_mean = 0.05 + r;
    a.points.push_back(p);
    b.points.push_back(p);
  }
  std::istringstream csv(roughness_csv({a, b}));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split_csv_line(line);
  ASSERT_EQ(header.size(), 12u);
  EXPECT_EQ(header[1], "roughness");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(split_csv_line(line));
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), header.size());
  EXPECT_EQ(rows[0][0], "fil; flat");  // a comma in a label would shift the columns
  EXPECT_EQ(std::stod(rows[1][1]), 1.0);
  EXPECT_EQ(std::stoi(rows[1][3]), 4);
  EXPECT_DOUBLE_EQ(std::stod(rows[3][5]), 1.05);
}

}  // namespace
}  // namespace walklab::analysis
