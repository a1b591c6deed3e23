#include "app/gui/simulation_thread3d.hpp"

#include <algorithm>

#include "biped3d/ode_runtime.hpp"

namespace walklab::gui {

namespace {
// The largest r a new terrain takes: five times the paper's roughest (Appendix A: 0.02).
constexpr double kMaxRoughness3d = 0.1;
}  // namespace

SimulationThread3D::SimulationThread3D(Setup setup)
    : Loop(setup),
      params_(std::move(setup.params)),
      terrain_half_width_(setup.terrain_half_width),
      config_(setup.config.value_or(trial::default_trial_config_3d())),
      terrain_seed_(setup.terrain_seed),
      roughness_(std::clamp(setup.roughness, 0.0, kMaxRoughness3d)) {
  terrain_ = std::make_unique<const terrain::Terrain3D>(
      trial::make_trial_terrain_3d(terrain_seed_, roughness_));
  reset_trial();
  start();
}

SimulationThread3D::~SimulationThread3D() {
  stop();
  stop_recording(recording_);  // the thread has ended: finish the file (or remove an empty one)
}

void SimulationThread3D::on_thread_start() {
  biped3d::ensure_ode_thread();
}

void SimulationThread3D::apply(Command3D& command) {
  std::visit(
      [&](auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, cmd::NewTerrain>) {
          terrain_seed_ = c.seed;
          roughness_ = std::clamp(c.roughness, 0.0, kMaxRoughness3d);
          // The old trials walk on the old terrain: they go first.
          trial_.reset();
          ghost_trial_.reset();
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
        } else if constexpr (std::is_same_v<T, cmd::StartRecording3D>) {
          start_recording(recording_, std::move(c), trial_->sensors().time, params_.time_step);
        } else if constexpr (std::is_same_v<T, cmd::StopRecording>) {
          stop_recording(recording_);
        } else if constexpr (std::is_same_v<T, cmd::Branch>) {
          if (const auto sample = history_.at(c.index)) {
            // The trial goes on from the recorded moment with the controller as it is now.
            biped3d::State state;
            state.q = sample->sensors.q;
            state.qd = sample->sensors.qd;
            history_.truncate(c.index + 1);
            trial_.reset();
            // The branch goes on with what the trial it came from has left, as in 2D: the budget
            // not yet spent and the time cap less the time walked (its own clock starts at 0).
            trial::TrialConfig rest = config_;
            rest.torque_budget = std::max(1e-9, config_.torque_budget - sample->torque_cost);
            rest.max_time = std::max(params_.time_step, config_.max_time - sample->sensors.time);
            trial_ = std::make_unique<trial::Trial3D>(params_, *terrain_, controller_, rest, state);
            trial_started();
            branch_contacts_ = sample->contacts;
            pushes_.clear(feet_down(), 0.0, sample->sensors.time);  // its clock starts at 0 there
            external_force_peak_ = 0.0;  // the branch is pushed by nothing before its own steps
            end_seek();
            distance_offset_ = sample->distance;
            cost_offset_ = sample->torque_cost;
            work_offset_ = sample->positive_work;
            time_offset_ = sample->sensors.time;
            next_sample_time_ = sample->sensors.time + History3D::kSampleInterval;
            if (recording_) recording_->next_frame_time = trial_->sensors().time;
            // The ghost goes back to the same moment (its record fills with the history's).
            if (ghost_controller_ && c.index < ghost_history_.size()) {
              ghost_history_.resize(c.index + 1);
              const GhostSample3D moment = ghost_history_.back();
              reset_ghost(&moment);
            }
            say("branched at " + format_seconds(sample->sensors.time) + " with the current weights");
          }
        } else if constexpr (std::is_same_v<T, cmd::SetDrag3D>) {
          if (c.body < 0 || c.body >= biped3d::kBodies) return;
          // A new grab fixes the point on the body; a repeat only moves the target.
          if (!drag_ || drag_->spec.body != c.body || drag_->spec.grab != c.grab)
            drag_ = Drag{c, trial_->world().body_point(c.body, c.grab)};
          else
            drag_->spec = c;
        } else if constexpr (std::is_same_v<T, cmd::ClearDrag>) {
          drag_.reset();
        } else if constexpr (std::is_same_v<T, cmd::Push3D>) {
          if (!pushes_.add(c, trial_->sensors().time)) say("that push is given for every trial already");
        } else if constexpr (std::is_same_v<T, cmd::CancelPushes>) {
          const int given = pushes_.pending() + pushes_.every_trial();
          pushes_.cancel_all();
          if (given > 0) say("pushes cancelled");
        } else if constexpr (std::is_same_v<T, cmd::SetWeight> || std::is_same_v<T, cmd::SetLink>) {
          // An edit of a link this controller does not have (a stale view) changes nothing.
          if (c.network >= 0 && c.network < controller_.network_count && c.input >= 0 &&
              c.input < controller_.input_count)
            apply_shared(c);
        } else {
          apply_shared(c);  // pause, step, speed, reset, auto-restart: as every walker
        }
      },
      command);
}

