// The evolution strategy (paper §2.7, SPEC §6): operators, determinism, resume, pruning.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "control/biped2d_inputs.hpp"
#include "evolution/operators.hpp"
#include "evolution/run_folder.hpp"
#include "evolution/strategy.hpp"
#include "io/controller_json.hpp"
#include "io/run_json.hpp"

namespace walklab::evolution {
namespace {

namespace in = control::biped2d_inputs;
using control::Controller;

Controller random_fil(std::uint64_t seed) {
  Rng rng(seed);
  Controller c = in::make_controller(control::Topology::kFIL);
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i) {
      c.networks[n].walk[i] = rng.uniform(-100, 100);
      c.networks[n].init[i] = rng.uniform(-100, 100);
    }
  return c;
}

TEST(Operators, CrossoverTakesEachLinkWithItsMaskBitFromOneParent) {
  Controller a = random_fil(1), b = random_fil(2);
  for (int i = 0; i < a.input_count; i += 2) b.networks[3].mask[i] = a.prunable(3, i) ? false : true;
  Rng rng(5);
  int from_b = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Controller child = crossover(a, b, rng);
    for (int n = 0; n < a.network_count; ++n)
      for (int i = 0; i < a.input_count; ++i) {
        const bool is_a = child.networks[n].walk[i] == a.networks[n].walk[i];
        const bool is_b = child.networks[n].walk[i] == b.networks[n].walk[i];
        ASSERT_TRUE(is_a || is_b);
        EXPECT_EQ(child.networks[n].mask[i], is_a ? a.networks[n].mask[i] : b.networks[n].mask[i]);
        from_b += is_b;
      }
  }
  const int links = 20 * a.network_count * a.input_count;
  EXPECT_NEAR(static_cast<double>(from_b) / links, 0.5, 0.05);
}

TEST(Operators, MutationIsScaledByLearningRateAndNetworkGain) {
  const Controller base = in::make_controller(control::Topology::kLPD);
  MutationSpec spec;
  spec.learning_rate_tau = 0.0;  // fixed α for the measurement
  Rng rng(7);
  double sum_sq_knee = 0.0, sum_sq_swing = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    Controller c = base;
    mutate(c, spec, rng);
    sum_sq_knee += std::pow(c.networks[in::kStanceKneeNetwork].walk[in::kBias], 2);
    sum_sq_swing += std::pow(c.networks[in::kSwingKneeNetwork].walk[in::kBias], 2);
  }
  // σ0 α g: 0.05 · 1 · 300 for the stance knee, 0.05 · 1 · 10 for the swing knee.
  EXPECT_NEAR(std::sqrt(sum_sq_knee / n), 15.0, 0.6);
  EXPECT_NEAR(std::sqrt(sum_sq_swing / n), 0.5, 0.02);
  // Unconnected links stay untouched.
  Controller c = base;
  mutate(c, spec, rng);
  EXPECT_EQ(c.networks[0].walk[in::kSwingAnkleRate], 0.0);
}

TEST(Operators, PruningRemovesOneNonLocalLinkAndNeverALocalOne) {
  Controller c = in::make_controller(control::Topology::kFIL);
  Rng rng(11);
  const int before = c.connection_count();
  int removed = 0;
  while (prune_random_link(c, rng)) ++removed;
  EXPECT_EQ(removed, 78);  // 13 non-local links in each of 6 networks
  EXPECT_EQ(c.connection_count(), before - 78);
  for (int n = 0; n < c.network_count; ++n) EXPECT_EQ(c.networks[n].mask, control::topology_mask_2d(control::Topology::kLPD, n));
  EXPECT_EQ(c.topology, control::Topology::kSIL);
}

TEST(Operators, InitialLpdPopulationIsThePapersPdControllers) {
  Rng rng(13);
  for (int k = 0; k < 50; ++k) {
    const Controller c = random_lpd_individual(rng);
    for (int n = 0; n < in::kNetworkCount; ++n) {
      const auto g = in::pd_gains(c, n);
      EXPECT_NEAR(g.kp, in::kPaperKp[n], 1e-9);
      EXPECT_NEAR(g.kd, in::kPaperKd[n], 1e-9);
      EXPECT_GE(g.set_point, -1.0);
      EXPECT_LE(g.set_point, 1.0);
    }
    EXPECT_GE(c.t_init, 0.0);
    EXPECT_LE(c.t_init, 2.0);
  }
}

