// The desktop application's live simulation (app/gui/simulation_thread, DESIGN.md § Threads),
// without Qt: commands posted from several threads while the simulation thread steps, exact
// stepping while paused, latest-wins snapshots read while it runs flat out, history cleared by a
// reset, and stopping while it runs. Built into the tsan preset: every test here should also be
// free of data races.
#include "app/gui/simulation_thread.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <unistd.h>

#include "control/biped2d_inputs.hpp"
#include "io/biped2d_json.hpp"
#include "io/controller_json.hpp"
#include "render/media.hpp"

namespace walklab::gui {
namespace {

namespace in = control::biped2d_inputs;
using biped2d::Vec2;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Sanitized builds step several times slower; the waits are generous, the runs short.
constexpr auto kWait = std::chrono::seconds(30);

SimulationThread::Setup make_setup(bool paused, double speed) {
  SimulationThread::Setup s;
  s.params = io::load_biped2d_params(std::string(WALKLAB_ASSET_DIR) + "/models/biped2d.json");
  // The seed-1 ES LPD winner (lpd.json until session 10): t_init 0, so walking weights act from
  // the first step; a fixed file, whatever lpd.json becomes.
  const std::filesystem::path walker = std::filesystem::path(WALKLAB_ASSET_DIR) / "runs" / "lpd-s1" / "winner.json";
  s.controller = io::load_controller(walker);
  s.terrain_seed = 2;
  s.roughness = 1.0;
  s.start_paused = paused;
  s.speed = speed;
  return s;
}

double step_size(const SimulationThread& sim) {
  return sim.params().time_step;
}

// Waits (polling the snapshot) until `pred(snapshot)` holds or `timeout` passes.
template <class Pred>
std::shared_ptr<const Snapshot> wait_for(const SimulationThread& sim, Pred pred,
                                         std::chrono::milliseconds timeout = kWait) {
  const auto end = Clock::now() + timeout;
  auto s = sim.snapshot();
  while (!pred(*s) && Clock::now() < end) {
    std::this_thread::sleep_for(2ms);
    s = sim.snapshot();
  }
  return s;
}

// A weight the default (LPD) controller has pruned: changing it leaves the walk alone, so
// commands can be posted flat out while the walker keeps walking.
constexpr int kUnusedInput = in::kDoubleStance;

TEST(LiveSim, CommandsFromSeveralThreadsWhileSteppingAreAllAppliedInOrder) {
  SimulationThread sim(make_setup(/*paused=*/false, /*speed=*/0.0));  // as fast as it can
  ASSERT_FALSE(sim.snapshot()->controller.networks[0].mask[kUnusedInput]);
  const std::uint64_t revision0 = sim.snapshot()->controller_revision;
  ASSERT_EQ(sim.snapshot()->applied_seq, 0u);

  constexpr int kThreads = 4, kPerThread = 150;
  constexpr int kSharedNetwork = 5;
  // Per thread: the (sequence number, value) of each command it posted to the shared cell.
  std::vector<std::vector<std::pair<std::uint64_t, double>>> shared_posts(kThreads);
  std::vector<std::vector<std::uint64_t>> seqs(kThreads);
  std::atomic<bool> go{false}, posting_done{false};
  std::atomic<int> inconsistent{0}, regressions{0}, observed{0};

  // Every command is a SetWeight (one controller revision each), applied in sequence order: any
  // snapshot's revision is then exactly the first revision plus its applied_seq.
  std::thread monitor([&] {
    std::uint64_t last_seq = 0;
    const auto give_up = Clock::now() + kWait;
    while (Clock::now() < give_up) {
      const auto s = sim.snapshot();
      if (s->controller_revision != revision0 + s->applied_seq) ++inconsistent;
      if (s->applied_seq < last_seq) ++regressions;
      if (s->applied_seq != last_seq) ++observed;
      last_seq = s->applied_seq;
      if (posting_done.load() && last_seq >= kThreads * 2 * kPerThread) break;
      std::this_thread::yield();
    }
  });
  std::vector<std::thread> posters;
  for (int t = 0; t < kThreads; ++t)
    posters.emplace_back([&, t] {
      while (!go.load()) std::this_thread::yield();
      for (int k = 0; k < kPerThread; ++k) {
        // Its own cell (network t), then the cell every thread writes.
        seqs[t].push_back(sim.post(cmd::SetWeight{t, kUnusedInput, 1000.0 * t + k}));
        const double v = 1e6 + 1000.0 * t + k;
        const std::uint64_t seq = sim.post(cmd::SetWeight{kSharedNetwork, kUnusedInput, v});
        seqs[t].push_back(seq);
        shared_posts[t].emplace_back(seq, v);
        if (k % 16 == 0) std::this_thread::sleep_for(100us);  // spread over several batches
      }
    });
  go.store(true);
  for (auto& p : posters) p.join();
  posting_done.store(true);
  monitor.join();  // once every command shows as applied (or after kWait)

  // Sequence numbers: increasing per thread, and together exactly 1..N.
  std::vector<std::uint64_t> all;
  for (const auto& s : seqs) {
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    all.insert(all.end(), s.begin(), s.end());
  }
  std::sort(all.begin(), all.end());
  const std::uint64_t n = kThreads * 2 * kPerThread;
  ASSERT_EQ(all.size(), n);
  for (std::uint64_t i = 0; i < n; ++i) ASSERT_EQ(all[i], i + 1);

  ASSERT_TRUE(sim.wait_applied(n, kWait));
  const auto s = sim.snapshot();
  EXPECT_EQ(s->applied_seq, n);
  EXPECT_EQ(s->controller_revision, revision0 + n);
  EXPECT_EQ(inconsistent.load(), 0);
  EXPECT_EQ(regressions.load(), 0);
  EXPECT_GT(observed.load(), 0);
  // Each thread's own cell holds its last value; the shared cell the value of the newest command.
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(s->controller.networks[t].walk[kUnusedInput], 1000.0 * t + kPerThread - 1);
  std::pair<std::uint64_t, double> newest{0, 0.0};
  for (const auto& posts : shared_posts)
    for (const auto& p : posts) newest = std::max(newest, p);
  EXPECT_EQ(s->controller.networks[kSharedNetwork].walk[kUnusedInput], newest.second);
  // The walker kept stepping while the commands arrived.
  EXPECT_GT(s->total_steps, 0u);
}

TEST(LiveSim, SetWeightPostedFromAnotherThreadReachesTheNextStepsTorque) {
  SimulationThread sim(make_setup(/*paused=*/true, 1.0));
  const control::Controller c = sim.snapshot()->controller;
  const int net = in::kStanceKneeNetwork;
  const double bias = c.networks[net].walk[in::kBias];
  ASSERT_TRUE(c.networks[net].mask[in::kBias]);
  ASSERT_EQ(c.t_init, 0.0);  // the walk weights act from the first step

  // One step with the controller as loaded: the stance knee's torque.
  const auto step_with = [&](double weight) {
    std::uint64_t last = 0;
    std::thread poster([&] {
      sim.post(cmd::Reset{});
      sim.post(cmd::SetWeight{net, in::kBias, weight});
      last = sim.post(cmd::Step{1});
    });
    poster.join();
    EXPECT_TRUE(sim.wait_applied(last, kWait));
    const auto s = sim.snapshot();
    EXPECT_EQ(s->state.time, step_size(sim));
    EXPECT_EQ(s->controller.networks[net].walk[in::kBias], weight);
    return s->last_step.applied.knee[s->scene.stance];
  };
  const double base = step_with(bias);
  const double delta = 25.0;  // [N m]: the bias input is 1
  const double pushed = step_with(bias + delta);
  EXPECT_NEAR(pushed - base, delta, 0.1 * delta);
  // Back to the loaded weight: the same torque to the last bit (the trial is deterministic).
  EXPECT_EQ(step_with(bias), base);
}

TEST(LiveSim, PausedStepAdvancesExactlyThatManyIntegrationSteps) {
  {
    SimulationThread sim(make_setup(/*paused=*/true, 1.0));
    const double h = step_size(sim);
    EXPECT_EQ(sim.snapshot()->total_steps, 0u);
    const std::uint64_t seq = sim.post(cmd::Step{25});
    ASSERT_TRUE(sim.wait_applied(seq, kWait));
    const auto s = sim.snapshot();
    EXPECT_EQ(s->total_steps, 25u);
    EXPECT_EQ(s->result.integration_steps, 25);
    EXPECT_NEAR(s->state.time, 25 * h, 1e-12);
    EXPECT_TRUE(s->paused);
    std::this_thread::sleep_for(60ms);  // paused: nothing more
    EXPECT_EQ(sim.snapshot()->total_steps, 25u);
  }
  {
    // Running in real time, paused from another thread, then stepped from three at once.
    SimulationThread sim(make_setup(/*paused=*/false, 1.0));
    const double h = step_size(sim);
    ASSERT_TRUE(sim.wait_steps(0, 50, kWait));
    std::uint64_t pause_seq = 0;
    std::thread([&] { pause_seq = sim.post(cmd::Pause{true}); }).join();
    ASSERT_TRUE(sim.wait_applied(pause_seq, kWait));
    const auto s0 = sim.snapshot();
    ASSERT_TRUE(s0->paused);
    ASSERT_FALSE(s0->finished);
    std::this_thread::sleep_for(60ms);
    ASSERT_EQ(sim.snapshot()->total_steps, s0->total_steps);

    constexpr int kThreads = 3, kPosts = 3, kSteps = 7;
    std::atomic<std::uint64_t> last{0};
    std::vector<std::thread> posters;
    for (int t = 0; t < kThreads; ++t)
      posters.emplace_back([&] {
        for (int k = 0; k < kPosts; ++k) {
          const std::uint64_t seq = sim.post(cmd::Step{kSteps});
          std::uint64_t prev = last.load();
          while (seq > prev && !last.compare_exchange_weak(prev, seq)) {
          }
        }
      });
    for (auto& p : posters) p.join();
    ASSERT_TRUE(sim.wait_applied(last.load(), kWait));
    const auto s1 = sim.snapshot();
    const int n = kThreads * kPosts * kSteps;
    EXPECT_EQ(s1->total_steps, s0->total_steps + n);
    EXPECT_EQ(s1->result.integration_steps, s0->result.integration_steps + n);
    EXPECT_NEAR(s1->state.time - s0->state.time, n * h, 1e-9);
    EXPECT_TRUE(s1->paused);
    std::this_thread::sleep_for(60ms);
    EXPECT_EQ(sim.snapshot()->total_steps, s1->total_steps);
  }
}

TEST(LiveSim, SnapshotAndHistoryReadersSeeMonotonicTimeAtMaxSpeed) {
  SimulationThread sim(make_setup(/*paused=*/false, /*speed=*/0.0));
  const double h = step_size(sim);
  std::atomic<bool> stop{false};
  std::atomic<int> failures{0};
  std::atomic<long long> reads{0}, distinct{0}, samples_read{0};

  const auto fail = [&] { ++failures; };
  std::vector<std::thread> threads;
  for (int r = 0; r < 2; ++r)
    threads.emplace_back([&] {
      std::shared_ptr<const Snapshot> last = sim.snapshot();
      while (!stop.load()) {
        const auto s = sim.snapshot();
        ++reads;
        if (s == last) continue;
        ++distinct;
        // Later snapshots never go back, and each one is one moment, not a mix of two.
        if (s->state.time < last->state.time || s->total_steps < last->total_steps ||
            s->applied_seq < last->applied_seq || s->history_size < last->history_size)
          fail();
        if (std::abs(s->state.time - static_cast<double>(s->total_steps) * h) > 1e-6) fail();
        if (s->result.time != s->state.time || s->scene.time != s->state.time) fail();
        if (s->result.integration_steps != static_cast<long long>(s->total_steps)) fail();
        last = s;
      }
    });
  // The history, read incrementally as the GUI's plots do.
  threads.emplace_back([&] {
    std::uint64_t epoch = sim.history().epoch();
    std::size_t have = 0;
    double last_time = -1.0;
    while (!stop.load()) {
      std::uint64_t now_epoch = 0;
      const auto samples = sim.history().read(have, epoch, &now_epoch);
      if (now_epoch != epoch) fail();  // nothing here clears it
      for (const widgets::SimSample& sample : samples) {
        if (sample.state.time <= last_time) fail();
        if (last_time >= 0.0 && sample.state.time - last_time > History::kSampleInterval + 1.5 * h)
          fail();
        last_time = sample.state.time;
      }
      have += samples.size();
      samples_read += static_cast<long long>(samples.size());
      std::this_thread::sleep_for(1ms);
    }
  });
  // Commands arrive meanwhile (speed and a pruned weight: the walk itself is not changed).
  threads.emplace_back([&] {
    for (int k = 0; !stop.load(); ++k) {
      if (k % 2) sim.post(cmd::SetSpeed{0.0});
      else sim.post(cmd::SetWeight{0, kUnusedInput, double(k)});
      std::this_thread::sleep_for(1ms);
    }
  });

  // Run until the trial has gone 0.5 s of simulated time (or ended), at least 0.3 s of wall time.
  const auto start = Clock::now();
  const auto s = wait_for(sim, [&](const Snapshot& s) {
    return (s.state.time >= 0.5 || s.finished) && Clock::now() - start >= 300ms;
  });
  stop.store(true);
  for (auto& t : threads) t.join();
  EXPECT_TRUE(s->state.time >= 0.5 || s->finished) << "time " << s->state.time;
  EXPECT_EQ(failures.load(), 0);
  EXPECT_GT(distinct.load(), 5);
  EXPECT_GT(samples_read.load(), 10);
  EXPECT_FALSE(s->diverged);
}

TEST(LiveSim, ResetAndNewTerrainClearTheHistory) {
  SimulationThread sim(make_setup(/*paused=*/false, /*speed=*/0.0));
  const double h = step_size(sim);
  auto s0 = wait_for(sim, [](const Snapshot& s) { return s.history_size > 20 || s.finished; });
  ASSERT_GT(s0->history_size, 20u);
  const std::uint64_t epoch0 = s0->history_epoch;

  // A reset while it runs: a new epoch, and the history is the new trial's alone.
  std::uint64_t seq = sim.post(cmd::Reset{});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  auto s1 = sim.snapshot();
  EXPECT_EQ(s1->trial_revision, s0->trial_revision + 1);
  EXPECT_GT(s1->history_epoch, epoch0);
  EXPECT_LE(static_cast<double>(s1->history_size), s1->state.time / History::kSampleInterval + 1.5);
  std::uint64_t epoch_out = 0;
  EXPECT_TRUE(sim.history().read(0, epoch0, &epoch_out).empty());
  EXPECT_GE(epoch_out, s1->history_epoch);
  ASSERT_TRUE(sim.history().at(0).has_value());
  EXPECT_EQ(sim.history().at(0)->state.time, 0.0);
  // Sample k is at k sample intervals (not one after the first step).
  ASSERT_TRUE(sim.history().at(1).has_value());
  EXPECT_NEAR(sim.history().at(1)->state.time, History::kSampleInterval, 0.6 * h);

  // Paused, some way in: a reset leaves the first sample alone, at time 0.
  seq = sim.post(cmd::Pause{true});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  seq = sim.post(cmd::Step{600});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto paused = sim.snapshot();
  ASSERT_GT(paused->history_size, 5u);
  const std::uint64_t steps = paused->total_steps;
  seq = sim.post(cmd::Reset{});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  auto s2 = sim.snapshot();
  EXPECT_EQ(s2->history_size, 1u);
  EXPECT_EQ(sim.history().size(), 1u);
  EXPECT_EQ(s2->state.time, 0.0);
  EXPECT_EQ(s2->total_steps, steps);  // counts since the thread started
  EXPECT_GT(s2->history_epoch, paused->history_epoch);
  EXPECT_TRUE(s2->paused);

  // A new terrain: the same, on other ground.
  seq = sim.post(cmd::Step{600});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto before = sim.snapshot();
  ASSERT_GT(before->history_size, 5u);
  seq = sim.post(cmd::NewTerrain{7, 0.5});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  auto s3 = sim.snapshot();
  EXPECT_EQ(s3->terrain_seed, 7u);
  EXPECT_EQ(s3->roughness, 0.5);
  EXPECT_EQ(s3->history_size, 1u);
  EXPECT_EQ(s3->state.time, 0.0);
  EXPECT_EQ(s3->trial_revision, before->trial_revision + 1);
  EXPECT_GT(s3->history_epoch, before->history_epoch);
  EXPECT_NE(s3->scene.terrain, s2->scene.terrain);
  // And it walks on from there.
  seq = sim.post(cmd::Step{10});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  EXPECT_NEAR(sim.snapshot()->state.time, 10 * h, 1e-12);
}

TEST(LiveSim, SeekAndBranchFromAnotherThreadCutTheHistory) {
  SimulationThread sim(make_setup(/*paused=*/true, 1.0));
  const double h = step_size(sim);
  std::uint64_t seq = sim.post(cmd::Step{2500});  // 0.5 s
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto s0 = sim.snapshot();
  ASSERT_FALSE(s0->finished);
  ASSERT_GT(s0->history_size, 40u);
  const auto sample = sim.history().at(30);
  ASSERT_TRUE(sample.has_value());

  std::thread([&] { seq = sim.post(cmd::Seek{30}); }).join();
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  auto s = sim.snapshot();
  EXPECT_EQ(s->viewing, 30);
  EXPECT_EQ(s->state.time, sample->state.time);
  EXPECT_EQ(s->total_steps, s0->total_steps);  // the live trial stays where it was
  // The recorded moment as it was, not as a trial started from it: its mean speed and the
  // forces its contacts carried.
  ASSERT_GT(sample->state.time, 0.0);
  EXPECT_DOUBLE_EQ(s->scene.mean_speed, sample->distance / sample->state.time);
  double carried = 0.0;
  std::array<biped2d::Vec2, 4> replayed_forces;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s->scene.contacts[i].touching, sample->state.contacts[i].touching) << i;
    carried += s->scene.contacts[i].force.y();
    replayed_forces[i] = s->scene.contacts[i].force;
  }
  EXPECT_GT(carried, 100.0);  // the walker stands on the ground

