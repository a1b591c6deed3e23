#include "app/gui/simulation_thread3d.hpp"

#include <algorithm>
#include <cstdio>

#include "biped3d/ode_runtime.hpp"

namespace walklab::gui {

using Clock = std::chrono::steady_clock;

namespace {
// The largest r a new terrain takes: five times the paper's roughest (Appendix A: 0.02).
constexpr double kMaxRoughness3d = 0.1;

std::string format_number(double v, const char* unit) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.2f %s", v, unit);
  return buffer;
}
}  // namespace

SimulationThread3D::SimulationThread3D(Setup setup)
    : params_(std::move(setup.params)),
      terrain_half_width_(setup.terrain_half_width),
      controller_(std::move(setup.controller)),
      config_(setup.config.value_or(trial::default_trial_config_3d())),
      terrain_seed_(setup.terrain_seed),
      roughness_(std::clamp(setup.roughness, 0.0, kMaxRoughness3d)),
      paused_(setup.start_paused),
      speed_(setup.speed),
      auto_restart_(setup.auto_restart) {
  terrain_ = std::make_unique<const terrain::Terrain3D>(
      trial::make_trial_terrain_3d(terrain_seed_, roughness_));
  reset_trial();
  publish();
  thread_ = std::thread([this] { run(); });
}

