// Falls and cost against terrain roughness (analysis/roughness_sweep.hpp).
#include "analysis/roughness_sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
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
  EXPECT_NEAR(curve.points[0].summary.distance_std, 0.0, 1e-9);  // the sd's rounding, no more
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

TEST(RoughnessSweep, HandsOverEachPointAndStopsWhenCancelled) {
  const control::Controller walker = io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
  const biped2d::Params model;
  std::atomic<bool> cancel{false};
  std::vector<RoughnessPoint> handed;
  // Cancelled once the first roughness is done: the second is not walked to its end.
  const RoughnessCurve curve = sweep_roughness(
      model, walker, {0.2, 0.4, 0.6}, short_trials(), {}, nullptr, &cancel,
      [&](const RoughnessPoint& p) {
        handed.push_back(p);
        cancel.store(true);
      });
  ASSERT_EQ(curve.points.size(), 1u);
  ASSERT_EQ(handed.size(), 1u);
  EXPECT_EQ(handed[0].roughness, 0.2);
  EXPECT_EQ(handed[0].summary.distance_mean, curve.points[0].summary.distance_mean);
  EXPECT_EQ(handed[0].summary.trials, 3);
  // Cancelled before it begins: nothing.
  EXPECT_TRUE(sweep_roughness(model, walker, {0.0}, short_trials(), {}, nullptr, &cancel).points.empty());
}

TEST(RoughnessSweep, CsvHasARowPerWalkerAndRoughness) {
  RoughnessCurve a{"fil, flat", {}}, b{"lpd", {}};
  for (double r : {0.0, 1.0}) {
    RoughnessPoint p{r, {}};
    p.summary.trials = 10;
    p.summary.falls = r > 0.0 ? 10 : 4;  // at roughness 1 every trial fell
    p.summary.fall_percent = 10.0 * p.summary.falls;
    p.summary.cmt_mean = 0.05;
    p.summary.cmt_trials = p.summary.walked();
    p.summary.cmt_all_trials = r > 0.0 ? 3 : 10;
    p.summary.cmt_all_mean = 0.05 + r;
    a.points.push_back(p);
    b.points.push_back(p);
  }
  std::istringstream csv(roughness_csv({a, b}));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split_csv_line(line);
  ASSERT_EQ(header.size(), 13u);
  EXPECT_EQ(header[1], "roughness");
  EXPECT_EQ(header[5], "cmt_mean");
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  for (const std::string& l : lines) EXPECT_EQ(std::count(l.begin(), l.end(), ','), 12) << l;
  const std::vector<std::string> flat = split_csv_line(lines[0]), rough = split_csv_line(lines[1]);
  EXPECT_EQ(flat[0], "fil; flat");  // a comma in a label would shift the columns
  EXPECT_DOUBLE_EQ(std::stod(flat[5]), 0.05);
  EXPECT_EQ(std::stod(rough[1]), 1.0);
  EXPECT_EQ(std::stoi(rough[3]), 10);
  EXPECT_EQ(rough[5], "");  // no trial walked: no Cmt, not 0
  EXPECT_EQ(std::stoi(rough[10]), 3);
  EXPECT_DOUBLE_EQ(std::stod(rough[11]), 1.05);  // the falls past the start still have one
}

}  // namespace
}  // namespace walklab::analysis