  std::thread([&] { seq = sim.post(cmd::Branch{30}); }).join();
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  s = sim.snapshot();
  EXPECT_EQ(s->viewing, -1);
  EXPECT_EQ(s->history_size, 31u);
  EXPECT_GT(s->history_epoch, s0->history_epoch);
  EXPECT_EQ(s->state.time, sample->state.time);
  EXPECT_EQ(s->trial_revision, s0->trial_revision + 1);
  // Branched, before a step: the moment's contacts and forces, not contacts settled afresh.
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s->state.contacts[i].anchor_x, sample->state.contacts[i].anchor_x) << i;
    EXPECT_EQ(s->scene.contacts[i].force, replayed_forces[i]) << i;
  }

  seq = sim.post(cmd::Step{10});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  EXPECT_NEAR(sim.snapshot()->state.time, sample->state.time + 10 * h, 1e-9);
  // After the branch the overlay's mean speed is the whole walk's, the distance before the
  // branch included, as the result's is.
  const auto branched = sim.snapshot();
  EXPECT_DOUBLE_EQ(branched->scene.mean_speed, branched->result.distance / branched->result.time);
  EXPECT_DOUBLE_EQ(branched->scene.distance, branched->result.distance);
}

// A ghost of the walker itself walks in step with it, exactly as a trial of its own would on
// the same terrain; a push moves the walker only; a branch takes the ghost back to where it was
// at that moment of the history.
TEST(LiveSim, AGhostWalksUnpushedInStepAndABranchTakesItBack) {
  SimulationThread::Setup setup = make_setup(/*paused=*/true, 1.0);
  const control::Controller walker = setup.controller;
  SimulationThread sim(setup);
  // The ghost's own trial, stepped here: the same terrain, rules and start.
  const terrain::Terrain2D ground = terrain::make_rough_terrain(setup.terrain_seed, {});
  trial::TrialConfig config;
  config.torque_budget = trial::paper_torque_budget(walker.topology);
  trial::Trial2D alone(setup.params, ground, walker, config);
  std::uint64_t seq = sim.post(cmd::SetGhost{walker, "reference"});
  seq = sim.post(cmd::Step{1500});  // 0.3 s
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  for (int i = 0; i < 1500; ++i) alone.step();
  auto s = sim.snapshot();
  ASSERT_TRUE(s->ghost.has_value());
  EXPECT_EQ(s->ghost->controller_name, "reference");
  EXPECT_EQ(s->ghost->hip, render::snapshot(alone).hip);
  EXPECT_EQ(s->scene.hip, s->ghost->hip);  // the same walker, unpushed so far: the same place
  const Vec2 ghost_at_branch = s->ghost->hip;
  const auto sample = sim.history().at(30);
  ASSERT_TRUE(sample && std::abs(sample->state.time - 0.3) < 1e-9);

  cmd::Push push;  // 400 N backwards on the trunk for 0.1 s
  push.force = Vec2(-400.0, 0.0);
  push.duration = 0.1;
  sim.post(push);
  seq = sim.post(cmd::Step{1000});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  for (int i = 0; i < 1000; ++i) alone.step();
  s = sim.snapshot();
  EXPECT_EQ(s->ghost->hip, render::snapshot(alone).hip);  // the ghost felt nothing
  EXPECT_GT(s->ghost->hip.x() - s->scene.hip.x(), 0.01);  // the walker was held back
  ASSERT_TRUE(s->ghost_result.has_value());
  EXPECT_EQ(s->ghost_result->torque_cost, alone.result().torque_cost);

  seq = sim.post(cmd::Branch{30});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  s = sim.snapshot();
  EXPECT_EQ(s->ghost->hip, ghost_at_branch);
  EXPECT_EQ(s->scene.hip, ghost_at_branch);
  // Both go on from there together (the same weights, no push since), the ghost's budget where
  // its trial had it.
  seq = sim.post(cmd::Step{1000});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  s = sim.snapshot();
  EXPECT_GT((s->ghost->hip - ghost_at_branch).norm(), 1e-3);
  EXPECT_EQ(s->ghost->hip, s->scene.hip);
  EXPECT_GT(s->ghost_result->torque_cost, sample->torque_cost);
  EXPECT_EQ(s->ghost_result->torque_cost, s->result.torque_cost);
  // No ghost: none drawn, and the walk goes on where it was.
  const auto before = sim.snapshot();
  seq = sim.post(cmd::SetGhost{});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  EXPECT_FALSE(sim.snapshot()->ghost.has_value());
  EXPECT_EQ(sim.snapshot()->state.time, before->state.time);
  EXPECT_EQ(sim.snapshot()->history_size, before->history_size);
}

