// The 2D renderer: scene snapshots of a running trial and what draw() puts into the image.
#include "render/draw2d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "control/biped2d_inputs.hpp"
#include "io/controller_json.hpp"
#include "render/hershey.hpp"
#include "render/overlay.hpp"
#include "render/scene2d.hpp"
#include "trial/trial2d.hpp"
#include "support/image_compare.hpp"

namespace walklab::render {
namespace {

using test::colour_distance;
using test::pixel_at;

const biped2d::Params kParams;
const terrain::Terrain2D kTerrain = terrain::make_rough_terrain(3);
const cv::Size kSize(640, 360);

control::Controller bootstrap() {
  return io::load_controller(WALKLAB_ASSET_DIR "/controllers/lpd-bootstrap.json");
}

// The overlays' colours as draw() takes them from the 2D style.
OverlayColours overlay_colours(const Style2D& style) {
  return {style.text, style.fell, style.budget_bar, style.walker.stance_leg, style.sky};
}

// Pixels that differ from the sky colour.
int non_sky_pixels(const cv::Mat& image, const cv::Scalar& sky) {
  cv::Mat mask;
  cv::inRange(image, sky, sky, mask);
  return image.rows * image.cols - cv::countNonZero(mask);
}

// A walker in mid-stride, built by hand: right leg (stance) under the hip, left leg behind.
Scene2D mid_stride_scene() {
  Scene2D s;
  s.hip = {0.0, 0.9};
  s.body_top = {0.05, 1.5};
  s.body_com = {0.025, 1.2};
  s.legs[0] = {s.hip, {0.15, 0.48}, {0.2, 0.07}, {0.15, 0.0}, {0.36, 0.0}, true};
  s.legs[1] = {s.hip, {-0.2, 0.5}, {-0.45, 0.15}, {-0.5, 0.09}, {-0.3, 0.05}, false};
  s.terrain = {{-6.0, 0.0}, {6.0, 0.0}};
  s.torque_budget = 3000.0;
  return s;
}

TEST(Snapshot, DescribesTheStandingWalker) {
  const trial::Trial2D trial(kParams, kTerrain, bootstrap(), trial::TrialConfig{});
  const Scene2D s = snapshot(trial, 2.0);
  const biped2d::Kinematics kin = biped2d::compute_kinematics(kParams, trial.state().q);
  EXPECT_TRUE(s.hip.isApprox(kin.hip));
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_TRUE(s.legs[leg].ankle.isApprox(kin.ankle(leg)));
    EXPECT_NEAR((s.legs[leg].toe - s.legs[leg].heel).norm(), kParams.foot.heel_to_toe, 1e-9);
    EXPECT_EQ(s.legs[leg].stance, leg == trial.stance());
  }
  EXPECT_NEAR((s.body_top - s.hip).norm(), 0.6, 1e-9);
  // Terrain window: sorted, hip ± 2 m, on the terrain.
  ASSERT_GE(s.terrain.size(), 40u);
  EXPECT_NEAR(s.terrain.front().x(), s.hip.x() - 2.0, 1e-9);
  EXPECT_NEAR(s.terrain.back().x(), s.hip.x() + 2.0, 1e-9);
  for (std::size_t i = 1; i < s.terrain.size(); ++i) {
    EXPECT_LT(s.terrain[i - 1].x(), s.terrain[i].x());
    EXPECT_NEAR(s.terrain[i].y(), kTerrain.height(s.terrain[i].x()), 1e-12);
  }
  EXPECT_EQ(s.status, "walking");
  EXPECT_DOUBLE_EQ(s.torque_budget, 3000.0);
}

// The scene's corner says how a trial ended in words, and a rounded zero has no minus sign.
TEST(Snapshot, StatusInWordsAndNoNegativeZero) {
  trial::TrialResult r;
  EXPECT_EQ(trial::status_words(r), "walking");
  r.end = trial::TrialEnd::kFell;
  r.fall_reason = trial::FallReason::kHipTooLow;
  EXPECT_EQ(trial::status_words(r), "fell: the hip sank too low");
  r.end = trial::TrialEnd::kBudgetSpent;
  EXPECT_EQ(trial::status_words(r), "budget spent");
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", printable(-0.004));
  EXPECT_STREQ(text, "0.00");
  std::snprintf(text, sizeof text, "%.2f", printable(-0.006));
  EXPECT_STREQ(text, "-0.01");
  std::snprintf(text, sizeof text, "%.0f", printable(-0.4, 0));
  EXPECT_STREQ(text, "0");
}

TEST(Snapshot, ContactForcesCarryTheWeightAfterSettling) {
  // Stand for a moment: the contact springs then carry about the walker's weight.
  trial::TrialConfig config;
  const terrain::Terrain2D flat = terrain::Terrain2D::flat();  // the trial keeps a reference
  trial::Trial2D trial(kParams, flat, bootstrap(), config);
  for (int i = 0; i < 500; ++i) trial.step();
  const Scene2D s = snapshot(trial);
  Vec2 total = Vec2::Zero();
  int touching = 0;
  for (const ContactScene& c : s.contacts) {
    total += c.force;
    touching += c.touching;
    if (!c.touching) {
      EXPECT_EQ(c.force.norm(), 0.0);
    }
  }
  EXPECT_GE(touching, 2);
  EXPECT_NEAR(total.y(), kParams.total_mass() * kParams.gravity,
              0.25 * kParams.total_mass() * kParams.gravity);
}

TEST(Draw, ImageIsNotBlank) {
  const trial::Trial2D trial(kParams, kTerrain, bootstrap(), trial::TrialConfig{});
  const Scene2D s = snapshot(trial);
  cv::Mat image(kSize, CV_8UC3, cv::Scalar(0, 0, 0));
  const DrawOptions options;
  draw(s, follow_camera(s, kSize), options, image);
  const int drawn = non_sky_pixels(image, options.style.sky);
  // The ground fills about a fifth, the walker and text some more; never all of it.
  EXPECT_GT(drawn, kSize.area() / 8);
  EXPECT_LT(drawn, kSize.area() / 2);
  // Top-left overlays write text on the sky.
  EXPECT_GT(non_sky_pixels(image(cv::Rect(0, 0, 200, 40)), options.style.sky), 100);
}

// Over the walker's dark ink (its head behind the budget's line in a small video) the text
// is ringed with the sky's colour, and every line keeps a ring: none is swallowed.
TEST(Overlays, TextOverTheWalkerIsRingedWithTheSky) {
  const Style2D style;
  const cv::Scalar ink = style.walker.body;
  cv::Mat image(cv::Size(480, 270), CV_8UC3, ink);
  OverlayText text;
  text.speed = "speed 1.00 m/s (mean 1.00)";
  text.torque_budget = 1000.0;
  text.controller_name = "default";
  text.status = "walking";
  const OverlayColours colours = overlay_colours(style);
  draw_overlays(text, colours, image);
  cv::Mat on_sky(image.size(), CV_8UC3, style.sky);
  draw_overlays(text, colours, on_sky);
  const TextStyle lines = text_style(image);
  ASSERT_TRUE(compact_overlays(image));  // three lines of text over the budget's bar
  for (int row = 0; row < 3; ++row) {
    const cv::Rect line(0, lines.line_height / 2 + row * lines.line_height, 240, lines.line_height);
    const cv::Mat ring = image(line);
    EXPECT_GT(ring.rows * ring.cols - non_sky_pixels(ring, style.sky), 50) << "line " << row;
    // On the sky the ring is invisible and the letters alone show: the ring is under them.
    EXPECT_GT(non_sky_pixels(on_sky(line), style.sky), 50) << "line " << row << ": the text over its ring";
  }
  // The right column too, and the rest of the frame is untouched.
  const cv::Mat name = image(cv::Rect(380, 0, 100, 30));
  EXPECT_GT(name.rows * name.cols - non_sky_pixels(name, style.sky), 30);
  EXPECT_EQ(colour_distance(pixel_at(image, {240, 240}), ink), 0.0);
}

// Hershey fonts have ASCII alone: the overlay's "walking · a push to come" read "walking ??
// a push to come", on the desktop and in videos. The text is spelt in ASCII first.
TEST(Overlays, TextOutsideAsciiIsSpeltInIt) {
  EXPECT_EQ(hershey_text("walking · a push to come"), "walking - a push to come");
  EXPECT_EQ(hershey_text("φb′ τk,st W⁺ Σ 3–4 … ×2"), "phib' tauk,st W+ Sigma 3-4 ... x2");
  EXPECT_EQ(hershey_text("Müller-Gómez ÆØ"), "Muller-Gomez AO");
  EXPECT_EQ(hershey_text("plain ASCII, 1.52 m/s"), "plain ASCII, 1.52 m/s");
  EXPECT_EQ(hershey_text("\xff\xfe ok \xe2\x82"), "?? ok ??");  // bytes that are not UTF-8: one '?' each
  EXPECT_EQ(hershey_text("日本"), "??");                      // a character it cannot spell: one '?'
  for (const char c : hershey_text("≤ ≥ ≈ ° ± → ← “x” ‘y’ ½")) EXPECT_GE(static_cast<unsigned char>(c), 0x20u);

  // Drawn: a status with a middle dot draws as the same status with a hyphen.
  const Style2D style;
  const OverlayColours colours = overlay_colours(style);
  OverlayText text;
  text.speed = "speed 1.00 m/s (mean 1.00)";
  text.torque_budget = 1000.0;
  text.controller_name = "sil · edited";
  text.status = "walking · a push to come";
  cv::Mat dotted(cv::Size(1280, 720), CV_8UC3, style.sky);
  draw_overlays(text, colours, dotted);
  text.controller_name = "sil - edited";
  text.status = "walking - a push to come";
  cv::Mat hyphenated(dotted.size(), CV_8UC3, style.sky);
  draw_overlays(text, colours, hyphenated);
  cv::Mat difference;
  cv::absdiff(dotted, hyphenated, difference);
  EXPECT_EQ(cv::countNonZero(difference.reshape(1)), 0);
}

// A small video keeps its text to the top of the frame: the compact layout's three lines and
// the bar end within its top third (the full layout's six reached down to 44 % at 480×270).
TEST(Overlays, SmallFrameKeepsTheTextInItsTopThird) {
  const Style2D style;
  const OverlayColours colours = overlay_colours(style);
  OverlayText text;
  text.time = 12.34;
  text.distance = 12.34;
  text.speed = "speed 1.52 m/s (mean 1.48)";
  text.torque_budget = 1000.0;
  text.controller_name = "fil-positive-work";
  text.status = "walking";
  auto lowest_ink_row = [&](cv::Size size) {
    cv::Mat image(size, CV_8UC3, style.sky);
    draw_overlays(text, colours, image);
    for (int y = image.rows - 1; y >= 0; --y)
      if (non_sky_pixels(image.row(y), style.sky) > 0) return y;
    return -1;
  };
  EXPECT_LT(lowest_ink_row({480, 270}), 270 / 3);
  EXPECT_LT(lowest_ink_row({640, 360}), 360 / 3);
  // A 720p frame keeps the full layout, stance leg and all, in its top quarter.
  const int full = lowest_ink_row({1280, 720});
  EXPECT_GT(full, 4 * 26);
  EXPECT_LT(full, 720 / 4);
}

// A controller's name too long for the space the left column leaves is cut short with dots, so
// the two columns never run into each other; a short one is left whole.
TEST(Overlays, LongNameIsCutShortClearOfTheLeftColumn) {
  const Style2D style;
  const OverlayColours colours = overlay_colours(style);
  OverlayText text;
  text.speed = "speed 1.52 m/s (mean 1.48)";
  text.torque_budget = 1000.0;
  text.controller_name = "fil-positive-work, edited: stance ankle from the swing knee, gen. 400 elite";
  cv::Mat image(cv::Size(480, 270), CV_8UC3, style.sky);
  draw_overlays(text, colours, image);
  // In the first line's band a gap of sky at least a margin wide stands between the columns.
  const TextStyle lines = text_style(image);
  const cv::Mat band = image(cv::Rect(0, lines.line_height / 4, image.cols, lines.line_height));
  int longest_gap = 0, gap = 0;
  for (int x = 150; x < image.cols - 60; ++x) {
    gap = non_sky_pixels(band.col(x), style.sky) == 0 ? gap + 1 : 0;
    longest_gap = std::max(longest_gap, gap);
  }
  EXPECT_GE(longest_gap, lines.line_height / 2);

  EXPECT_EQ(elided("default", 200, lines), "default");
  const std::string cut = elided(text.controller_name, 120, lines);
  EXPECT_LT(cut.size(), text.controller_name.size());
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
  int baseline = 0;
  EXPECT_LE(cv::getTextSize(cut, cv::FONT_HERSHEY_SIMPLEX, lines.scale, lines.thickness, &baseline).width, 120);
  // Cut at a whole character: "é" is two bytes, and neither is left alone.
  const std::string accented = elided("éééééééééééééééééééééééééééé", 60, lines);
  EXPECT_EQ((accented.size() - 3) % 2, 0u);
}

TEST(Draw, ImageChangesWhenTheWalkerMoves) {
  trial::Trial2D trial(kParams, kTerrain, bootstrap(), trial::TrialConfig{});
  DrawOptions options;
  options.overlays = false;  // the time alone would change the image
  const Scene2D before = snapshot(trial);
  const Camera2D camera = follow_camera(before, kSize);  // fixed: the same camera for both
  cv::Mat a(kSize, CV_8UC3), b(kSize, CV_8UC3);
  draw(before, camera, options, a);
  for (int i = 0; i < 2500 && !trial.finished(); ++i) trial.step();  // 0.5 s
  draw(snapshot(trial), camera, options, b);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(diff > 30), 200);
  // The same scene draws the same image.
  cv::Mat c(kSize, CV_8UC3);
  draw(snapshot(trial), camera, options, c);
  cv::absdiff(b, c, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST(Draw, WalkerPixelsAreWhereTheCameraMapsThem) {
  const Scene2D s = mid_stride_scene();
  Camera2D camera;
  camera.center = {0.3, 0.6};
  camera.pixels_per_metre = 300.0;
  DrawOptions options;
  options.overlays = false;
  options.contact_forces = false;
  options.metre_marks = false;
  options.style.joints = false;
  const cv::Size size(900, 600);
  cv::Mat image(size, CV_8UC3);
  draw(s, camera, options, image);
  const Style2D& st = options.style;
  auto pixel = [&](const Vec2& p) { return world_to_pixel(camera, size, p); };
  // Mid-thigh and mid-shank of each leg carry that leg's colour; the trunk the body's.
  EXPECT_LT(colour_distance(pixel_at(image, pixel(0.5 * (s.legs[0].hip + s.legs[0].knee))),
                            st.walker.stance_leg),
            30);
  EXPECT_LT(colour_distance(pixel_at(image, pixel(0.5 * (s.legs[0].knee + s.legs[0].ankle))),
                            st.walker.stance_leg),
            30);
  EXPECT_LT(colour_distance(pixel_at(image, pixel(0.5 * (s.legs[1].knee + s.legs[1].ankle))),
                            st.walker.swing_leg),
            30);
  EXPECT_LT(colour_distance(pixel_at(image, pixel(0.5 * (s.hip + s.body_top))), st.walker.body), 30);
  EXPECT_LT(colour_distance(pixel_at(image, pixel(s.hip)), st.walker.stance_leg),
            30);  // stance leg in front
  // Beside the walker: sky above the ground, ground below it.
  EXPECT_LT(colour_distance(pixel_at(image, pixel({0.9, 0.9})), st.sky), 1);
  EXPECT_LT(colour_distance(pixel_at(image, pixel({0.9, -0.2})), st.ground), 1);
  // The camera's centre is the image centre, and back.
  const cv::Point2d c = pixel(camera.center);
  EXPECT_NEAR(c.x, 450.0, 1e-9);
  EXPECT_NEAR(c.y, 300.0, 1e-9);
  EXPECT_TRUE(pixel_to_world(camera, size, pixel({1.2, -0.4})).isApprox(Vec2(1.2, -0.4)));
}

// A close view of mid_stride_scene (300 px a metre, 900 × 600), and the walker with pushes and
// springs but no text, forces or metre marks.
const cv::Size kCloseSize(900, 600);
Camera2D close_camera() {
  Camera2D camera;
  camera.center = {0.0, 0.8};
  camera.pixels_per_metre = 300.0;
  return camera;
}
DrawOptions walker_only() {
  DrawOptions options;
  options.overlays = options.contact_forces = options.metre_marks = false;
  return options;
}

// A push acting on the walker is an arrow into the body at its point, in the push colour, its
// length growing with the force; without it the same place is sky.
TEST(Draw, APushIsAnArrowIntoTheBody) {
  Scene2D s = mid_stride_scene();
  const Camera2D camera = close_camera();
  DrawOptions options = walker_only();
  const cv::Size size = kCloseSize;
  cv::Mat bare(size, CV_8UC3), pushed(size, CV_8UC3);
  draw(s, camera, options, bare);
  s.pushes.push_back({s.body_com, Vec2(200.0, 0.0)});  // 200 N forward: the arrow comes from behind
  draw(s, camera, options, pushed);
  auto pixel = [&](const Vec2& p) { return world_to_pixel(camera, size, p); };
  const Vec2 mid_arrow = s.body_com - Vec2(0.3, 0.0);  // 0.6 m long at 200 N
  EXPECT_LT(colour_distance(pixel_at(pushed, pixel(mid_arrow)), options.style.push), 60);
  EXPECT_LT(colour_distance(pixel_at(bare, pixel(mid_arrow)), options.style.sky), 1);
  // In front of the body, where the force points, nothing is drawn.
  const Vec2 ahead = s.body_com + Vec2(0.3, 0.0);
  EXPECT_LT(colour_distance(pixel_at(pushed, pixel(ahead)), options.style.sky), 1);
  // Switched off, no arrow.
  options.pushes = false;
  draw(s, camera, options, pushed);
  EXPECT_LT(colour_distance(pixel_at(pushed, pixel(mid_arrow)), options.style.sky), 1);
}

// The mouse spring: a line in the pushes' colour from the pulled point to where it pulls.
TEST(Draw, TheMouseSpringIsALineToTheTarget) {
  Scene2D s = mid_stride_scene();
  const Camera2D camera = close_camera();
  const DrawOptions options = walker_only();
  const cv::Size size = kCloseSize;
  cv::Mat image(size, CV_8UC3);
  s.spring = SpringScene{s.body_com, s.body_com + Vec2(0.0, 0.5)};
  draw(s, camera, options, image);
  const Vec2 mid = s.body_com + Vec2(0.0, 0.4);  // past the head's top, on the line
  EXPECT_LT(colour_distance(pixel_at(image, world_to_pixel(camera, size, mid)), options.style.push), 60);
}

// A ghost walker is drawn in its paler colours behind the walker, and out of the frame its name
// and distance ahead stand at the frame's edge.
TEST(Draw, AGhostWalksBehindAndIsNamedAtTheEdgeOutOfView) {
  const Scene2D s = mid_stride_scene();
  Scene2D ghost = mid_stride_scene();
  for (Vec2* p : {&ghost.hip, &ghost.body_top, &ghost.body_com}) *p += Vec2(0.6, 0.0);
  for (LegScene& leg : ghost.legs)
    for (Vec2* p : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe}) *p += Vec2(0.6, 0.0);
  ghost.controller_name = "FIL";
  const Camera2D camera = close_camera();
  const DrawOptions options = walker_only();
  const cv::Size size = kCloseSize;
  cv::Mat image(size, CV_8UC3);
  draw(s, ghost, camera, options, image);
  const Vec2 ghost_shank = 0.5 * (ghost.legs[0].knee + ghost.legs[0].ankle);  // between the joint dots
  EXPECT_LT(colour_distance(pixel_at(image, world_to_pixel(camera, size, ghost_shank)), options.style.ghost.stance_leg),
            60);
  // 10 m ahead: off the frame, named at its right edge.
  for (Vec2* p : {&ghost.hip, &ghost.body_top, &ghost.body_com}) *p += Vec2(10.0, 0.0);
  for (LegScene& leg : ghost.legs)
    for (Vec2* p : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe}) *p += Vec2(10.0, 0.0);
  cv::Mat alone(size, CV_8UC3), ahead(size, CV_8UC3);
  draw(s, camera, options, alone);
  draw(s, ghost, camera, options, ahead);
  cv::Mat diff;
  cv::absdiff(alone, ahead, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  const cv::Rect right_edge(size.width - 350, 0, 350, size.height);
  EXPECT_GT(cv::countNonZero(diff(right_edge) > 30), 30);
  EXPECT_EQ(cv::countNonZero(diff(cv::Rect(0, 0, size.width - 350, size.height)) > 30), 0);
}

namespace {
// `s` moved `ahead` metres along x (a ghost beside it).
Scene2D moved_ahead(const Scene2D& s, double ahead) {
  Scene2D ghost = s;
  for (Vec2* p : {&ghost.hip, &ghost.body_top, &ghost.body_com}) *p += Vec2(ahead, 0.0);
  for (LegScene& leg : ghost.legs)
    for (Vec2* p : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe}) *p += Vec2(ahead, 0.0);
  return ghost;
}
// Where drawing `what` changed the image: the pixels of one thing drawn, grey > 30.
cv::Mat drawn_difference(const cv::Mat& with, const cv::Mat& without) {
  cv::Mat diff;
  cv::absdiff(with, without, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  return diff > 30;
}
// The ghost's name drawn (named against unnamed), and the boxes of the overlays' two text
// columns as drawn (with overlays against without), for a scene and its ghost in `size`.
struct GhostName {
  std::vector<cv::Point> name;
  cv::Rect left_text, right_text;
};
GhostName ghost_name(const Scene2D& s, Scene2D ghost, const Camera2D& camera, cv::Size size) {
  DrawOptions options;
  options.contact_forces = options.metre_marks = false;
  cv::Mat named(size, CV_8UC3), unnamed(size, CV_8UC3), alone(size, CV_8UC3), bare(size, CV_8UC3);
  draw(s, ghost, camera, options, named);
  ghost.controller_name.clear();
  draw(s, ghost, camera, options, unnamed);
  draw(s, camera, options, alone);  // the overlays' text: the walker alone, with and without it
  options.overlays = false;
  draw(s, camera, options, bare);
  GhostName g;
  cv::findNonZero(drawn_difference(named, unnamed), g.name);
  std::vector<cv::Point> text;
  cv::findNonZero(drawn_difference(alone, bare), text);
  std::vector<cv::Point> left, right;
  for (const cv::Point& p : text) (p.x < size.width / 2 ? left : right).push_back(p);
  if (!left.empty()) g.left_text = cv::boundingRect(left);
  if (!right.empty()) g.right_text = cv::boundingRect(right);
  return g;
}
}  // namespace

// A ghost's name keeps clear of the overlays' text: ahead out of the frame at the height of
// the walker's head, or over a head high in the frame, it was drawn over the budget's line and
// the status ("lpd as it was" across "budget left ..."); mid-frame it was drawn under a long
// walker name. Between the text's columns it stays over its head (pushed under the text, it
// went across its trunk). The columns are measured on the drawn overlays.
TEST(Draw, AGhostsNameKeepsClearOfTheOverlays) {
  const Scene2D s = mid_stride_scene();
  const auto clear_of_text = [](const GhostName& g) {
    for (const cv::Point& p : g.name)
      if (g.left_text.contains(p) || g.right_text.contains(p)) return false;
    return true;
  };
  for (const double ahead : {0.6, 10.0}) {  // in the frame, and out of it
    Scene2D ghost = moved_ahead(s, ahead);
    ghost.controller_name = "lpd as it was";
    Camera2D camera;  // the head 30 px under the top edge: the overlays' band
    camera.pixels_per_metre = 300.0;
    camera.center = {0.0, 0.4};
    const GhostName g = ghost_name(s, ghost, camera, {1280, 720});
    EXPECT_GT(g.name.size(), 30u) << "ghost " << ahead << " m ahead: its name is drawn";
    EXPECT_GT(g.left_text.area(), 0);
    EXPECT_GT(g.right_text.area(), 0);
    EXPECT_TRUE(clear_of_text(g)) << "ghost " << ahead << " m ahead";
  }
  // In a scene as short as the desktop's at 1280 × 720: between the columns, over its head in
  // the text's band; under a long walker name, below the name.
  const cv::Size scene_size(1280, 400);
  const Camera2D camera = follow_camera(s, scene_size, 4.0);
  Scene2D ghost = moved_ahead(s, 0.6);
  ghost.controller_name = "lpd as it was";
  const GhostName between = ghost_name(s, ghost, camera, scene_size);
  ASSERT_GT(between.name.size(), 30u);
  EXPECT_TRUE(clear_of_text(between));
  const double head_top = world_to_pixel(camera, scene_size, ghost.body_top).y -
                          2.0 * DrawOptions{}.style.head_radius * camera.pixels_per_metre;
  ASSERT_GT(head_top, 20.0);
  ASSERT_LT(head_top, std::max(between.left_text.br().y, between.right_text.br().y));  // the head is in the text's band
  for (const cv::Point& p : between.name) ASSERT_LT(p.y, head_top) << "the name reaches down to row " << p.y;
  Scene2D long_named = s;
  long_named.controller_name = "fil-positive-work winner, gen. 1234 (3 weights changed)";
  Scene2D beside = moved_ahead(s, 1.2);
  beside.controller_name = "lpd as it was";
  const GhostName under = ghost_name(long_named, beside, camera, scene_size);
  ASSERT_GT(under.name.size(), 30u);
  EXPECT_TRUE(clear_of_text(under)) << "the ghost's name across the walker's";
}

TEST(FollowCamera, KeepsTheHipCentred) {
  const cv::Size size(1280, 720);
  // The same walker carried along a slope: wherever it is, the hip stays at the centre column
  // and the ground under it in the lower third.
  for (const double x : {-3.0, 0.0, 7.3, 42.0}) {
    Scene2D s = mid_stride_scene();
    const Vec2 offset(x, 0.2 * x);
    for (Vec2* p : {&s.hip, &s.body_top, &s.body_com}) *p += offset;
    for (LegScene& leg : s.legs)
      for (Vec2* p : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe}) *p += offset;
    s.terrain = {{x - 6.0, 0.2 * (x - 6.0)}, {x + 6.0, 0.2 * (x + 6.0)}};
    const Camera2D camera = follow_camera(s, size, 4.0);
    EXPECT_DOUBLE_EQ(camera.pixels_per_metre, 320.0);
    const cv::Point2d hip = world_to_pixel(camera, size, s.hip);
    EXPECT_NEAR(hip.x, 640.0, 1e-6);
    const cv::Point2d ground = world_to_pixel(camera, size, {s.hip.x(), 0.2 * s.hip.x()});
    EXPECT_GT(ground.y, 720.0 * 2 / 3);
    EXPECT_LT(ground.y, 720.0);
    EXPECT_NEAR(hip.y, ground.y - 0.9 * 320.0, 1e-6);
    // And the walker is drawn there.
    DrawOptions options;
    options.overlays = false;
    cv::Mat image(size, CV_8UC3);
    draw(s, camera, options, image);
    const cv::Point2d mid_thigh =
        world_to_pixel(camera, size, 0.5 * (s.legs[0].hip + s.legs[0].knee));
    EXPECT_LT(colour_distance(pixel_at(image, mid_thigh), options.style.walker.stance_leg), 30);
  }
  // A wide, short view (the desktop's scene is about 2:1): the scale shrinks so that the whole
  // walker, head included, stays inside the image instead of running off its top.
  for (const cv::Size wide : {cv::Size(880, 450), cv::Size(1600, 500)}) {
    const Scene2D s = mid_stride_scene();
    const Camera2D camera = follow_camera(s, wide, 4.0);
    EXPECT_LT(camera.pixels_per_metre, wide.width / 4.0);
    const Vec2 head_top = s.hip + Vec2(0.0, 1.7 - 0.9);  // 1.7 m above the ground, hip at 0.9
    EXPECT_GT(world_to_pixel(camera, wide, head_top).y, 0.0);
    EXPECT_NEAR(world_to_pixel(camera, wide, s.hip).x, wide.width / 2.0, 1e-6);
  }
  // A running trial: the hip stays centred as it moves.
  trial::Trial2D trial(kParams, kTerrain, bootstrap(), trial::TrialConfig{});
  const double start = trial.state().q[biped2d::kHipX];
  for (int i = 0; i < 2500; ++i) trial.step();
  const Scene2D s = snapshot(trial);
  EXPECT_GT(std::abs(s.hip.x() - start), 0.05);
  EXPECT_NEAR(world_to_pixel(follow_camera(s, size), size, s.hip).x, 640.0, 1e-6);
}

}  // namespace
}  // namespace walklab::render
