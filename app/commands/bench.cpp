// `walklab bench`: speed of the hot paths (a benchmark, never a test assertion).
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <thread>

#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "app/gui/simulation_thread.hpp"
#include "biped2d/joints.hpp"
#include "biped2d/walker.hpp"
#include "io/controller_json.hpp"
#include "render/draw2d.hpp"
#include "render/draw3d.hpp"
#include "terrain/terrain2d.hpp"
#include "trial/trial3d.hpp"

namespace walklab::app {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Stiff PD towards target joint angles; damping goes to the implicit part of the command.
biped2d::MotorCommand track(const biped2d::State& s, const biped2d::JointValues& target) {
  biped2d::MotorCommand c;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) {
      const double kp = joint == biped2d::kAnkle ? 3000.0 : 2000.0;
      c.torque.at(joint, leg) = kp * (target.at(joint, leg) - biped2d::joint_angle(s.q, joint, leg));
      c.damping.at(joint, leg) = joint == biped2d::kAnkle ? 300.0 : 150.0;
    }
  return c;
}

// Bare walker steps per second: standing on rough terrain with both feet down (4 contacts), or
// stepping (legs swinging, contacts made and broken).
double step_rate(const biped2d::Params& p, const terrain::Terrain2D& terrain, bool stepping, double min_seconds) {
  const biped2d::State start = biped2d::standing_state(p, terrain);
  biped2d::JointValues stand;
  for (int leg = 0; leg < 2; ++leg)
    for (int joint = 0; joint < 3; ++joint) stand.at(joint, leg) = biped2d::joint_angle(start.q, joint, leg);
  biped2d::State s = start;
  long long steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while ((elapsed = seconds_since(t0)) < min_seconds) {
    for (int i = 0; i < 10000; ++i) {
      biped2d::JointValues target = stand;
      if (stepping) {
        // Alternate knee lifts at 1 Hz: each foot leaves the ground and lands again.
        const double phase = 2.0 * M_PI * s.time;
        for (int leg = 0; leg < 2; ++leg) {
          const double lift = std::max(0.0, std::sin(phase + M_PI * leg));
          target.hip[leg] += 0.5 * lift;
          target.knee[leg] -= 1.0 * lift;
        }
      }
      if (biped2d::step(p, terrain, track(s, target), s) != biped2d::StepStatus::kOk || s.time > 20.0) s = start;
      ++steps;
    }
  }
  return steps / elapsed;
}

// Milliseconds a call of `fn` takes, on average over as many calls as fit in `min_seconds`.
template <class Fn>
double milliseconds_per_call(Fn&& fn, double min_seconds) {
  long long calls = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while ((elapsed = seconds_since(t0)) < min_seconds) {
    fn();
    ++calls;
  }
  return 1000.0 * elapsed / calls;
}

// Milliseconds to draw one 1280x720 frame of the 2D scene (issue 6: under 4 ms on one core).
double draw_ms_2d(const biped2d::Params& p, const terrain::Terrain2D& terrain,
                  const control::Controller& controller, double min_seconds) {
  trial::Trial2D t(p, terrain, controller, trial::TrialConfig{});
  for (int i = 0; i < 2000 && !t.finished(); ++i) t.step();
  const render::Scene2D scene = render::snapshot(t);
  cv::Mat image(720, 1280, CV_8UC3);
  const render::Camera2D camera = render::follow_camera(scene, image.size());
  const render::DrawOptions options;
  return milliseconds_per_call([&] { render::draw(scene, camera, options, image); }, min_seconds);
}

// Milliseconds to draw one 1280x720 frame of the 3D scene (draw3d.hpp), as `record --model 3d`
// draws it: the bundled 3D controller 0.5 s into a trial, terrain 4 m around the hip.
double draw_ms_3d(double min_seconds) {
  const biped3d::Params params = load_model3d_params("");
  const control::Controller controller = io::load_controller(default_controller_3d());
  const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(1, kDefaultRoughness3d);
  trial::Trial3D t(params, terrain, controller, trial::default_trial_config_3d());
  for (int i = 0; i < 500 && !t.finished(); ++i) t.step();
  const biped3d::Scene3D scene = trial::snapshot(t, 4.0);
  cv::Mat image(720, 1280, CV_8UC3);
  const render::OrbitCamera camera = render::follow_camera(scene, image.size());
  const render::DrawOptions3D options;
  return milliseconds_per_call([&] { render::draw(scene, camera, options, image); }, min_seconds);
}