// The walker pushed over, its ghost walks on to where its own trial goes, the steps counted on
// the ghost's clock; the walker stays where it fell.
TEST(LiveSim, AGhostWalksOnAfterTheWalkerFalls) {
  SimulationThread::Setup setup = make_setup(/*paused=*/true, 1.0);
  const control::Controller walker = setup.controller;
  SimulationThread sim(setup);
  sim.post(cmd::SetGhost{walker, "unpushed"});
  cmd::Push shove;  // 1500 N backwards for 0.3 s: over it goes
  shove.force = Vec2(-1500.0, 0.0);
  shove.duration = 0.3;
  sim.post(shove);
  const std::uint64_t seq = sim.post(cmd::Step{15000});  // 3 s
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto s = sim.snapshot();
  ASSERT_TRUE(s->finished);
  EXPECT_EQ(s->result.end, trial::TrialEnd::kFell);
  EXPECT_LT(s->result.time, 2.0);
  ASSERT_TRUE(s->ghost_result.has_value());
  EXPECT_EQ(s->ghost_result->end, trial::TrialEnd::kRunning);
  EXPECT_NEAR(s->ghost_result->time, 3.0, 1e-6);
  EXPECT_GT(s->ghost->hip.x() - s->scene.hip.x(), 0.1);
  EXPECT_NE(s->message.find("the walker fell at"), std::string::npos) << s->message;
  EXPECT_NE(s->message.find(" on terrain " + std::to_string(s->terrain_seed) + " (Random tries another)"), std::string::npos)
      << s->message;  // which terrain, and that another may go otherwise
  EXPECT_NE(s->message.find("; the ghost walks on"), std::string::npos) << s->message;
}