TEST(Operators, BootstrapSwitchesOnTheTopologysLinksAtZeroPlusNoise) {
  Rng rng(17);
  const Controller lpd = random_lpd_individual(rng);
  const Controller exact = bootstrap_individual(lpd, control::Topology::kFIL, 0.0, rng);
  EXPECT_EQ(exact.connection_count(), 96);
  EXPECT_EQ(exact.networks[2].walk[in::kBodyAngle], 0.0);
  EXPECT_EQ(exact.networks[2].walk[in::kStanceKneeAngle], lpd.networks[2].walk[in::kStanceKneeAngle]);
  const Controller noisy = bootstrap_individual(lpd, control::Topology::kRSIL, 0.005, rng);
  EXPECT_EQ(noisy.connection_count(), 18 + 15);
  EXPECT_NE(noisy.networks[0].walk[in::kStanceAnkleAngle], 0.0);
}

RunConfig tiny_config(std::uint64_t seed) {
  RunConfig config;
  config.population = 8;
  config.generations = 3;
  config.seed = seed;
  config.trial.max_time = 0.8;  // short trials: the test checks bookkeeping, not walking
  return config;
}

biped2d::Params params() { return {}; }

std::vector<GenerationStats> run_all(RunState& s, int threads) {
  std::vector<GenerationStats> all;
  while (s.generation < s.config.generations) all.push_back(run_generation(s, params(), threads));
  return all;
}

TEST(Strategy, SameSeedSameRunOnOneAndTwoThreads) {
  RunState one = start_run(tiny_config(3)), two = start_run(tiny_config(3));
  const auto a = run_all(one, 1), b = run_all(two, 2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t g = 0; g < a.size(); ++g) {
    EXPECT_EQ(a[g].best, b[g].best);
    EXPECT_EQ(a[g].mean, b[g].mean);
    EXPECT_EQ(a[g].sd, b[g].sd);
  }
  EXPECT_EQ(io::to_json(one.population.back()), io::to_json(two.population.back()));
  RunState other = start_run(tiny_config(4));
  EXPECT_NE(run_all(other, 2).back().mean, a.back().mean);
}

// --trials-per-individual K: each individual walks K terrains, the first the one a K = 1 run
// draws; its fitness is their mean, the fall share counts every trial, and so do evaluations.
TEST(Strategy, SeveralTerrainsPerIndividualAverageTheirFitness) {
  RunConfig config = tiny_config(21);
  const RunState single = start_run(config);
  config.trials_per_individual = 3;
  RunState s = start_run(config);
  const trial::TrialBatch batch = generation_batch(s), one = generation_batch(single);
  ASSERT_EQ(batch.tasks.size(), 3 * s.population.size());
  for (std::size_t i = 0; i < s.population.size(); ++i) {
    EXPECT_EQ(batch.tasks[3 * i].controller, static_cast<int>(i));
    EXPECT_EQ(batch.tasks[3 * i + 2].controller, static_cast<int>(i));
    EXPECT_EQ(batch.tasks[3 * i].terrain_seed, one.tasks[i].terrain_seed);
    EXPECT_NE(batch.tasks[3 * i + 1].terrain_seed, batch.tasks[3 * i].terrain_seed);
  }
  trial::ThreadBatchRunner runner(1);
  const std::vector<trial::TrialResult> results = runner.run(params(), batch);
  std::vector<double> means(s.population.size(), 0.0);
  int falls = 0;
  for (std::size_t t = 0; t < results.size(); ++t) {
    means[t / 3] += results[t].fitness / 3.0;
    falls += results[t].fell();
  }
  const GenerationStats stats = run_generation(s, params(), 2);
  EXPECT_DOUBLE_EQ(stats.best, *std::max_element(means.begin(), means.end()));
  EXPECT_NEAR(stats.mean, std::accumulate(means.begin(), means.end(), 0.0) / means.size(), 1e-12);
  EXPECT_DOUBLE_EQ(stats.fall_percent, 100.0 * falls / results.size());
  EXPECT_EQ(stats.evaluations, static_cast<long long>(results.size()));
  // The count travels in the checkpoint; a run with one terrain keeps its old form.
  EXPECT_EQ(io::run_state_from_json(io::Field(io::to_json(s), "checkpoint.json")).config.trials_per_individual, 3);
  EXPECT_FALSE(io::to_json(single)["config"].contains("trials_per_individual"));
}

TEST(Strategy, ElitismCopiesTheBestUnchanged) {
  RunState s = start_run(tiny_config(5));
  const std::vector<Controller> before = s.population;
  run_generation(s, params(), 2);
  const Controller& elite = s.elites.back().controller;
  EXPECT_EQ(io::to_json(s.population[0])["networks"], io::to_json(elite)["networks"]);
  bool found = false;
  for (const auto& c : before) found = found || io::to_json(c)["networks"] == io::to_json(elite)["networks"];
  EXPECT_TRUE(found);
  EXPECT_EQ(s.elites.back().controller.provenance.generation, 0);
  EXPECT_EQ(s.elites.back().controller.provenance.note, "the best individual of generation 0");
}

