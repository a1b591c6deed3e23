// The Figure 5 stick-figure strip: every figure where the camera puts it, and time labels that
// never overlap, stacked in a second row where figures crowd.
#include "render/strip2d.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "io/controller_json.hpp"
#include "render/scene2d.hpp"
#include "support/image_compare.hpp"
#include "trial/trial2d.hpp"

namespace walklab::render {
namespace {

using test::colour_distance;
using test::pixel_at;

// A walker in mid-stride on flat ground, carried `dx` along it, at time `t`.
Scene2D stride_at(double dx, double t) {
  const Vec2 d(dx, 0.0);
  Scene2D s;
  s.time = t;
  s.hip = Vec2(0.0, 0.9) + d;
  s.body_top = Vec2(0.05, 1.5) + d;
  s.body_com = Vec2(0.025, 1.2) + d;
  s.legs[0] = {s.hip, Vec2(0.15, 0.48) + d, Vec2(0.2, 0.07) + d, Vec2(0.15, 0.0) + d,
               Vec2(0.36, 0.0) + d, true};
  s.legs[1] = {s.hip, Vec2(-0.2, 0.5) + d, Vec2(-0.45, 0.15) + d, Vec2(-0.5, 0.09) + d,
               Vec2(-0.3, 0.05) + d, false};
  s.terrain = {{dx - 2.0, 0.0}, {dx + 2.0, 0.0}};
  return s;
}

// Labels drawn (row >= 0) that overlap each other.
int overlapping_pairs(const std::vector<StripLabel>& labels) {
  int pairs = 0;
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      if (labels[i].row >= 0 && labels[j].row >= 0 && (labels[i].box & labels[j].box).area() > 0)
        ++pairs;
  return pairs;
}

TEST(Strip, FiguresAreWhereTheCameraPutsThemAndLabelsSitOverTheirHeads) {
  const std::vector<Scene2D> frames = {stride_at(0.0, 0.0), stride_at(1.0, 0.5),
                                       stride_at(2.0, 1.0)};
  cv::Size size;
  const Camera2D camera = strip_camera(frames, {}, size);
  const cv::Mat image = draw_strip(frames);
  ASSERT_EQ(image.size(), size);
  const Style2D style;
  const std::vector<StripLabel> labels = strip_labels(frames);
  ASSERT_EQ(labels.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Scene2D& s = frames[i];
    // The stance shank carries the stance colour; the point between two figures is sky.
    const cv::Point2d shank = world_to_pixel(camera, size, 0.5 * (s.legs[0].knee + s.legs[0].ankle));
    EXPECT_LT(colour_distance(pixel_at(image, shank), style.walker.stance_leg), 60) << i;
    const cv::Point2d between = world_to_pixel(camera, size, s.hip + Vec2(0.55, 0.3));
    EXPECT_LT(colour_distance(pixel_at(image, between), style.sky), 1) << i;
    // Figures a metre apart have room: every label in the first row, above its own head,
    // centred on it and inside the image.
    const StripLabel& label = labels[i];
    EXPECT_EQ(label.row, 0) << i;
    EXPECT_EQ(label.text, std::to_string(static_cast<int>(s.time)) + "." +
                              std::to_string(static_cast<int>(s.time * 10) % 10) + " s");
    const cv::Point2d head = world_to_pixel(camera, size, s.body_top);
    EXPECT_LT(label.box.br().y, head.y) << i;
    EXPECT_NEAR(label.box.x + 0.5 * label.box.width, head.x, 0.1 * camera.pixels_per_metre) << i;
    EXPECT_TRUE((cv::Rect(0, 0, size.width, size.height) & label.box) == label.box) << i;
  }
}

TEST(Strip, CrowdedLabelsStackInASecondRowAndTheRestAreLeftOut) {
  // Five figures 2 cm apart: the first label in row 0, the next in row 1, no room for the rest.
  std::vector<Scene2D> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(stride_at(0.02 * i, 0.1 * i));
  const std::vector<StripLabel> labels = strip_labels(frames);
  ASSERT_EQ(labels.size(), 5u);
  EXPECT_EQ(labels[0].row, 0);
  EXPECT_EQ(labels[1].row, 1);
  for (int i = 2; i < 5; ++i) EXPECT_EQ(labels[i].row, -1) << i;
  EXPECT_LT(labels[1].box.br().y, labels[0].box.y);
  EXPECT_EQ(overlapping_pairs(labels), 0);
  // The second row has room above it: the strip is taller than the same figures unlabelled
  // by more than the first row's room alone would make it.
  cv::Size labelled, bare;
  strip_camera(frames, {}, labelled);
  StripOptions no_labels;
  no_labels.time_labels = false;
  strip_camera(frames, no_labels, bare);
  EXPECT_EQ(labelled.width, bare.width);
  EXPECT_GE(labelled.height - bare.height, labels[0].box.height);
  EXPECT_GE(labels[1].box.y, 0);
  // Without labels, none are placed in a second row and the image is the sparse one's height.
  const std::vector<Scene2D> sparse = {stride_at(0.0, 0.0), stride_at(1.0, 0.5)};
  cv::Size sparse_size;
  strip_camera(sparse, {}, sparse_size);
  EXPECT_EQ(sparse_size.height, bare.height);
}

TEST(Strip, AWalkingTrialsLabelsNeverOverlap) {
  // The default walker's first three seconds, a figure every 0.2 s: it starts slowly, so its
  // first figures crowd.
  const control::Controller controller =
      io::load_controller(WALKLAB_ASSET_DIR "/controllers/default.json");
  const biped2d::Params params;  // the trial keeps references to its model and terrain
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(2);
  trial::Trial2D trial(params, terrain, controller, trial::TrialConfig{});
  std::vector<Scene2D> frames;
  double next = 0.0;
  while (trial.state().time < 3.0 && !trial.finished()) {
    if (trial.state().time >= next - 1e-9) {
      frames.push_back(snapshot(trial, 1.5));
      next += 0.2;
    }
    trial.step();
  }
  ASSERT_GE(frames.size(), 14u);
  const std::vector<StripLabel> labels = strip_labels(frames);
  EXPECT_EQ(overlapping_pairs(labels), 0);
  int drawn = 0, second_row = 0;
  for (const StripLabel& l : labels) {
    drawn += l.row >= 0;
    second_row += l.row == 1;
  }
  EXPECT_GT(second_row, 0);
  EXPECT_GT(drawn, static_cast<int>(frames.size()) * 2 / 3);
  EXPECT_EQ(labels.front().row, 0);  // the first figure is always labelled
  EXPECT_EQ(labels.back().row, 0);   // and walking ones, 0.2 s apart, have room
}

}  // namespace
}  // namespace walklab::render
