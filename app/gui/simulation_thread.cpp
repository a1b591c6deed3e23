#include "app/gui/simulation_thread.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "biped2d/kinematics.hpp"
#include "core/error.hpp"
#include "render/scene2d.hpp"

namespace walklab::gui {

using biped2d::Vec2;
using biped2d::Vec9;

namespace {
// The drawn length of the upper body in render::Scene2D (hip to body_top).
constexpr double kBodyDrawnLength = 0.6;

}  // namespace

Vec2 body_point_position(const biped2d::Params& params, const Vec9& q, const BodyPoint& p) {
  const biped2d::Kinematics kin = biped2d::compute_kinematics(params, q);
  Vec2 a, b;
  if (p.segment == biped2d::kBodyAngle) {
    a = kin.hip;
    const double n = kin.body_com.norm();
    b = kin.hip + (n > 0 ? kin.body_com / n : Vec2(0, 1)) * kBodyDrawnLength;
  } else {
    const int leg = p.segment >= biped2d::kLeftThighAngle ? biped2d::kLeft : biped2d::kRight;
    const int depth = p.segment - biped2d::thigh_coordinate(leg);
    if (depth == 0) {
      a = kin.hip, b = kin.knee(leg);
    } else if (depth == 1) {
      a = kin.knee(leg), b = kin.ankle(leg);
    } else {
      a = kin.contact_point(2 * leg), b = kin.contact_point(2 * leg + 1);
    }
  }
  return a + std::clamp(p.fraction, 0.0, 1.0) * (b - a);
}

// ---- SimulationThread -------------------------------------------------------------------------

SimulationThread::SimulationThread(Setup setup)
    : Loop(setup),
      params_(setup.params),
      requested_config_(setup.config),
      terrain_seed_(setup.terrain_seed),
      roughness_(setup.roughness) {
  terrain::RoughTerrainSpec spec;
  spec.roughness = roughness_;
  terrain_ = std::make_shared<terrain::Terrain2D>(terrain::make_rough_terrain(terrain_seed_, spec));
  reset_trial();
  start();
}

SimulationThread::~SimulationThread() {
  stop();
  stop_recording(recording_);  // the thread has ended: finish the file (or remove an empty one)
}

void SimulationThread::apply(Command& command) {
  namespace inputs = control::biped2d_inputs;
  std::visit(
      [&](auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, cmd::NewTerrain>) {
          terrain_seed_ = c.seed;
          roughness_ = std::clamp(c.roughness, 0.0, 10.0);
          terrain::RoughTerrainSpec spec;
          spec.roughness = roughness_;
          terrain_ = std::make_shared<terrain::Terrain2D>(
              terrain::make_rough_terrain(terrain_seed_, spec));
          reset_trial();
        } else if constexpr (std::is_same_v<T, cmd::SetTrialRules>) {
          rules_ = c.rules;
          reset_trial();
          say("trial rules: " + trial_rules_text());
        } else if constexpr (std::is_same_v<T, cmd::SetController>) {
          const bool budget_changes = c.controller.topology != controller_.topology;
          controller_ = std::move(c.controller);
          controller_changed();
          // A new topology has its own paper budget (§2.7.3): start that trial afresh.
          if (budget_changes && !requested_config_ && !(rules_ && rules_->budget)) reset_trial();
        } else if constexpr (std::is_same_v<T, cmd::SetPd>) {
          inputs::set_pd_weights(controller_, c.network, c.gains);
          controller_changed();
        } else if constexpr (std::is_same_v<T, cmd::SetDrag>) {
          if (!drag_ || drag_->point.segment != c.point.segment ||
              drag_->point.fraction != c.point.fraction)
            drag_has_last_ = false;
          drag_ = c;
        } else if constexpr (std::is_same_v<T, cmd::ClearDrag>) {
          drag_.reset();
          drag_has_last_ = false;
        } else if constexpr (std::is_same_v<T, cmd::Push>) {
          if (!pushes_.add(c, trial_->state().time)) say("that push is given for every trial already");
        } else if constexpr (std::is_same_v<T, cmd::CancelPushes>) {
          const int given = pushes_.pending() + pushes_.every_trial();
          pushes_.cancel_all();
          if (given > 0) say("pushes cancelled");
        } else if constexpr (std::is_same_v<T, cmd::Branch>) {
          if (const auto sample = history_.at(c.index)) {
            history_.truncate(c.index + 1);
            reset_trial(sample->state, sample->torque_cost);
            end_seek();
            distance_offset_ = sample->distance;
            cost_offset_ = sample->torque_cost;
            work_offset_ = sample->positive_work;
            next_sample_time_ = sample->state.time + History::kSampleInterval;
            // The ghost goes back to the same moment (its record fills with the history's).
            if (ghost_controller_ && c.index < ghost_history_.size()) {
              ghost_history_.resize(c.index + 1);
              const GhostSample moment = ghost_history_.back();
              reset_ghost(&moment);
            }
            say("branched at " + format_seconds(sample->state.time) + " with the current weights");
          }
        } else if constexpr (std::is_same_v<T, cmd::StartRecording>) {
          start_recording(recording_, std::move(c), trial_->state().time, params_.time_step);
        } else if constexpr (std::is_same_v<T, cmd::StopRecording>) {
          stop_recording(recording_);
        } else {
          apply_shared(c);  // speed, reset, weight, link, auto-restart: as every walker
        }
      },
      command);
}