void SimulationThread3D::reset_trial() {
  trial_ = std::make_unique<trial::Trial3D>(params_, *terrain_, controller_, config_);
  trial_started();
  branch_contacts_.reset();
  viewing_ = -1;
  distance_offset_ = cost_offset_ = work_offset_ = time_offset_ = 0.0;
  reset_ghost();  // before the first sample, which records the ghost's start too
  history_.clear();
  external_force_peak_ = 0.0;  // nothing has pushed the new trial's start
  record_sample();  // the start, then one every kSampleInterval
  next_sample_time_ = History3D::kSampleInterval;
  pushes_.clear(feet_down());  // a push belongs to the trial it was given to, but those of every trial
  if (recording_) recording_->next_frame_time = trial_->sensors().time;  // the video goes on
}

std::array<bool, 2> SimulationThread3D::feet_down() const {
  const biped3d::Sensors& s = trial_->sensors();
  return {s.foot_touching(biped3d::kRight), s.foot_touching(biped3d::kLeft)};
}

biped3d::Vec3 SimulationThread3D::pull() {
  const cmd::SetDrag3D& spring = drag_->spec;
  const biped3d::World::PointMotion p =
      trial_->world().point_motion(spring.body, drag_->point_in_body);
  const biped3d::Vec3 force = mouse_spring_force(spring.target, p.position, p.velocity, spring.stiffness,
                                                 spring.damping, spring.max_force);
  trial_->push_at(spring.body, force, p.position);
  return force;
}

void SimulationThread3D::reset_ghost(const GhostSample3D* from) {
  if (!ghost_controller_) {
    ghost_trial_.reset();
    ghost_history_.clear();
    return;
  }
  ghost_trial_.reset();  // its ODE world goes before the next is made
  if (from) {
    // What the ghost's trial had left at that moment, as a branch of the walker's.
    trial::TrialConfig rest = config_;
    rest.torque_budget = std::max(1e-9, config_.torque_budget - from->torque_cost);
    rest.max_time = std::max(params_.time_step, config_.max_time - from->time);
    ghost_trial_ = std::make_unique<trial::Trial3D>(params_, *terrain_, *ghost_controller_, rest, from->state);
    ghost_before_ = {{from->time, from->distance, from->torque_cost, from->positive_work}, from->end, from->fall_reason};
  } else {
    ghost_trial_ = std::make_unique<trial::Trial3D>(params_, *terrain_, *ghost_controller_, config_);
    ghost_history_.clear();
    ghost_before_ = {};
  }
}

trial::TrialResult SimulationThread3D::ghost_total_result() const {
  return ghost_before_.continued(ghost_trial_->result(), params_.total_mass(), params_.gravity);
}

biped3d::Scene3D SimulationThread3D::ghost_scene(const GhostSample3D& moment) const {
  const biped3d::World world(params_, *terrain_, moment.state);
  biped3d::Scene3D scene = biped3d::snapshot(world, moment.stance, terrain_half_width_);
  scene.controller_name = ghost_name_;
  return scene;
}

