// `walklab record`: the video it writes has the frames and size asked for, and shows motion;
// the strip is written; bad flags are input errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "render/media.hpp"

namespace walklab::app {
namespace {

std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("walklab-record-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

RecordOptions options(const std::filesystem::path& out) {
  RecordOptions o;
  o.controller = asset_path("controllers/lpd-bootstrap.json");
  o.out = out.string();
  o.duration = 1.0;
  o.fps = 10.0;
  o.size = "320x180";
  o.progress = false;
  o.json = true;
  return o;
}

std::vector<cv::Mat> read_all(const std::filesystem::path& path) {
  return render::read_video(path);
}

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3.0;
}

TEST(Record, VideoHasTheFramesAndSizeAskedForAndChanges) {
  const auto dir = temp_dir();
  RecordOptions o = options(dir / "gait.mp4");
  o.strip = (dir / "strip.png").string();
  ASSERT_EQ(run_record(o), 0);
  const std::vector<cv::Mat> frames = read_all(dir / "gait.mp4");
  ASSERT_EQ(frames.size(), 10u);  // 1 s at 10 fps
  EXPECT_EQ(frames[0].cols, 320);
  EXPECT_EQ(frames[0].rows, 180);
  // Time overlay and walker change frame to frame; the last is far from the first.
  for (std::size_t i = 1; i < frames.size(); ++i)
    EXPECT_GT(mean_abs_difference(frames[i - 1], frames[i]), 0.05);
  EXPECT_GT(mean_abs_difference(frames.front(), frames.back()), 0.5);
  // The strip: figures at 0, 0.5 and 1 s side by side, wider than tall.
  const cv::Mat strip = render::read_image(o.strip);
  ASSERT_FALSE(strip.empty());
  EXPECT_GT(strip.cols, strip.rows / 2);
  std::filesystem::remove_all(dir);
}

TEST(Record, SlowMotionWritesMoreFramesPerSimulatedSecond) {
  const auto dir = temp_dir();
  RecordOptions o = options(dir / "slow.mp4");
  o.duration = 0.5;
  o.slowmo = 4.0;
  ASSERT_EQ(run_record(o), 0);
  EXPECT_EQ(read_all(dir / "slow.mp4").size(), 20u);  // 0.5 s × 10 fps × 4
  std::filesystem::remove_all(dir);
}

TEST(Record, ATrialThatEndsEarlyIsHeldForASecondThenStops) {
  const auto dir = temp_dir();
  RecordOptions o = options(dir / "short.mp4");
  o.duration = 5.0;
  o.budget = 20.0;  // spent within a fraction of a second
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(run_record(o), 0);
  const nlohmann::json j = nlohmann::json::parse(::testing::internal::GetCapturedStdout());
  EXPECT_EQ(j["end"], "budget_spent");
  const double end = j["seconds_simulated"];
  ASSERT_LT(end, 1.0);
  // Frames up to the end at 10 fps, then 10 frames (1 s) of the last picture.
  const long long live = static_cast<long long>(std::floor(end * 10.0 + 0.5)) + 1;
  EXPECT_EQ(j["frames"], live + 10);
  const std::vector<cv::Mat> frames = read_all(dir / "short.mp4");
  ASSERT_EQ(static_cast<long long>(frames.size()), live + 10);
  EXPECT_LT(mean_abs_difference(frames[frames.size() - 1], frames[frames.size() - 5]), 0.5);
  std::filesystem::remove_all(dir);
}

// A video of a walker that does not fall runs its trial to the duration, 2D and 3D alike: the
// JSON's end read time_limit for a 2D clip with a strip but running for one without, and for a
// 3D clip (its last frame is a frame's time short of the duration).
TEST(Record, AWholeClipEndsAtItsTimeLimit) {
  const auto dir = temp_dir();
  for (const char* walker : {"controllers/default.json", "controllers/3d-sil.json"}) {
    RecordOptions o = options(dir / "whole.mp4");
    o.controller = asset_path(walker);
    o.duration = 0.5;
    o.seed = 2;  // a terrain default.json walks (the desktop's)
    ::testing::internal::CaptureStdout();
    ASSERT_EQ(run_record(o), 0);
    const nlohmann::json j = nlohmann::json::parse(::testing::internal::GetCapturedStdout());
    EXPECT_EQ(j["end"], "time_limit") << walker;
    EXPECT_NEAR(j["seconds_simulated"].get<double>(), 0.5, 1e-3) << walker;
    EXPECT_EQ(j["frames"], 5) << walker;  // 0.5 s at 10 fps
  }
  std::filesystem::remove_all(dir);
}

TEST(Record, BadFlagsAreInputErrors) {
  const auto dir = temp_dir();
  RecordOptions o = options(dir / "x.mp4");
  o.size = "320x181";
  EXPECT_THROW(run_record(o), InputError);
  o.size = "wide";
  EXPECT_THROW(run_record(o), InputError);
  o = options(dir / "x.mp4");
  o.model = "3d";
  EXPECT_THROW(run_record(o), InputError);
  o = options("");
  EXPECT_THROW(run_record(o), InputError);  // neither --out nor --strip
  o = options(dir / "x.mp4");
  o.strip = "/nonexistent-folder/strip.png";
  EXPECT_THROW(run_record(o), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace walklab::app