trial::TrialConfig SimulationThread::config_for(const control::Controller& controller) const {
  trial::TrialConfig config = requested_config_.value_or(trial::TrialConfig{});
  if (!requested_config_) config.torque_budget = trial::paper_torque_budget(controller.topology);
  if (rules_) trial::apply_rules(*rules_, config);
  return config;
}

void SimulationThread::reset_ghost(const GhostSample* from) {
  if (!ghost_controller_) {
    ghost_trial_.reset();
    ghost_history_.clear();
    return;
  }
  const trial::TrialConfig config = config_for(*ghost_controller_);
  if (from) {
    trial::TrialConfig rest = config;
    rest.torque_budget = std::max(1e-9, config.torque_budget - from->torque_cost);
    ghost_trial_ = std::make_unique<trial::Trial2D>(params_, *terrain_, *ghost_controller_, rest, from->state,
                                                    trial::StartContacts::kRecorded);
    ghost_before_ = {{0.0, from->distance, from->torque_cost, from->positive_work}, from->end, from->fall_reason};
  } else {
    ghost_trial_ = std::make_unique<trial::Trial2D>(params_, *terrain_, *ghost_controller_, config);
    ghost_history_.clear();
    ghost_before_ = {};
  }
}

trial::TrialResult SimulationThread::ghost_total_result() const {
  return ghost_before_.continued(ghost_trial_->result(), params_.total_mass(), params_.gravity);
}

render::Scene2D SimulationThread::ghost_scene(const biped2d::State& state) const {
  const trial::Trial2D at(params_, *terrain_, *ghost_controller_, config_for(*ghost_controller_), state);
  render::Scene2D scene = render::snapshot(at);
  scene.controller_name = ghost_name_;
  return scene;
}

void SimulationThread::reset_trial(std::optional<biped2d::State> from, double spent) {
  config_ = config_for(controller_);
  trial::TrialConfig config = config_;
  config.measure_contact_work = true;  // the transitions' strike loss (7 % of a step)
  external_force_peak_ = 0.0;           // nothing has pushed the new trial (a branch's neither)
  if (from) {
    // A branch continues the trial it came from: the budget it has not yet spent.
    config.torque_budget = std::max(1e-9, config_.torque_budget - spent);
    // Its contacts as recorded: the stance foot's anchors and forces go on, not re-settled.
    trial_ = std::make_unique<trial::Trial2D>(params_, *terrain_, controller_, config, *from,
                                              trial::StartContacts::kRecorded);
  } else {
    trial_ = std::make_unique<trial::Trial2D>(params_, *terrain_, controller_, config);
    reset_ghost();  // before the first sample, which records the ghost's start too
    history_.clear();
    distance_offset_ = cost_offset_ = work_offset_ = 0.0;
    strikes_offset_ = 0;
    record_sample();  // t = 0; the next sample one interval later, so sample k is at k · interval
    next_sample_time_ = History::kSampleInterval;
  }
  transitions_ = analysis::TransitionRecorder{};
  transitions_.observe(*trial_);
  trial_started();
  viewing_ = -1;
  pushes_.clear({trial_->state().foot_touching(biped2d::kRight), trial_->state().foot_touching(biped2d::kLeft)},
                trial_->state().time);  // a branch goes on at its moment: the pushes of every trial after it
  drag_has_last_ = false;
  if (recording_) recording_->next_frame_time = trial_->state().time;
}

std::string SimulationThread::trial_rules_text() const { return trial::describe_rules(config_, controller_.topology); }