SimulationThread3D::~SimulationThread3D() {
  queue_.stop();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t SimulationThread3D::post(Command3D command) {
  return queue_.post(std::move(command));
}

bool SimulationThread3D::wait_applied(std::uint64_t seq, std::chrono::milliseconds timeout) const {
  return snapshot_.wait([&](const Snapshot3D& s) { return s.applied_seq >= seq; }, timeout);
}

bool SimulationThread3D::wait_steps(std::uint64_t since, std::uint64_t steps,
                                    std::chrono::milliseconds timeout) const {
  return snapshot_.wait([&](const Snapshot3D& s) { return s.total_steps >= since + steps; },
                        timeout);
}

std::shared_ptr<const Snapshot3D> SimulationThread3D::snapshot() const {
  return snapshot_.get();
}

void SimulationThread3D::run() {
  // The trial was built on the constructing thread; ODE wants its data on this one too.
  biped3d::ensure_ode_thread();
  auto last = Clock::now();
  auto last_publish = last;
  StepPacer pacer;
  bool dirty = false;  // stepped since the last publish
  CommandQueue<Command3D>::Batch batch;
  const auto step_once = [&] {
    trial_->step();
    ++total_steps_;
  };
  const auto finished = [&] { return trial_->finished(); };
  for (;;) {
    if (!queue_.take(batch)) return;
    const bool had_commands = !batch.empty();
    for (auto& [seq, command] : batch) {
      apply(command);
      applied_seq_ = seq;
    }
    batch.clear();

    const auto now = Clock::now();
    const double wall = std::chrono::duration<double>(now - last).count();
    last = now;
    if (restart_countdown_ >= 0.0) {
      restart_countdown_ -= wall;
      if (restart_countdown_ < 0.0) {
        reset_trial();
        say("restarted after the fall");
        dirty = true;
      }
    }

    const bool running = !paused_ && !trial_->finished();
    const double sim_before = trial_->sensors().time;
    const bool stepped = pacer.advance(pending_steps_, /*live=*/true, running, speed_, wall,
                                       params_.time_step, step_once, finished);
    pacer.measure(running, trial_->sensors().time - sim_before, wall);
    achieved_speed_ = pacer.achieved_speed();

    // The end of a trial: a divergence pauses and says so; a fall or a spent budget may restart.
    if (stepped && trial_->finished() && restart_countdown_ < 0.0 && !end_reported_) {
      const trial::TrialResult r = trial_->result();
      end_reported_ = true;  // report each end once
      if (r.fall_reason == trial::FallReason::kDiverged) {
        paused_ = true;
        say("the simulation diverged at " + format_number(r.time, "s") +
            " (a state blew up): paused. Reset, or undo the last edit.");
      } else {
        const std::string why =
            r.fell() ? "fell (" + trial::to_string(r.fall_reason) + ")" : trial::to_string(r.end);
        say("trial ended at " + format_number(r.time, "s") + ": " + why + ", " +
            format_number(r.distance, "m"));
        if (auto_restart_) restart_countdown_ = 1.0;
      }
    }

    // Publish what changed: at most every kPublishInterval while running, at once when the
    // trial stops (a fall, a pause) so the last state is never left unpublished.
    dirty = dirty || stepped;
    const bool still_running = !paused_ && !trial_->finished();
    if (had_commands ||
        (dirty && (!still_running || Clock::now() - last_publish >= StepPacer::kPublishInterval))) {
      publish();
      last_publish = Clock::now();
      dirty = false;
    }

    const bool idle = !running && restart_countdown_ < 0.0;
    queue_.wait(StepPacer::sleep_time(running, speed_, idle));
  }
}

void SimulationThread3D::apply(Command3D& command) {
  std::visit(
      [&](auto& c) {
        using T = std::decay_t<decltype(c)>;
        const auto controller_changed = [&] {
          trial_->set_controller(controller_);
          ++controller_revision_;
        };
        // An edit of a link this controller does not have (a stale view) changes nothing.
        const auto has_link = [&](int network, int input) {
          return network >= 0 && network < controller_.network_count && input >= 0 &&
                 input < controller_.input_count;
        };
        if constexpr (std::is_same_v<T, cmd::Pause>) {
          paused_ = c.paused;
        } else if constexpr (std::is_same_v<T, cmd::Step>) {
          paused_ = true;
          pending_steps_ += std::max(0, c.steps);
        } else if constexpr (std::is_same_v<T, cmd::SetSpeed>) {
          speed_ = c.factor;
        } else if constexpr (std::is_same_v<T, cmd::Reset>) {
          reset_trial();
        } else if constexpr (std::is_same_v<T, cmd::NewTerrain>) {
          terrain_seed_ = c.seed;
          roughness_ = std::clamp(c.roughness, 0.0, kMaxRoughness3d);
          // The old trial walks on the old terrain: it goes first.
          trial_.reset();
          terrain_ = std::make_unique<const terrain::Terrain3D>(
              trial::make_trial_terrain_3d(terrain_seed_, roughness_));
          reset_trial();
        } else if constexpr (std::is_same_v<T, cmd::SetController>) {
          if (c.controller.model != "3d") {
            say("not a 3D controller (model \"" + c.controller.model + "\"): ignored", true);
            return;
          }
          controller_ = std::move(c.controller);
          controller_changed();
        } else if constexpr (std::is_same_v<T, cmd::SetWeight>) {
          if (!has_link(c.network, c.input)) return;
          controller_.networks[c.network].walk[c.input] = c.value;
          controller_changed();
        } else if constexpr (std::is_same_v<T, cmd::SetLink>) {
          if (!has_link(c.network, c.input)) return;
          controller_.networks[c.network].mask[c.input] = c.connected;
          controller_changed();
        } else if constexpr (std::is_same_v<T, cmd::SetAutoRestart>) {
          auto_restart_ = c.enabled;
          if (!auto_restart_) restart_countdown_ = -1.0;
        }
      },
      command);
}

void SimulationThread3D::reset_trial() {
  trial_ = std::make_unique<trial::Trial3D>(params_, *terrain_, controller_, config_);
  ++trial_revision_;
  restart_countdown_ = -1.0;
  end_reported_ = false;
}

void SimulationThread3D::say(std::string message, bool error) {
  message_ = std::move(message);
  message_is_error_ = error;
  ++message_seq_;
}

void SimulationThread3D::publish() {
  auto s = std::make_shared<Snapshot3D>();
  s->scene = trial::snapshot(*trial_, terrain_half_width_);
  s->last_step = trial_->last_step();
  s->result = trial_->result();
  if (paused_ && !trial_->finished()) s->scene.status = "paused";
  s->controller = controller_;
  s->controller_revision = controller_revision_;
  s->paused = paused_;
  s->finished = trial_->finished();
  s->diverged = s->finished && s->result.fall_reason == trial::FallReason::kDiverged;
  s->speed = speed_;
  s->achieved_speed = achieved_speed_;
  s->terrain_seed = terrain_seed_;
  s->roughness = roughness_;
  s->applied_seq = applied_seq_;
  s->total_steps = total_steps_;
  s->trial_revision = trial_revision_;
  s->message = message_;
  s->message_seq = message_seq_;
  s->message_is_error = message_is_error_;
  snapshot_.publish(std::move(s));
}

}  // namespace walklab::gui
