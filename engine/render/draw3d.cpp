#include "render/draw3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "render/hershey.hpp"
#include "render/overlay.hpp"
#include "render/subpixel.hpp"
#include <vector>

namespace walklab::render {

using biped3d::Scene3D;
using biped3d::SceneShape;
using biped3d::SceneTerrain;
using biped3d::ShapeKind;

namespace {

using namespace subpixel;

// [m] points nearer the camera than this (or behind it) are not drawn.
constexpr double kNear = 0.05;
// Fog levels of the terrain's far rim (grid lines are drawn in runs of one level).
constexpr int kFogLevels = 8;

cv::Scalar scaled(const cv::Scalar& c, double k) {
  return {std::min(255.0, c[0] * k), std::min(255.0, c[1] * k), std::min(255.0, c[2] * k)};
}

cv::Scalar mix(const cv::Scalar& a, const cv::Scalar& b, double t) {
  return a * (1.0 - t) + b * t;
}

// The camera's frame, computed once a frame: right, up and forward unit vectors in the world.
struct View {
  Vec3 eye, right, up, forward;
  double focal = 1.0;  // [px]
  double cx = 0.0, cy = 0.0;
  cv::Size size;

  Vec3 to_camera(const Vec3& p) const {
    const Vec3 d = p - eye;
    return {d.dot(right), d.dot(up), d.dot(forward)};
  }
  // Pixel of a point in camera coordinates; precondition c.z() > 0.
  cv::Point2d pixel(const Vec3& c) const {
    return {cx + focal * c.x() / c.z(), cy - focal * c.y() / c.z()};
  }
  // Image row of the horizon (where a level line of sight lands).
  double horizon_row(double elevation) const { return cy - focal * std::tan(elevation); }
};

View make_view(const OrbitCamera& camera, cv::Size size) {
  View v;
  const double ca = std::cos(camera.azimuth), sa = std::sin(camera.azimuth);
  const double ce = std::cos(camera.elevation), se = std::sin(camera.elevation);
  const Vec3 back(ce * ca, ce * sa, se);  // from the target towards the eye
  v.eye = camera.target + camera.distance * back;
  v.forward = -back;
  v.right = Vec3(-sa, ca, 0.0);
  v.up = v.right.cross(v.forward);
  v.focal = 0.5 * size.height / std::tan(0.5 * camera.fov_y);
  v.cx = 0.5 * size.width;
  v.cy = 0.5 * size.height;
  v.size = size;
  return v;
}

// Brightness of a face with unit normal n under the style's light: ambient + diffuse.
double shade(const Style3D& style, const Vec3& light, const Vec3& n) {
  return style.ambient + (1.0 - style.ambient) * std::max(0.0, n.dot(light));
}

// Height of the scene's terrain patch at (x, y): bilinear between its nodes, clamped to the patch.
double patch_height(const SceneTerrain& t, double x, double y) {
  if (t.nx < 2 || t.ny < 2) return t.heights.empty() ? 0.0 : t.heights.front();
  const double sx = std::clamp((x - t.start_x) / t.spacing, 0.0, t.nx - 1.0);
  const double sy = std::clamp((y - t.start_y) / t.spacing, 0.0, t.ny - 1.0);
  const int ix = std::min(static_cast<int>(sx), t.nx - 2);
  const int iy = std::min(static_cast<int>(sy), t.ny - 2);
  const double fx = sx - ix, fy = sy - iy;
  const double* row = t.heights.data() + static_cast<std::size_t>(iy) * t.nx + ix;
  return (1.0 - fy) * ((1.0 - fx) * row[0] + fx * row[1]) +
         fy * ((1.0 - fx) * row[t.nx] + fx * row[t.nx + 1]);
}

// Colour of the level ground beyond the patch at image row y: hazy at the horizon.
cv::Scalar far_ground(const Style3D& style, double horizon, double rows, double y) {
  const double t = std::clamp((y - horizon) / std::max(1.0, 0.6 * rows), 0.0, 1.0);
  return mix(style.ground_far, style.ground, std::sqrt(t));
}

// Sky above the horizon (a gradient down to the horizon's haze), level far ground below it.
void draw_background(const View& view, const OrbitCamera& camera, const Style3D& style,
                     cv::Mat& image) {
  const double horizon = view.horizon_row(camera.elevation);
  for (int y = 0; y < image.rows; ++y) {
    cv::Scalar colour;
    if (y < horizon) {
      const double t = std::clamp((horizon - y) / std::max(1.0, 0.8 * image.rows), 0.0, 1.0);
      colour = mix(style.sky_horizon, style.sky_top, t);
    } else {
      colour = far_ground(style, horizon, image.rows, y);
    }
    image.row(y).setTo(colour);
  }
}

// A terrain node seen by the camera.
struct Node {
  cv::Point pixel;  // fixed point
  double depth;     // [m]
  double fog;       // 0 inside the patch, 1 at its rim (blends into the far ground)
  bool visible;     // in front of the camera
};

struct Scratch {
  std::vector<Node> nodes;
  std::vector<cv::Point> line;
  struct Item {
    double depth;
    int index;
  };
  std::vector<Item> items;
  std::vector<cv::Point> shadow;         // fixed-point polygons, in runs
  std::vector<int> shadow_counts;        // points per polygon; 0 a thick segment (2 points + width)
  std::vector<int> shadow_widths;        // [px] per segment
  cv::Mat shadow_mask;                   // image-sized; its shadow's bounding box is used
};

// The patch's nodes in the camera, with their fog towards the patch's rim (so its square edge
// fades into the far ground instead of showing).
void project_terrain(const Scene3D& scene, const View& view, std::vector<Node>& nodes) {
  const SceneTerrain& t = scene.terrain;
  nodes.resize(static_cast<std::size_t>(t.nx) * t.ny);
  const double end_x = t.start_x + (t.nx - 1) * t.spacing;
  const double end_y = t.start_y + (t.ny - 1) * t.spacing;
  const double fade = 0.35 * std::max(t.spacing, std::min(end_x - t.start_x, end_y - t.start_y));
  for (int iy = 0; iy < t.ny; ++iy) {
    const double y = t.start_y + iy * t.spacing;
    for (int ix = 0; ix < t.nx; ++ix) {
      const double x = t.start_x + ix * t.spacing;
      const std::size_t i = static_cast<std::size_t>(iy) * t.nx + ix;
      const Vec3 c = view.to_camera({x, y, t.heights[i]});
      Node& n = nodes[i];
      n.depth = c.z();
      n.visible = c.z() > kNear;
      n.pixel = n.visible ? fixed(view.pixel(c)) : cv::Point();
      const double rim = std::min({x - t.start_x, end_x - x, y - t.start_y, end_y - y});
      n.fog = 1.0 - std::clamp(rim / fade, 0.0, 1.0);
    }
  }
}

// Terrain cells as flat-shaded quads, far to near (a height field's painter's order: the grid
// walked away from the camera's side along the axis nearer its line of sight first).
void draw_terrain_cells(const Scene3D& scene, const View& view, const OrbitCamera& camera,
                        const Style3D& style, const std::vector<Node>& nodes, cv::Mat& image) {
  const SceneTerrain& t = scene.terrain;
  if (t.nx < 2 || t.ny < 2) return;
  const Vec3 light = style.light.normalized();
  const double level = shade(style, light, Vec3::UnitZ());
  const double horizon = view.horizon_row(camera.elevation);
  const double ca = std::cos(camera.azimuth), sa = std::sin(camera.azimuth);
  const int cells_x = t.nx - 1, cells_y = t.ny - 1;
  const bool x_outer = std::abs(ca) >= std::abs(sa);
  const int outer_n = x_outer ? cells_x : cells_y, inner_n = x_outer ? cells_y : cells_x;
  // The camera sits towards +x when cos(azimuth) > 0: the far cells are then those at small x.
  const bool x_up = ca >= 0.0, y_up = sa >= 0.0;
  const int w = image.cols << kShift, h = image.rows << kShift;
  const double g = style.terrain_relief / (2.0 * t.spacing);
  for (int o = 0; o < outer_n; ++o) {
    for (int in = 0; in < inner_n; ++in) {
      int ix = x_outer ? o : in, iy = x_outer ? in : o;
      if (!x_up) ix = cells_x - 1 - ix;
      if (!y_up) iy = cells_y - 1 - iy;
      const std::size_t i00 = static_cast<std::size_t>(iy) * t.nx + ix;
      const Node* corner[4] = {&nodes[i00], &nodes[i00 + 1], &nodes[i00 + t.nx + 1],
                               &nodes[i00 + t.nx]};
      if (!(corner[0]->visible && corner[1]->visible && corner[2]->visible && corner[3]->visible))
        continue;
      const cv::Point q[4] = {corner[0]->pixel, corner[1]->pixel, corner[2]->pixel,
                              corner[3]->pixel};
      const int min_x = std::min({q[0].x, q[1].x, q[2].x, q[3].x});
      const int max_x = std::max({q[0].x, q[1].x, q[2].x, q[3].x});
      const int min_y = std::min({q[0].y, q[1].y, q[2].y, q[3].y});
      const int max_y = std::max({q[0].y, q[1].y, q[2].y, q[3].y});
      if (max_x < 0 || min_x > w || max_y < 0 || min_y > h) continue;
      // The cell's normal from its mean slopes, the slopes exaggerated for shading.
      const double* hp = t.heights.data() + i00;
      const double dzdx = g * ((hp[1] - hp[0]) + (hp[t.nx + 1] - hp[t.nx]));
      const double dzdy = g * ((hp[t.nx] - hp[0]) + (hp[t.nx + 1] - hp[1]));
      const Vec3 n = Vec3(-dzdx, -dzdy, 1.0).normalized();
      const cv::Scalar lit = scaled(style.ground, shade(style, light, n) / level);
      const double fog =
          0.25 * (corner[0]->fog + corner[1]->fog + corner[2]->fog + corner[3]->fog);
      const cv::Scalar colour =
          fog > 0.0 ? mix(lit, far_ground(style, horizon, image.rows, (min_y + max_y) * 0.5 / kOne),
                          fog)
                    : lit;
      cv::fillConvexPoly(image, q, 4, colour, cv::LINE_8, kShift);
    }
  }
}

// A polyline through n terrain nodes (node(i) gives the i-th), broken where a node is behind the
// camera and in runs of one fog level, each run's colour faded towards the far ground.
template <class NodeAt>
void draw_terrain_line(int n, NodeAt node_at, const cv::Scalar& colour, int thickness,
                       const Style3D& style, double horizon, cv::Mat& image,
                       std::vector<cv::Point>& run) {
  run.clear();
  int run_level = -1;
  auto flush = [&]() {
    if (run.size() >= 2 && run_level < kFogLevels) {
      const double fog = static_cast<double>(run_level) / kFogLevels;
      int y = 0;
      for (const cv::Point& p : run) y += p.y;
      const double row = static_cast<double>(y) / run.size() / kOne;
      const cv::Scalar c = mix(colour, far_ground(style, horizon, image.rows, row), fog);
      const cv::Point* pts = run.data();
      const int count = static_cast<int>(run.size());
      cv::polylines(image, &pts, &count, 1, false, c, thickness, cv::LINE_AA, kShift);
    }
    run.clear();
  };
  for (int i = 0; i < n; ++i) {
    const Node& a = node_at(i);
    if (!a.visible) {
      flush();
      run_level = -1;
      continue;
    }
    const int level = std::min(kFogLevels, static_cast<int>(a.fog * kFogLevels + 0.5));
    if (level != run_level && !run.empty()) {
      // The run ends at this node, so the line stays joined.
      run.push_back(a.pixel);
      flush();
    }
    run_level = level;
    run.push_back(a.pixel);
  }
  flush();
}

// Lines along the node rows and columns (the mesh, so the roughness reads) and a darker line
// across the patch every metre of x, labelled with world x so motion reads under a following
// camera.
void draw_terrain_lines(const Scene3D& scene, const View& view, const OrbitCamera& camera,
                        const DrawOptions3D& options, Scratch& scratch, cv::Mat& image) {
  const SceneTerrain& t = scene.terrain;
  const Style3D& style = options.style;
  if (t.nx < 2 || t.ny < 2) return;
  const double horizon = view.horizon_row(camera.elevation);
  const std::vector<Node>& nodes = scratch.nodes;
  const double k = std::max(0.5, image.rows / 720.0);
  if (options.terrain_grid) {
    for (int iy = 0; iy < t.ny; ++iy)
      draw_terrain_line(
          t.nx, [&](int i) -> const Node& { return nodes[static_cast<std::size_t>(iy) * t.nx + i]; },
          style.grid_line, 1, style, horizon, image, scratch.line);
    for (int ix = 0; ix < t.nx; ++ix)
      draw_terrain_line(
          t.ny, [&](int i) -> const Node& { return nodes[static_cast<std::size_t>(i) * t.nx + ix]; },
          style.grid_line, 1, style, horizon, image, scratch.line);
  }
  if (!options.metre_marks) return;
  // Metre lines on the nearest node column (the nodes sit every 0.1 m, so on the metre).
  const double end_x = t.start_x + (t.nx - 1) * t.spacing;
  const int thickness = px(2.0 * k);
  const double label_side = std::sin(camera.azimuth) >= 0.0 ? 1.0 : -1.0;
  char label[32];
  for (long long m = static_cast<long long>(std::ceil(t.start_x)); m <= end_x; ++m) {
    const int ix = std::clamp(static_cast<int>(std::lround((m - t.start_x) / t.spacing)), 0,
                              t.nx - 1);
    draw_terrain_line(
        t.ny, [&](int i) -> const Node& { return nodes[static_cast<std::size_t>(i) * t.nx + ix]; },
        style.metre_line, thickness, style, horizon, image, scratch.line);
    // The label on the camera's side of the walker's track.
    const double x = static_cast<double>(m), y = scene.hip.y() + 0.9 * label_side;
    const Vec3 c = view.to_camera({x, y, patch_height(t, x, y)});
    const int iy = std::clamp(static_cast<int>(std::lround((y - t.start_y) / t.spacing)), 0,
                              t.ny - 1);
    if (c.z() <= kNear || nodes[static_cast<std::size_t>(iy) * t.nx + ix].fog > 0.5) continue;
    const cv::Point2d p = view.pixel(c);
    std::snprintf(label, sizeof label, "%lld m", m);
    const double scale = 0.5 * k;
    const int text_thickness = std::max(1, static_cast<int>(std::lround(1.2 * k)));
    int baseline = 0;
    const cv::Size extent =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, text_thickness, &baseline);
    const cv::Point origin(static_cast<int>(p.x) - extent.width / 2,
                           static_cast<int>(p.y) + extent.height + static_cast<int>(6 * k));
    if (origin.x < 0 || origin.y < 0 || origin.x > image.cols || origin.y > image.rows) continue;
    cv::putText(image, label, origin, cv::FONT_HERSHEY_SIMPLEX, scale, style.metre_line,
                text_thickness, cv::LINE_AA);
  }
}

// The walker's drawable pieces: shapes (and the head) as items sorted by depth.
struct Piece {
  const SceneShape* shape;  // null: the head
  Vec3 centre;              // [m] world
  double radius;            // head only [m]
};

cv::Scalar shape_colour(const SceneShape& s, int stance, const WalkerColours& c) {
  if (s.leg < 0) return c.body;
  return s.leg == stance ? c.stance_leg : c.swing_leg;
}

// A box: its faces turned towards the camera, flat shaded, with dark edges.
void draw_box(const SceneShape& s, const View& view, const Style3D& style, const Vec3& light,
              const cv::Scalar& colour, double line_scale, cv::Mat& image) {
  std::array<Vec3, 8> world;
  std::array<cv::Point, 8> pixel;
  for (int i = 0; i < 8; ++i) {
    const Vec3 local(((i & 1) ? 0.5 : -0.5) * s.size.x(), ((i & 2) ? 0.5 : -0.5) * s.size.y(),
                     ((i & 4) ? 0.5 : -0.5) * s.size.z());
    world[i] = s.centre + s.rotation * local;
    const Vec3 c = view.to_camera(world[i]);
    if (c.z() <= kNear) return;
    pixel[i] = fixed(view.pixel(c));
  }
  // Faces by corner bits: axis a, side 0 or 1; corners in a loop around the face.
  static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                       {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  static constexpr int kAxis[6] = {0, 0, 1, 1, 2, 2};
  static constexpr double kSign[6] = {-1, 1, -1, 1, -1, 1};
  const cv::Scalar edge = scaled(colour, 0.45);
  const int edge_thickness = px(line_scale);
  for (int f = 0; f < 6; ++f) {
    const Vec3 n = kSign[f] * s.rotation.col(kAxis[f]);
    const Vec3 face_centre = s.centre + 0.5 * s.size[kAxis[f]] * n;
    if ((face_centre - view.eye).dot(n) >= 0.0) continue;  // turned away
    const cv::Point q[4] = {pixel[kFaces[f][0]], pixel[kFaces[f][1]], pixel[kFaces[f][2]],
                            pixel[kFaces[f][3]]};
    cv::fillConvexPoly(image, q, 4, scaled(colour, shade(style, light, n)), cv::LINE_AA, kShift);
    const cv::Point* pts = q;
    const int count = 4;
    cv::polylines(image, &pts, &count, 1, true, edge, edge_thickness, cv::LINE_AA, kShift);
  }
}

// A capsule: a dark silhouette (a round-capped thick line), the far end cap, the cylinder's
// facets turned towards the camera, the near end cap.
void draw_capsule(const SceneShape& s, const View& view, const Style3D& style, const Vec3& light,
                  const cv::Scalar& colour, double line_scale, cv::Mat& image) {
  const Vec3 axis = s.rotation.col(2);
  const double r = s.size.x(), half = 0.5 * s.size.z();
  const Vec3 end[2] = {s.centre - half * axis, s.centre + half * axis};
  const Vec3 c0 = view.to_camera(end[0]), c1 = view.to_camera(end[1]);
  if (c0.z() <= kNear + r || c1.z() <= kNear + r) return;
  const cv::Point2d p0 = view.pixel(c0), p1 = view.pixel(c1);
  const double r0 = r * view.focal / c0.z(), r1 = r * view.focal / c1.z();
  // Silhouette: one pixel (at 720 lines) wider than the capsule all round.
  const cv::Scalar edge = scaled(colour, 0.45);
  const double rim = line_scale;
  cv::line(image, fixed(p0), fixed(p1), edge, px(r0 + r1 + 2.0 * rim), cv::LINE_AA, kShift);
  cv::circle(image, fixed(p0), static_cast<int>(std::lround((r0 + rim) * kOne)), edge, cv::FILLED,
             cv::LINE_AA, kShift);
  cv::circle(image, fixed(p1), static_cast<int>(std::lround((r1 + rim) * kOne)), edge, cv::FILLED,
             cv::LINE_AA, kShift);
  // The end caps are spheres: a disc lit as a face towards the camera.
  const cv::Scalar cap = scaled(colour, shade(style, light, -view.forward));
  const int near_end = c0.z() < c1.z() ? 0 : 1;
  auto draw_cap = [&](int e) {
    cv::circle(image, fixed(e == 0 ? p0 : p1),
               static_cast<int>(std::lround((e == 0 ? r0 : r1) * kOne)), cap, cv::FILLED,
               cv::LINE_AA, kShift);
  };
  draw_cap(1 - near_end);
  const int facets = std::clamp(style.capsule_facets, 3, 64);
  const Vec3 u = s.rotation.col(0), v = s.rotation.col(1);
  std::array<cv::Point, 65> ring0, ring1;
  std::array<Vec3, 65> normal;
  for (int k = 0; k <= facets; ++k) {
    const double a = 2.0 * M_PI * k / facets;
    normal[k] = std::cos(a) * u + std::sin(a) * v;
    ring0[k] = fixed(view.pixel(view.to_camera(end[0] + r * normal[k])));
    ring1[k] = fixed(view.pixel(view.to_camera(end[1] + r * normal[k])));
  }
  for (int k = 0; k < facets; ++k) {
    const double a = 2.0 * M_PI * (k + 0.5) / facets;
    const Vec3 n = std::cos(a) * u + std::sin(a) * v;
    if ((s.centre + r * n - view.eye).dot(n) >= 0.0) continue;  // turned away
    const cv::Point q[4] = {ring0[k], ring0[k + 1], ring1[k + 1], ring1[k]};
    cv::fillConvexPoly(image, q, 4, scaled(colour, shade(style, light, n)), cv::LINE_8, kShift);
  }
  draw_cap(near_end);
}

// The head: a sphere above the torso along its axis, as a lit disc with a dark rim.
void draw_head(const Piece& head, const View& view, const Style3D& style, const Vec3& light,
               const cv::Scalar& colour, double line_scale, cv::Mat& image) {
  const Vec3 c = view.to_camera(head.centre);
  if (c.z() <= kNear + head.radius) return;
  const cv::Point p = fixed(view.pixel(c));
  const double r = head.radius * view.focal / c.z();
  cv::circle(image, p, static_cast<int>(std::lround((r + line_scale) * kOne)),
             scaled(colour, 0.45), cv::FILLED, cv::LINE_AA, kShift);
  // Shading of a sphere in three discs: the shadowed side, then brighter discs shifted towards
  // the light as the camera sees it.
  const Vec3 towards = view.to_camera(view.eye + light);
  cv::Point2d shift(towards.x(), -towards.y());
  const double n = std::hypot(shift.x, shift.y);
  shift = n > 1e-9 ? shift * (r / n) : cv::Point2d();
  const double lit = shade(style, light, light);
  const cv::Point2d centre = view.pixel(c);
  const double radii[3] = {1.0, 0.72, 0.4}, shifts[3] = {0.0, 0.22, 0.38};
  const double brightness[3] = {style.ambient + 0.25 * (lit - style.ambient),
                                style.ambient + 0.65 * (lit - style.ambient), lit};
  for (int i = 0; i < 3; ++i)
    cv::circle(image, fixed(centre + shifts[i] * shift),
               static_cast<int>(std::lround(radii[i] * r * kOne)),
               scaled(colour, brightness[i]), cv::FILLED, cv::LINE_AA, kShift);
}

// The walker, shape by shape from far to near (each shape is convex, so its own front faces
// never overlap).
void draw_walker(const Scene3D& scene, const View& view, const Style3D& style, const WalkerColours& colours,
                 std::vector<Piece>& pieces, Scratch& scratch, double line_scale, cv::Mat& image) {
  const Vec3 light = style.light.normalized();
  pieces.clear();
  for (const SceneShape& s : scene.shapes) pieces.push_back({&s, s.centre, 0.0});
  if (style.head)
    for (const SceneShape& s : scene.shapes)
      if (s.leg < 0 && s.kind == ShapeKind::kBox) {
        const Vec3 up = s.rotation.col(2);
        pieces.push_back(
            {nullptr, s.centre + (0.5 * s.size.z() + 0.6 * style.head_radius) * up +
                          0.4 * style.head_radius * s.rotation.col(0),
             style.head_radius});
        break;
      }
  auto& items = scratch.items;
  items.clear();
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i)
    items.push_back({view.to_camera(pieces[i].centre).z(), i});
  std::sort(items.begin(), items.end(), [](const Scratch::Item& a, const Scratch::Item& b) {
    return a.depth != b.depth ? a.depth > b.depth : a.index < b.index;
  });
  for (const Scratch::Item& item : items) {
    const Piece& piece = pieces[item.index];
    if (!piece.shape) {
      draw_head(piece, view, style, light, colours.body, line_scale, image);
      continue;
    }
    const SceneShape& s = *piece.shape;
    const cv::Scalar colour = shape_colour(s, scene.stance, colours);
    if (s.kind == ShapeKind::kBox) draw_box(s, view, style, light, colour, line_scale, image);
    else draw_capsule(s, view, style, light, colour, line_scale, image);
  }
}

// The walker's shadow: every shape projected along the light onto the level plane of the ground
// under the hip, filled into a mask, and the image darkened under the mask.
void draw_shadow(const Scene3D& scene, const View& view, const Style3D& style, Scratch& scratch,
                 cv::Mat& image) {
  const Vec3 light = style.light.normalized();
  if (light.z() < 0.1) return;
  const double ground = patch_height(scene.terrain, scene.hip.x(), scene.hip.y());
  std::vector<cv::Point>& pts = scratch.shadow;
  std::vector<int>& counts = scratch.shadow_counts;
  std::vector<int>& widths = scratch.shadow_widths;
  pts.clear();
  counts.clear();
  widths.clear();
  // A world point's shadow pixel (fixed point), false when it falls behind the camera.
  auto cast = [&](const Vec3& p, cv::Point& out, double* depth = nullptr) {
    const Vec3 q = p - light * ((p.z() - ground) / light.z());
    const Vec3 c = view.to_camera(q);
    if (c.z() <= kNear) return false;
    out = fixed(view.pixel(c));
    if (depth) *depth = c.z();
    return true;
  };
  for (const SceneShape& s : scene.shapes) {
    if (s.kind == ShapeKind::kBox) {
      // The box's shadow is the union of its faces' shadows.
      std::array<cv::Point, 8> corner;
      bool ok = true;
      for (int i = 0; i < 8 && ok; ++i) {
        const Vec3 local(((i & 1) ? 0.5 : -0.5) * s.size.x(), ((i & 2) ? 0.5 : -0.5) * s.size.y(),
                         ((i & 4) ? 0.5 : -0.5) * s.size.z());
        ok = cast(s.centre + s.rotation * local, corner[i]);
      }
      if (!ok) continue;
      static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
      for (const auto& face : kFaces) {
        for (int c : face) pts.push_back(corner[c]);
        counts.push_back(4);
      }
    } else {
      // The capsule's shadow: a round-capped segment as wide as the capsule.
      const Vec3 axis = s.rotation.col(2);
      cv::Point a, b, middle;
      double depth = 0.0;
      if (!cast(s.centre - 0.5 * s.size.z() * axis, a) ||
          !cast(s.centre + 0.5 * s.size.z() * axis, b) || !cast(s.centre, middle, &depth))
        continue;
      pts.push_back(a);
      pts.push_back(b);
      counts.push_back(0);
      widths.push_back(px(2.0 * s.size.x() * view.focal / depth));
    }
  }
  if (pts.empty()) return;
  // The mask over the shadow's bounding box only.
  cv::Rect box = cv::boundingRect(pts);
  const int widest = widths.empty() ? 0 : *std::max_element(widths.begin(), widths.end());
  const int margin = (widest + 2) << kShift;
  box = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
  cv::Rect roi(box.x >> kShift, box.y >> kShift, (box.width >> kShift) + 2,
               (box.height >> kShift) + 2);
  roi &= cv::Rect(0, 0, image.cols, image.rows);
  if (roi.area() <= 0) return;
  // The scratch mask covers the whole image (reallocated only when the image size changes).
  scratch.shadow_mask.create(image.size(), CV_8UC1);
  cv::Mat mask = scratch.shadow_mask(roi);
  mask.setTo(0);
  const cv::Point offset(roi.x << kShift, roi.y << kShift);
  std::size_t at = 0, segment = 0;
  for (int count : counts) {
    if (count == 0) {
      cv::line(mask, pts[at] - offset, pts[at + 1] - offset, 255, widths[segment++], cv::LINE_8,
               kShift);
      at += 2;
    } else {
      cv::Point q[4];
      for (int i = 0; i < count; ++i) q[i] = pts[at + i] - offset;
      cv::fillConvexPoly(mask, q, count, 255, cv::LINE_8, kShift);
      at += static_cast<std::size_t>(count);
    }
  }
  // Darken the pixels under the mask.
  const int keep = static_cast<int>(std::lround(256.0 * std::clamp(style.shadow_darkening, 0.0, 1.0)));
  for (int y = 0; y < roi.height; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    std::uint8_t* row = image.ptr<std::uint8_t>(roi.y + y) + 3 * roi.x;
    for (int x = 0; x < roi.width; ++x)
      if (m[x])
        for (int ch = 0; ch < 3; ++ch)
          row[3 * x + ch] = static_cast<std::uint8_t>((row[3 * x + ch] * keep) >> 8);
  }
}

// One arrow per foot: the sum of its touching contacts' forces at their force-weighted centre,
// and a dot at each touching contact.
void draw_contact_forces(const Scene3D& scene, const View& view, const DrawOptions3D& options,
                         double line_scale, cv::Mat& image) {
  const Style3D& style = options.style;
  for (int leg = 0; leg < 2; ++leg) {
    Vec3 force = Vec3::Zero(), weighted = Vec3::Zero();
    double weight = 0.0;
    for (const biped3d::SceneContact& c : scene.contacts) {
      if (c.leg != leg || !c.touching) continue;
      force += c.force;
      const double w = std::max(1e-9, c.force.norm());
      weighted += w * c.point;
      weight += w;
      const Vec3 cc = view.to_camera(c.point);
      if (cc.z() > kNear)
        cv::circle(image, fixed(view.pixel(cc)),
                   static_cast<int>(std::lround(std::max(1.5 * line_scale,
                                                         0.012 * view.focal / cc.z()) * kOne)),
                   style.force, cv::FILLED, cv::LINE_AA, kShift);
    }
    if (weight <= 0.0 || force.squaredNorm() < 1e-6) continue;
    const double metres = std::min(force.norm() / options.newtons_per_metre, options.longest_force_arrow);
    const Vec3 from = weighted / weight, to = from + metres * force.normalized();
    const Vec3 a = view.to_camera(from), b = view.to_camera(to);
    if (a.z() <= kNear || b.z() <= kNear) continue;
    const cv::Point2d pa = view.pixel(a), pb = view.pixel(b);
    const double length = cv::norm(pb - pa);
    if (length < 1.0) continue;
    const double head = std::min(0.35, 12.0 * line_scale / length);
    cv::arrowedLine(image, fixed(pa), fixed(pb), style.force, px(2.5 * line_scale), cv::LINE_AA,
                    kShift, head);
  }
}

// An arrow into the torso at each acting push, its tail 0.25 to 1 m back along the force (0.3 m
// at 100 N, as in 2D), and its size in newtons at the tail.
void draw_pushes(const Scene3D& scene, const View& view, const Style3D& style, double line_scale, cv::Mat& image) {
  for (const biped3d::ScenePush& p : scene.pushes) {
    const double newtons = p.force.norm();
    if (newtons < 1e-6) continue;
    const double length = std::clamp(0.003 * newtons, 0.25, 1.0);
    const Vec3 a = view.to_camera(p.point - length * p.force / newtons), b = view.to_camera(p.point);
    if (a.z() <= kNear || b.z() <= kNear) continue;
    const cv::Point2d pa = view.pixel(a), pb = view.pixel(b);
    const double pixels = cv::norm(pb - pa);
    if (pixels < 1.0) continue;
    cv::arrowedLine(image, fixed(pa), fixed(pb), style.push, px(3.0 * line_scale), cv::LINE_AA, kShift,
                    std::min(0.4, 14.0 * line_scale / pixels));
    char label[32];
    std::snprintf(label, sizeof label, "%.0f N", newtons);
    cv::putText(image, label, {static_cast<int>(pa.x) + 4, static_cast<int>(pa.y) - 4}, cv::FONT_HERSHEY_SIMPLEX,
                0.5 * line_scale, style.push, 1, cv::LINE_AA);
  }
}

// The shared overlays (overlay.hpp); the 3D scene has no current speed, so the mean. The halo
// takes the top-left corner's colour: the sky is a gradient (the ground, looking down steeply),
// and the corner, under the text's margin, is what the text stands on.
void draw_overlays(const Scene3D& scene, const Style3D& style, cv::Mat& image) {
  const cv::Vec3b corner = image.at<cv::Vec3b>(0, 0);
  char speed[96];
  std::snprintf(speed, sizeof speed, "mean speed %.2f m/s",
                printable(scene.time > 0.0 ? scene.distance / scene.time : 0.0));
  render::draw_overlays({scene.time, scene.distance, speed, scene.torque_cost, scene.torque_budget, scene.stance,
                         scene.controller_name, scene.status, scene.fell},
                        {style.text, style.fell, style.budget_bar, style.walker.stance_leg,
                         cv::Scalar(corner[0], corner[1], corner[2])},
                        image);
}

}  // namespace