// A fresh path for a test's video, and a small, quick recording to it: 160x120 at 50 fps.
// A paused walker on a torque budget of 30 N m s, spent well within a second of walking.
SimulationThread::Setup short_budget_setup(bool auto_restart) {
  SimulationThread::Setup setup = make_setup(/*paused=*/true, 1.0);
  trial::TrialConfig rules;
  rules.torque_budget = 30.0;
  setup.config = rules;
  setup.auto_restart = auto_restart;
  return setup;
}

std::filesystem::path temp_video(const std::string& stem) {
  const std::filesystem::path path =
      std::filesystem::path(testing::TempDir()) / (stem + std::to_string(::getpid()) + ".avi");
  std::filesystem::remove(path);
  return path;
}
cmd::StartRecording small_video(const std::filesystem::path& path) {
  cmd::StartRecording start;
  start.path = path.string();
  start.width = 160;
  start.height = 120;
  start.fps = 50.0;
  return start;
}

TEST(LiveSim, RecordsTheLiveTrialToAVideoUntilStopped) {
  SimulationThread sim(make_setup(/*paused=*/true, 1.0));
  const std::filesystem::path path = temp_video("walklab_live_test_");
  cmd::StartRecording start = small_video(path);
  std::uint64_t seq = 0;
  std::thread([&] {
    sim.post(std::move(start));
    seq = sim.post(cmd::Step{1000});  // 0.2 s: a frame every 0.02 s from 0
  }).join();
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  auto s = sim.snapshot();
  ASSERT_TRUE(s->recording) << s->message;
  EXPECT_FALSE(s->message_is_error);
  EXPECT_GE(s->recorded_frames, 10);
  EXPECT_LE(s->recorded_frames, 11);
  seq = sim.post(cmd::StopRecording{});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  s = sim.snapshot();
  EXPECT_FALSE(s->recording);
  EXPECT_NE(s->message.find("recorded"), std::string::npos) << s->message;
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 0u);
  std::filesystem::remove(path);
}

