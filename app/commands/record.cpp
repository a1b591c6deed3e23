// `walklab record`: steps a trial and renders it to a video (issue 7), with the same renderer as
// the GUI's scene view, and optionally a stick-figure strip like the paper's Figure 5 (2D only).
// The 3D walker is drawn by render/draw3d through an orbit camera following its hip.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <utility>
#include <iomanip>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "core/error.hpp"
#include "io/controller_json.hpp"
#include "render/draw2d.hpp"
#include "render/draw3d.hpp"
#include "render/media.hpp"
#include "render/strip2d.hpp"
#include "render/video_writer.hpp"
#include "trial/trial3d.hpp"

namespace walklab::app {
namespace {

// "1280x720" → size; both even (H.264's 4:2:0 frames) and within 16..7680.
cv::Size parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X'))
    throw InputError("--size: " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  if (w < 16 || h < 16 || w > 7680 || h > 7680)
    throw InputError("--size: " + text + ": width and height must be within 16 to 7680");
  if (w % 2 || h % 2)
    throw InputError("--size: " + text + ": width and height must be even (H.264)");
  return {w, h};
}

// Seconds of video that show the last frame after a trial ends before the duration (a fall).
constexpr double kHoldSeconds = 1.0;

double simulated_time(const trial::Trial2D& t) { return t.state().time; }
double simulated_time(const trial::Trial3D& t) { return t.sensors().time; }

// The simulated time between frames: 1 / (fps · K) to whole simulation steps of `h`
// (render::frame_interval_in_steps), so that frames are evenly spaced.
double frame_interval(const RecordOptions& o, double h) {
  return render::frame_interval_in_steps(1.0 / (o.fps * o.slowmo), h);
}

// The frame loop of both models. Frame k shows simulated time k · frame_interval, about
// k / (fps · K): the video plays K (--slowmo) times slower than the walker, to whole steps.
// `advance_to(t)` steps the trial up to simulated time t, `draw_frame(frame)` renders its
// present state. A trial that ends before the duration (a fall, a spent budget) is held for
// kHoldSeconds, then the video stops.
template <class Trial, class AdvanceTo, class DrawFrame>
void write_frames(const Trial& trial, const RecordOptions& o, double h, double duration, cv::Size size,
                  render::VideoWriter& video, AdvanceTo advance_to, DrawFrame draw_frame) {
  const double frame_dt = frame_interval(o, h);
  const long long planned = std::max(1LL, std::llround(duration / frame_dt));
  ProgressBar progress("recording", static_cast<int>(planned), o.progress);
  cv::Mat frame(size, CV_8UC3);
  long long hold = -1;  // frames of the final picture still to write once the trial has ended
  for (long long k = 0; k < planned && !interrupted().load(); ++k) {
    const double t = static_cast<double>(k) * frame_dt;
    advance_to(t);
    if (trial.finished() && hold < 0 && t > simulated_time(trial) + 0.5 * frame_dt)
      hold = std::llround(kHoldSeconds * o.fps);  // the trial ended early: hold, then stop
    if (hold == 0) break;
    if (hold > 0) --hold;
    draw_frame(frame);
    video.write(frame);
    progress.update(static_cast<int>(k + 1));
  }
  progress.finish();
}

// What a recording did, for the report.
struct Recording {
  trial::TrialResult result;
  std::optional<trial::TrialResult> ghost;  // the --ghost walker's trial
  double simulated = 0.0;          // [s]
  std::size_t strip_figures = 0;
  double frame_interval = 0.0;     // [s] simulated between frames
  double time_step = 0.0;          // [s] of the simulation
};

// The 2D walker: video and/or the stick-figure strip.
Recording record_2d(const RecordOptions& o, const control::Controller& controller, cv::Size size,
                    double duration, render::VideoWriter* video) {
  const biped2d::Params params = load_model_params(o.model_params);
  terrain::RoughTerrainSpec spec;
  spec.roughness = o.roughness;
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(o.seed, spec);
  CommonTrialOptions trial_options = o;
  trial_options.duration = duration;
  trial::Trial2D trial(params, terrain, controller, trial_config(trial_options, controller));
  // The ghost walks the same terrain under its own topology's budget, and stops where it ends.
  std::optional<control::Controller> ghost_controller;
  std::optional<trial::Trial2D> ghost;
  if (!o.ghost.empty()) {
    ghost_controller = io::load_controller(o.ghost);
    ghost.emplace(params, terrain, *ghost_controller, trial_config(trial_options, *ghost_controller));
  }

  render::DrawOptions draw_options;
  draw_options.overlays = o.overlays;
  draw_options.contact_forces = o.contact_forces;
  std::vector<render::Scene2D> strip_frames;
  double next_strip = 0.0;
  const double h = params.time_step;
  // Steps the trial up to simulated time t, taking strip snapshots on the way.
  auto advance_to = [&](double t) {
    for (;;) {
      if (!o.strip.empty() && trial.state().time >= next_strip - 0.5 * h) {
        strip_frames.push_back(render::snapshot(trial, 1.5));
        next_strip += o.strip_interval;
      }
      if (ghost)
        while (!ghost->finished() && ghost->state().time < std::min(t, trial.state().time) - 0.5 * h) ghost->step();
      if (trial.finished() || trial.state().time >= t - 0.5 * h || interrupted().load()) return;
      trial.step();
    }
  };
  if (video)
    write_frames(trial, o, h, duration, size, *video, advance_to, [&](cv::Mat& frame) {
      const render::Scene2D scene = render::snapshot(trial);
      const render::Camera2D camera = render::follow_camera(scene, size, o.metres_across);
      if (!ghost) return render::draw(scene, camera, draw_options, frame);
      render::Scene2D behind = render::snapshot(*ghost);
      behind.controller_name = ghost_controller->name.empty() ? "ghost" : ghost_controller->name;
      render::draw(scene, behind, camera, draw_options, frame);
    });
  // The trial runs to the duration (the last frame is a frame's time short of it), so that its
  // end reads time_limit as a trial of that --duration's does; a strip alone, or a video cut
  // short by a fall, covers the whole of it. An interrupted recording writes no strip.
  if (!interrupted().load()) advance_to(duration);
  if (!o.strip.empty() && !interrupted().load()) {
    const cv::Mat strip = render::draw_strip(strip_frames);
    if (!render::write_image(o.strip, strip))
      throw InputError(o.strip + ": cannot write the strip image (a .png in a writable folder?)");
  }
  return {trial.result(),
          ghost ? std::optional<trial::TrialResult>(ghost->result()) : std::nullopt,
          trial.state().time,
          strip_frames.size(),
          frame_interval(o, h),
          h};
}

// The 3D walker (model3d.hpp's model, terrain and trial configuration): a video through the
// orbit camera, following the hip from the front-left.
Recording record_3d(const RecordOptions& o, const control::Controller& controller, cv::Size size,
                    double duration, render::VideoWriter& video) {
  const biped3d::Params params = load_model3d_params(o.model_params);
  const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(o.seed, roughness_3d(o));
  CommonTrialOptions trial_options = o;
  trial_options.duration = duration;
  trial::Trial3D trial(params, terrain, controller, trial_config_3d(trial_options));
  // The ghost walks the same terrain under the same rules, and stops where it ends (as in 2D).
  std::optional<control::Controller> ghost_controller;
  std::optional<trial::Trial3D> ghost;
  if (!o.ghost.empty()) {
    ghost_controller = io::load_controller(o.ghost);
    ghost.emplace(params, terrain, *ghost_controller, trial_config_3d(trial_options));
  }

  render::DrawOptions3D draw_options;
  draw_options.overlays = o.overlays;
  draw_options.contact_forces = o.contact_forces;
  // Terrain drawn around the hip [m]: enough to reach the frame's edges at the walker.
  const double terrain_half_width = std::max(3.0, o.metres_across);
  const double h = params.time_step;
  auto advance_to = [&](double t) {
    while (!trial.finished() && trial.sensors().time < t - 0.5 * h) trial.step();
    if (ghost)
      while (!ghost->finished() && ghost->sensors().time < std::min(t, trial.sensors().time) - 0.5 * h) ghost->step();
  };
  write_frames(trial, o, h, duration, size, video, advance_to, [&](cv::Mat& frame) {
    const biped3d::Scene3D scene = trial::snapshot(trial, terrain_half_width);
    render::OrbitCamera camera = render::follow_camera(scene, size, o.metres_across);
    if (o.azimuth_deg) camera.azimuth = *o.azimuth_deg * M_PI / 180.0;
    if (o.elevation_deg) camera.elevation = *o.elevation_deg * M_PI / 180.0;
    if (!ghost) return render::draw(scene, camera, draw_options, frame);
    biped3d::Scene3D behind = trial::snapshot(*ghost, terrain_half_width);
    behind.controller_name = ghost_controller->name.empty() ? "ghost" : ghost_controller->name;
    render::draw(scene, behind, camera, draw_options, frame);
  });
  if (!interrupted().load()) advance_to(duration);  // to the duration, as in 2D: its end reads time_limit
  return {trial.result(), ghost ? std::optional<trial::TrialResult>(ghost->result()) : std::nullopt,
          trial.sensors().time, 0, frame_interval(o, h), h};
}

}  // namespace

int run_record(const RecordOptions& o) {
  if (!o.model.empty() && o.model != "2d" && o.model != "3d")
    throw InputError("--model: " + o.model + ": expected 2d or 3d");
  if (o.out.empty() && o.strip.empty())
    throw InputError("nothing to write: give --out FILE.mp4, --strip FILE.png or both");
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) throw InputError("--fps: must be within (0, 1000]");
  if (!(o.slowmo >= 0.01 && o.slowmo <= 1000.0))
    throw InputError("--slowmo: must be within 0.01 to 1000");
  if (!(o.strip_interval > 0.0)) throw InputError("--strip-interval: must be positive");
  const cv::Size size = parse_size(o.size);
  for (const std::string& file : {o.out, o.strip}) check_output_file(file);
  // ".mp4" alone is a hidden file's name with no type to std::filesystem: it became ".mp4.mp4".
  for (const auto& [flag, file] : {std::pair{"--out", o.out}, std::pair{"--strip", o.strip}})
    if (const std::string name = std::filesystem::path(file).filename().string();
        !name.empty() && name.front() == '.' && name.find('.', 1) == std::string::npos)
      throw InputError(std::string(flag) + ": " + file + " is a type without a name; give one (walk" + name + ")");
  // Before minutes of rendering, not after them.
  if (!o.strip.empty() && !render::can_write_image(o.strip))
    throw InputError("--strip: " + o.strip + ": not an image type WalkLab writes; give .png");