Vec9 SimulationThread::external_force() {
  Vec9 f = Vec9::Zero();
  Vec2 sum = Vec2::Zero();
  const biped2d::State& s = trial_->state();
  const double h = params_.time_step;
  if (drag_) {
    const Vec2 p = body_point_position(params_, s.q, drag_->point);
    const Vec2 v = drag_has_last_ ? Vec2((p - drag_last_point_) / h) : Vec2::Zero();
    drag_last_point_ = p;
    drag_has_last_ = true;
    const Vec2 force = mouse_spring_force(drag_->target, p, v, drag_->stiffness, drag_->damping,
                                          drag_->max_force);
    f += biped2d::point_force_generalised(params_, s.q, drag_->point.segment, p, force);
    sum += force;
  }
  pushes_.apply_acting(s.time, [&](const cmd::Push& push) {
    const Vec2 at = body_point_position(params_, s.q, push.point);
    f += biped2d::point_force_generalised(params_, s.q, push.point.segment, at, push.force);
    sum += push.force;
  });
  external_force_peak_ = std::max(external_force_peak_, sum.norm());
  return f;
}

void SimulationThread::step_once() {
  if (trial_->finished()) {  // the ghost walks on alone (keeps_stepping)
    if (ghost_walking()) ghost_trial_->step();
    return;
  }
  const bool perturbed = drag_.has_value() || !pushes_.empty();
  if (perturbed) {
    const Vec9 f = external_force();
    trial_->step(&f);
  } else {
    trial_->step();
  }
  transitions_.observe(*trial_);
  // The ghost steps with the walker, unperturbed, until its own trial ends (or had ended before a
  // branch).
  if (ghost_walking()) ghost_trial_->step();
  const biped2d::State& s = trial_->state();
  // Pushes waiting for a touchdown start at it (plus their delay); finished ones go.
  pushes_.after_step({s.foot_touching(biped2d::kRight), s.foot_touching(biped2d::kLeft)}, s.time);
  if (s.time >= next_sample_time_ - 0.5 * params_.time_step) {
    record_sample();
    next_sample_time_ += History::kSampleInterval;
  }
  if (recording_ && recording_->due(s.time, params_.time_step)) record_frame();
}

void SimulationThread::record_frame() {
  draw_frame();
  recording_->write();
}

void SimulationThread::draw_frame() {
  // A video frame of the live trial, drawn as the scene view draws it.
  render::Scene2D scene = render::snapshot(*trial_);
  scene.controller_name = shown_name();
  if (paused_ && !trial_->finished()) scene.status = "paused";
  // The pushes and the mouse spring, as the screen shows them (the scene view draws its own
  // spring line, at the mouse's rate).
  describe_perturbations(scene);
  if (drag_) scene.spring = render::SpringScene{body_point_position(params_, trial_->state().q, drag_->point),
                                                drag_->target};
  const trial::TrialResult r = total_result();
  scene.distance = r.distance;
  scene.mean_speed = r.speed;
  scene.torque_cost = r.torque_cost;
  scene.torque_budget = config_.torque_budget;
  const cmd::StartRecording& spec = recording_->spec;
  render::Camera2D camera =
      render::follow_camera(scene, recording_->frame.size(), spec.metres_across);
  camera.center = spec.fixed_centre ? *spec.fixed_centre : Vec2(camera.center + spec.pan);
  render::DrawOptions options;
  options.overlays = spec.overlays;
  options.contact_forces = spec.contact_forces;
  if (ghost_trial_) {
    render::Scene2D ghost = render::snapshot(*ghost_trial_);
    ghost.controller_name = ghost_name_;
    render::draw(scene, ghost, camera, options, recording_->frame);
  } else {
    render::draw(scene, camera, options, recording_->frame);
  }
}

widgets::SimSample SimulationThread::current_sample() const {
  widgets::SimSample sample;
  sample.state = trial_->state();
  sample.applied = trial_->last_step().applied;
  sample.limits = trial_->last_step().limits;
  const trial::TrialResult r = total_result();
  sample.torque_cost = r.torque_cost;
  sample.positive_work = r.positive_work;
  sample.distance = r.distance;
  sample.stance = trial_->stance();
  sample.external_force = external_force_peak_;
  return sample;
}

void SimulationThread::record_sample() {
  history_.append(current_sample());
  if (ghost_trial_ && ghost_history_.size() < history_.size()) {
    const trial::TrialResult r = ghost_total_result();
    ghost_history_.push_back({ghost_trial_->state(), r.torque_cost, r.positive_work, r.distance, r.end, r.fall_reason});
  }
  external_force_peak_ = 0.0;  // the next sample's starts now
}