// An elite of a run from a start that carries a note (a tournament winner, say) says it is this
// run's elite, and keeps the start's note as the start's, not as its own.
TEST(Strategy, AnElitesNoteIsItsOwnAndNamesTheStartsAsTheStarts) {
  Controller start = io::load_controller(WALKLAB_ASSET_DIR "/controllers/lpd-bootstrap.json");
  start.provenance.note = "tournament winner of some-run: the elite of generation 198";
  RunConfig config = tiny_config(5);
  config.population = 4;
  config.generations = 1;
  config.trial.max_time = 0.3;  // the note, not the walking: kept cheap under the sanitizers
  RunState s = start_run(config, &start);
  run_all(s, 1);
  const control::Provenance& p = s.elites.back().controller.provenance;
  EXPECT_EQ(p.generation, 0);
  EXPECT_EQ(p.note, "the best individual of generation 0; the run's start: " + start.provenance.note);
  // The population itself is untouched: the next generation's elite says the same of itself.
  EXPECT_EQ(s.population[0].provenance.note, start.provenance.note);
}

// The paper's schedule (§3.5.2) steps on every generation; with roughness_max_falls a generation
// in which more trials fell holds it, and the step travels in the checkpoint.
TEST(Strategy, RoughnessScheduleStepsOnlyAfterGenerationsWithFewFalls) {
  RunConfig config = tiny_config(31);
  config.generations = 5;
  config.roughness = 0.0;
  config.roughness_end = 1.0;
  config.roughness_generations = 4;
  RunState linear = start_run(config);
  const auto paper = run_all(linear, 2);
  for (int g = 0; g < config.generations; ++g) EXPECT_DOUBLE_EQ(paper[g].roughness, std::min(1.0, g / 4.0));
  EXPECT_EQ(linear.roughness_step, linear.generation);
  EXPECT_FALSE(io::to_json(linear).contains("roughness_step"));

  // Random LPD walkers in 1.5 s trials: some fall in every generation, so a limit of 0 % holds
  // the terrain flat throughout, and one of 100 % is the paper's schedule again.
  config.roughness_max_falls = 0.0;
  RunState held = start_run(config);
  const auto stats = run_all(held, 2);
  int step = 0;
  for (const GenerationStats& g : stats) {
    EXPECT_DOUBLE_EQ(g.roughness, roughness_at(config, step)) << "generation " << g.generation;
    step += g.fall_percent <= config.roughness_max_falls;
  }
  EXPECT_EQ(held.roughness_step, step);
  ASSERT_LT(step, config.generations) << "no generation held the schedule: the test needs falls";
  const RunState back = io::run_state_from_json(io::Field(io::to_json(held), "checkpoint.json"));
  EXPECT_EQ(back.roughness_step, held.roughness_step);
  EXPECT_EQ(back.config.roughness_max_falls, 0.0);
  EXPECT_DOUBLE_EQ(current_roughness(back), current_roughness(held));
  EXPECT_THROW(io::run_state_from_json(io::Field([&] {
                 io::Json j = io::to_json(held);
                 j["roughness_step"] = held.generation + 1;  // a step beyond the generations run
                 return j;
               }(), "checkpoint.json")),
               InputError);
}

std::string log_without_wall_time(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i != 8) out << cells[i] << ',';  // column 8: wall_seconds
    out << '\n';
  }
  return out.str();
}

TEST(RunFolder, ResumedRunEqualsUninterruptedRun) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_resume_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  RunConfig config = tiny_config(9);
  config.generations = 4;
  // An adaptive roughness schedule, so that its step has to survive the resume too.
  config.roughness = 0.0;
  config.roughness_generations = 4;
  config.roughness_max_falls = 0.0;

  // Uninterrupted.
  auto whole = RunFolder::create(root / "whole");
  RunState a = start_run(config);
  whole.checkpoint(a);
  while (a.generation < a.config.generations) {
    const auto g = run_generation(a, params(), 2);
    whole.record(g, a);
  }

  // Stopped after two generations, with a log row the checkpoint never saw, then resumed.
  auto part = RunFolder::create(root / "part");
  RunState b = start_run(config);
  part.checkpoint(b);
  for (int g = 0; g < 2; ++g) part.record(run_generation(b, params(), 1), b);
  { std::ofstream(part.log_path(), std::ios::app) << "2,999,999,999,999,999,0,0,0,0,0,1\n"; }  // a whole row
  RunState resumed = RunFolder::open(root / "part").load();
  EXPECT_EQ(resumed.generation, 2);
  while (resumed.generation < resumed.config.generations) part.record(run_generation(resumed, params(), 2), resumed);

  ASSERT_LT(a.roughness_step, a.generation) << "no generation held the schedule: the resume did not carry a held step";
  EXPECT_EQ(log_without_wall_time(whole.log_path()), log_without_wall_time(part.log_path()));
  a.wall_seconds = resumed.wall_seconds = 0.0;
  EXPECT_EQ(io::to_json(a), io::to_json(resumed));
  EXPECT_EQ(io::to_json(io::load_controller(whole.best_path())), io::to_json(io::load_controller(part.best_path())));
  EXPECT_THROW(RunFolder::create(root / "whole"), InputError);
  std::filesystem::remove_all(root);
}

