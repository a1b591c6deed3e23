// The 3D walker's live simulation (app/gui/simulation_thread3d, DESIGN.md § Threads), without
// Qt: exact 1 ms steps while paused, a weight posted from another thread reaching the next step,
// a reset, stopping while it runs flat out, and latest-wins snapshots read while it runs. Built
// into live_tests (and so the tsan preset): every test here should also be free of data races.
#include "app/gui/simulation_thread3d.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "control/biped3d_inputs.hpp"
#include "io/biped3d_json.hpp"
#include "io/controller_json.hpp"
#include "render/media.hpp"

namespace walklab::gui {
namespace {

namespace in3 = control::biped3d_inputs;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Sanitized builds step several times slower; the waits are generous, the runs short.
constexpr auto kWait = std::chrono::seconds(30);

SimulationThread3D::Setup make_setup(bool paused, double speed) {
  SimulationThread3D::Setup s;
  s.params = io::load_biped3d_params(std::string(WALKLAB_ASSET_DIR) + "/models/biped3d.json");
  s.controller =
      io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/3d-bootstrap.json");
  s.terrain_seed = 1;
  s.start_paused = paused;
  s.speed = speed;
  return s;
}

std::shared_ptr<const Snapshot3D> apply(SimulationThread3D& sim, Command3D c) {
  const std::uint64_t seq = sim.post(std::move(c));
  EXPECT_TRUE(sim.wait_applied(seq, kWait));
  return sim.snapshot();
}

double motor_difference(const biped3d::MotorCommand& a, const biped3d::MotorCommand& b) {
  double d = std::abs(a.hip_adduction - b.hip_adduction);
  for (int leg = 0; leg < 2; ++leg)
    d += std::abs(a.hip[leg] - b.hip[leg]) + std::abs(a.knee[leg] - b.knee[leg]) +
         std::abs(a.ankle[leg] - b.ankle[leg]);
  return d;
}

TEST(LiveSim3D, StartsWithTheThreeDimensionalWalkerStanding) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const auto s = sim.snapshot();
  EXPECT_EQ(s->controller.model, "3d");
  EXPECT_TRUE(s->paused);
  EXPECT_FALSE(s->finished);
  EXPECT_EQ(s->total_steps, 0u);
  EXPECT_DOUBLE_EQ(s->roughness, kLiveRoughness3d);
  EXPECT_FALSE(s->scene.shapes.empty());
  EXPECT_GT(s->scene.terrain.nx, 50);  // about 4 m either side of the hip at 0.1 m
  EXPECT_DOUBLE_EQ(s->scene.torque_budget, trial::kTorqueBudget3d);
}

TEST(LiveSim3D, RecordsTheLiveTrialToAVideoOfMovingFramesUntilStopped) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) /
                                     ("walklab_live3d_test_" + std::to_string(::getpid()) + ".avi");
  std::filesystem::remove(path);
  cmd::StartRecording3D start;
  start.path = path.string();
  start.width = 160;
  start.height = 120;
  start.fps = 20.0;
  start.camera = render::OrbitCamera{};  // a user's view: azimuth 0.8, 3.1 m, following the hip
  auto s = apply(sim, std::move(start));
  ASSERT_TRUE(s->recording) << s->message;
  EXPECT_EQ(s->recording_path, path.string());
  s = apply(sim, cmd::Step{500});  // 0.5 s: a frame every 0.05 s from t = 0
  EXPECT_GE(s->recorded_frames, 10);
  EXPECT_LE(s->recorded_frames, 11);
  s = apply(sim, cmd::StopRecording{});
  EXPECT_FALSE(s->recording);
  EXPECT_NE(s->message.find("recorded"), std::string::npos) << s->message;

  // Read back: the frames written, of the size asked, and they change as the walker moves.
  const std::vector<cv::Mat> frames = render::read_video(path);
  ASSERT_GE(frames.size(), 10u);
  EXPECT_EQ(frames.front().cols, 160);
  EXPECT_EQ(frames.front().rows, 120);
  cv::Mat diff;
  cv::absdiff(frames.front(), frames.back(), diff);
  EXPECT_GT(cv::norm(diff, cv::NORM_L1), 1000.0) << "the video does not show the walker moving";
  std::filesystem::remove(path);

  // A file that cannot be written is said as an error; nothing records.
  cmd::StartRecording3D bad;
  bad.path = "/nonexistent-folder/walk.mp4";
  s = apply(sim, std::move(bad));
  EXPECT_FALSE(s->recording);
  EXPECT_TRUE(s->message_is_error);
  EXPECT_NE(s->message.find("could not record"), std::string::npos) << s->message;
}

