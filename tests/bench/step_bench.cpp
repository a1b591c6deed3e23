// Google Benchmark for the hot paths (timings live here and in `walklab bench`, never in tests).
#include <memory>

#include <benchmark/benchmark.h>

#include "biped2d/joints.hpp"
#include "biped2d/walker.hpp"
#include "control/biped2d_inputs.hpp"
#include "terrain/terrain2d.hpp"
#include "trial/trial2d.hpp"

namespace {

using namespace walklab;

// The bare walker step standing on rough terrain with both feet down (4 contacts).
void BM_WalkerStepStanding(benchmark::State& bench) {
  const biped2d::Params p;
  const auto terrain = terrain::make_rough_terrain(1);
  const biped2d::State start = biped2d::standing_state(p, terrain);
  biped2d::State s = start;
  for (auto _ : bench) {
    biped2d::MotorCommand command;
    for (int leg = 0; leg < 2; ++leg)
      for (int joint = 0; joint < 3; ++joint) {
        command.torque.at(joint, leg) =
            2000.0 * (biped2d::joint_angle(start.q, joint, leg) - biped2d::joint_angle(s.q, joint, leg));
        command.damping.at(joint, leg) = 150.0;
      }
    biped2d::step(p, terrain, command, s);
    benchmark::DoNotOptimize(s.q.data());
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_WalkerStepStanding);

// One trial step with the controller, bookkeeping and fall checks, restarting on a fall.
void BM_TrialStep(benchmark::State& bench) {
  const biped2d::Params p;
  const auto terrain = terrain::make_rough_terrain(1);
  control::Controller c = control::biped2d_inputs::make_controller(control::Topology::kFIL);
  for (int n = 0; n < c.network_count; ++n)
    control::biped2d_inputs::set_pd_weights(c, n, {control::biped2d_inputs::kPaperKp[n], control::biped2d_inputs::kPaperKd[n], 0.0});
  trial::TrialConfig config;
  auto trial = std::make_unique<trial::Trial2D>(p, terrain, c, config);
  for (auto _ : bench) {
    trial->step();
    if (trial->finished()) {
      bench.PauseTiming();
      trial = std::make_unique<trial::Trial2D>(p, terrain, c, config);
      bench.ResumeTiming();
    }
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_TrialStep);

void BM_MassMatrixAndSolve(benchmark::State& bench) {
  const biped2d::Params p;
  biped2d::Vec9 q = biped2d::Vec9::Constant(0.1), rhs = biped2d::Vec9::Constant(1.0);
  for (auto _ : bench) {
    const auto kin = biped2d::compute_kinematics(p, q);
    const auto qdd = biped2d::solve_accelerations(biped2d::compute_mass_matrix(p, kin), rhs);
    benchmark::DoNotOptimize(qdd.data());
    q[3] += 1e-9;
  }
}
BENCHMARK(BM_MassMatrixAndSolve);

}  // namespace

BENCHMARK_MAIN();