// Readers of a run that may still be going (tournament, prune's source, the run browser) read
// its checkpoint and leave its log alone; only a resume trims the log to the checkpoint.
TEST(RunFolder, ReadLeavesTheLogAlone) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_read_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  auto folder = RunFolder::create(root);
  RunState s = start_run(tiny_config(14));
  folder.record(run_generation(s, params(), 2), s);
  // The running process has appended generation 1's row and not yet written its checkpoint.
  { std::ofstream(folder.log_path(), std::ios::app) << "1,5,5,5,0,5,0,16,0.2,18,0,1\n"; }
  auto text = [&] {
    std::ifstream in(folder.log_path());
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = text();
  const RunState read = RunFolder::open(root).read();
  EXPECT_EQ(text(), before);
  EXPECT_EQ(read.generation, 1);
  EXPECT_EQ(io::to_json(read), io::to_json(s));
  RunFolder::open(root).load();
  EXPECT_EQ(text().find("1,5,5,5"), std::string::npos);  // the resume drops the unseen row
  std::filesystem::remove_all(root);
}

// A resume refuses a log row it cannot keep (a mended log with a stray line), naming the line and
// leaving the log as it was; a last row cut short by a crash is dropped, and the rows the
// checkpoint has seen stay.
TEST(RunFolder, ResumeRefusesAStrayRowAndDropsACutOne) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_stray_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  auto folder = RunFolder::create(root);
  RunState s = start_run(tiny_config(14));
  folder.record(run_generation(s, params(), 2), s);
  folder.record(run_generation(s, params(), 2), s);
  auto text = [&] {
    std::ifstream in(folder.log_path());
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string whole = text();
  { std::ofstream(folder.log_path(), std::ios::app) << "2,5,5,5,0,5,0,16,0.2"; }  // cut mid-row
  RunFolder::open(root).load();
  EXPECT_EQ(text(), whole);
  { std::ofstream(folder.log_path(), std::ios::app) << "garbage\n1,5,5\n"; }
  const std::string stray = text();
  try {
    RunFolder::open(root).load();
    ADD_FAILURE() << "a stray row was kept";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("log.csv: line 4 is not a row of this log"), std::string::npos) << e.what();
  }
  EXPECT_EQ(text(), stray);
  std::filesystem::remove_all(root);
}

// One writer at a time: a second lock on a folder being written is refused, with the folder
// named, and the folder is free again once the first run lets go.
TEST(RunFolder, OneWriterAtATime) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_lock_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  const auto folder = RunFolder::create(root);
  folder.checkpoint(start_run(tiny_config(3)));
  {
    RunFolderLock held = folder.lock_for_writing();
    try {
      (void)RunFolder::open(root).lock_for_writing();
      ADD_FAILURE() << "a second writer was let in";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(root.string() + ": another run is writing"), std::string::npos) << e.what();
    }
    const RunFolderLock moved = std::move(held);
    EXPECT_THROW((void)folder.lock_for_writing(), InputError);  // the lock went with the move
  }
  EXPECT_NO_THROW((void)folder.lock_for_writing());
  // A run made with its lock holds it from the start: a second start on the folder is refused
  // before it can truncate the first's log.
  const auto second = root / "second";
  RunFolderLock writing;
  const auto made = RunFolder::create(second, &writing);
  EXPECT_TRUE(writing.held());
  { std::ofstream(made.log_path(), std::ios::app) << "0,1,1,1,0,1,0,4,0.1,18,0,1\n"; }
  EXPECT_THROW(RunFolder::create(second), InputError);
  std::ifstream log(made.log_path());
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(log), {}, '\n'), 2) << "the first run's log was touched";
  std::filesystem::remove_all(root);
}

