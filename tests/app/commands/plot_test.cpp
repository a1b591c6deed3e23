// `walklab plot`: each figure kind writes a PNG; bad input is an InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/commands.hpp"
#include "core/error.hpp"

namespace walklab::app {
namespace {

std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("walklab-plot-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

nlohmann::json run_json(PlotOptions o) {
  o.json = true;
  o.progress = false;
  ::testing::internal::CaptureStdout();
  const int code = run_plot(o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 0);
  return nlohmann::json::parse(out);
}

TEST(Plot, FitnessFromRunFolders) {
  const auto dir = temp_dir();
  for (int run = 0; run < 2; ++run) {
    std::filesystem::create_directories(dir / ("run" + std::to_string(run)));
    std::ofstream log(dir / ("run" + std::to_string(run)) / "log.csv");
    log << "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,"
           "connections,pruning\n";
    for (int g = 0; g < 30; ++g)
      log << g << ',' << 5 + g + run << ',' << g / 2.0 << ",0,0,0,0,0,0,18,0\n";
  }
  PlotOptions o;
  o.kind = "fitness";
  o.runs = {(dir / "run0").string(), (dir / "run1" / "log.csv").string()};
  o.out = (dir / "fitness.png").string();
  o.size = "800x500";
  const nlohmann::json j = run_json(o);
  EXPECT_EQ(j["runs"], 2);
  EXPECT_EQ(j["generations"], 30);
  EXPECT_DOUBLE_EQ(j["best_final"].get<double>(), 34.5);
  const cv::Mat png = cv::imread(o.out);
  EXPECT_EQ(png.size(), cv::Size(800, 500));
  std::filesystem::remove_all(dir);
}

TEST(Plot, DensityFromTrials) {
  const auto dir = temp_dir();
  PlotOptions o;
  o.kind = "density";
  o.controller = WALKLAB_TEST_DATA "/lpd-walker.json";
  o.strides = 30;
  o.seed = 4;
  o.out = (dir / "density.png").string();
  const nlohmann::json j = run_json(o);
  EXPECT_GE(j["strides"].get<int>(), 30);
  EXPECT_FALSE(cv::imread(o.out).empty());
  // A walker that never strides: no strides is an input error that says so.
  o.controller = asset_path("controllers/lpd-bootstrap.json");
  o.max_trials = 4;
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Plot, SurvivalFromTableWritesCsvToo) {
  const auto dir = temp_dir();
  PlotOptions o;
  o.kind = "survival";
  o.table = WALKLAB_TEST_DATA "/paper_table3.csv";
  o.out = (dir / "table3.png").string();
  o.csv = (dir / "table3.csv").string();
  const nlohmann::json j = run_json(o);
  EXPECT_EQ(j["rows"], 16);
  EXPECT_EQ(j["columns"], 6);
  EXPECT_FALSE(cv::imread(o.out).empty());
  EXPECT_TRUE(std::filesystem::exists(o.csv));
  std::filesystem::remove_all(dir);
}

TEST(Plot, BadInputIsAnInputError) {
  PlotOptions o;
  o.kind = "fitness";
  o.out = "/tmp/x.png";
  EXPECT_THROW(run_plot(o), InputError);  // no runs
  o.runs = {"/nonexistent-run"};
  EXPECT_THROW(run_plot(o), InputError);
  o.kind = "histogram";
  EXPECT_THROW(run_plot(o), InputError);
  o.kind = "survival";
  o.runs.clear();
  EXPECT_THROW(run_plot(o), InputError);  // no source
  o.table = WALKLAB_TEST_DATA "/paper_table3.csv";
  o.out = "/nonexistent-folder/t.png";
  EXPECT_THROW(run_plot(o), InputError);
}

}  // namespace
}  // namespace walklab::app