// Frames fall on whole simulation steps: a slow motion they cannot give exactly is said with the
// one they give (0.25 at 30 fps is a frame every 41.7 steps of 0.2 ms: 42 steps, 0.252), one
// they can is not.
TEST(LiveSim, ARecordingSaysTheSlowMotionWholeStepsGive) {
  SimulationThread sim(make_setup(/*paused=*/true, 1.0));
  const std::filesystem::path path = temp_video("walklab_slowmo_test_");
  cmd::StartRecording start = small_video(path);  // 50 fps, 1×: a frame every 100 steps
  std::uint64_t seq = sim.post(start);
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  EXPECT_EQ(sim.snapshot()->message.find("slow motion"), std::string::npos) << sim.snapshot()->message;
  start.fps = 30.0;
  start.slow_motion = 0.25;
  seq = sim.post(start);
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const std::string said = sim.snapshot()->message;
  EXPECT_NE(said.find("(frames on whole 0.2 ms steps: 0.252 s of the trial a second, 3.97 times slower)"),
            std::string::npos)
      << said;
  seq = sim.post(cmd::StopRecording{});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  std::filesystem::remove(path);
}

// A push at a touchdown waits for a real one: a foot that lands again within 50 ms of leaving
// the ground (a heel's bounce) starts nothing; its next landing after a swing does.
TEST(PushSchedule, ABounceIsNoTouchdown) {
  PushSchedule<cmd::Push> pushes;
  pushes.clear({true, true});
  cmd::Push push;
  push.trigger_leg = 0;
  push.duration = 0.1;
  pushes.add(push, 0.0);
  pushes.after_step({false, true}, 0.10);  // the right foot lifts
  pushes.after_step({true, true}, 0.12);   // and lands 20 ms later: a bounce
  EXPECT_EQ(pushes.waiting(0.13), 1);
  pushes.after_step({false, true}, 0.13);
  pushes.after_step({true, true}, 0.50);  // a swing of 0.37 s
  EXPECT_EQ(pushes.waiting(0.50), 0);
  int acting = 0;
  pushes.for_each_acting(0.55, [&](const cmd::Push&) { ++acting; });
  EXPECT_EQ(acting, 1);
}