// A start whose first checkpoint cannot be written (a full disk) leaves no half-made run: a
// folder it made is gone, one that was there keeps only what it held, and the name is free for
// the next start. A folder that a start cut short before its checkpoint left with a log of its
// header alone (as WalkLab did before the checkpoint came first) is taken by a new start, and a
// resume says why there is nothing to resume.
TEST(RunFolder, FailedStartLeavesTheFolderAsItWas) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_begin_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  const RunState s = start_run(tiny_config(5));

  // Made here: a start walker that would not load is not written, and the folder goes with it.
  control::Controller broken = s.population.front();
  broken.networks[0].walk[0] = std::nan("");
  broken.networks[0].mask[0] = true;
  EXPECT_THROW(RunFolder::begin(root / "new", s, nullptr, &broken), InputError);
  EXPECT_FALSE(std::filesystem::exists(root / "new"));

  // There before, with a file of its own: the checkpoint cannot be written (its temporary
  // name is a folder), and the folder keeps its file and nothing else.
  const auto given = root / "given";
  std::filesystem::create_directories(given / "checkpoint.json.tmp");
  { std::ofstream(given / "checkpoint.json.tmp" / "keep") << "x"; }
  { std::ofstream(given / "notes.txt") << "mine"; }
  EXPECT_THROW(RunFolder::begin(given, s), InputError);
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(given)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"checkpoint.json.tmp", "notes.txt"}));
  // The same folder named through one that does not exist yet ("typo/../given" does not exist
  // until "typo" is made): it was taken for a folder made here and removed whole, notes and all.
  EXPECT_THROW(RunFolder::begin(root / "typo" / ".." / "given", s), InputError);
  EXPECT_TRUE(std::filesystem::exists(given / "notes.txt"));
  EXPECT_TRUE(std::filesystem::exists(given / "checkpoint.json.tmp" / "keep"));
  std::filesystem::remove_all(given / "checkpoint.json.tmp");
  RunFolderLock writing;
  const RunFolder made = RunFolder::begin(given, s, &writing);
  EXPECT_TRUE(writing.held());
  EXPECT_EQ(io::to_json(RunFolder::open(given).read()), io::to_json(s));
  std::ifstream log(made.log_path());
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header, RunFolder::log_header());

  // Stuck the old way: a header-only log, no checkpoint.
  const auto stuck = root / "stuck";
  std::filesystem::create_directories(stuck);
  { std::ofstream(stuck / "log.csv") << RunFolder::log_header() << '\n'; }
  try {
    (void)RunFolder::open(stuck);
    ADD_FAILURE() << "a folder without a checkpoint was opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stopped before its first one"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(RunFolder::begin(stuck, s));
  EXPECT_TRUE(std::filesystem::exists(stuck / "checkpoint.json"));
  // A log with rows is a run's, checkpoint or not.
  const auto logged = root / "logged";
  std::filesystem::create_directories(logged);
  { std::ofstream(logged / "log.csv") << RunFolder::log_header() << "\n0,1,1,1,0,1,0,8,0.1,18,0,0\n"; }
  EXPECT_THROW(RunFolder::begin(logged, s), InputError);
  EXPECT_TRUE(std::filesystem::exists(logged / "log.csv"));
  std::filesystem::remove_all(root);
}

// A log written before the roughness column resumes with the column, its rows given the
// roughness their (linear) schedule had, so that the log stays one table.
TEST(RunFolder, OldLogGetsTheRoughnessColumnOnResume) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_oldlog_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  RunConfig config = tiny_config(12);
  config.roughness = 0.5;
  config.roughness_end = 1.0;
  config.roughness_generations = 2;
  auto folder = RunFolder::create(root);
  RunState s = start_run(config);
  for (int g = 0; g < 2; ++g) folder.record(run_generation(s, params(), 2), s);
  {
    std::ofstream old(folder.log_path(), std::ios::trunc);
    old << "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,connections,pruning\n"
        << "0,1,1,1,0,1,0,8,0.1,18,0\n1,2,2,2,0,2,0,16,0.2,18,0,0.75\n";  // the second row already has it
  }
  const RunState resumed = RunFolder::open(root).load();
  std::ifstream in(folder.log_path());
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, RunFolder::log_header());
  EXPECT_EQ(first, "0,1,1,1,0,1,0,8,0.1,18,0,0.5");
  EXPECT_EQ(second, "1,2,2,2,0,2,0,16,0.2,18,0,0.75");
  EXPECT_EQ(resumed.generation, 2);
  std::filesystem::remove_all(root);
}

TEST(Strategy, PruningStopsWhenRecentElitesFallBelowNinetyPercent) {
  RunConfig config = tiny_config(21);
  config.topology = control::Topology::kSIL;
  config.mutation.sigma = 0.005;
  config.generations = 6;
  config.pruning.enabled = true;
  config.pruning.interval = 1;
  config.pruning.recent_elites = 2;
  config.pruning.after_generations = 1;
  config.pruning.reference_median = 1e6;  // unreachable: the first check stops pruning
  Rng rng(1);
  const Controller seed = bootstrap_individual(random_lpd_individual(rng), control::Topology::kFIL, 0.0, rng);
  RunState s = start_run(config, &seed, 0.005);
  const auto first = run_generation(s, params(), 2);
  EXPECT_TRUE(first.pruning);
  EXPECT_LT(s.population[1].connection_count(), 96);
  EXPECT_EQ(s.population[0].connection_count(), 96);  // the elite is never pruned
  run_generation(s, params(), 2);
  EXPECT_FALSE(s.pruning_active);
  EXPECT_EQ(s.pruning_stopped_at, 1);
  EXPECT_TRUE(s.pruning_stopped_by == PruningStop::kRule);
  EXPECT_EQ(s.config.generations, 3);  // stop + 1 + after
}