Vec3 camera_position(const OrbitCamera& camera) {
  const double ce = std::cos(camera.elevation);
  return camera.target + camera.distance * Vec3(ce * std::cos(camera.azimuth),
                                                ce * std::sin(camera.azimuth),
                                                std::sin(camera.elevation));
}

cv::Point2d world_to_pixel(const OrbitCamera& camera, cv::Size image_size, const Vec3& p,
                           double* depth) {
  const View view = make_view(camera, image_size);
  const Vec3 c = view.to_camera(p);
  if (depth) *depth = c.z();
  return c.z() > 0.0 ? view.pixel(c) : cv::Point2d(view.cx, view.cy);
}

Vec3 pixel_to_world(const OrbitCamera& camera, cv::Size image_size, const cv::Point2d& pixel,
                    double depth) {
  const View view = make_view(camera, image_size);
  const double x = (pixel.x - view.cx) * depth / view.focal;
  const double y = (view.cy - pixel.y) * depth / view.focal;
  return view.eye + x * view.right + y * view.up + depth * view.forward;
}

OrbitCamera follow_camera(const Scene3D& scene, cv::Size image_size, double metres_across) {
  OrbitCamera camera;
  camera.target = scene.hip;
  // At the target's distance the image width spans metres_across.
  const double aspect =
      static_cast<double>(image_size.width) / std::max(1, image_size.height);
  const double half_width_angle = std::tan(0.5 * camera.fov_y) * aspect;
  camera.distance = std::clamp(0.5 * metres_across / half_width_angle, kMinDistance, kMaxDistance);
  return camera;
}