// The desktop application's loop without Qt (issue 6): the live simulation thread at 1x while
// this thread, at 60 Hz, takes the newest snapshot and draws it at 1280x720, as the scene view's
// timer does. Reports the simulated seconds per wall second and the redraw rate achieved.
nlohmann::json live_realtime(const biped2d::Params& p, const control::Controller& controller, double seconds) {
  gui::SimulationThread::Setup setup;
  setup.params = p;
  setup.controller = controller;
  setup.terrain_seed = 2;
  setup.speed = 1.0;
  setup.auto_restart = true;  // a fall or a spent budget starts again: the clock keeps running
  gui::SimulationThread sim(setup);
  cv::Mat image(720, 1280, CV_8UC3);
  const render::DrawOptions options;
  using clock = std::chrono::steady_clock;
  const auto frame = std::chrono::microseconds(16667);
  const std::uint64_t steps0 = sim.snapshot()->total_steps;
  const auto t0 = clock::now();
  auto next = t0;
  long long frames = 0;
  double worst_frame_ms = 0.0;
  while (seconds_since(t0) < seconds) {
    next += frame;
    std::this_thread::sleep_until(next);
    const auto f0 = clock::now();
    const std::shared_ptr<const gui::Snapshot> snap = sim.snapshot();
    render::draw(snap->scene, render::follow_camera(snap->scene, image.size()), options, image);
    worst_frame_ms = std::max(worst_frame_ms, 1000.0 * seconds_since(f0));
    ++frames;
  }
  const double wall = seconds_since(t0);
  const double simulated = static_cast<double>(sim.snapshot()->total_steps - steps0) * p.time_step;
  return {{"live_realtime_factor_1x", simulated / wall},
          {"live_redraw_hz", frames / wall},
          {"live_worst_frame_ms", worst_frame_ms}};
}

}  // namespace

int run_bench(const BenchOptions& o) {
  const biped2d::Params p = load_model_params("");
  const terrain::Terrain2D terrain = terrain::make_rough_terrain(1);
  const double standing = step_rate(p, terrain, false, o.seconds);
  const double stepping = step_rate(p, terrain, true, o.seconds);

  // Full trials of the seed-1 ES LPD winner (the README's figures; lpd.json until session 10, a
  // fixed file so that the figures stay comparable): sensors, networks, bookkeeping, fall checks.
  const control::Controller controller = io::load_controller(asset_path("runs/lpd-s1/winner.json"));
  trial::TrialConfig config;
  config.torque_budget = trial::paper_torque_budget(controller.topology);
  long long trial_steps = 0;
  int trials = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while ((elapsed = seconds_since(t0)) < std::max(o.seconds, 2.0)) {
    const auto r = trial::run_trial(p, controller, config, 1000 + trials, 1.0);
    trial_steps += r.integration_steps;
    ++trials;
  }
  const double trial_step_rate = trial_steps / elapsed;
  const double overhead = standing / trial_step_rate - 1.0;
  const double draw_ms = draw_ms_2d(p, terrain, controller, std::min(o.seconds, 1.0));
  const double draw_ms_3d_frame = draw_ms_3d(std::min(o.seconds, 1.0));
  // The 3D walker (model3d.cpp): full trials of the bundled 3D controller, one core.
  const nlohmann::json bench3d = bench_3d(o.seconds);
  const nlohmann::json live = live_realtime(p, controller, std::max(o.seconds, 3.0));

  if (o.json) {
    nlohmann::json j = {{"steps_per_second_2d", standing},
                {"steps_per_second_2d_stepping", stepping},
                {"trial_steps_per_second_2d", trial_step_rate},
                {"controller_overhead_percent", 100.0 * overhead},
                {"trials_per_second", trials / elapsed},
                {"trial_controller", controller.name},
                {"mean_trial_simulated_seconds", trial_steps * p.time_step / trials},
                {"draw_ms_2d_1280x720", draw_ms},
                {"draw_ms_3d_1280x720", draw_ms_3d_frame}};
    j.update(bench3d);
    j.update(live);
    print_json(j);
  } else {
    std::cout << std::fixed << std::setprecision(4) << "2D walker, one core, h = " << p.time_step << " s:\n"
              << std::setprecision(0)
              << "  standing, 4 contacts    " << standing << " steps/s\n"
              << "  stepping                " << stepping << " steps/s\n"
              << "  full trial (" << controller.name << ")  " << trial_step_rate << " steps/s ("
              << std::setprecision(1) << 100.0 * overhead << " % over the bare step)\n"
              << "  trials                  " << std::setprecision(2) << trials / elapsed << " per second\n"
              << "  draw a 1280x720 frame   " << std::setprecision(2) << draw_ms << " ms\n"
              << "3D walker, one core, h = 0.001 s:\n"
              << "  full trial (" << bench3d["trial_controller_3d"].get<std::string>() << ")  " << std::setprecision(0)
              << bench3d["steps_per_second_3d"].get<double>() << " steps/s, " << std::setprecision(1)
              << bench3d["mean_contacts_3d"].get<double>() << " contacts a step\n"
              << "  draw a 1280x720 frame   " << std::setprecision(2) << draw_ms_3d_frame << " ms\n"
              << "The desktop application's loop (simulation thread at 1x, redraws at 60 Hz):\n"
              << "  simulated/wall time     " << std::setprecision(3) << live["live_realtime_factor_1x"].get<double>()
              << "x, " << std::setprecision(1) << live["live_redraw_hz"].get<double>() << " redraws/s, worst frame "
              << std::setprecision(2) << live["live_worst_frame_ms"].get<double>() << " ms\n";
  }
  return 0;
}

}  // namespace walklab::app