// The FIL walker the pruning tests start from, and a FIL run of it three generations long:
// enough elites for a reference of 3.
Controller fil_seed() {
  Rng rng(1);
  return bootstrap_individual(random_lpd_individual(rng), control::Topology::kFIL, 0.0, rng);
}
RunState fil_run_to_prune(std::uint64_t seed, int population, double trial_seconds) {
  RunConfig config = tiny_config(seed);
  config.population = population;
  config.trial.max_time = trial_seconds;
  config.topology = control::Topology::kFIL;
  const Controller start = fil_seed();
  RunState s = start_run(config, &start, 0.005);
  for (int g = 0; g < 3; ++g) run_generation(s, params(), 1);
  return s;
}

// WalkLab's cap (PruningSpec): a rule that never fires still ends the phase after the cap, and
// the generations without pruning follow; the cap survives a checkpoint, and a run from before it
// (no cap in its checkpoint) loads without one.
TEST(Strategy, PruningStopsAtItsCapAndTheGenerationsAfterFollow) {
  RunState s = fil_run_to_prune(22, 6, 0.5);
  PruningStart start;
  start.reference_generations = 3;
  start.max_generations = 2;
  start.after_generations = 1;
  EXPECT_EQ(s.population.front().name, "FIL");
  begin_pruning(s, start);
  for (const Controller& c : s.population) EXPECT_EQ(c.name, "SIL");  // a pruning run's walkers
  s.config.pruning.interval = 1;
  s.config.pruning.recent_elites = 2;
  s.config.pruning.reference_median = -1e9;  // the rule cannot fire: only the cap ends pruning
  EXPECT_EQ(s.config.pruning.started_at, 3);
  EXPECT_EQ(s.config.generations, 6);  // start + cap + after

  const io::Json saved = io::to_json(s);
  EXPECT_EQ(saved["config"]["pruning"]["max_generations"], 2);
  const RunState loaded = io::run_state_from_json(io::Field(saved, "checkpoint.json"));
  EXPECT_EQ(loaded.config.pruning.max_generations, 2);
  EXPECT_EQ(loaded.config.pruning.started_at, 3);
  io::Json old = saved;
  old["config"]["pruning"].erase("max_generations");
  old["config"]["pruning"].erase("started_at");
  EXPECT_EQ(io::run_state_from_json(io::Field(old, "checkpoint.json")).config.pruning.max_generations, 0);

  const GenerationStats first = run_generation(s, params(), 1);
  EXPECT_TRUE(first.pruning);
  EXPECT_FALSE(first.pruning_stopped);
  EXPECT_TRUE(s.pruning_active);
  const GenerationStats second = run_generation(s, params(), 1);
  EXPECT_FALSE(second.pruning);  // the phase's last generation breeds the next without pruning
  EXPECT_TRUE(second.pruning_stopped);
  EXPECT_FALSE(s.pruning_active);
  EXPECT_EQ(s.pruning_stopped_at, 4);
  // What stopped it is recorded, and survives a checkpoint (the result line had guessed it
  // from the generation: a rule and a cap firing together read as the cap).
  EXPECT_TRUE(s.pruning_stopped_by == PruningStop::kCap);
  EXPECT_TRUE(io::run_state_from_json(io::Field(io::to_json(s), "checkpoint.json")).pruning_stopped_by == PruningStop::kCap);
  EXPECT_FALSE(io::to_json(loaded).contains("pruning_stopped_by"));  // while pruning, as before
  EXPECT_EQ(s.config.generations, 6);  // stop + 1 + after
  EXPECT_FALSE(run_generation(s, params(), 1).pruning);
}