TEST(LiveSim3D, PausedStepAdvancesExactlyNSteps) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const double h = sim.params().time_step;
  ASSERT_DOUBLE_EQ(h, 0.001);
  std::this_thread::sleep_for(50ms);  // paused: the clock asks for nothing
  EXPECT_EQ(sim.snapshot()->total_steps, 0u);

  auto s = apply(sim, cmd::Step{37});
  EXPECT_EQ(s->total_steps, 37u);
  EXPECT_EQ(s->result.integration_steps, 37);
  EXPECT_NEAR(s->scene.time, 37 * h, 1e-9);
  EXPECT_TRUE(s->paused);

  s = apply(sim, cmd::Step{1});
  EXPECT_EQ(s->total_steps, 38u);
  std::this_thread::sleep_for(50ms);  // and it stays paused
  EXPECT_EQ(sim.snapshot()->total_steps, 38u);
  EXPECT_NEAR(sim.snapshot()->scene.time, 38 * h, 1e-9);
}

TEST(LiveSim3D, SetWeightFromAnotherThreadChangesTheNextStep) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const int n = in3::kUpperBodyNetwork, bias = in3::kBias;
  apply(sim, cmd::Step{100});
  const auto before = apply(sim, cmd::Step{1});
  const double old_bias = before->controller.networks[n].walk[bias];

  // The same 100 steps again (ODE steps are deterministic), then the edit from another thread.
  apply(sim, cmd::Reset{});
  const auto at100 = apply(sim, cmd::Step{100});
  const std::uint64_t revision = at100->controller_revision;
  std::thread poster([&] {
    const std::uint64_t seq = sim.post(cmd::SetWeight{n, bias, old_bias + 0.5});
    EXPECT_TRUE(sim.wait_applied(seq, kWait));
  });
  poster.join();
  EXPECT_EQ(sim.snapshot()->controller.networks[n].walk[bias], old_bias + 0.5);
  EXPECT_EQ(sim.snapshot()->controller_revision, revision + 1);
  EXPECT_EQ(sim.snapshot()->total_steps, at100->total_steps);  // the edit did not step
  EXPECT_NEAR(sim.snapshot()->scene.time, 0.1, 1e-9);
  const auto after = apply(sim, cmd::Step{1});
  EXPECT_GT(motor_difference(after->last_step.motor, before->last_step.motor), 1e-6);

  // Put back, the same step gives the same torques: it was the weight and nothing else.
  apply(sim, cmd::SetWeight{n, bias, old_bias});
  apply(sim, cmd::Reset{});
  apply(sim, cmd::Step{100});
  const auto again = apply(sim, cmd::Step{1});
  EXPECT_EQ(motor_difference(again->last_step.motor, before->last_step.motor), 0.0);

  // A link outside the controller, or a 2D controller, changes nothing.
  const auto kept = apply(sim, cmd::SetLink{n, control::kMaxInputs + 3, false});
  EXPECT_EQ(kept->controller_revision, again->controller_revision);
  control::Controller flat = again->controller;
  flat.model = "2d";
  const auto refused = apply(sim, cmd::SetController{flat});
  EXPECT_EQ(refused->controller.model, "3d");
  EXPECT_TRUE(refused->message_is_error);
}

TEST(LiveSim3D, SetLinkPrunesTheLinkInTheTrial) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const int n = in3::kUpperBodyNetwork, i = in3::kBodyRollAngle;
  const bool was = sim.snapshot()->controller.networks[n].mask[i];
  const auto s = apply(sim, cmd::SetLink{n, i, !was});
  EXPECT_EQ(s->controller.networks[n].mask[i], !was);
}