void follow(OrbitCamera& camera, const Scene3D& scene) {
  camera.target = scene.hip;
}

void orbit(OrbitCamera& camera, double d_azimuth, double d_elevation) {
  double a = std::remainder(camera.azimuth + d_azimuth, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  camera.azimuth = a;
  camera.elevation = std::clamp(camera.elevation + d_elevation, -kMaxElevation, kMaxElevation);
}

namespace {
// The mouse spring: a dashed line from the grabbed point to where it pulls, dots at both ends
// (the desktop's view and its videos alike).
void draw_spring(const Scene3D& scene, const View& view, const Style3D& style, double line_scale, cv::Mat& image) {
  if (!scene.spring) return;
  const Vec3 a = view.to_camera(scene.spring->from), b = view.to_camera(scene.spring->to);
  if (a.z() <= kNear || b.z() <= kNear) return;
  const cv::Point2d pa = view.pixel(a), pb = view.pixel(b);
  const double length = cv::norm(pb - pa), dash = 10.0 * line_scale;
  for (double t = 0.0; t < length; t += 2.0 * dash) {
    const double u0 = t / length, u1 = std::min(1.0, (t + dash) / length);
    cv::line(image, pa + u0 * (pb - pa), pa + u1 * (pb - pa), style.spring, px(2.0 * line_scale), cv::LINE_AA);
  }
  cv::circle(image, pa, px(4.0 * line_scale), style.spring, cv::FILLED, cv::LINE_AA);
  cv::circle(image, pb, px(3.0 * line_scale), style.spring, cv::FILLED, cv::LINE_AA);
}
}  // namespace

void zoom(OrbitCamera& camera, double factor) {
  camera.distance = std::clamp(camera.distance / factor, kMinDistance, kMaxDistance);
}

namespace {

// The ghost's name over its head (the top of its torso and a head's height); out of the frame,
// its name and how far ahead or behind it is along x, at that edge, as in 2D.
void draw_ghost_label(const Scene3D& ghost, const Scene3D& scene, const View& view, const Style3D& style,
                      double line_scale, bool overlays, cv::Mat& image) {
  Vec3 above = ghost.hip + Vec3(0.0, 0.0, 0.9);
  for (const SceneShape& s : ghost.shapes)
    if (s.leg < 0 && s.kind == ShapeKind::kBox) {
      above = s.centre + (0.5 * s.size.z() + 2.5 * style.head_radius + 0.05) * s.rotation.col(2);
      break;
    }
  const Vec3 c = view.to_camera(above);
  const cv::Point2d at = c.z() > 0.0 ? view.pixel(c) : cv::Point2d(-1.0, view.cy);
  const bool outside = c.z() <= 0.0 || at.x < 0.0 || at.x >= image.cols;
  const bool ahead = ghost.hip.x() >= scene.hip.x();
  // Off the frame it goes to the edge on the side it lies, an arrow pointing there; behind the
  // camera, on the side the walking direction points to on screen if it is ahead.
  const Vec3 forward_on_screen = view.to_camera(scene.hip + Vec3::UnitX()) - view.to_camera(scene.hip);
  const bool right_edge = c.z() > 0.0 ? at.x >= image.cols : (forward_on_screen.x() >= 0.0) == ahead;
  std::string label = ghost.controller_name.empty() ? "ghost" : ghost.controller_name;
  if (outside) {
    char gap[48];
    std::snprintf(gap, sizeof gap, " %.1f m %s", std::abs(ghost.hip.x() - scene.hip.x()), ahead ? "ahead" : "behind");
    label = (right_edge ? "" : "< ") + label + gap + (right_edge ? " >" : "");
  }
  label = hershey_text(label);  // a name may hold any character
  // As the overlay's text shrinks, down to its floor and no further (the 2D ghost's name keeps
  // 0.35): at half line_scale, in the desktop's 360-row scene, the name was too small to read.
  const double scale = std::max(0.5 * line_scale, 0.75 * text_style(image).scale);
  int baseline = 0;
  const cv::Size extent = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const int margin = 8;
  const int x = !outside    ? static_cast<int>(at.x) - extent.width / 2
                : right_edge ? image.cols - extent.width - margin
                             : margin;
  const int y = outside ? static_cast<int>(view.cy) : static_cast<int>(at.y);
  // In the frame, and where it would meet the overlays' text, under it (it was drawn over it).
  const int left = std::clamp(x, margin, std::max(margin, image.cols - extent.width - margin));
  const int text_top = overlays ? overlays_bottom_over(image, left, left + extent.width, scene.controller_name, scene.status) : 0;
  const int top = std::max(extent.height + margin, text_top + extent.height);
  cv::putText(image, label, {left, std::clamp(y, top, std::max(top, image.rows - margin))},
              cv::FONT_HERSHEY_SIMPLEX, scale, 0.6 * style.ghost.body, 1, cv::LINE_AA);
}

void draw_scene(const Scene3D& scene, const Scene3D* ghost, const OrbitCamera& camera, const DrawOptions3D& options,
                cv::Mat& image) {
  const Style3D& style = options.style;
  const View view = make_view(camera, image.size());
  thread_local Scratch scratch;             // reused: no allocation per frame once warm
  thread_local std::vector<Piece> pieces;   // the walker's shapes in depth order
  const double line_scale = std::max(0.5, image.rows / 720.0);
  draw_background(view, camera, style, image);
  project_terrain(scene, view, scratch.nodes);
  draw_terrain_cells(scene, view, camera, style, scratch.nodes, image);
  draw_terrain_lines(scene, view, camera, options, scratch, image);
  if (options.walker) {
    if (options.shadow) draw_shadow(scene, view, style, scratch, image);
    if (ghost) {
      // See-through: drawn on a copy, then blended in where it was drawn.
      thread_local cv::Mat behind;
      image.copyTo(behind);
      draw_walker(*ghost, view, style, style.ghost, pieces, scratch, line_scale, image);
      cv::addWeighted(image, style.ghost_opacity, behind, 1.0 - style.ghost_opacity, 0.0, image);
      draw_ghost_label(*ghost, scene, view, style, line_scale, options.overlays, image);
    }
    draw_walker(scene, view, style, style.walker, pieces, scratch, line_scale, image);
  }
  if (options.contact_forces) draw_contact_forces(scene, view, options, line_scale, image);
  if (options.pushes) {
    draw_pushes(scene, view, style, line_scale, image);
    draw_spring(scene, view, style, line_scale, image);
  }
  if (options.overlays) draw_overlays(scene, style, image);
}

}  // namespace

void draw(const Scene3D& scene, const OrbitCamera& camera, const DrawOptions3D& options, cv::Mat& image) {
  draw_scene(scene, nullptr, camera, options, image);
}

void draw(const Scene3D& scene, const Scene3D& ghost, const OrbitCamera& camera, const DrawOptions3D& options,
          cv::Mat& image) {
  draw_scene(scene, &ghost, camera, options, image);
}

}  // namespace walklab::render
