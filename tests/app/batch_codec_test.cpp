// The MPI batch message round-trips every genome exactly (issue 9).
#include "app/batch_codec.hpp"

#include <gtest/gtest.h>

#include "evolution/operators.hpp"
#include "evolution/strategy.hpp"
#include "io/controller_json.hpp"

namespace walklab::app {
namespace {

TEST(BatchCodec, RoundTripsAPrunedFilGeneration) {
  Rng rng(3);
  const control::Controller lpd = evolution::random_lpd_individual(rng);
  evolution::RunConfig config;
  config.topology = control::Topology::kFIL;
  config.population = 20;
  config.trial.torque_budget = 1234.5;
  config.roughness = 0.7;
  evolution::RunState state = evolution::start_run(config, &lpd, 0.005);
  for (auto& c : state.population) evolution::prune_random_link(c, rng);  // masks differ per genome
  trial::TrialBatch batch = evolution::generation_batch(state);
  batch.config.flight_tolerance = 0.025;  // evaluate --flight-tolerance reaches every rank
  batch.config.max_collision_angle = 0.6;  // and --max-collision-angle
  batch.config.measure_contact_work = true;  // and evaluate --ledger's measurement
  batch.config.budget_counts_work = true;    // and a budget on positive work alone
  batch.config.budget_counts_only_positive_work = true;
  batch.config.budget_pools_motor_power = true;  // and pooled
  biped2d::Params params;
  params.knee_limit = biped2d::Params::stiff_knee_limit();

  trial::TrialBatch back;
  biped2d::Params params_back;
  int threads = -1;
  decode_batch(encode_batch(params, batch, 3), params_back, back, threads);
  EXPECT_EQ(threads, 3);
  EXPECT_EQ(params_back.knee_limit.stiffness, params.knee_limit.stiffness);
  EXPECT_EQ(back.config.torque_budget, 1234.5);
  EXPECT_EQ(back.config.flight_tolerance, 0.025);
  EXPECT_TRUE(back.config.measure_contact_work);
  EXPECT_TRUE(back.config.budget_counts_work);
  EXPECT_TRUE(back.config.budget_counts_only_positive_work);
  EXPECT_TRUE(back.config.budget_pools_motor_power);
  EXPECT_EQ(back.config.max_collision_angle, 0.6);
  EXPECT_EQ(back.roughness, 0.7);
  ASSERT_EQ(back.controllers.size(), batch.controllers.size());
  for (std::size_t i = 0; i < batch.controllers.size(); ++i)
    EXPECT_EQ(io::to_json(back.controllers[i])["networks"], io::to_json(batch.controllers[i])["networks"]) << i;
  ASSERT_EQ(back.tasks.size(), batch.tasks.size());
  for (std::size_t k = 0; k < batch.tasks.size(); ++k) {
    EXPECT_EQ(back.tasks[k].controller, batch.tasks[k].controller);
    EXPECT_EQ(back.tasks[k].terrain_seed, batch.tasks[k].terrain_seed);
  }
}

}  // namespace
}  // namespace walklab::app