void SimulationThread3D::step_once() {
  if (trial_->finished()) {  // the ghost walks on alone (keeps_stepping)
    if (ghost_walking()) ghost_trial_->step();
    return;
  }
  biped3d::Vec3 sum = biped3d::Vec3::Zero();
  if (drag_) sum += pull();
  // Pushes due now act on the torso in this step; touchdowns start the waiting ones.
  pushes_.apply_acting(trial_->sensors().time, [&](const cmd::Push3D& push) {
    trial_->push(biped3d::kTorso, push.force);
    sum += push.force;
  });
  external_force_peak_ = std::max(external_force_peak_, sum.norm());
  trial_->step();
  // The ghost steps with the walker, unpushed, until its own trial ends (or had ended before a
  // branch).
  if (ghost_walking()) ghost_trial_->step();
  pushes_.after_step(feet_down(), trial_->sensors().time);
  if (walker_time() >= next_sample_time_ - 0.5 * params_.time_step) {
    record_sample();
    next_sample_time_ += History3D::kSampleInterval;
  }
  if (recording_ && recording_->due(trial_->sensors().time, params_.time_step)) record_frame();
}

trial::TrialResult SimulationThread3D::total_result() const {
  return continued(trial_->result(), {time_offset_, distance_offset_, cost_offset_, work_offset_},
                   params_.total_mass(), params_.gravity);
}

void SimulationThread3D::record_sample() {
  const trial::TrialResult r = total_result();
  widgets::SimSample3D sample;
  sample.sensors = trial_->sensors();
  sample.sensors.time = walker_time();
  sample.step = trial_->last_step();
  sample.torque_cost = r.torque_cost;
  sample.positive_work = r.positive_work;
  sample.distance = r.distance;
  sample.stance = trial_->stance();
  sample.external_force = external_force_peak_;
  for (int i = 0; i < biped3d::kContactSpheres; ++i) {
    const biped3d::ContactPoint& c = trial_->world().contacts()[i];
    sample.contacts[i] = {c.position.cast<float>(), c.force.cast<float>(), c.touching};
  }
  history_.append(sample);
  if (ghost_trial_ && ghost_history_.size() < history_.size()) {
    const trial::TrialResult g = ghost_total_result();
    ghost_history_.push_back({{ghost_trial_->sensors().q, ghost_trial_->sensors().qd},
                              g.time,
                              ghost_trial_->stance(),
                              g.torque_cost,
                              g.positive_work,
                              g.distance,
                              g.end,
                              g.fall_reason});
  }
  external_force_peak_ = 0.0;  // the next sample's starts now
}

void SimulationThread3D::record_frame() {
  draw_frame();
  recording_->write();
}

void SimulationThread3D::draw_frame() {
  // A video frame of the live trial, drawn as the scene view draws it.
  biped3d::Scene3D scene = live_scene();
  if (drag_)  // the mouse spring, as the screen shows it
    scene.spring = biped3d::Scene3D::Spring{
        trial_->world().point_motion(drag_->spec.body, drag_->point_in_body).position, drag_->spec.target};
  const cmd::StartRecording3D& spec = recording_->spec;
  render::OrbitCamera camera;
  if (spec.camera) {
    camera = *spec.camera;
    render::follow(camera, scene);
  } else {
    camera = render::follow_camera(scene, recording_->frame.size(), spec.metres_across);
  }
  render::DrawOptions3D options;
  options.overlays = spec.overlays;
  options.contact_forces = spec.contact_forces;
  if (ghost_trial_)
    render::draw(scene, live_ghost_scene(), camera, options, recording_->frame);
  else
    render::draw(scene, camera, options, recording_->frame);
}

namespace {
/// A recorded moment's contacts in a scene drawn from a world rebuilt at that moment.
void show_contacts(biped3d::Scene3D& scene,
                   const std::array<widgets::ContactMoment3D, biped3d::kContactSpheres>& contacts) {
  for (int i = 0; i < biped3d::kContactSpheres; ++i) {
    scene.contacts[i].point = contacts[i].point.cast<double>();
    scene.contacts[i].force = contacts[i].force.cast<double>();
    scene.contacts[i].touching = contacts[i].touching;
  }
}
}  // namespace