// A push of every trial acts at its trial time in the trial it is given to, if that is still to
// come, and in every new trial; a branch re-arms those after its moment (a 3D branch's clock
// starting again at 0); cancel_all ends them.
TEST(PushSchedule, APushOfEveryTrialActsAtItsTimeInEachTrialUntilCancelled) {
  PushSchedule<cmd::Push> pushes;
  pushes.clear({true, true});
  const auto acting_at = [&](double t) {
    int n = 0;
    pushes.for_each_acting(t, [&](const cmd::Push&) { ++n; });
    return n;
  };
  cmd::Push at_half;
  at_half.every_trial = true;
  at_half.delay = 0.5;
  at_half.duration = 0.1;
  EXPECT_TRUE(pushes.add(at_half, 0.2));
  EXPECT_FALSE(pushes.add(at_half, 0.25));  // given twice: one push, not twice the force
  EXPECT_EQ(pushes.every_trial(), 1);
  EXPECT_EQ(pushes.pending(), 1);
  EXPECT_EQ(acting_at(0.45), 0);
  EXPECT_EQ(acting_at(0.55), 1);
  pushes.after_step({true, true}, 0.61);
  EXPECT_EQ(pushes.pending(), 0);  // over in this trial
  EXPECT_EQ(pushes.every_trial(), 1);
  cmd::Push at_third = at_half;
  at_third.delay = 0.3;
  pushes.add(at_third, 0.7);  // too late for this trial
  EXPECT_EQ(pushes.pending(), 0);
  pushes.clear({true, true});  // a new trial: both again
  EXPECT_EQ(pushes.pending(), 2);
  EXPECT_EQ(acting_at(0.35), 1);
  pushes.after_step({true, true}, 0.45);  // the push at 0.3 s is over
  EXPECT_EQ(pushes.pending(), 1);
  EXPECT_EQ(acting_at(0.55), 1);
  pushes.clear({true, true}, 0.4);  // a 2D branch at 0.4 s: only the push at 0.5 is to come
  EXPECT_EQ(pushes.pending(), 1);
  EXPECT_EQ(acting_at(0.55), 1);
  pushes.clear({true, true}, 0.0, 0.4);  // a 3D branch at 0.4 s: its clock's 0.1 is 0.5
  EXPECT_EQ(pushes.pending(), 1);
  EXPECT_EQ(acting_at(0.05), 0);
  EXPECT_EQ(acting_at(0.15), 1);
  pushes.clear({true, true}, 0.55);  // a branch while the push at 0.5 s acts: the rest of it
  EXPECT_EQ(pushes.pending(), 1);
  EXPECT_EQ(acting_at(0.56), 1);
  pushes.after_step({true, true}, 0.6);
  EXPECT_EQ(pushes.pending(), 0);
  pushes.cancel_all();
  EXPECT_EQ(pushes.pending() + pushes.every_trial(), 0);
  pushes.clear({true, true});
  EXPECT_EQ(pushes.pending(), 0);
}

// The same push at the same moment of two trials: the same walk, exactly; cancelled, the walk
// of no push.
TEST(LiveSim, APushOfEveryTrialMeetsEachTrialAlike) {
  SimulationThread sim(make_setup(/*paused=*/true, 1.0));
  cmd::Push push;
  push.force = Vec2(-300.0, 0.0);
  push.duration = 0.1;
  push.delay = 0.2;
  push.every_trial = true;
  sim.post(push);
  sim.post(push);  // a second click of Push: the same push, once
  std::uint64_t seq = sim.post(cmd::Step{2500});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto first = sim.snapshot();
  EXPECT_EQ(first->every_trial_pushes, 1);
  EXPECT_NE(first->message.find("already"), std::string::npos) << first->message;
  EXPECT_NEAR(sim.history().at(25)->external_force, 300.0, 1e-6);
  sim.post(cmd::Reset{});
  seq = sim.post(cmd::Step{2500});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto second = sim.snapshot();
  EXPECT_EQ(second->state.q, first->state.q);
  EXPECT_GT(second->history_size, 30u);
  EXPECT_GT(sim.history().at(25)->external_force, 250.0);  // acting at 0.25 s, as in the first
  sim.post(cmd::CancelPushes{});
  sim.post(cmd::Reset{});
  seq = sim.post(cmd::Step{2500});
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  const auto unpushed = sim.snapshot();
  EXPECT_EQ(unpushed->every_trial_pushes, 0);
  EXPECT_EQ(sim.history().at(25)->external_force, 0.0);
  EXPECT_GT(unpushed->state.q.x() - first->state.q.x(), 0.005);  // no push held it back
}

// A push while the desktop records shows in the video as on the screen: the magenta arrow into
// the body while it acts (render::Style2D::push), none once it has ended.
TEST(LiveSim, AVideoShowsAPushWhileItActs) {
  SimulationThread sim(make_setup(/*paused=*/true, 1.0));
  const std::filesystem::path path = temp_video("walklab_live_push_");
  cmd::StartRecording start = small_video(path);
  start.width = 320;
  start.height = 240;
  start.overlays = false;  // at this size the text would cover the arrow at the upper body
  cmd::Push push;
  push.point = {biped2d::kBodyAngle, 0.5};
  push.force = {150.0, 0.0};
  push.duration = 0.1;
  std::uint64_t seq = 0;
  std::thread([&] {
    sim.post(std::move(start));
    sim.post(push);
    seq = sim.post(cmd::Step{1000});  // 0.2 s at 50 fps: frames at 0, 0.02, ..., 0.2 s
  }).join();
  ASSERT_TRUE(sim.wait_applied(seq, kWait));
  ASSERT_TRUE(sim.wait_applied(sim.post(cmd::StopRecording{}), kWait));
  const std::vector<cv::Mat> frames = render::read_video(path);
  ASSERT_GE(frames.size(), 10u);
  const auto magenta_pixels = [](const cv::Mat& frame) {
    cv::Mat near;
    cv::inRange(frame, cv::Scalar(130, 0, 160), cv::Scalar(210, 80, 240), near);  // BGR around (170, 40, 200)
    return cv::countNonZero(near);
  };
  EXPECT_GT(magenta_pixels(frames[2]), 40);  // 0.04 s: pushing
  EXPECT_LT(magenta_pixels(frames[8]), 5);   // 0.16 s: the push ended at 0.1 s
  std::filesystem::remove(path);
}

