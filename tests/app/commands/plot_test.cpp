// `walklab plot`: each figure kind writes a PNG; bad input is an InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/survival.hpp"
#include "app/commands.hpp"
#include "control/controller.hpp"
#include "io/controller_json.hpp"
#include "render/media.hpp"
#include "core/error.hpp"
#include "trial/evaluate.hpp"

namespace walklab::app {
namespace {

std::filesystem::path plot_temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("walklab-plot-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

nlohmann::json run_json(PlotOptions o) {
  o.json = true;
  o.progress = false;
  ::testing::internal::CaptureStdout();
  const int code = run_plot(o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 0);
  return nlohmann::json::parse(out);
}

TEST(Plot, FitnessFromRunFolders) {
  const auto dir = plot_temp_dir();
  for (int run = 0; run < 2; ++run) {
    std::filesystem::create_directories(dir / ("run" + std::to_string(run)));
    std::ofstream log(dir / ("run" + std::to_string(run)) / "log.csv");
    log << "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,"
           "connections,pruning\n";
    for (int g = 0; g < 30; ++g)
      log << g << ',' << 5 + g + run << ',' << g / 2.0 << ",0,0,0,0,0,0,18,0\n";
  }
  PlotOptions o;
  o.kind = "fitness";
  o.runs = {(dir / "run0").string(), (dir / "run1" / "log.csv").string()};
  o.out = (dir / "fitness.png").string();
  o.size = "800x500";
  const nlohmann::json j = run_json(o);
  EXPECT_EQ(j["runs"], 2);
  EXPECT_EQ(j["generations"], 30);
  EXPECT_DOUBLE_EQ(j["best_final"].get<double>(), 34.5);
  EXPECT_EQ(j["runs_by_generation"].size(), 1u);
  const cv::Mat png = render::read_image(o.out);
  EXPECT_EQ(png.size(), cv::Size(800, 500));

  // A third run of 20 generations: from generation 20 the curves are two runs' (said, not
  // silently averaged), their end the mean of those two.
  {
    std::filesystem::create_directories(dir / "run2");
    std::ofstream log(dir / "run2" / "log.csv");
    log << "generation,best,mean\n";
    for (int g = 0; g < 20; ++g) log << g << ',' << 100 << ',' << 1 << "\n";
  }
  o.runs.push_back((dir / "run2").string());
  const nlohmann::json three = run_json(o);
  EXPECT_EQ(three["runs"], 3);
  EXPECT_EQ(three["runs_final"], 2);
  EXPECT_DOUBLE_EQ(three["best_final"].get<double>(), 34.5);
  ASSERT_EQ(three["runs_by_generation"].size(), 2u);
  EXPECT_EQ(three["runs_by_generation"][0]["runs"], 3);
  EXPECT_EQ(three["runs_by_generation"][0]["last_generation"], 19);
  EXPECT_EQ(three["runs_by_generation"][1]["first_generation"], 20);
  EXPECT_EQ(three["runs_by_generation"][1]["runs"], 2);
  o.json = false;
  o.progress = false;
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run_plot(o), 0);
  const std::string text = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(text.find("not every run has every generation, so the curves average 3 runs over generations 0 to 19 and "
                      "2 runs over generations 20 to 29"),
            std::string::npos)
      << text;
  std::filesystem::remove_all(dir);
}

TEST(Plot, PhasesStitchLpdFilAndPruning) {
  const auto dir = plot_temp_dir();
  // An LPD run of 20 generations, a FIL run of 30, a pruning run of 25 that pruned up to its 15th.
  auto write = [&](const std::string& name, int generations, int first, int last_pruned) {
    std::filesystem::create_directories(dir / name);
    std::ofstream log(dir / name / "log.csv");
    log << "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,"
           "connections,pruning\n";
    for (int g = 0; g < generations; ++g)
      log << first + g << ",30,10,0,0,0,0,0,0,18," << (g <= last_pruned && g % 5 == 0) << "\n";
  };
  write("lpd", 20, 0, -1);
  write("fil", 30, 0, -1);
  write("prune", 25, 30, 15);
  PlotOptions o;
  o.kind = "phases";
  o.phases = {"LPD=" + (dir / "lpd").string(), "FIL=" + (dir / "fil").string(),
              "pruning=" + (dir / "prune").string()};
  o.out = (dir / "phases.png").string();
  const nlohmann::json j = run_json(o);
  ASSERT_EQ(j["phases"].size(), 4u);
  EXPECT_EQ(j["phases"][0]["name"], "LPD");
  EXPECT_DOUBLE_EQ(j["phases"][0]["scale"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["phases"][1]["start"], 20.0);
  EXPECT_EQ(j["phases"][2]["name"], "pruning");
  EXPECT_EQ(j["phases"][2]["end"], 66.0);  // 50 + 16 pruning generations (0 to 15)
  EXPECT_EQ(j["phases"][3]["name"], "post-pruning");
  EXPECT_EQ(j["phases"][3]["end"], 75.0);
  EXPECT_FALSE(render::read_image(o.out).empty());
  o.phases = {"FIL"};
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

// Two optimisers with different population sizes compare at equal evaluations: --up-to cuts
// each log by its evaluations column, and the JSON averages each one's last 10 generations.
TEST(Plot, OptimizersCompareAtEqualEvaluations) {
  const auto dir = plot_temp_dir();
  auto write = [&](const std::string& name, int generations, int lambda, double slope) {
    std::filesystem::create_directories(dir / name);
    std::ofstream log(dir / name / "log.csv");
    log << "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,"
           "connections,pruning\n";
    for (int g = 0; g < generations; ++g)
      log << g << ',' << 2 * slope * g << ',' << slope * g << ',' << slope * g << ",0,0," << g % 2 * 50 << ','
          << (g + 1) * lambda << ",0,96,0\n";
  };
  write("es", 40, 10, 1.0);     // 400 evaluations
  write("cma", 100, 4, 0.5);    // 400 evaluations
  // A row repeated (a run killed between its log and its checkpoint) counts once.
  { std::ofstream(dir / "es" / "log.csv", std::ios::app) << "15,30,15,15,0,0,50,160,0,96,0\n"; }
  PlotOptions o;
  o.kind = "optimizers";
  o.series = {"ES=" + (dir / "es").string(), "CMA-ES=" + (dir / "cma").string()};
  o.up_to = 200;  // ES: generations 0 to 19; CMA-ES: 0 to 49
  o.out = (dir / "optimizers.png").string();
  o.size = "900x500";
  const nlohmann::json j = run_json(o);
  ASSERT_EQ(j["series"].size(), 2u);
  EXPECT_EQ(j["series"][0]["name"], "ES");
  EXPECT_EQ(j["series"][0]["evaluations"], 200);
  EXPECT_DOUBLE_EQ(j["series"][0]["last10_mean"].get<double>(), 14.5);  // generations 10 to 19
  EXPECT_DOUBLE_EQ(j["series"][0]["last10_best"].get<double>(), 29.0);
  EXPECT_DOUBLE_EQ(j["series"][0]["last10_fall_percent"].get<double>(), 25.0);
  EXPECT_EQ(j["series"][1]["evaluations"], 200);
  EXPECT_DOUBLE_EQ(j["series"][1]["last10_mean"].get<double>(), 0.5 * 44.5);  // generations 40 to 49
  EXPECT_EQ(render::read_image(o.out).size(), cv::Size(900, 500));
  o.up_to = 1;  // nothing within one evaluation
  EXPECT_THROW(run_plot(o), InputError);
  o.up_to = 0;
  o.series = {"CMA-ES"};
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Plot, DensityFromTrials) {
  const auto dir = plot_temp_dir();
  PlotOptions o;
  o.kind = "density";
  o.controller = WALKLAB_TEST_DATA "/lpd-walker.json";
  o.strides = 30;
  o.seed = 4;
  o.out = (dir / "density.png").string();
  const nlohmann::json j = run_json(o);
  EXPECT_GE(j["strides"].get<int>(), 30);
  EXPECT_FALSE(render::read_image(o.out).empty());
  // A walker that never strides: no strides is an input error that says so.
  o.controller = asset_path("controllers/lpd-bootstrap.json");
  o.max_trials = 4;
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Plot, TransitionsOfOneTrial) {
  const auto dir = plot_temp_dir();
  PlotOptions o;
  o.kind = "transitions";
  o.trial.controller = WALKLAB_TEST_DATA "/lpd-walker.json";
  o.trial.seed = 4;
  o.out = (dir / "transitions.png").string();
  o.size = "900x500";
  const nlohmann::json j = run_json(o);
  EXPECT_GE(j["transitions"]["steps"].get<int>(), 10);  // 25 m on this terrain
  EXPECT_FALSE(j["fell"].get<bool>());
  EXPECT_GT(j["transitions"]["cmt"].get<double>(),
            j["transitions"]["simplest_walker_cmt"]["pre_emptive_push_off"].get<double>());
  EXPECT_EQ(render::read_image(o.out).size(), cv::Size(900, 500));
  // The trial's options are simulate's: a work budget of 1500 J ends it sooner.
  o.trial.work_budget = true;
  o.trial.budget = 1500.0;
  EXPECT_LT(run_json(o)["distance_m"].get<double>(), j["distance_m"].get<double>());
  // A walker that never takes a whole step, and a 3D controller: input errors.
  o.trial.controller = asset_path("controllers/lpd-bootstrap.json");
  EXPECT_THROW(run_plot(o), InputError);
  o.trial.controller = asset_path("controllers/3d-bootstrap.json");
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Plot, RoughnessSweepsWalkersOverTheSameTerrains) {
  const auto dir = plot_temp_dir();
  PlotOptions o;
  o.kind = "roughness";
  o.walkers = {WALKLAB_TEST_DATA "/lpd-walker.json", WALKLAB_TEST_DATA "/lpd-walker.json"};
  o.labels = {"first", "again"};
  o.roughness_values = {1.0, 0.0, 1.0};  // sorted, once each
  o.trials = 2;
  o.trial.seed = 4;
  o.trial.duration = 3.0;
  o.threads = 1;
  o.out = (dir / "roughness.png").string();
  o.csv = (dir / "roughness.csv").string();
  const nlohmann::json j = run_json(o);
  ASSERT_EQ(j["walkers"].size(), 2u);
  ASSERT_EQ(j["walkers"][0]["points"].size(), 2u);
  EXPECT_EQ(j["walkers"][0]["points"][0]["roughness"].get<double>(), 0.0);
  EXPECT_EQ(j["walkers"][1]["label"], "again");
  EXPECT_EQ(j["walkers"][0]["points"], j["walkers"][1]["points"]);  // the same walker, the same terrains
  EXPECT_EQ(render::read_image(o.out).size(), cv::Size(1600, 650));
  std::ifstream csv(o.csv);
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 4);
  // Labels must match the controllers; a 2D and a 3D walker do not share a roughness.
  o.labels = {"one"};
  EXPECT_THROW(run_plot(o), InputError);
  o.labels.clear();
  o.walkers = {WALKLAB_TEST_DATA "/lpd-walker.json", asset_path("controllers/3d-bootstrap.json")};
  EXPECT_THROW(run_plot(o), InputError);
  o.walkers.clear();
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

// A figure name WalkLab cannot write as an image is refused before the trials, with its type
// named as the problem (density and roughness had walked all their trials first).
TEST(Plot, OutThatIsNoImageIsRefusedBeforeTheTrials) {
  const auto dir = plot_temp_dir();
  const auto refused = [](const PlotOptions& o) {
    try {
      run_plot(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  PlotOptions o;
  o.kind = "roughness";
  o.walkers = {WALKLAB_TEST_DATA "/lpd-walker.json"};
  o.roughness_values = {0.0};
  o.trials = 1;
  o.trial.duration = 1.0;
  o.progress = false;
  for (const char* name : {"figure", "figure.bmpx"}) {
    o.out = (dir / name).string();
    EXPECT_EQ(refused(o), "--out: " + o.out + ": not an image type WalkLab writes; give .png");
  }
  o.kind = "density";
  o.controller = WALKLAB_TEST_DATA "/lpd-walker.json";
  o.strides = 1;
  o.max_trials = 1;
  o.out = (dir / "noext").string();
  EXPECT_EQ(refused(o), "--out: " + o.out + ": not an image type WalkLab writes; give .png");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

// plot ledger: each walker's bar is evaluate --ledger's numbers on the same terrains.
TEST(Plot, LedgerIsTheEvaluationsWorkDestination) {
  const auto dir = plot_temp_dir();
  PlotOptions o;
  o.kind = "ledger";
  o.walkers = {WALKLAB_TEST_DATA "/lpd-walker.json", asset_path("controllers/default.json")};
  o.trials = 2;
  o.trial.seed = 4;
  o.trial.roughness = 0.5;
  o.trial.duration = 3.0;
  o.threads = 1;
  o.out = (dir / "ledger.png").string();
  const nlohmann::json j = run_json(o);
  ASSERT_EQ(j["walkers"].size(), 2u);
  EXPECT_EQ(j["walkers"][1]["label"], "default");
  const control::Controller walker = io::load_controller(o.walkers[1]);
  trial::EvaluationSpec spec;
  spec.trials = 2;
  spec.seed = 4;
  spec.roughness = 0.5;
  spec.threads = 1;
  spec.config.torque_budget = 1000.0;  // the FIL walker's paper budget
  spec.config.max_time = 3.0;
  spec.config.measure_contact_work = true;
  const trial::EvaluationSummary s = trial::summarise(trial::evaluate(biped2d::Params{}, walker, spec));
  ASSERT_GT(s.walked(), 0);
  // Every part is the evaluation's, per metre over the walker's weight.
  const biped2d::Params model;
  const trial::WorkDestination expected = s.work_per_metre * (1.0 / (model.total_mass() * model.gravity));
  const auto& w = j["walkers"][1]["work_destination_cmt"];
  EXPECT_NEAR(w["positive"].get<double>(), s.cmt_mean, 1e-9) << w;
  EXPECT_NEAR(w["ground_heels"].get<double>(), expected.ground_heels, 1e-12) << w;
  EXPECT_NEAR(w["ground_toes"].get<double>(), expected.ground_toes, 1e-12) << w;
  EXPECT_NEAR(w["ground_tangential"].get<double>(), expected.ground_tangential, 1e-12) << w;
  EXPECT_NEAR(w["motors_braking"].get<double>(), expected.motors_braking, 1e-12) << w;
  EXPECT_NEAR(w["limits"].get<double>(), expected.limits, 1e-12) << w;
  EXPECT_GT(expected.ground_heels, 0.0);
  EXPECT_EQ(j["walkers"][0]["budget"].get<double>(), 3000.0);  // the LPD walker's paper budget
  EXPECT_EQ(render::read_image(o.out).cols, 1400);
  // A 3D walker has no such ledger here.
  o.walkers = {asset_path("controllers/3d-bootstrap.json")};
  EXPECT_THROW(run_plot(o), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Plot, SurvivalFromTableWritesCsvToo) {
  const auto dir = plot_temp_dir();
  PlotOptions o;
  o.kind = "survival";
  o.table = WALKLAB_TEST_DATA "/paper_table3.csv";
  o.out = (dir / "table3.png").string();
  o.csv = (dir / "table3.csv").string();
  const nlohmann::json j = run_json(o);
  EXPECT_EQ(j["rows"], 16);
  EXPECT_EQ(j["columns"], 6);
  EXPECT_FALSE(render::read_image(o.out).empty());
  EXPECT_TRUE(std::filesystem::exists(o.csv));
  std::filesystem::remove_all(dir);
}

// Table 3 at 0.80 implies the RSIL topology of SPEC §4: the mask file, applied to an LPD
// controller, gives exactly the built-in RSIL mask (15 non-local links).
TEST(Plot, SurvivalWritesTheRsilMaskItImplies) {
  const auto dir = plot_temp_dir();
  PlotOptions o;
  o.kind = "survival";
  o.table = WALKLAB_TEST_DATA "/paper_table3.csv";
  o.out = (dir / "table3.png").string();
  o.rsil_mask = (dir / "rsil-mask.json").string();
  const nlohmann::json j = run_json(o);
  EXPECT_EQ(j["rsil_links"], 15);
  const analysis::ConnectionMask mask = analysis::read_mask_json(o.rsil_mask);
  control::Controller c = io::load_controller(WALKLAB_TEST_DATA "/lpd-walker.json");
  const control::Controller lpd = c;
  analysis::apply_mask(mask, o.rsil_mask, c);
  for (int n = 0; n < c.network_count; ++n) {
    const control::Mask expected = control::topology_mask_2d(control::Topology::kRSIL, n);
    for (int i = 0; i < c.input_count; ++i) {
      EXPECT_EQ(c.networks[n].mask[i], expected[i]) << n << " " << i;
      // The LPD links keep their weights; the new ones start at 0.
      EXPECT_EQ(c.networks[n].walk[i], lpd.networks[n].mask[i] ? lpd.networks[n].walk[i] : 0.0);
    }
  }
  // A higher threshold keeps fewer links.
  o.threshold = 0.95;
  EXPECT_LT(run_json(o)["rsil_links"].get<int>(), 15);
  // A mask that drops a local link, or names an unknown input, is refused with the file named.
  analysis::ConnectionMask bad = mask;
  ASSERT_EQ(bad.networks[0].first, "upper_body");
  ASSERT_EQ(bad.networks[0].second.front(), "body_angle");  // its local angle
  bad.networks[0].second.erase(bad.networks[0].second.begin());
  EXPECT_THROW(analysis::apply_mask(bad, "bad.json", c), InputError);
  bad = mask;
  bad.networks[1].second.push_back("tail_angle");
  try {
    analysis::apply_mask(bad, "bad.json", c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: networks.inter_leg: no input named \"tail_angle\""),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "broken.json") << "{\"format\": \"walklab-mask\", \"networks\": [1]}";
  EXPECT_THROW(analysis::read_mask_json(dir / "broken.json"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Plot, BadInputIsAnInputError) {
  PlotOptions o;
  o.kind = "fitness";
  o.out = "/tmp/x.png";
  EXPECT_THROW(run_plot(o), InputError);  // no runs
  o.runs = {"/nonexistent-run"};
  EXPECT_THROW(run_plot(o), InputError);
  o.kind = "histogram";
  EXPECT_THROW(run_plot(o), InputError);
  o.kind = "survival";
  o.runs.clear();
  EXPECT_THROW(run_plot(o), InputError);  // no source
  o.table = WALKLAB_TEST_DATA "/paper_table3.csv";
  o.out = "/nonexistent-folder/t.png";
  EXPECT_THROW(run_plot(o), InputError);
}

}  // namespace
}  // namespace walklab::app