  // The model follows the controller (as simulate and evaluate do); --model 3d asks for a 3D one
  // and, without --controller, takes the bundled 3D controller.
  if (o.controller.empty() && o.model != "3d")
    throw InputError("--controller: required for the 2D walker");
  const std::string controller_path = o.controller.empty() ? default_controller_3d() : o.controller;
  const control::Controller controller = io::load_controller(controller_path);
  const bool model3d = controller.model == "3d";
  if (o.model == "3d" && !model3d)
    throw InputError("--model 3d: " + controller_path +
                     " is a 2D controller (a 3D one: assets/controllers/3d-bootstrap.json)");
  if (o.model == "2d" && model3d) throw InputError("--model 2d: " + controller_path + " is a 3D controller");
  if (model3d && !o.strip.empty())
    throw InputError("--strip: the stick-figure strip is 2D only; record the 3D walker with --out");
  if (!model3d && (o.azimuth_deg || o.elevation_deg))
    throw InputError(std::string(o.azimuth_deg ? "--azimuth" : "--elevation") +
                     ": the 3D walker's camera; the 2D walker is seen from its side");
  if (!o.ghost.empty()) {
    if (o.out.empty()) throw InputError("--ghost: a ghost is drawn in the video; give --out FILE.mp4");
    const std::string walker_model = model3d ? "3d" : "2d";
    if (const control::Controller g = io::load_controller(o.ghost); g.model != walker_model)
      throw InputError("--ghost: " + o.ghost + " is a " + g.model + " controller; the ghost walks the " +
                       walker_model + " walker's terrain");
  }