// The end of a trial stays on a video a second, as `walklab record` holds it: the last state
// for one second of frames. With a restart to come the video goes on into the next trial;
// without one it ends there and takes its name, as `walklab record`'s does, and the end's
// message says so (it used to wait, recording nothing, until File → Stop recording).
TEST(LiveSim, AVideoHoldsTheEndOfATrialAndEndsWithItWhenNoRestartFollows) {
  for (const bool restart : {false, true}) {
    SCOPED_TRACE(restart ? "restart when a trial ends" : "no restart");
    SimulationThread sim(short_budget_setup(/*auto_restart=*/restart));
    const std::filesystem::path path = temp_video("walklab_live_end_");
    cmd::StartRecording start = small_video(path);
    std::uint64_t seq = 0;
    std::thread([&] {
      sim.post(std::move(start));
      seq = sim.post(cmd::Step{25000});  // 5 s: past the budget's end
    }).join();
    ASSERT_TRUE(sim.wait_applied(seq, kWait));
    const auto s = sim.snapshot();
    ASSERT_TRUE(s->finished || restart);
    // Frames every 0.02 s from 0 up to the end, then the end itself for 50 more.
    const auto expect_frames = [](long long frames, double end) {
      const long long walking = static_cast<long long>(end / 0.02) + 1;
      EXPECT_GE(frames, walking + 50);
      EXPECT_LE(frames, walking + 51);
    };
    if (restart) {
      ASSERT_TRUE(s->recording) << s->message;
      const long long held = s->recorded_frames;
      EXPECT_GE(held, static_cast<long long>(s->result.time / 0.02) + 51);
      // A second later the next trial starts, and the video goes on with it.
      const auto restarted = wait_for(sim, [&](const Snapshot& now) { return now.trial_revision != s->trial_revision; });
      ASSERT_NE(restarted->trial_revision, s->trial_revision);
      ASSERT_TRUE(sim.wait_applied(sim.post(cmd::Step{500}), kWait));  // 0.1 s: five more frames
      const auto next = sim.snapshot();
      ASSERT_TRUE(next->recording) << next->message;
      EXPECT_GE(next->recorded_frames, held + 5);
      ASSERT_TRUE(sim.wait_applied(sim.post(cmd::StopRecording{}), kWait));
    } else {
      EXPECT_FALSE(s->recording) << s->message;
      EXPECT_NE(s->message.find("the walker spent its torque budget"), std::string::npos) << s->message;
      EXPECT_NE(s->message.find("; the video ends with it: recorded "), std::string::npos) << s->message;
      EXPECT_NE(s->message.find(path.string()), std::string::npos) << s->message;
      ASSERT_TRUE(std::filesystem::exists(path));  // named, not NAME.part
      expect_frames(static_cast<long long>(render::read_video(path).size()), s->result.time);
    }
    std::filesystem::remove(path);
  }
}

// Restart switched off while the restart after a trial's end is still counting down: that
// trial is the last, and its video ends (it was left recording nothing, REC on, NAME.part).
TEST(LiveSim, SwitchingRestartOffBeforeTheRestartEndsTheVideo) {
  SimulationThread sim(short_budget_setup(/*auto_restart=*/true));
  const std::filesystem::path path = temp_video("walklab_live_restart_off_");
  std::uint64_t seq = 0;
  std::thread([&] {
    sim.post(small_video(path));
    seq = sim.post(cmd::Step{25000});
  }).join();
  ASSERT_TRUE(sim.wait_applied(seq, kWait));  // the trial has ended; its restart counts down a second
  const auto ended = sim.snapshot();
  ASSERT_TRUE(ended->finished && ended->recording) << ended->message;
  ASSERT_TRUE(sim.wait_applied(sim.post(cmd::SetAutoRestart{false}), kWait));
  const auto s = sim.snapshot();
  if (s->trial_revision != ended->trial_revision) GTEST_SKIP() << "the restart came first (a slow machine)";
  ASSERT_TRUE(s->waiting) << s->message;  // no restart comes
  EXPECT_FALSE(s->recording) << s->message;
  EXPECT_NE(s->message.find("the video ends with the trial: recorded "), std::string::npos) << s->message;
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
}

// Restart switched on while a trial that ended waits: it restarts a second later, as though it
// had been on when the trial ended (it waited for the Restart button).
TEST(LiveSim, SwitchingRestartOnRestartsAWaitingTrial) {
  SimulationThread sim(short_budget_setup(/*auto_restart=*/false));
  ASSERT_TRUE(sim.wait_applied(sim.post(cmd::Step{25000}), kWait));
  const auto ended = sim.snapshot();
  ASSERT_TRUE(ended->waiting);
  ASSERT_TRUE(sim.wait_applied(sim.post(cmd::SetAutoRestart{true}), kWait));
  EXPECT_FALSE(sim.snapshot()->waiting);  // its restart counts down
  const auto restarted = wait_for(sim, [&](const Snapshot& s) { return s.trial_revision != ended->trial_revision; });
  EXPECT_NE(restarted->trial_revision, ended->trial_revision);
  EXPECT_FALSE(restarted->finished);
}