TEST(LiveSim3D, ResetClearsTheTrial) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const auto stepped = apply(sim, cmd::Step{250});
  ASSERT_NEAR(stepped->scene.time, 0.25, 1e-9);
  const auto reset = apply(sim, cmd::Reset{});
  EXPECT_EQ(reset->trial_revision, stepped->trial_revision + 1);
  EXPECT_DOUBLE_EQ(reset->scene.time, 0.0);
  EXPECT_DOUBLE_EQ(reset->result.time, 0.0);
  EXPECT_EQ(reset->result.integration_steps, 0);
  EXPECT_DOUBLE_EQ(reset->result.torque_cost, 0.0);
  EXPECT_FALSE(reset->finished);
  EXPECT_EQ(reset->total_steps, 250u);  // steps since the thread started: not cleared

  // A new terrain: seed and r as asked, the walker standing again on it.
  const auto terrain = apply(sim, cmd::NewTerrain{7, 0.01});
  EXPECT_EQ(terrain->terrain_seed, 7u);
  EXPECT_DOUBLE_EQ(terrain->roughness, 0.01);
  EXPECT_EQ(terrain->trial_revision, reset->trial_revision + 1);
  EXPECT_DOUBLE_EQ(terrain->scene.time, 0.0);
}

// The mouse spring: grabbing the torso at its centre and pulling it 0.15 m to the walker's left
// (about 95 N, two thirds of its weight) moves the hip left of the same trial left alone; the
// snapshot shows the grabbed point following the torso and the target; letting go ends the
// pull. A repeat of the same grab moves only the target (the point stays where it is on the
// body). (A pull harder than the walker's weight lifts it: the trial ends in flight.)
TEST(LiveSim3D, MouseSpringPullsTheGrabbedPointTowardsTheTarget) {
  SimulationThread3D pulled(make_setup(/*paused=*/true, 1.0)), alone(make_setup(/*paused=*/true, 1.0));
  const auto start = pulled.snapshot();
  const biped3d::Vec3 centre = start->scene.shapes[biped3d::kTorso].centre;
  cmd::SetDrag3D drag;
  drag.body = biped3d::kTorso;
  drag.grab = centre;
  drag.target = centre + biped3d::Vec3(0.0, 0.15, 0.0);
  auto s = apply(pulled, drag);
  EXPECT_TRUE(s->dragging);
  EXPECT_LT((s->drag_point - centre).norm(), 1e-9);
  EXPECT_LT((s->drag_target - drag.target).norm(), 1e-12);
  s = apply(pulled, cmd::Step{200});
  const auto a = apply(alone, cmd::Step{200});
  EXPECT_FALSE(s->scene.fell) << s->scene.status;
  EXPECT_GT(s->scene.hip.y() - a->scene.hip.y(), 0.02) << s->scene.hip.y() << " vs " << a->scene.hip.y();
  // The grabbed point moved with the torso: it is the torso's centre now.
  const biped3d::Vec3 centre_now = s->scene.shapes[biped3d::kTorso].centre;
  EXPECT_LT((s->drag_point - centre_now).norm(), 1e-9);
  // The same grab again with a new target keeps the point on the body.
  drag.target = centre_now + biped3d::Vec3(0.0, -0.2, 0.0);
  s = apply(pulled, drag);
  EXPECT_LT((s->drag_point - centre_now).norm(), 1e-9);
  EXPECT_LT((s->drag_target - drag.target).norm(), 1e-12);
  s = apply(pulled, cmd::ClearDrag{});
  EXPECT_FALSE(s->dragging);
  // A body that does not exist changes nothing.
  drag.body = biped3d::kBodies;
  s = apply(pulled, drag);
  EXPECT_FALSE(s->dragging);
}