  // The rest of the input (model files, the 3D terrain's r) before any file is opened.
  if (model3d) {
    (void)load_model3d_params(o.model_params);
    (void)roughness_3d(o);
  } else {
    (void)load_model_params(o.model_params);
  }

  const double duration = o.duration.value_or(kDefaultRecordSeconds);
  // Ctrl-C ends the recording between frames: the video so far is finished, playable, and left
  // under its partial name, so that an earlier take of the name is not replaced by a cut one.
  catch_interrupts();
  std::optional<render::VideoWriter> video;
  if (!o.out.empty()) video.emplace(o.out, o.fps, size);
  const auto start = std::chrono::steady_clock::now();
  const Recording rec = model3d ? record_3d(o, controller, size, duration, *video)
                                : record_2d(o, controller, size, duration,
                                            video ? &*video : nullptr);
  if (interrupted().load()) {
    if (video) {
      video->close_unfinished();
      std::cerr << "interrupted after " << video->frames() << " frames (" << std::fixed << std::setprecision(2)
                << rec.simulated << " s simulated): the video so far is in " << video->partial_path().string()
                << (std::filesystem::exists(video->path()) ? "; " + video->path().string() + " is as it was" : "")
                << "\n";
    }
    if (!o.strip.empty()) std::cerr << "no strip written (" << o.strip << ")\n";
    return 130;
  }
  if (std::string error; video && !video->close(&error)) throw std::runtime_error(error);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const trial::TrialResult& r = rec.result;
  if (o.json) {
    nlohmann::json j = {{"frames", video ? video->frames() : 0},
                        {"path", video ? video->path().string() : ""},
                        {"codec", video ? video->codec() : ""},
                        {"model", model3d ? "3d" : "2d"},
                        {"seconds_simulated", rec.simulated},
                        {"fps", o.fps},
                        {"slowmo", o.slowmo},
                        {"slowmo_effective", 1.0 / (o.fps * rec.frame_interval)},
                        {"width", size.width},
                        {"height", size.height},
                        {"wall_seconds", wall},
                        {"strip", o.strip},
                        {"strip_figures", rec.strip_figures},
                        {"distance_m", r.distance},
                        {"end", trial::to_string(r.end)},
                        {"fall_reason", trial::to_string(r.fall_reason)}};
    if (rec.ghost)
      j["ghost"] = {{"controller", o.ghost},
                    {"distance_m", rec.ghost->distance},
                    {"end", trial::to_string(rec.ghost->end)},
                    {"fall_reason", trial::to_string(rec.ghost->fall_reason)}};
    print_json(j);
  } else {
    if (video) {
      std::cout << "wrote " << video->frames() << " frames (" << video->codec() << ", "
                << size.width << "x" << size.height << " at " << o.fps << " fps) to "
                << video->path().string() << "\n";
      const double slowmo = 1.0 / (o.fps * rec.frame_interval);
      if (std::abs(slowmo - o.slowmo) > 0.005 * o.slowmo)
        std::cout << "frames every " << std::lround(rec.frame_interval / rec.time_step)
                  << " simulation steps: the video plays " << slowmo << " times slower (asked " << o.slowmo
                  << "), so that its frames are evenly spaced\n";
    }
    if (!o.strip.empty())
      std::cout << "wrote a strip of " << count_of(static_cast<long long>(rec.strip_figures), "figure") << " to " << o.strip << "\n";
    std::cout << std::fixed << std::setprecision(2) << (model3d ? "3D walker: " : "")
              << rec.simulated << " s simulated in " << wall << " s; walked " << r.distance
              << " m, " << trial::to_string(r.end)
              << (r.fell() ? " (" + trial::to_string(r.fall_reason) + ")" : "") << "\n";
    if (rec.ghost)
      std::cout << "the ghost " << o.ghost << " walked " << rec.ghost->distance << " m, "
                << trial::to_string(rec.ghost->end)
                << (rec.ghost->fell() ? " (" + trial::to_string(rec.ghost->fall_reason) + ")" : "") << "\n";
  }
  return 0;
}

}  // namespace walklab::app