// A recording started on a trial that has ended and waits says it will start with the next
// trial; stopped before that, it leaves no empty, unplayable file behind.
TEST(LiveSim, ARecordingOfAnEndedTrialStoppedAtOnceLeavesNoFile) {
  SimulationThread sim(short_budget_setup(/*auto_restart=*/false));
  ASSERT_TRUE(sim.wait_applied(sim.post(cmd::Step{25000}), kWait));
  ASSERT_TRUE(sim.snapshot()->waiting);
  const std::filesystem::path path = temp_video("walklab_live_ended_");
  ASSERT_TRUE(sim.wait_applied(sim.post(small_video(path)), kWait));
  auto s = sim.snapshot();
  ASSERT_TRUE(s->recording) << s->message;
  EXPECT_EQ(s->recorded_frames, 0);
  EXPECT_NE(s->message.find("restarted"), std::string::npos) << s->message;
  ASSERT_TRUE(sim.wait_applied(sim.post(cmd::StopRecording{}), kWait));
  s = sim.snapshot();
  EXPECT_FALSE(s->recording);
  EXPECT_NE(s->message.find("no video was written"), std::string::npos) << s->message;
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A reader of a history gets each sample once, and starts over when the history is cleared or
// cut (a new trial, a branch).
TEST(SampleHistory, ReadNewGivesEachSampleOnceAndStartsOverAfterAClear) {
  SampleHistory<int> history;
  SampleHistory<int>::Cursor cursor;
  bool restarted = false;
  for (int i = 0; i < 3; ++i) history.append(i);
  EXPECT_EQ(history.read_new(cursor, &restarted), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(restarted);  // a fresh cursor has seen no epoch
  EXPECT_TRUE(history.read_new(cursor, &restarted).empty());
  EXPECT_FALSE(restarted);
  history.append(3);
  EXPECT_EQ(history.read_new(cursor, &restarted), (std::vector<int>{3}));
  EXPECT_FALSE(restarted);
  history.truncate(2);
  history.append(7);
  EXPECT_EQ(history.read_new(cursor, &restarted), (std::vector<int>{0, 1, 7}));
  EXPECT_TRUE(restarted);
  history.clear();
  EXPECT_TRUE(history.read_new(cursor, &restarted).empty());
  EXPECT_TRUE(restarted);
}

// Restart after a trial's end: a second later the walker stands again on the same terrain, and
// the message says why the last trial ended (here its small budget, not a fall).
TEST(LiveSim, RestartsASecondAfterTheBudgetIsSpentAndSaysWhy) {
  for (const bool work : {false, true}) {
    SCOPED_TRACE(work ? "a work budget" : "a torque budget");
    SimulationThread::Setup setup = make_setup(/*paused=*/false, /*speed=*/1.0);
    setup.auto_restart = true;
    trial::TrialConfig config;
    config.torque_budget = work ? 20.0 : 60.0;  // spent in about 0.2 s of real time: the restart's message shows that long
    config.budget_counts_work = work;
    setup.config = config;
    SimulationThread sim(std::move(setup));
    const auto first = wait_for(sim, [](const Snapshot& s) { return s.finished; });
    ASSERT_TRUE(first->finished);
    ASSERT_FALSE(first->result.fell()) << first->message;
    EXPECT_EQ(first->result.end, trial::TrialEnd::kBudgetSpent);
    const auto again = wait_for(sim, [&](const Snapshot& s) { return s.trial_revision > first->trial_revision; },
                                std::chrono::seconds(10));
    ASSERT_GT(again->trial_revision, first->trial_revision);
    const auto said = wait_for(sim, [](const Snapshot& s) { return s.message.find("restarted") != std::string::npos; });
    EXPECT_NE(said->message.find(work ? "spent its work budget" : "spent its torque budget"), std::string::npos)
        << said->message;
  }
}

// A fall is said in words, with why: the paper's hand-set LPD start falls within a few metres.
TEST(LiveSim, SaysInWordsWhyTheWalkerFell) {
  SimulationThread::Setup setup = make_setup(/*paused=*/false, /*speed=*/0.0);
  setup.controller = io::load_controller(std::string(WALKLAB_ASSET_DIR) + "/controllers/lpd-bootstrap.json");
  SimulationThread sim(std::move(setup));
  const auto ended = wait_for(sim, [](const Snapshot& s) { return s.finished && !s.message.empty(); },
                              std::chrono::seconds(30));
  ASSERT_TRUE(ended->finished);
  ASSERT_TRUE(ended->result.fell()) << ended->message;
  EXPECT_EQ(ended->message.rfind("the walker fell at ", 0), 0u) << ended->message;
  EXPECT_NE(ended->message.find(trial::describe(ended->result.fall_reason)), std::string::npos) << ended->message;
  EXPECT_EQ(ended->message.find('_'), std::string::npos) << "a code name: " << ended->message;
}

TEST(LiveSim, DestroyingWhileRunningOrWithCommandsQueuedJoinsPromptly) {
  struct Case {
    bool paused;
    double speed;
  };
  for (const Case c : {Case{false, 0.0}, Case{false, 1.0}, Case{true, 1.0}}) {
    auto sim = std::make_unique<SimulationThread>(make_setup(c.paused, c.speed));
    if (!c.paused) {
      ASSERT_TRUE(sim->wait_steps(0, 20, kWait));
    }
    // Commands from two threads, the last ones still queued when it stops.
    std::vector<std::thread> posters;
    for (int t = 0; t < 2; ++t)
      posters.emplace_back([&, t] {
        for (int k = 0; k < 300; ++k) {
          sim->post(cmd::SetWeight{t, kUnusedInput, double(k)});
          if (k % 50 == 0) sim->post(cmd::Step{5});
          if (k % 100 == 0) sim->post(cmd::Pause{c.paused});
        }
      });
    for (auto& p : posters) p.join();
    const auto start = Clock::now();
    sim.reset();
    EXPECT_LT(Clock::now() - start, 2s) << "paused " << c.paused << " speed " << c.speed;
  }
  // Started and stopped at once, over and over.
  const auto setup = make_setup(false, 0.0);
  const auto start = Clock::now();
  for (int i = 0; i < 20; ++i) {
    SimulationThread sim(setup);
    sim.post(cmd::Step{3});
    if (i % 2) sim.post(cmd::Reset{});
  }
  EXPECT_LT(Clock::now() - start, 10s);
}

}  // namespace
}  // namespace walklab::gui