trial::TrialResult SimulationThread::total_result() const {
  return continued(trial_->result(), {0.0, distance_offset_, cost_offset_, work_offset_}, params_.total_mass(),
                   params_.gravity);
}

void SimulationThread::describe_perturbations(render::Scene2D& scene) const {
  // The pushes as the walker feels them, and those still to come.
  const biped2d::State& now = trial_->state();
  pushes_.for_each_acting(now.time, [&](const cmd::Push& push) {
    scene.pushes.push_back({body_point_position(params_, now.q, push.point), push.force});
  });
  scene.pushes_waiting = pushes_.waiting(now.time);
  if (!trial_->finished() && scene.pushes_waiting > 0)
    scene.status += scene.pushes_waiting == 1 ? ", a push to come" : ", pushes to come";
}

void SimulationThread::describe(Snapshot& s) const {
  if (viewing_ >= 0) {
    // A recorded moment: draw it through a throw-away trial started from its state.
    const auto sample = history_.at(static_cast<std::size_t>(viewing_));
    if (sample) {
      const trial::Trial2D replay(params_, *terrain_, controller_, config_, sample->state);
      s.scene = render::snapshot(replay);
      s.state = sample->state;
      s.last_step = replay.last_step();
      s.last_step.applied = sample->applied;
      s.last_step.limits = sample->limits;
      s.result.time = sample->state.time;
      s.result.distance = sample->distance;
      s.result.torque_cost = sample->torque_cost;
      s.result.positive_work = sample->positive_work;
      // The throw-away trial has not stepped: the forces and mean speed are the recorded moment's.
      render::describe_contacts(params_, *terrain_, sample->state, s.scene);
      s.result.speed = sample->state.time > 0.0 ? sample->distance / sample->state.time : 0.0;
      s.scene.stance = sample->stance;
      for (int leg = 0; leg < 2; ++leg) s.scene.legs[leg].stance = leg == sample->stance;
      s.scene.status = "replay " + format_seconds(sample->state.time);
      if (ghost_trial_ && static_cast<std::size_t>(viewing_) < ghost_history_.size()) {
        const GhostSample& g = ghost_history_[static_cast<std::size_t>(viewing_)];
        s.ghost = ghost_scene(g.state);
        s.ghost_result = recorded_result(g, g.state.time);
      }
    }
  } else {
    s.scene = render::snapshot(*trial_);
    s.state = trial_->state();
    s.last_step = trial_->last_step();
    s.result = total_result();
    const std::vector<analysis::Transition>& steps = transitions_.transitions();
    s.transitions = analysis::summarise(steps, params_, transitions_.flights());
    const std::size_t recent = std::min(steps.size(), Snapshot::kRecentSteps);
    s.recent_steps.assign(steps.end() - static_cast<std::ptrdiff_t>(recent), steps.end());
    s.recent_steps_first = static_cast<int>(steps.size() - recent) + 1;
    if (paused_ && !trial_->finished()) s.scene.status = "paused";
    describe_perturbations(s.scene);
    if (ghost_trial_) {
      s.ghost = render::snapshot(*ghost_trial_);
      s.ghost->controller_name = ghost_name_;
      s.ghost_result = ghost_total_result();
    }
  }
  // The whole walk's, a branch's earlier part included (the trial's own start at the branch).
  s.scene.distance = s.result.distance;
  s.scene.mean_speed = s.result.speed;
  s.scene.torque_cost = s.result.torque_cost;
  s.scene.torque_budget = config_.torque_budget;
  s.scene.controller_name = shown_name();
  s.scene.budget_counts_work = config_.budget_counts_work;
  s.scene.budget_counts_only_positive_work = config_.budget_counts_only_positive_work;
  s.scene.budget_pools_motor_power = config_.budget_pools_motor_power;
  s.terrain_seed = terrain_seed_;
  s.roughness = roughness_;
  s.history_size = history_.size();
  s.history_epoch = history_.epoch();
  if (drag_) {
    s.dragging = true;
    s.drag_point = body_point_position(params_, s.state.q, drag_->point);
    s.drag_target = drag_->target;
  }
  s.pending_pushes = pushes_.pending();
  s.pushing = pushes_.acting();
  s.every_trial_pushes = pushes_.every_trial();
  if (recording_) recording_->describe(s);
}

}  // namespace walklab::gui