// A push to the walker's left (+y) moves its hip left of where the same trial goes unpushed;
// it acts for its duration and then goes. A push waiting for the swing leg's touchdown acts
// only once that foot lands.
TEST(LiveSim3D, SidewaysPushMovesTheHipSidewaysForItsDuration) {
  SimulationThread3D pushed(make_setup(/*paused=*/true, 1.0)), alone(make_setup(/*paused=*/true, 1.0));
  cmd::Push3D push;
  push.force = biped3d::Vec3(0.0, 150.0, 0.0);
  push.duration = 0.1;
  auto s = apply(pushed, push);
  EXPECT_EQ(s->pending_pushes, 1);
  s = apply(pushed, cmd::Step{50});
  EXPECT_TRUE(s->pushing);
  EXPECT_EQ(s->pending_pushes, 1);
  // The scene draws it where it acts, at the torso, as long as it acts.
  ASSERT_EQ(s->scene.pushes.size(), 1u);
  EXPECT_EQ(s->scene.pushes[0].force, push.force);
  EXPECT_EQ(s->scene.pushes[0].point, s->scene.shapes[biped3d::kTorso].centre);
  s = apply(pushed, cmd::Step{150});
  EXPECT_FALSE(s->pushing);
  EXPECT_TRUE(s->scene.pushes.empty());
  EXPECT_EQ(s->pending_pushes, 0);
  // The record says when it pushed and how hard: 150 N while it acted, none before or after.
  std::uint64_t epoch = 0;
  const std::vector<widgets::SimSample3D> samples = pushed.history().read(0, pushed.history().epoch(), &epoch);
  ASSERT_GT(samples.size(), 15u);
  EXPECT_EQ(samples.front().external_force, 0.0);
  EXPECT_NEAR(samples[5].external_force, 150.0, 1e-9) << "at " << samples[5].sensors.time << " s";
  EXPECT_EQ(samples.back().external_force, 0.0) << "at " << samples.back().sensors.time << " s";
  // A push shorter than the sample interval, between two samples, is in the next one.
  SimulationThread3D brief(make_setup(/*paused=*/true, 1.0));
  apply(brief, cmd::Step{3});
  cmd::Push3D jab = push;
  jab.duration = 0.004;
  apply(brief, jab);
  apply(brief, cmd::Step{17});  // to 20 ms: samples at 10 and 20 ms
  const std::vector<widgets::SimSample3D> after = brief.history().read(0, brief.history().epoch(), &epoch);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_NEAR(after[1].external_force, 150.0, 1e-9);
  EXPECT_EQ(after[2].external_force, 0.0);
  const auto a = apply(alone, cmd::Step{200});
  EXPECT_NEAR(s->scene.time, a->scene.time, 1e-12);
  // 150 N for 0.1 s on a walker of about 15 kg: about 1 m/s sideways at the end of the push.
  EXPECT_GT(s->scene.hip.y() - a->scene.hip.y(), 0.02) << s->scene.hip.y() << " vs " << a->scene.hip.y();

  SimulationThread3D waiting(make_setup(/*paused=*/true, 1.0));
  const int swing = 1 - waiting.snapshot()->scene.stance;
  push.trigger_leg = swing;
  s = apply(waiting, push);
  bool acted = false, waited = false;
  for (int i = 0; i < 100 && !acted; ++i) {
    s = apply(waiting, cmd::Step{10});
    if (s->pushing) {
      acted = true;
    } else if (s->pending_pushes == 1) {
      waited = true;
    }
  }
  EXPECT_TRUE(waited);
  EXPECT_TRUE(acted) << "no touchdown of leg " << swing << " in 1 s";
}

// The telemetry's record: the start, then a sample every 10 ms of simulated time, each with the
// sensors and costs of its moment; a new trial starts a new record (epoch).
TEST(LiveSim3D, RecordsASampleEveryTenMillisecondsAndStartsOverWithATrial) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const History3D& history = sim.history();
  const std::uint64_t first_epoch = history.epoch();
  EXPECT_EQ(history.size(), 1u);
  const auto s = apply(sim, cmd::Step{100});
  ASSERT_EQ(history.size(), 11u);
  std::uint64_t epoch = 0;
  const std::vector<widgets::SimSample3D> samples = history.read(0, first_epoch, &epoch);
  ASSERT_EQ(samples.size(), 11u);
  for (std::size_t i = 0; i < samples.size(); ++i)
    EXPECT_NEAR(samples[i].sensors.time, 0.01 * static_cast<double>(i), 1e-9);
  EXPECT_EQ(samples.back().torque_cost, s->result.torque_cost);
  EXPECT_GT(samples.back().torque_cost, samples[1].torque_cost);
  EXPECT_NE(samples.back().sensors.q[biped3d::kRightKnee], samples.front().sensors.q[biped3d::kRightKnee]);

  apply(sim, cmd::Reset{});
  EXPECT_NE(history.epoch(), first_epoch);
  EXPECT_EQ(history.size(), 1u);
  EXPECT_TRUE(history.read(0, first_epoch, &epoch).empty());  // a reader of the old trial starts over
}

