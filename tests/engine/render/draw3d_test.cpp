// The 3D renderer: the orbit camera's projection and what draw() puts into the image.
#include "render/draw3d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <unordered_set>

#include "app/commands.hpp"
#include "app/commands/model3d.hpp"
#include "io/controller_json.hpp"
#include "trial/trial3d.hpp"
#include "support/image_compare.hpp"

namespace walklab::render {
namespace {

using test::mean_abs_difference;

const cv::Size kFrameSize(640, 360);

// A walking 3D trial of the bundled controller on the paper's slightly rough terrain.
struct Walking3D {
  biped3d::Params params = app::load_model3d_params("");
  terrain::Terrain3D terrain = trial::make_trial_terrain_3d(4, app::kDefaultRoughness3d);
  control::Controller controller = io::load_controller(app::default_controller_3d());
  trial::Trial3D trial{params, terrain, controller, trial::default_trial_config_3d()};

  void advance(double seconds) {
    const double end = trial.sensors().time + seconds;
    while (!trial.finished() && trial.sensors().time < end) trial.step();
  }
};

// The walker's scene after `seconds` of the walking trial.
biped3d::Scene3D walked_scene(double seconds) {
  Walking3D w;
  w.advance(seconds);
  return trial::snapshot(w.trial);
}

int distinct_colours(const cv::Mat& image) {
  std::unordered_set<int> colours;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
      colours.insert(c[0] | (c[1] << 8) | (c[2] << 16));
    }
  return static_cast<int>(colours.size());
}

const biped3d::SceneShape& shape(const biped3d::Scene3D& scene, const std::string& name) {
  for (const biped3d::SceneShape& s : scene.shapes)
    if (s.name == name) return s;
  ADD_FAILURE() << "no shape " << name;
  return scene.shapes.front();
}

TEST(OrbitCamera, TheTargetLandsAtTheImageCentre) {
  for (const double azimuth : {0.0, 0.8, 2.5, -1.9})
    for (const double elevation : {-0.4, 0.0, 0.25, 1.2})
      for (const double distance : {0.5, 3.1, 40.0}) {
        OrbitCamera camera;
        camera.target = Vec3(2.0, -1.0, 0.6);
        camera.azimuth = azimuth;
        camera.elevation = elevation;
        camera.distance = distance;
        double depth = 0.0;
        const cv::Point2d p = world_to_pixel(camera, kFrameSize, camera.target, &depth);
        EXPECT_NEAR(p.x, 320.0, 1e-9);
        EXPECT_NEAR(p.y, 180.0, 1e-9);
        EXPECT_NEAR(depth, distance, 1e-9);
        EXPECT_NEAR((camera_position(camera) - camera.target).norm(), distance, 1e-9);
      }
}

TEST(OrbitCamera, UpIsUpAndTheWalkersLeftIsOnTheRightFromTheFront) {
  OrbitCamera camera;  // azimuth 0: in front of a walker heading +x, looking back at it
  camera.azimuth = 0.0;
  camera.elevation = 0.2;
  const cv::Point2d above = world_to_pixel(camera, kFrameSize, Vec3(0.0, 0.0, 0.3));
  EXPECT_NEAR(above.x, 320.0, 1e-9);
  EXPECT_LT(above.y, 170.0);
  EXPECT_GT(world_to_pixel(camera, kFrameSize, Vec3(0.0, 0.3, 0.0)).x, 330.0);
  // A point nearer the camera looks bigger: the same offset spans more pixels.
  const double near_span = world_to_pixel(camera, kFrameSize, Vec3(1.0, 0.3, 0.0)).x -
                           world_to_pixel(camera, kFrameSize, Vec3(1.0, 0.0, 0.0)).x;
  const double far_span = world_to_pixel(camera, kFrameSize, Vec3(-1.0, 0.3, 0.0)).x -
                          world_to_pixel(camera, kFrameSize, Vec3(-1.0, 0.0, 0.0)).x;
  EXPECT_GT(near_span, 1.2 * far_span);
}

TEST(OrbitCamera, OrbitingHalfARoundMirrorsAPointAboutTheCentre) {
  OrbitCamera camera;
  camera.target = Vec3(1.0, 2.0, 0.5);
  camera.azimuth = 0.3;
  camera.elevation = 0.4;
  // A point off the target along the camera's horizontal right axis and above it: half an orbit
  // round puts it as far on the other side, at the same height.
  const Vec3 right(-std::sin(camera.azimuth), std::cos(camera.azimuth), 0.0);
  const Vec3 p = camera.target + 0.4 * right + Vec3(0.0, 0.0, 0.3);
  const cv::Point2d a = world_to_pixel(camera, kFrameSize, p);
  OrbitCamera behind = camera;
  orbit(behind, M_PI, 0.0);
  const cv::Point2d b = world_to_pixel(behind, kFrameSize, p);
  EXPECT_GT(std::abs(a.x - 320.0), 20.0);
  EXPECT_NEAR(a.x - 320.0, -(b.x - 320.0), 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
}

TEST(OrbitCamera, OrbitWrapsAndClampsZoomClamps) {
  OrbitCamera camera;
  camera.azimuth = 3.0;
  orbit(camera, 0.5, 10.0);
  EXPECT_NEAR(camera.azimuth, 3.5 - 2.0 * M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(camera.elevation, kMaxElevation);
  orbit(camera, 0.0, -20.0);
  EXPECT_DOUBLE_EQ(camera.elevation, -kMaxElevation);
  camera.distance = 3.0;
  zoom(camera, 2.0);
  EXPECT_DOUBLE_EQ(camera.distance, 1.5);
  zoom(camera, 0.25);
  EXPECT_DOUBLE_EQ(camera.distance, 6.0);
  zoom(camera, 1e6);
  EXPECT_DOUBLE_EQ(camera.distance, kMinDistance);
}

TEST(FollowCamera, TargetsTheHipFromTheFrontLeftWithTheWidthAskedFor) {
  Walking3D w;
  w.advance(0.5);
  const biped3d::Scene3D scene = trial::snapshot(w.trial);
  const cv::Size size(1280, 720);
  const OrbitCamera camera = follow_camera(scene, size, 4.0);
  EXPECT_TRUE(camera.target.isApprox(scene.hip));
  // Front-left and above: the camera is ahead of the hip, on its left, higher.
  const Vec3 eye = camera_position(camera) - scene.hip;
  EXPECT_GT(eye.x(), 0.5);
  EXPECT_GT(eye.y(), 0.5);
  EXPECT_GT(eye.z(), 0.2);
  // 4 m across at the hip's distance: points 2 m either side along the camera's right axis land
  // on the image's left and right edges.
  const Vec3 right(-std::sin(camera.azimuth), std::cos(camera.azimuth), 0.0);
  EXPECT_NEAR(world_to_pixel(camera, size, scene.hip + 2.0 * right).x, 1280.0, 1e-6);
  EXPECT_NEAR(world_to_pixel(camera, size, scene.hip - 2.0 * right).x, 0.0, 1e-6);
  // follow() keeps a user's view and only moves its target.
  OrbitCamera user = camera;
  orbit(user, 1.0, 0.2);
  zoom(user, 1.5);
  const OrbitCamera before = user;
  w.advance(0.3);
  const biped3d::Scene3D later = trial::snapshot(w.trial);
  follow(user, later);
  EXPECT_TRUE(user.target.isApprox(later.hip));
  EXPECT_EQ(user.azimuth, before.azimuth);
  EXPECT_EQ(user.elevation, before.elevation);
  EXPECT_EQ(user.distance, before.distance);
}

// pixel_to_world inverts world_to_pixel, from any view and depth.
TEST(OrbitCamera, PixelAndDepthGiveTheWorldPointBack) {
  OrbitCamera camera;
  camera.target = Vec3(3.0, -0.2, 0.6);
  for (int k = 0; k < 12; ++k) {
    orbit(camera, 0.7, k % 2 ? 0.3 : -0.2);
    const Vec3 p = camera.target + Vec3(0.3 * std::sin(k), 0.4 * std::cos(2.0 * k), 0.05 * k - 0.3);
    double depth = 0.0;
    const cv::Point2d px = world_to_pixel(camera, kFrameSize, p, &depth);
    ASSERT_GT(depth, 0.0);
    EXPECT_LT((pixel_to_world(camera, kFrameSize, px, depth) - p).norm(), 1e-9) << k;
  }
}

// The mouse spring's pick: the line of sight through a shape's projected centre meets that
// shape first (or one in front of it) on its surface; a line through the sky meets nothing.
TEST(ScenePick, TheLineOfSightMeetsTheShapeUnderThePixel) {
  const biped3d::Scene3D scene = walked_scene(0.5);
  const OrbitCamera camera = follow_camera(scene, kFrameSize, 3.0);
  const Vec3 eye = camera_position(camera);
  for (const char* name : {"torso", "right_thigh", "left_shank", "right_foot"}) {
    const biped3d::SceneShape& target = shape(scene, name);
    const std::optional<biped3d::SceneHit> hit =
        biped3d::first_hit(scene, eye, target.centre - eye);
    ASSERT_TRUE(hit) << name;
    const double to_centre = (target.centre - eye).norm();
    EXPECT_LT(hit->distance, to_centre) << name;  // entered before its centre
    EXPECT_LT((hit->point - (eye + hit->distance * (target.centre - eye) / to_centre)).norm(), 1e-9);
    if (scene.shapes[hit->shape].name == name) {
      // On the surface: for a box one local coordinate is at the half size; for a capsule the
      // point is one radius from its axis segment.
      const biped3d::SceneShape& s = target;
      const Vec3 local = s.rotation.transpose() * (hit->point - s.centre);
      if (s.kind == biped3d::ShapeKind::kBox) {
        const Vec3 excess = local.cwiseAbs() - 0.5 * s.size;
        EXPECT_NEAR(excess.maxCoeff(), 0.0, 1e-9) << name;
      } else {
        const double z = std::clamp(local.z(), -0.5 * s.size.z(), 0.5 * s.size.z());
        EXPECT_NEAR((local - Vec3(0.0, 0.0, z)).norm(), s.size.x(), 1e-9) << name;
      }
    }
  }
  // The torso is nearest the camera's target: its pick is the torso (nothing in front of it
  // from the front-left), and a margin only makes the hit nearer.
  const std::optional<biped3d::SceneHit> torso = biped3d::first_hit(scene, eye, shape(scene, "torso").centre - eye);
  ASSERT_TRUE(torso);
  EXPECT_EQ(scene.shapes[torso->shape].name, "torso");
  EXPECT_EQ(torso->shape, static_cast<int>(biped3d::kTorso));
  const auto grown = biped3d::first_hit(scene, eye, shape(scene, "torso").centre - eye, 0.02);
  ASSERT_TRUE(grown);
  EXPECT_LT(grown->distance, torso->distance);
  // Straight up from the camera: sky.
  EXPECT_FALSE(biped3d::first_hit(scene, eye, Vec3(0.0, 0.0, 1.0)));
  // Away from the walker: nothing behind the camera is picked.
  EXPECT_FALSE(biped3d::first_hit(scene, eye, eye - scene.hip));
}

TEST(Draw3D, AFrameIsNotBlankAndShowsTheWalkerWhereItProjects) {
  const biped3d::Scene3D scene = walked_scene(0.6);
  const OrbitCamera camera = follow_camera(scene, kFrameSize);
  DrawOptions3D options;
  cv::Mat full(kFrameSize, CV_8UC3, cv::Scalar(0, 0, 0)), bare(kFrameSize, CV_8UC3);
  draw(scene, camera, options, full);
  // Sky, shaded terrain, grid, walker and text: many colours.
  EXPECT_GT(distinct_colours(full), 500);
  // The same scene without the walker: the difference is the walker (and its shadow).
  options.walker = false;
  options.contact_forces = false;
  draw(scene, camera, options, bare);
  cv::Mat diff;
  cv::absdiff(full, bare, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  const int walker_pixels = cv::countNonZero(diff > 20);
  EXPECT_GT(walker_pixels, kFrameSize.area() / 100);
  EXPECT_LT(walker_pixels, kFrameSize.area() / 3);
  // The torso's centre projects onto torso-coloured pixels: a shade of the body's grey.
  const cv::Point2d torso = world_to_pixel(camera, kFrameSize, shape(scene, "torso").centre);
  const cv::Vec3b c = full.at<cv::Vec3b>(static_cast<int>(torso.y), static_cast<int>(torso.x));
  EXPECT_GT(diff.at<std::uint8_t>(static_cast<int>(torso.y), static_cast<int>(torso.x)), 20);
  const cv::Scalar& body = options.style.walker.body;
  const double k = (c[0] + c[1] + c[2]) / (body[0] + body[1] + body[2]);
  EXPECT_GT(k, 0.3);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c[ch], k * body[ch], 12.0) << ch;
  // Both legs' colours appear: blue-dominant stance pixels and orange-dominant swing pixels.
  int stance = 0, swing = 0;
  for (int y = 0; y < kFrameSize.height; ++y)
    for (int x = 0; x < kFrameSize.width; ++x) {
      if (diff.at<std::uint8_t>(y, x) <= 20) continue;
      const cv::Vec3b p = full.at<cv::Vec3b>(y, x);
      stance += p[0] > 2 * p[2] && p[0] > 60;
      swing += p[2] > 2 * p[0] && p[2] > 80;
    }
  EXPECT_GT(stance, 100);
  EXPECT_GT(swing, 100);
}

// The pixels of `scene` drawn within `tolerance` of `colour` (BGR), by the camera following it.
int pixels_near(const biped3d::Scene3D& scene, const DrawOptions3D& options, const cv::Scalar& colour,
                double tolerance) {
  cv::Mat image(kFrameSize, CV_8UC3), near;
  draw(scene, follow_camera(scene, kFrameSize), options, image);
  const cv::Scalar spread(tolerance, tolerance, tolerance);
  cv::inRange(image, colour - spread, colour + spread, near);
  return cv::countNonZero(near);
}

// The same walker moved by `offset` [m], as a ghost.
biped3d::Scene3D moved(biped3d::Scene3D scene, const biped3d::Vec3& offset) {
  for (biped3d::SceneShape& s : scene.shapes) s.centre += offset;
  scene.hip += offset;
  scene.controller_name = "other";
  return scene;
}

int pixels_changed(const cv::Mat& a, const cv::Mat& b, int threshold) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(diff > threshold);
}

// A ghost (record --ghost) is a second walker, paler and see-through, that leaves the walker's
// own pixels alone; out of the frame, only its name shows, at an edge.
TEST(Draw3D, AGhostIsAPaleSeeThroughWalkerBesideTheFirst) {
  const biped3d::Scene3D scene = walked_scene(0.6);
  const OrbitCamera camera = follow_camera(scene, kFrameSize);
  DrawOptions3D options;
  options.overlays = false;
  cv::Mat alone(kFrameSize, CV_8UC3), with(kFrameSize, CV_8UC3), bare(kFrameSize, CV_8UC3);
  draw(scene, camera, options, alone);
  const biped3d::Scene3D beside = moved(scene, {0.0, 0.7, 0.0});  // 0.7 m to the walker's left
  draw(scene, beside, camera, options, with);
  EXPECT_GT(pixels_changed(alone, with, 10), kFrameSize.area() / 200);
  const auto at = [&](const cv::Mat& image, const biped3d::Scene3D& s) {
    const cv::Point2d p = world_to_pixel(camera, kFrameSize, shape(s, "torso").centre);
    return image.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
  };
  EXPECT_EQ(at(with, scene), at(alone, scene));  // the walker over it, unchanged
  // The ghost's torso: brighter than the walker's, and what lay behind shows through it.
  const cv::Vec3b ghost_torso = at(with, beside), walker_torso = at(alone, scene);
  EXPECT_GT(ghost_torso[0] + ghost_torso[1] + ghost_torso[2], walker_torso[0] + walker_torso[1] + walker_torso[2] + 60);
  DrawOptions3D opaque = options;
  opaque.style.ghost_opacity = 1.0;
  cv::Mat solid(kFrameSize, CV_8UC3);
  draw(scene, beside, camera, opaque, solid);
  options.walker = false;
  draw(scene, camera, options, bare);
  const double k = options.style.ghost_opacity;
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(ghost_torso[ch], k * at(solid, beside)[ch] + (1.0 - k) * at(bare, beside)[ch], 1.0) << ch;
  // Far ahead: its name alone, a few pixels at an edge.
  options.walker = true;
  draw(scene, moved(scene, {30.0, 0.0, 0.0}), camera, options, with);
  const int label = pixels_changed(alone, with, 10);
  EXPECT_GT(label, 20);
  EXPECT_LT(label, kFrameSize.area() / 100);
}

// A push acting on the torso is a magenta arrow into it, as in 2D; switched off, none.
TEST(Draw3D, APushIsAnArrowIntoTheTorso) {
  biped3d::Scene3D scene = walked_scene(0.3);
  DrawOptions3D options;
  options.overlays = false;
  const auto magenta = [&](const biped3d::Scene3D& s) { return pixels_near(s, options, cv::Scalar(170, 40, 200), 20); };
  const int before = magenta(scene);
  scene.pushes.push_back({shape(scene, "torso").centre, biped3d::Vec3(0.0, 200.0, 0.0)});  // 200 N to the left
  EXPECT_GT(magenta(scene), before + 100);
  options.pushes = false;
  EXPECT_EQ(magenta(scene), before);
}

// A contact-force arrow grows with the force up to options.longest_force_arrow and no further:
// a strike's spike of a few kN stays in the frame as an arrow of that length (at 400 N/m it
// reached 12 m out of the view). The camera stays on the walker (the hip), whatever the force.
TEST(Draw3D, AContactForceArrowStopsGrowingAtItsLongest) {
  biped3d::Scene3D scene = walked_scene(0.3);
  DrawOptions3D options;
  options.overlays = false;
  const auto arrow_pixels = [&](double newtons) {
    biped3d::Scene3D s = scene;
    for (biped3d::SceneContact& c : s.contacts) c.touching = false;
    s.contacts[0].touching = true;
    s.contacts[0].point = s.contacts[0].sphere_centre - biped3d::Vec3(0.0, 0.0, s.contacts[0].radius);
    s.contacts[0].force = biped3d::Vec3(0.0, 0.0, newtons);
    return pixels_near(s, options, options.style.force, 20);
  };
  const double longest = options.longest_force_arrow * options.newtons_per_metre;  // [N]
  const int half = arrow_pixels(0.5 * longest), full = arrow_pixels(longest), spike = arrow_pixels(5000.0);
  EXPECT_GT(full, 1.3 * half);                 // longer up to the longest
  EXPECT_NEAR(spike, full, 0.02 * full + 4);   // then no longer
}

// The mouse spring is a dashed line in its colour from the grabbed point to the target, on
// screen and in a video alike (the renderer draws it); with the pushes switched off, none.
TEST(Draw3D, TheMouseSpringIsADashedLineToItsTarget) {
  biped3d::Scene3D scene = walked_scene(0.3);
  DrawOptions3D options;
  options.overlays = false;
  const auto spring_pixels = [&](const biped3d::Scene3D& s) { return pixels_near(s, options, options.style.spring, 15); };
  const int before = spring_pixels(scene);
  const biped3d::Vec3 grab = shape(scene, "torso").centre;
  scene.spring = biped3d::Scene3D::Spring{grab, grab + biped3d::Vec3(0.0, 0.6, 0.3)};
  EXPECT_GT(spring_pixels(scene), before + 25);  // a 2 px dashed line across a fifth of the frame
  options.pushes = false;
  EXPECT_EQ(spring_pixels(scene), before);
}

TEST(Draw3D, TheFrameChangesAsTheTrialAdvancesAndIsRepeatable) {
  Walking3D w;
  w.advance(0.3);
  DrawOptions3D options;
  options.overlays = false;  // the time alone would change the image
  const biped3d::Scene3D before = trial::snapshot(w.trial);
  const OrbitCamera camera = follow_camera(before, kFrameSize);  // fixed: the same camera for both
  cv::Mat a(kFrameSize, CV_8UC3), b(kFrameSize, CV_8UC3), again(kFrameSize, CV_8UC3);
  draw(before, camera, options, a);
  w.advance(0.4);
  ASSERT_FALSE(w.trial.finished());
  const biped3d::Scene3D after = trial::snapshot(w.trial);
  draw(after, camera, options, b);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(diff > 30), 500);
  // A following camera keeps the walker centred while the ground moves under it.
  draw(after, follow_camera(after, kFrameSize), options, b);
  EXPECT_GT(mean_abs_difference(a, b), 0.5);
  // The same scene draws the same image.
  draw(before, camera, options, again);
  EXPECT_EQ(mean_abs_difference(a, again), 0.0);
}

TEST(Draw3D, ViewsFromAnywhereDraw) {
  // Below the ground, inside the walker, far away, straight down: nothing throws or crashes and
  // the image is drawn over.
  Walking3D w;
  w.advance(0.2);
  const biped3d::Scene3D scene = trial::snapshot(w.trial);
  const DrawOptions3D options;
  for (const double elevation : {-1.5, -0.3, 0.0, 1.5})
    for (const double distance : {kMinDistance, 3.0, kMaxDistance}) {
      OrbitCamera camera = follow_camera(scene, kFrameSize);
      camera.elevation = elevation;
      camera.distance = distance;
      cv::Mat image(kFrameSize, CV_8UC3, cv::Scalar(0, 0, 0));
      draw(scene, camera, options, image);
      cv::Mat grey;
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      EXPECT_EQ(cv::countNonZero(grey == 0), 0) << elevation << " " << distance;
    }
  // An empty scene (no shapes, no terrain) draws sky and overlays.
  cv::Mat image(kFrameSize, CV_8UC3);
  draw(biped3d::Scene3D{}, OrbitCamera{}, options, image);
  EXPECT_GT(distinct_colours(image), 20);
}

}  // namespace
}  // namespace walklab::render