// A pruning run's walkers are SIL, whichever parent a child copies: crossover had taken the
// first parent's FIL label with mask bits of a pruned second parent, a walker that would not
// load again, so the run's best.json was refused and its checkpoint would not resume (session
// 34's walkthrough, at its third generation). A checkpoint written that way still resumes.
TEST(Strategy, APruningRunsWalkersAreSilAndItsCheckpointLoads) {
  const Controller seed = fil_seed();
  RunState s = fil_run_to_prune(23, 10, 0.3);
  PruningStart start;
  start.reference_generations = 3;
  start.max_generations = 5;
  begin_pruning(s, start);
  s.config.pruning.interval = 1;
  s.config.pruning.reference_median = -1e9;  // only the cap ends pruning
  const auto every_walker_loads = [](const RunState& state) {
    for (const Controller& c : state.population)
      if (c.topology != control::Topology::kSIL || !control::links_match_topology(c)) return false;
    for (const Elite& e : state.elites)
      if (!control::links_match_topology(e.controller)) return false;
    return true;
  };
  EXPECT_TRUE(every_walker_loads(s));
  int pruned_walkers = 0;
  for (int g = 0; g < 4; ++g) {
    run_generation(s, params(), 1);
    ASSERT_TRUE(every_walker_loads(s)) << "generation " << s.generation - 1;
  }
  for (const Controller& c : s.population) pruned_walkers += c.connection_count() < seed.connection_count();
  EXPECT_GE(pruned_walkers, 2);  // children of pruned parents: the case that went wrong
  const io::Json saved = io::to_json(s);
  EXPECT_NO_THROW(io::run_state_from_json(io::Field(saved, "checkpoint.json")));

  // A checkpoint of the old labels: every walker called FIL, pruned or not (every other one
  // the unpruned start). It loads (the pruned ones as SIL), and its next generation's children
  // are all SIL.
  io::Json old = saved;
  for (std::size_t i = 0; i < old["population"].size(); i += 2) old["population"][i] = io::to_json(seed);
  for (io::Json& c : old["population"]) c["topology"] = "FIL";
  for (io::Json& e : old["elites"]) e["controller"]["topology"] = "FIL";
  RunState resumed = io::run_state_from_json(io::Field(old, "checkpoint.json"));
  bool some_still_fil = false;
  for (const Controller& c : resumed.population) some_still_fil |= c.topology == control::Topology::kFIL;
  EXPECT_TRUE(some_still_fil);  // the unpruned ones keep their label: the children must not
  resumed.config.pruning.interval = 1000;  // a generation that prunes nothing relabels nothing
  resumed.config.parent_fraction = 1.0;    // and every walker a parent: unpruned and pruned mix
  run_generation(resumed, params(), 1);
  EXPECT_TRUE(every_walker_loads(resumed));
  // Outside a pruning run a FIL file must still have its links.
  io::Json fil = io::to_json(s.population.back());
  fil["topology"] = "FIL";
  EXPECT_THROW(io::controller_from_json(io::Field(fil, "fil.json")), InputError);
}

// `evolve --resume DIR --stop-pruning`: pruning ends after the last generation run, as if the
// stop rule had fired there.
TEST(Strategy, StopPruningEndsThePhaseAfterTheLastGeneration) {
  RunState s = start_run(RunConfig{});
  s.config.topology = control::Topology::kFIL;
  s.generation = 60;
  s.elite_history.assign(60, 5.0);
  EXPECT_THROW(stop_pruning(s), InputError);
  PruningStart start;
  start.after_generations = 30;
  begin_pruning(s, start);
  s.generation = 100;
  stop_pruning(s);
  EXPECT_FALSE(s.pruning_active);
  EXPECT_EQ(s.pruning_stopped_at, 99);
  EXPECT_TRUE(s.pruning_stopped_by == PruningStop::kByHand);
  EXPECT_EQ(io::to_json(s)["pruning_stopped_by"], "hand");
  EXPECT_EQ(s.config.generations, 130);
  EXPECT_THROW(stop_pruning(s), InputError);
  // Pruned once: a second pruning of the pruning run is refused (its reference median would
  // come from the first pruning's generations), while a SIL run that is not one may be pruned.
  s.generation = 130;
  s.elite_history.assign(130, 5.0);
  EXPECT_NE(pruning_refusal(s, 50).find("a pruning run already"), std::string::npos);
  EXPECT_THROW(begin_pruning(s, start), InputError);
  RunState sil = start_run(RunConfig{});
  sil.config.topology = control::Topology::kSIL;
  sil.elite_history.assign(60, 5.0);
  EXPECT_EQ(pruning_refusal(sil, 50), "");
}