// Scrubbing the 3D history: Seek shows a recorded moment (the walker where it was then, and
// its contact forces) and the live trial waits; Live returns to it; Branch goes on from the
// moment, its clock and costs continued, the later samples gone, the moment's contact forces
// drawn until its first step.
TEST(LiveSim3D, SeekShowsARecordedMomentAndBranchGoesOnFromIt) {
  SimulationThread3D sim(make_setup(/*paused=*/true, 1.0));
  const auto live = apply(sim, cmd::Step{300});
  ASSERT_EQ(live->history_size, 31u);
  const widgets::SimSample3D moment = *sim.history().at(10);
  // The walker stands on its soles at 0.1 s: the moment's contacts as the trial had them.
  const auto expect_moment_contacts = [&moment](const biped3d::Scene3D& scene) {
    int touching = 0;
    for (int i = 0; i < biped3d::kContactSpheres; ++i) {
      EXPECT_EQ(scene.contacts[i].touching, moment.contacts[i].touching) << i;
      EXPECT_EQ(scene.contacts[i].force, moment.contacts[i].force.cast<double>()) << i;
      EXPECT_EQ(scene.contacts[i].point, moment.contacts[i].point.cast<double>()) << i;
      touching += scene.contacts[i].touching;
    }
    EXPECT_GT(touching, 0);
  };
  double weight_borne = 0.0;
  for (const widgets::ContactMoment3D& c : moment.contacts) weight_borne += c.force.z();
  EXPECT_GT(weight_borne, 20.0);  // [N] the ground pushes on the landing walker then

  auto s = apply(sim, cmd::Seek{10});
  EXPECT_EQ(s->viewing, 10);
  EXPECT_TRUE(s->paused);
  EXPECT_NEAR(s->time, 0.10, 1e-9);
  EXPECT_NEAR(s->result.torque_cost, moment.torque_cost, 1e-12);
  EXPECT_NEAR(s->scene.hip.x(), moment.sensors.q[biped3d::kHipX], 1e-6);
  EXPECT_NEAR(s->scene.hip.z(), moment.sensors.q[biped3d::kHipZ], 1e-6);
  expect_moment_contacts(s->scene);
  EXPECT_EQ(s->total_steps, live->total_steps);  // the live trial waited

  s = apply(sim, cmd::Live{});
  EXPECT_EQ(s->viewing, -1);
  EXPECT_NEAR(s->time, 0.30, 1e-9);
  EXPECT_NEAR(s->scene.hip.x(), live->scene.hip.x(), 1e-12);

  s = apply(sim, cmd::Branch{10});
  EXPECT_EQ(s->viewing, -1);
  EXPECT_EQ(s->history_size, 11u);
  EXPECT_NEAR(s->time, 0.10, 1e-9);
  EXPECT_NEAR(s->result.torque_cost, moment.torque_cost, 1e-12);
  EXPECT_NEAR(s->scene.hip.x(), moment.sensors.q[biped3d::kHipX], 1e-6);
  expect_moment_contacts(s->scene);
  s = apply(sim, cmd::Step{1});  // the branch's own contacts from its first step on
  double borne = 0.0;
  for (const biped3d::SceneContact& c : s->scene.contacts) borne += c.force.z();
  EXPECT_NE(s->scene.contacts[0].force, moment.contacts[0].force.cast<double>());
  EXPECT_GT(borne, 20.0);
  s = apply(sim, cmd::Step{49});
  EXPECT_NEAR(s->time, 0.15, 1e-9);
  EXPECT_EQ(s->history_size, 16u);
  EXPECT_GT(s->result.torque_cost, moment.torque_cost);
  const widgets::SimSample3D after = *sim.history().at(15);
  EXPECT_NEAR(after.sensors.time, 0.15, 1e-9);
}