biped3d::Scene3D SimulationThread3D::live_scene() const {
  biped3d::Scene3D scene = trial::snapshot(*trial_, terrain_half_width_);
  if (branch_contacts_ && trial_->sensors().time == 0.0) show_contacts(scene, *branch_contacts_);
  scene.controller_name = shown_name();
  // The whole walk's time, distance and cost, a branch's earlier part included, and the whole
  // walk's budget (a branched trial's own is what was left at the branch).
  const trial::TrialResult r = total_result();
  scene.distance = r.distance;
  scene.torque_cost = r.torque_cost;
  scene.torque_budget = config_.torque_budget;
  scene.time = walker_time();
  if (paused_ && !trial_->finished()) scene.status = "paused";
  // The pushes acting now, at the torso's centre of mass where they act (its shape's centre).
  pushes_.for_each_acting(trial_->sensors().time, [&](const cmd::Push3D& push) {
    scene.pushes.push_back({scene.shapes[biped3d::kTorso].centre, push.force});
  });
  return scene;
}

biped3d::Scene3D SimulationThread3D::live_ghost_scene() const {
  biped3d::Scene3D ghost = trial::snapshot(*ghost_trial_, terrain_half_width_);
  ghost.controller_name = ghost_name_;  // its overlay is not drawn: no totals needed
  return ghost;
}

void SimulationThread3D::describe(Snapshot3D& s) const {
  const std::optional<widgets::SimSample3D> sample =
      viewing_ >= 0 ? history_.at(static_cast<std::size_t>(viewing_)) : std::nullopt;
  if (sample) {
    // A recorded moment: drawn through a throw-away world put into its state.
    biped3d::State state;
    state.q = sample->sensors.q;
    state.qd = sample->sensors.qd;
    const biped3d::World world(params_, *terrain_, state);
    s.scene = biped3d::snapshot(world, sample->stance, terrain_half_width_);
    show_contacts(s.scene, sample->contacts);
    s.last_step = sample->step;
    s.result.time = sample->sensors.time;
    s.result.distance = sample->distance;
    s.result.torque_cost = sample->torque_cost;
    s.result.positive_work = sample->positive_work;
    s.time = sample->sensors.time;
    s.inputs = control::biped3d_inputs::read_inputs(sample->sensors, sample->stance);
    s.scene.distance = sample->distance;
    s.scene.torque_cost = sample->torque_cost;
    s.scene.torque_budget = config_.torque_budget;
    s.scene.time = sample->sensors.time;
    s.scene.status = "replay " + format_seconds(sample->sensors.time);
    if (ghost_trial_ && static_cast<std::size_t>(viewing_) < ghost_history_.size()) {
      const GhostSample3D& g = ghost_history_[static_cast<std::size_t>(viewing_)];
      s.ghost = ghost_scene(g);
      s.ghost_result = recorded_result(g, g.time);
    }
  } else {
    s.scene = live_scene();
    s.last_step = trial_->last_step();
    s.result = total_result();
    s.time = walker_time();
    s.inputs = control::biped3d_inputs::read_inputs(trial_->sensors(), trial_->stance());
    if (ghost_trial_) {
      s.ghost = live_ghost_scene();
      s.ghost_result = ghost_total_result();
    }
  }
  s.scene.controller_name = shown_name();
  s.history_size = history_.size();
  s.history_epoch = history_.epoch();
  s.terrain_seed = terrain_seed_;
  s.roughness = roughness_;
  s.pending_pushes = pushes_.pending();
  s.pushing = pushes_.acting();
  s.every_trial_pushes = pushes_.every_trial();
  if (drag_) {
    s.dragging = true;
    s.drag_point = trial_->world().point_motion(drag_->spec.body, drag_->point_in_body).position;
    s.drag_target = drag_->spec.target;
  }
  if (recording_) recording_->describe(s);
}

}  // namespace walklab::gui
