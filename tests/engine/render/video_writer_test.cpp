// The video writer: files read back with OpenCV have the frames written, at their size.
#include "render/video_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "render/media.hpp"
#include "support/image_compare.hpp"

namespace walklab::render {
namespace {

using test::mean_abs_difference;

std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("walklab-video-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// A disc crossing the frame: frame i differs from frame j.
cv::Mat moving_disc(cv::Size size, int i) {
  cv::Mat m(size, CV_8UC3, cv::Scalar(230, 230, 230));
  cv::circle(m, {20 + 15 * i, size.height / 2}, 25, cv::Scalar(40, 40, 200), cv::FILLED,
             cv::LINE_AA);
  return m;
}

std::vector<cv::Mat> read_all(const std::filesystem::path& path) {
  return render::read_video(path);
}

void expect_round_trip(const std::filesystem::path& path, const char* codec, bool allow_h264) {
  const cv::Size size(320, 240);
  VideoWriter writer(path, 25.0, size, allow_h264);
  EXPECT_EQ(writer.codec(), codec);
  for (int i = 0; i < 12; ++i) writer.write(moving_disc(size, i));
  EXPECT_EQ(writer.frames(), 12);
  writer.close();
  const std::vector<cv::Mat> frames = read_all(writer.path());
  ASSERT_EQ(frames.size(), 12u);
  EXPECT_EQ(frames[0].size(), size);
  // Lossy, but each frame is nearer what was written at its place than at any other.
  for (int i = 0; i < 12; i += 3) {
    const double own = mean_abs_difference(frames[i], moving_disc(size, i));
    EXPECT_LT(own, 4.0);
    for (int j = 0; j < 12; ++j) {
      if (std::abs(i - j) >= 3) {
        EXPECT_LT(own, mean_abs_difference(frames[i], moving_disc(size, j))) << i << " " << j;
      }
    }
  }
}

TEST(VideoWriter, WritesH264Mp4) {
  const auto dir = temp_dir();
  expect_round_trip(dir / "a.mp4", "avc1", true);
  std::filesystem::remove_all(dir);
}

TEST(VideoWriter, FallsBackToMjpgAvi) {
  const auto dir = temp_dir();
  {
    VideoWriter writer(dir / "b.mp4", 25.0, {64, 48}, false);
    EXPECT_TRUE(writer.fell_back());
    EXPECT_EQ(writer.path(), dir / "b.avi");
    EXPECT_FALSE(std::filesystem::exists(dir / "b.mp4"));
  }
  expect_round_trip(dir / "c.mp4", "MJPG", false);
  expect_round_trip(dir / "d.avi", "MJPG", true);
  std::filesystem::remove_all(dir);
}

// Frames go to a partial file; the video takes its name only on close(). Left without close()
// (an exception on the way), an earlier file of the name stays as it was: the partial file is
// kept if it has frames, under a name of its own beside an earlier interrupted take, and goes
// if it has none.
TEST(VideoWriter, TheNameIsTakenOnlyWhenTheVideoIsFinished) {
  const auto dir = temp_dir();
  const auto file = dir / "take.avi";
  const cv::Size size(64, 48);
  expect_round_trip(file, "MJPG", true);
  const auto before = std::filesystem::file_size(file);
  {
    VideoWriter unfinished(file, 25.0, size);
    EXPECT_EQ(unfinished.partial_path(), dir / "take.part.avi");
  }  // no frame, no close
  EXPECT_EQ(std::filesystem::file_size(file), before);
  EXPECT_FALSE(std::filesystem::exists(dir / "take.part.avi"));
  {
    VideoWriter interrupted(file, 25.0, size);
    for (int i = 0; i < 3; ++i) interrupted.write(moving_disc(size, i));
  }
  EXPECT_EQ(std::filesystem::file_size(file), before);
  EXPECT_EQ(read_all(dir / "take.part.avi").size(), 3u);
  {
    VideoWriter next(file, 25.0, size);
    EXPECT_EQ(next.partial_path(), dir / "take.part2.avi");  // the interrupted take's frames stay
    for (int i = 0; i < 5; ++i) next.write(moving_disc(size, i));
    EXPECT_TRUE(next.close());
  }
  EXPECT_EQ(read_all(file).size(), 5u);
  EXPECT_FALSE(std::filesystem::exists(dir / "take.part2.avi"));
  EXPECT_EQ(read_all(dir / "take.part.avi").size(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(VideoWriter, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(VideoWriter("/nonexistent-folder/x/y.mp4", 30.0, {64, 48}), InputError);
  EXPECT_THROW(VideoWriter("/tmp/z.mp4", 0.0, {64, 48}), InputError);
}

}  // namespace
}  // namespace walklab::render