// A ghost of the walker itself walks with it, in step, and feels none of its pushes; a replay
// shows the ghost where it was, a branch takes it back there, and No ghost takes it away. Of
// the other model, it is refused.
TEST(LiveSim3D, AGhostWalksUnpushedInStepAndABranchTakesItBack) {
  const SimulationThread3D::Setup setup = make_setup(/*paused=*/true, 1.0);
  SimulationThread3D sim(setup);
  auto s = apply(sim, cmd::SetGhost{setup.controller, "reference"});
  ASSERT_TRUE(s->ghost.has_value());
  s = apply(sim, cmd::Step{300});  // 0.3 s
  EXPECT_EQ(s->ghost->controller_name, "reference");
  EXPECT_EQ(s->ghost->hip, s->scene.hip);  // the same walker, unpushed so far: the same place
  const biped3d::Vec3 ghost_at = s->ghost->hip;
  cmd::Push3D push;  // 150 N to the walker's left for 0.1 s
  push.force = biped3d::Vec3(0.0, 150.0, 0.0);
  push.duration = 0.1;
  apply(sim, push);
  s = apply(sim, cmd::Step{200});
  EXPECT_GT(s->scene.hip.y() - s->ghost->hip.y(), 0.005);  // the walker moved left, the ghost did not
  ASSERT_TRUE(s->ghost_result.has_value());
  EXPECT_NEAR(s->ghost_result->time, 0.5, 1e-9);
  EXPECT_GT(s->ghost_result->torque_cost, 0.0);
  s = apply(sim, cmd::Seek{30});
  ASSERT_TRUE(s->ghost.has_value());
  EXPECT_NEAR((s->ghost->hip - ghost_at).norm(), 0.0, 1e-6);
  s = apply(sim, cmd::Branch{30});
  EXPECT_NEAR((s->ghost->hip - ghost_at).norm(), 0.0, 1e-6);
  EXPECT_NEAR((s->scene.hip - ghost_at).norm(), 0.0, 1e-6);
  s = apply(sim, cmd::Step{100});  // both go on from the same moment, unpushed
  EXPECT_GT((s->ghost->hip - ghost_at).norm(), 1e-3);
  EXPECT_NEAR((s->ghost->hip - s->scene.hip).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s->ghost_result->time, 0.4, 1e-9);
  EXPECT_NEAR(s->ghost_result->torque_cost, s->result.torque_cost, 1e-9);
  const auto before = s;
  s = apply(sim, cmd::SetGhost{});
  EXPECT_FALSE(s->ghost.has_value());
  EXPECT_EQ(s->time, before->time);
  s = apply(sim, cmd::SetGhost{io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/sil.json"), ""});
  EXPECT_FALSE(s->ghost.has_value());
  EXPECT_TRUE(s->message_is_error) << s->message;
}

// The walker pushed over, its ghost walks on to where its own trial goes, on the ghost's clock.
TEST(LiveSim3D, AGhostWalksOnAfterTheWalkerFalls) {
  SimulationThread3D::Setup setup = make_setup(/*paused=*/true, 1.0);
  setup.auto_restart = false;
  SimulationThread3D sim(setup);
  apply(sim, cmd::SetGhost{setup.controller, "unpushed"});
  cmd::Push3D shove;  // 400 N to the left for 0.3 s: over it goes
  shove.force = biped3d::Vec3(0.0, 400.0, 0.0);
  shove.duration = 0.3;
  apply(sim, shove);
  const auto s = apply(sim, cmd::Step{1500});  // 1.5 s
  ASSERT_TRUE(s->finished);
  EXPECT_EQ(s->result.end, trial::TrialEnd::kFell);
  EXPECT_EQ(s->time, s->result.time);  // the walker's clock stopped where it fell
  EXPECT_EQ(s->scene.time, s->result.time);
  EXPECT_LT(s->time, 1.4);
  ASSERT_TRUE(s->ghost_result.has_value());
  EXPECT_EQ(s->ghost_result->end, trial::TrialEnd::kRunning);
  EXPECT_NEAR(s->ghost_result->time, 1.5, 1e-6);
  EXPECT_NE(s->message.find("; the ghost walks on"), std::string::npos) << s->message;
}

// A branch goes on with what its trial has left: the budget not yet spent (and the time cap
// less the time walked), not a fresh one, so that the whole walk's cost stops at the budget.
TEST(LiveSim3D, ABranchSpendsOnlyWhatItsTrialHadLeft) {
  SimulationThread3D::Setup setup = make_setup(/*paused=*/true, 1.0);
  trial::TrialConfig rules = trial::default_trial_config_3d();
  setup.config = rules;
  setup.auto_restart = false;
  SimulationThread3D sim(std::move(setup));
  apply(sim, cmd::Step{300});
  const widgets::SimSample3D moment = *sim.history().at(20);
  ASSERT_GT(moment.torque_cost, 1.0);
  // A budget that the branch spends within a few tenths of a second: the rest after 0.2 s.
  trial::TrialConfig tight = rules;
  tight.torque_budget = moment.torque_cost + 5.0;
  SimulationThread3D::Setup again = make_setup(/*paused=*/true, 1.0);
  again.config = tight;
  again.auto_restart = false;
  SimulationThread3D branched(std::move(again));
  apply(branched, cmd::Step{300});
  ASSERT_NEAR(branched.history().at(20)->torque_cost, moment.torque_cost, 1e-9);  // the same walk
  // The overlay shows the whole walk's budget and its cost so far, not the branch's rest as its
  // total (it read "30 left of 515" where 515 were left of 1000).
  auto s = apply(branched, cmd::Branch{20});
  EXPECT_EQ(s->scene.torque_budget, tight.torque_budget);
  EXPECT_NEAR(s->scene.torque_cost, moment.torque_cost, 1e-9);
  s = apply(branched, cmd::Step{2000});
  ASSERT_TRUE(s->finished);
  EXPECT_EQ(s->result.end, trial::TrialEnd::kBudgetSpent);
  EXPECT_NEAR(s->result.torque_cost, tight.torque_budget, 0.5);  // the whole walk's, not 5 + a fresh budget
  EXPECT_EQ(s->scene.torque_budget, tight.torque_budget);
}

TEST(LiveSim3D, DestroyingWhileRunningJoinsPromptly) {
  auto sim = std::make_unique<SimulationThread3D>(make_setup(/*paused=*/false, /*speed=*/0.0));
  ASSERT_TRUE(sim->wait_steps(0, 50, kWait));
  const auto t0 = Clock::now();
  sim.reset();
  EXPECT_LT(Clock::now() - t0, 1s);
}

TEST(LiveSim3D, SnapshotsReadFromAnotherThreadAtMaxSpeedHaveMonotonicTime) {
  auto setup = make_setup(/*paused=*/false, /*speed=*/0.0);
  setup.auto_restart = false;  // one trial: its time only grows
  SimulationThread3D sim(std::move(setup));
  std::atomic<int> regressions{0}, reads{0};
  std::atomic<bool> stop{false};
  std::uint64_t last_steps_seen = 0;
  std::thread reader([&] {
    double last_time = -1.0;
    std::uint64_t last_steps = 0;
    while (!stop.load()) {
      const auto s = sim.snapshot();
      if (s->scene.time < last_time || s->total_steps < last_steps) ++regressions;
      if (std::abs(s->scene.time - s->result.time) > 1e-12) ++regressions;  // one moment
      last_time = s->scene.time;
      last_steps = s->total_steps;
      ++reads;
      std::this_thread::yield();
    }
    last_steps_seen = last_steps;
  });
  std::this_thread::sleep_for(400ms);
  stop.store(true);
  reader.join();
  EXPECT_EQ(regressions.load(), 0);
  EXPECT_GT(reads.load(), 10);
  EXPECT_GT(last_steps_seen, 0u);
  EXPECT_FALSE(sim.snapshot()->paused);
}

TEST(LiveSim3D, RunsAtRequestedSpeed) {
  SimulationThread3D sim(make_setup(/*paused=*/false, /*speed=*/0.5));
  const auto s0 = sim.snapshot();
  std::this_thread::sleep_for(400ms);
  const auto s1 = sim.snapshot();
  // About 0.2 s simulated; generous bounds for a loaded or sanitized machine.
  const double simulated = s1->scene.time - s0->scene.time;
  if (!s1->finished) {
    EXPECT_GT(simulated, 0.02);
    EXPECT_LT(simulated, 0.3);
  }
}

}  // namespace
}  // namespace walklab::gui