TEST(Strategy, CmaesRunIsThreadIndependentAndResumesExactly) {
  const auto root = std::filesystem::temp_directory_path() / ("walklab_cmaes_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  RunConfig config = tiny_config(13);
  config.population = 6;
  config.trial.max_time = 1.0;
  config.optimizer = Optimizer::kCmaes;
  config.topology = control::Topology::kFIL;
  config.mutation.sigma = 0.05;
  Rng rng(2);
  const Controller lpd = random_lpd_individual(rng);

  auto whole = RunFolder::create(root / "whole");
  RunState a = start_run(config, &lpd);
  EXPECT_FALSE(a.config.elitism);
  ASSERT_TRUE(a.cmaes.has_value());
  EXPECT_EQ(a.cmaes->reference.connection_count(), 96);
  whole.checkpoint(a);
  while (a.generation < a.config.generations) whole.record(run_generation(a, params(), 2), a);

  auto part = RunFolder::create(root / "part");
  RunState b = start_run(config, &lpd);
  part.checkpoint(b);
  part.record(run_generation(b, params(), 1), b);
  RunState resumed = RunFolder::open(root / "part").load();
  while (resumed.generation < resumed.config.generations) part.record(run_generation(resumed, params(), 1), resumed);

  EXPECT_EQ(log_without_wall_time(whole.log_path()), log_without_wall_time(part.log_path()));
  a.wall_seconds = resumed.wall_seconds = 0.0;
  EXPECT_EQ(io::to_json(a), io::to_json(resumed));
  EXPECT_EQ(io::to_json(a)["cmaes"], io::to_json(resumed)["cmaes"]);
  // The search moved: the mean left the start and the step size adapted.
  EXPECT_NE(a.cmaes->state.mean, GenomeCoding(a.cmaes->reference).encode(a.cmaes->reference));
  EXPECT_NE(a.cmaes->state.sigma, 0.05);
  EXPECT_EQ(a.cmaes->state.updates, 3);
  // CMA-ES runs do not prune (their mask is fixed by the coding).
  EXPECT_NE(pruning_refusal(a, 1).find("CMA-ES"), std::string::npos);
  // A CMA-ES checkpoint without its search state is refused; an ES checkpoint without the
  // optimizer key (as every one before CMA-ES) loads as the paper's strategy.
  io::Json broken = io::to_json(a);
  broken.erase("cmaes");
  EXPECT_THROW(io::run_state_from_json(io::Field(broken, "checkpoint.json")), InputError);
  io::Json es = io::to_json(start_run(tiny_config(13)));
  ASSERT_FALSE(es["config"].contains("optimizer"));
  const RunState loaded = io::run_state_from_json(io::Field(es, "checkpoint.json"));
  EXPECT_TRUE(loaded.config.optimizer == Optimizer::kPaperEs);
  EXPECT_FALSE(loaded.cmaes.has_value());
  std::filesystem::remove_all(root);
}

// evolve --search initiation: every individual walks with the start's walking weights, its
// initiation differs, and the choice survives a checkpoint (a resume searches the same space).
TEST(Strategy, CmaesInitiationSearchKeepsTheWalkingWeights) {
  RunConfig config = tiny_config(17);
  config.population = 6;
  config.trial.max_time = 1.0;
  config.optimizer = Optimizer::kCmaes;
  config.cmaes_search = CmaesSearch::kInitiation;
  config.mutation.sigma = 0.05;
  Rng rng(3);
  const Controller lpd = random_lpd_individual(rng);
  RunState s = start_run(config, &lpd);
  run_generation(s, params(), 1);
  ASSERT_EQ(s.generation, 1);
  int init_moved = 0;
  for (const Controller& c : s.population)
    for (int n = 0; n < c.network_count; ++n)
      for (int i = 0; i < c.input_count; ++i) {
        EXPECT_EQ(c.networks[n].walk[i], lpd.networks[n].walk[i]);
        init_moved += c.networks[n].init[i] != lpd.networks[n].init[i];
      }
  EXPECT_GT(init_moved, 0);
  const io::Json saved = io::to_json(s);
  EXPECT_EQ(saved["config"]["cmaes_search"], "initiation");
  const RunState loaded = io::run_state_from_json(io::Field(saved, "checkpoint.json"));
  EXPECT_TRUE(loaded.config.cmaes_search == CmaesSearch::kInitiation);
  EXPECT_EQ(io::to_json(loaded)["cmaes"], saved["cmaes"]);
  // Resumed from its checkpoint, the run goes on exactly as an uninterrupted one, here with two
  // terrains an individual as well.
  config.trials_per_individual = 2;
  RunState whole = start_run(config, &lpd), part = start_run(config, &lpd);
  run_generation(whole, params(), 2);
  run_generation(whole, params(), 2);
  run_generation(part, params(), 1);
  RunState resumed = io::run_state_from_json(io::Field(io::to_json(part), "checkpoint.json"));
  run_generation(resumed, params(), 1);
  EXPECT_EQ(io::to_json(resumed)["cmaes"], io::to_json(whole)["cmaes"]);
  EXPECT_EQ(resumed.evaluations, 2LL * 2 * config.population);
  // A search-everything run's checkpoint keeps its old form.
  config.cmaes_search = CmaesSearch::kAll;
  EXPECT_FALSE(io::to_json(start_run(config, &lpd))["config"].contains("cmaes_search"));
  // The 3D walker has no gait initiation to search (paper §2.6).
  config.cmaes_search = CmaesSearch::kInitiation;
  config.model = "3d";
  EXPECT_THROW(start_run(config, &lpd), InputError);
}

}  // namespace
}  // namespace walklab::evolution
