// End-to-end tests of the walklab command line: exit codes, JSON contracts, determinism.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "render/media.hpp"

namespace {

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

const std::string kWalklab = WALKLAB_BINARY;
const std::string kAssets = WALKLAB_ASSET_DIR;
const std::filesystem::path kTmp = std::filesystem::temp_directory_path() / ("walklab_cli_" + std::to_string(::getpid()));

CliRun run(const std::string& args) {
  std::filesystem::create_directories(kTmp);
  const auto err_path = kTmp / "stderr.txt";
  const std::string command = kWalklab + " " + args + " 2>" + err_path.string();
  CliRun r{};
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, VersionPrintsTheVersion) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("walklab ", 0), 0u) << r.out;
}

TEST(Cli, SimulatePrintsOneJsonObjectWithTheDocumentedKeys) {
  const CliRun r = run("simulate --controller " + kAssets + "/controllers/lpd-bootstrap.json --seed 2 --duration 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_count(r.out), 1);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"distance_m", "fell", "fall_reason", "time_s", "torque_cost", "cmt", "steps"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["time_s"].get<double>(), 0.0);
  // The energy ledger: the ground's work on the four heel and toe points, and its tangential
  // part on each, never more than the whole loss of a point that loses energy.
  const auto& ground = j["energy"]["ground_by_point_j"];
  const auto& tangential = j["energy"]["ground_tangential_by_point_j"];
  ASSERT_EQ(ground.size(), 4u) << j["energy"];
  ASSERT_EQ(tangential.size(), 4u) << j["energy"];
  for (const auto& [point, work] : ground.items()) {
    if (work.get<double>() < -1.0) {
      EXPECT_GT(tangential[point].get<double>(), work.get<double>()) << point;
    }
  }
  // Where the positive work went: what the ground, the braking motors and the limit stops did
  // not take is the walker's energy change, to within the integrator's error and the few joules
  // the contact springs hold at the end (F² / 2k: not in the walker's energy); the shares are
  // ten and a hundred times that.
  const auto& w = j["work_destination_j"];
  EXPECT_GT(w["positive"].get<double>(), 0.0);
  EXPECT_NEAR(w["rest"].get<double>(), j["energy"]["change_j"].get<double>(),
              0.03 * std::abs(j["energy"]["contacts_j"].get<double>()) + 5.0)
      << w;
}

// The 3D walker's JSON breaks the cost down by its seven motors (hip adduction among them) and
// carries the energy ledger with the ground's work on all eight contact spheres.
TEST(Cli, Simulate3dReportsItsSevenMotorsAndTheEnergyLedger) {
  const CliRun r = run("simulate -c " + kAssets + "/controllers/3d-sil.json --seed 2 --duration 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("motors")) << r.out;
  EXPECT_EQ(j["motors"].size(), 7u);
  double torque_cost = 0.0;
  for (const auto& [role, m] : j["motors"].items()) torque_cost += m["torque_cost"].get<double>();
  EXPECT_NEAR(torque_cost, j["torque_cost"].get<double>(), 1e-6);
  EXPECT_GT(j["motors"]["hip_adduction"]["torque_cost"].get<double>(), 0.0);
  ASSERT_TRUE(j.contains("energy")) << r.out;
  EXPECT_EQ(j["energy"]["ground_by_point_j"].size(), 8u);
  EXPECT_GT(j["energy"]["integrator_loss_j"].get<double>(), 0.0);
  EXPECT_LT(j["energy"]["ground_measured_j"].get<double>(), 0.0);
}

TEST(Cli, SimulateWritesTheTrajectoryCsv) {
  const auto csv = kTmp / "trajectory.csv";
  const CliRun r = run("simulate -c " + kAssets + "/controllers/lpd-bootstrap.json --duration 0.5 --trajectory " +
                    csv.string() + " --trajectory-rate 100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time,hip_x,hip_y,body_angle,right_thigh_angle", 0), 0u) << header;
  EXPECT_NE(header.find("left_foot_angle_rate"), std::string::npos);
  EXPECT_NE(header.find("right_heel_contact"), std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GE(rows, 40);  // 100 rows per simulated second until it ends
}

// `walklab FILE.json` opens the desktop on that controller; a file that will not load is refused
// before any window, in one line that names it (exit 2). A build without the desktop says so.
TEST(Cli, AControllerFileThatWillNotLoadIsRefusedBeforeTheWindow) {
  ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
  const CliRun r = run((kTmp / "no-such-walker.json").string());
  ::unsetenv("QT_QPA_PLATFORM");
  if (r.err.find("no desktop application") != std::string::npos) GTEST_SKIP() << r.err;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no-such-walker.json"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("command"), std::string::npos) << r.err;  // the loader's error, not the CLI's
  EXPECT_EQ(line_count(r.err), 1) << r.err;
}

// prune only starts a pruning run; its help says which command resumes one.
TEST(Cli, PruneHelpSaysHowAPruningRunIsResumed) {
  const CliRun r = run("prune --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("walklab evolve --resume DIR"), std::string::npos) << r.out;
}

TEST(Cli, BadInputExitsTwoWithOneLineNamingTheProblem) {
  std::filesystem::create_directories(kTmp);
  const auto bad = kTmp / "bad.json";
  std::ofstream(bad) << R"({"format": "walklab-controller", "model": "2d", "topology": "LPD", "t_init": 9})";
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"simulate --controller /nonexistent.json", "nonexistent.json"},
      {"simulate --controller " + bad.string(), "t_init: 9 is outside [0, 2]"},
      {"simulate --controller " + kAssets + "/controllers/lpd-bootstrap.json --roughness -1", "roughness"},
      {"simulate --controller " + kAssets + "/controllers/lpd-bootstrap.json --seed abc", "seed"},
      {"evaluate --controller " + kAssets + "/controllers/lpd-bootstrap.json --trials 0", "trials"},
      {"perturb -c " + kAssets + "/controllers/lpd-bootstrap.json --direction sideways", "\"sideways\" is none of forward"},
      {"perturb -c " + kAssets + "/controllers/3d-sil.json -c " + kAssets + "/controllers/sil.json", "perturb compares walkers of one model"},
      {"perturb -c " + kAssets + "/controllers/3d-sil.json --direction up", "up is not a push of the 3D walker's"},
      {"perturb -c " + kAssets + "/controllers/sil.json --direction left", "left is not a push of the 2D walker's"},
      {"perturb -c " + kAssets + "/controllers/3d-sil.json --at hip", "pushed on its torso"},
      {"perturb -c " + kAssets + "/controllers/3d-sil.json --roughness 1", "r is at most 0.1"},
      {"perturb -c " + kAssets + "/controllers/lpd-bootstrap.json --max-force 0", "max-force"},
      // Refused, not searched in coarser steps than asked while the JSON echoed the asked ones.
      {"perturb -c " + kAssets + "/controllers/lpd-bootstrap.json -n 1 --direction forward --max-force 1e9",
       "--max-force: at most 100000 N"},
      {"perturb -c " + kAssets + "/controllers/lpd-bootstrap.json -n 1 --direction forward --max-force 1e5 --force-step 0.01",
       "--force-step: at least a millionth of --max-force (0.1 N)"},
      {"perturb -c " + kAssets + "/controllers/3d-sil.json -n 1 --direction forward --max-force 1e5 --tolerance 0.01",
       "--tolerance: at least a millionth of --max-force (0.1 N)"},
      {"evaluate --controller " + kAssets + "/controllers/lpd-bootstrap.json --flight-tolerance -1", "flight-tolerance"},
      {"evaluate --controller " + kAssets + "/controllers/lpd-bootstrap.json --flight-tolerance nan", "flight-tolerance"},
      {"calibrate --controller " + kAssets + "/controllers/lpd-bootstrap.json --out " + (kTmp / "c.json").string() +
           " --flight-tolerance 0.02", "flight-tolerance"},  // calibration keeps the paper's rule
      {"frobnicate", "frobnicate"},
      {"evolve --topology FIL --out " + (kTmp / "fil").string(), "--from"},
      {"evolve --resume " + (kTmp / "no-such-run").string(), "no such run folder"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(line_count(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
}

// perturb on the 3D walker: sideways pushes on the torso, on the 3D terrain and at the 3D walker's
// scale of forces, in the JSON as in 2D.
TEST(Cli, PerturbPushesThe3dWalkerSideways) {
  const CliRun r = run("perturb -c " + kAssets + "/controllers/3d-sil-rough.json -n 1 --direction left --recovery-steps 3 "
                       "--force-step 25 --tolerance 5 -q --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "3d");
  EXPECT_DOUBLE_EQ(j["roughness"].get<double>(), 0.002);
  EXPECT_EQ(j["push"]["at"], "torso centre of mass");
  EXPECT_DOUBLE_EQ(j["push"]["max_force_n"].get<double>(), 500.0);
  const auto& left = j["controllers"][0]["directions"][0];
  EXPECT_EQ(left["direction"], "left");
  EXPECT_NEAR(left["direction_rad"].get<double>(), 1.5707963267948966, 1e-12);
  ASSERT_EQ(left["measured"], 1);
  EXPECT_GT(left["largest_force_n"][0].get<double>(), 10.0);
  EXPECT_LT(left["largest_force_n"][0].get<double>(), 500.0);
}

TEST(Cli, EvaluatePrintsTheSameJsonOnOneAndTwoThreads) {
  const std::string args = "evaluate -c " + kAssets + "/controllers/lpd-bootstrap.json --trials 6 --seed 4 -q --json";
  const CliRun one = run(args + " --threads 1"), two = run(args + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(one.out);
  for (const char* key : {"trials", "fall_percent", "cmt_mean", "cmt_std", "distance_mean", "speed_mean",
                          "step_length_mean", "double_stance_percent", "fall_reasons", "falls_within_2m",
                          "fall_distance_quartiles_m"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["trials"], 6);
  // The bootstrap walker falls (after about 1 m): every fall has a reason, counted once.
  int by_reason = 0;
  for (const auto& [reason, count] : j["fall_reasons"].items()) by_reason += count.get<int>();
  EXPECT_GT(j["falls"].get<int>(), 0);
  EXPECT_EQ(by_reason, j["falls"].get<int>());
  // It falls in every trial: the means over the trials that walked are null, not a Cmt of 0.
  ASSERT_EQ(j["falls"], 6);
  for (const char* key : {"cmt_mean", "cmt_std", "speed_mean", "step_length_mean", "double_stance_percent"})
    EXPECT_TRUE(j[key].is_null()) << key << " " << j[key];
  EXPECT_EQ(j["fall_distance_quartiles_m"].size(), 3u);
  const CliRun text = run("evaluate -c " + kAssets + "/controllers/lpd-bootstrap.json --trials 6 --seed 4 -q -j 1");
  EXPECT_NE(text.out.find("none, every trial fell"), std::string::npos) << text.out;
}

// Trials that end before the walker gets forward (a time cap of 10 ms) fall not, but have no
// cost per distance either: their Cmt is null, not 0.
TEST(Cli, NoCmtWithoutADistance) {
  const std::string walker = " -c " + kAssets + "/controllers/lpd.json --duration 0.01";
  const CliRun sim = run("simulate" + walker + " --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto s = nlohmann::json::parse(sim.out);
  ASSERT_LE(s["distance_m"].get<double>(), 0.0);
  EXPECT_GT(s["positive_work_j"].get<double>(), 0.0);
  EXPECT_TRUE(s["cmt"].is_null()) << s["cmt"];
  const CliRun ev = run("evaluate" + walker + " --trials 2 -q -j 1 --json");
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  const auto e = nlohmann::json::parse(ev.out);
  EXPECT_EQ(e["falls"], 0);
  EXPECT_TRUE(e["cmt_mean"].is_null()) << e["cmt_mean"];
  EXPECT_FALSE(e["speed_mean"].is_null());  // the trials walked (did not fall): their speed is a value
}

TEST(Cli, CalibratePrintsWhereItWroteAsJson) {
  const auto out = kTmp / "calibrated.json";
  const CliRun r = run("calibrate -c " + kAssets + "/controllers/lpd.json --out " + out.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["out"], out.string());
  EXPECT_EQ(j["terrain_seed"], 1);  // lpd.json walks the first terrain tried
  EXPECT_EQ(j["terrains_tried"], 1);
  EXPECT_TRUE(std::filesystem::exists(out));
}

// --flight-tolerance, a diagnostic: trials that never flew walk exactly as under the paper's rule,
// so no new falls appear; fil.json's falls are flights, some of them hops of under 20 ms that it
// lands from (on these 16 terrains).
TEST(Cli, EvaluateWithAFlightToleranceFallsOnlyWhereThePaperRuleDid) {
  const std::string args = "evaluate -c " + kAssets + "/controllers/fil.json --trials 16 --seed 1 -q --json";
  const CliRun paper = run(args), tolerant = run(args + " --flight-tolerance 0.02");
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  ASSERT_EQ(tolerant.exit_code, 0) << tolerant.err;
  const auto p = nlohmann::json::parse(paper.out), t = nlohmann::json::parse(tolerant.out);
  EXPECT_FALSE(p.contains("flight_tolerance_s"));
  EXPECT_EQ(t["flight_tolerance_s"], 0.02);
  ASSERT_GT(p["fall_reasons"].value("flight", 0), 0);
  EXPECT_EQ(p["trials_with_flight"], p["fall_reasons"]["flight"]);  // under the paper's rule every flight falls
  EXPECT_EQ(t["trials_with_flight"], p["trials_with_flight"]);
  EXPECT_LT(t["falls"].get<int>(), p["falls"].get<int>());
  EXPECT_GT(t["longest_flight_s"].get<double>(), 0.02);
}

TEST(Cli, SimulateIsTheSameAcrossRunsAndDiffersAcrossSeeds) {
  const std::string args = "simulate -c " + kAssets + "/controllers/default.json --duration 4 --json --seed ";
  const CliRun a = run(args + "7"), b = run(args + "7"), c = run(args + "8");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(nlohmann::json::parse(a.out)["distance_m"], nlohmann::json::parse(c.out)["distance_m"]);
}

TEST(Cli, SimulateReportsTheStepToStepTransitions) {
  // default.json walks 4 s on terrain seed 7: a few whole steps, each with a strike that costs
  // energy, and the simplest walker's two costs for the same steps below the walker's own.
  const CliRun r = run("simulate -c " + kAssets + "/controllers/default.json --duration 4 --json --seed 7");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = nlohmann::json::parse(r.out)["transitions"];
  EXPECT_GE(t["steps"].get<int>(), 3) << t;
  EXPECT_LT(t["ground_work_double_support_j"].get<double>(), 0.0);
  const double pre = t["simplest_walker_cmt"]["pre_emptive_push_off"].get<double>();
  const double after = t["simplest_walker_cmt"]["heel_strike_first"].get<double>();
  EXPECT_GT(pre, 0.0);
  EXPECT_LT(pre, after);
  EXPECT_LT(after, t["cmt"].get<double>());
  // And the text output names them.
  const CliRun text = run("simulate -c " + kAssets + "/controllers/default.json --duration 4 --seed 7");
  EXPECT_NE(text.out.find("simplest walker"), std::string::npos) << text.out;
}

TEST(Cli, EvaluatePoolsTheTransitionsOfTheTrialsThatWalked) {
  const std::string args = "evaluate -c " + kAssets + "/controllers/default.json --trials 4 --duration 3 --transitions --json -q -j ";
  const CliRun one = run(args + "1"), two = run(args + "2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);  // the same for any thread count
  const auto j = nlohmann::json::parse(one.out);
  const int walked = j["trials"].get<int>() - j["falls"].get<int>();
  ASSERT_GT(walked, 0) << j;
  // A few whole steps in each 3 s walk, pooled.
  EXPECT_GE(j["transitions"]["steps"].get<int>(), 2 * walked);
  EXPECT_LT(j["transitions"]["simplest_walker_cmt"]["pre_emptive_push_off"].get<double>(), j["transitions"]["cmt"].get<double>());
  // Without the flag there is none; the 3D walker has none to give.
  EXPECT_FALSE(nlohmann::json::parse(run("evaluate -c " + kAssets + "/controllers/default.json --trials 2 --duration 1 --json -q").out)
                   .contains("transitions"));
  const CliRun r3d = run("evaluate -c " + kAssets + "/controllers/3d-sil.json --trials 2 --transitions -q");
  EXPECT_NE(r3d.exit_code, 0);
  EXPECT_NE(r3d.err.find("2D"), std::string::npos) << r3d.err;
}

// evaluate --ledger: per metre as Cmt, the positive work is the walked trials' Cmt itself, and
// the ground, the braking motors and the limits take parts of it; measuring the ground's work
// changes no trial.
TEST(Cli, EvaluateLedgerSharesTheWalkedTrialsCmt) {
  const std::string args = "evaluate -c " + kAssets + "/controllers/default.json --trials 4 --duration 3 --json -q -j 1";
  const CliRun with = run(args + " --ledger"), without = run(args);
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const auto j = nlohmann::json::parse(with.out), plain = nlohmann::json::parse(without.out);
  EXPECT_FALSE(plain.contains("work_destination_cmt"));
  EXPECT_EQ(j["distance_mean"], plain["distance_mean"]);
  EXPECT_EQ(j["cmt_mean"], plain["cmt_mean"]);
  const auto& w = j["work_destination_cmt"];
  EXPECT_NEAR(w["positive"].get<double>(), j["cmt_mean"].get<double>(), 1e-9) << w;
  for (const char* share : {"ground_heels", "ground_toes", "motors_braking", "limits"})
    EXPECT_GT(w[share].get<double>(), 0.0) << share << ' ' << w;
  EXPECT_LT(w["ground_heels"].get<double>() + w["ground_toes"].get<double>(), w["positive"].get<double>());
  const CliRun r3d = run("evaluate -c " + kAssets + "/controllers/3d-sil.json --trials 2 --ledger -q");
  EXPECT_NE(r3d.exit_code, 0);
  EXPECT_NE(r3d.err.find("2D"), std::string::npos) << r3d.err;
}

TEST(Cli, EditChangesTheNamedWeightsOnlyAndSaysWhereTheFileCameFrom) {
  std::filesystem::create_directories(kTmp);
  const std::string source = kAssets + "/controllers/fil-cmaes.json";
  const auto out = kTmp / "edited.json";
  const CliRun r = run("controller edit " + source + " --add stance_ankle.inter_leg_angle=-150 --scale "
                       "stance_ankle.double_stance=0.5 --set upper_body.bias=12.5 --init --set swing_knee.bias=-3 --out " +
                       out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = read_json(source), after = read_json(out);
  // --init edits W_init for every --set/--add/--scale of the command.
  auto init = [](const nlohmann::json& c, int n, const char* input) { return c["networks"][n]["init"][input].get<double>(); };
  EXPECT_NEAR(init(after, 4, "inter_leg_angle"), init(before, 4, "inter_leg_angle") - 150.0, 1e-9);
  EXPECT_NEAR(init(after, 4, "double_stance"), 0.5 * init(before, 4, "double_stance"), 1e-9);
  EXPECT_EQ(init(after, 0, "bias"), 12.5);
  EXPECT_EQ(init(after, 3, "bias"), -3.0);
  // Nothing else moved: the walking weights and every other initiation weight.
  auto rest = [](nlohmann::json c) {
    for (auto& [net, input] : {std::pair{4, "inter_leg_angle"}, {4, "double_stance"}, {0, "bias"}, {3, "bias"}})
      c["networks"][net]["init"].erase(input);
    c.erase("provenance");
    return c;
  };
  EXPECT_EQ(rest(after), rest(before));
  EXPECT_NE(after["provenance"]["command"].get<std::string>().find("controller edit"), std::string::npos);
  EXPECT_EQ(after["provenance"]["generation"], before["provenance"]["generation"]);
  EXPECT_NE(after["provenance"]["note"].get<std::string>().find("fil-cmaes.json"), std::string::npos);
  // Its weights are not the source's, so neither is the fitness: the note keeps the source's.
  EXPECT_EQ(after["provenance"]["fitness"], 0.0);
  EXPECT_NE(after["provenance"]["note"].get<std::string>().find("before the edits"), std::string::npos);
  // Bad names and values are refused with what there is; an LPD network has no non-local link.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--set stance_ankel.bias=1", "unknown network \"stance_ankel\" (networks: upper_body"},
      {"--set stance_ankle.bias", "expected NETWORK.INPUT=VALUE"},
      {"--add stance_ankle.bias=1x", "\"1x\" is not a number"},
      {"--t-init 2.5", "--t-init: must be within 0 to 2 s"},
      {"", "nothing to change"}};
  for (const auto& [args, message] : bad) {
    const CliRun e = run("controller edit " + source + " " + args + " --out " + (kTmp / "edit-refused.json").string());
    EXPECT_NE(e.exit_code, 0) << args;
    EXPECT_NE(e.err.find(message), std::string::npos) << args << ": " << e.err;
  }
  // A rename alone is an edit: the weights stay, the name and the note change.
  const auto renamed = kTmp / "renamed.json";
  ASSERT_EQ(run("controller edit " + source + " --name other --out " + renamed.string()).exit_code, 0);
  const auto other = read_json(renamed);
  EXPECT_EQ(other["name"], "other");
  EXPECT_EQ(other["networks"], before["networks"]);
  EXPECT_EQ(other["provenance"]["note"].get<std::string>().rfind("renamed from ", 0), 0u);
  // The gait initiation's length: t_init alone changes, and the note says from what to what.
  const auto longer = kTmp / "t-init.json";
  ASSERT_EQ(run("controller edit " + source + " --t-init 0.6 --out " + longer.string()).exit_code, 0);
  const auto start = read_json(longer);
  EXPECT_EQ(start["t_init"], 0.6);
  EXPECT_EQ(start["networks"], before["networks"]);
  EXPECT_EQ(start["provenance"]["note"].get<std::string>().rfind("t_init ", 0), 0u) << start["provenance"]["note"];
  const CliRun three_d = run("controller edit " + kAssets + "/controllers/3d-sil.json --t-init 0.5 --out " +
                             (kTmp / "edit-refused.json").string());
  EXPECT_EQ(three_d.exit_code, 2);
  EXPECT_NE(three_d.err.find("without a gait initiation"), std::string::npos) << three_d.err;
  const CliRun lpd = run("controller edit " + kAssets + "/controllers/lpd.json --add stance_ankle.inter_leg_angle=1 --out " +
                         (kTmp / "edit-refused.json").string());
  EXPECT_NE(lpd.err.find("no link from inter_leg_angle in this LPD network"), std::string::npos) << lpd.err;
  EXPECT_FALSE(std::filesystem::exists(kTmp / "edit-refused.json"));
}

// --topology relabels the links, as an RSIL run on a pruned SIL's mask is that SIL's; LPD and
// FIL keep their fixed links.
TEST(Cli, EditRelabelsTheTopologyWhereTheLinksAllowIt) {
  std::filesystem::create_directories(kTmp);
  const std::string rsil = kAssets + "/controllers/rsil.json";
  const auto out = kTmp / "relabelled.json";
  const CliRun r = run("controller edit " + rsil + " --topology SIL --name probe --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = read_json(rsil), after = read_json(out);
  EXPECT_EQ(after["topology"], "SIL");
  EXPECT_EQ(after["networks"], before["networks"]);
  EXPECT_NE(after["provenance"]["note"].get<std::string>().find("topology RSIL -> SIL"), std::string::npos);
  // And it loads and walks as a SIL: the same trial as the RSIL it came from.
  const auto walked = [&](const std::string& file) {
    return nlohmann::json::parse(run("simulate -c " + file + " --seed 3 --duration 2 --json").out)["distance_m"].get<double>();
  };
  EXPECT_EQ(walked(out.string()), walked(rsil));
  // An RSIL's links are not FIL's; a name that is no topology is refused.
  for (const char* bad : {"FIL", "LPD", "XIL"}) {
    const CliRun e = run("controller edit " + rsil + " --topology " + bad + " --out " + (kTmp / "relabel-refused.json").string());
    EXPECT_NE(e.exit_code, 0) << bad;
    EXPECT_NE(e.err.find(bad), std::string::npos) << e.err;
  }
  EXPECT_FALSE(std::filesystem::exists(kTmp / "relabel-refused.json"));
}

TEST(Cli, FromPdAndShowRoundTripPhysicalGains) {
  const auto out = kTmp / "pd.json";
  ASSERT_EQ(run("controller from-pd --kp 300 100 300 10 300 20 --kd 15 0 15 0 0 1 --set-points 0.1 0.2 0.3 -0.4 -0.5 0.6 "
                "--out " + out.string()).exit_code, 0);
  const CliRun r = run("controller show --json " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["networks"][3]["set_point"].get<double>(), -0.4, 1e-12);
  EXPECT_NEAR(j["networks"][0]["kd"].get<double>(), 15.0, 1e-12);
  EXPECT_NE(j["provenance"]["command"].get<std::string>().find("controller from-pd"), std::string::npos);
  // The 3D walker has no gait initiation: its t_init is not shown as if it had one.
  const CliRun shown3d = run("controller show " + kAssets + "/controllers/3d-sil.json");
  ASSERT_EQ(shown3d.exit_code, 0) << shown3d.err;
  EXPECT_NE(shown3d.out.find("no gait initiation (3D)"), std::string::npos) << shown3d.out;
  EXPECT_EQ(shown3d.out.find("t_init"), std::string::npos) << shown3d.out;
}

TEST(Cli, RecordsThe3DWalker) {
  std::filesystem::create_directories(kTmp);
  const auto video = kTmp / "walk3d.mp4";
  std::filesystem::remove(video);
  const std::string controller = kAssets + "/controllers/3d-bootstrap.json";
  CliRun r = run("record --model 3d -c " + controller + " --out " + video.string() +
                 " --duration 0.5 --fps 20 --size 320x240 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "3d");
  EXPECT_EQ(j["frames"], 10);  // 0.5 s at 20 fps
  // Read back: the frames and size asked for, and the walker moves.
  const std::vector<cv::Mat> frames = walklab::render::read_video(j["path"].get<std::string>());
  ASSERT_EQ(frames.size(), 10u);
  EXPECT_EQ(frames[0].cols, 320);
  EXPECT_EQ(frames[0].rows, 240);
  cv::Mat diff;
  cv::absdiff(frames.front(), frames.back(), diff);
  EXPECT_GT(cv::sum(diff)[0] + cv::sum(diff)[1] + cv::sum(diff)[2], 0.5 * 3 * 320 * 240);
  // The strip is a 2D figure; a 2D controller is not a 3D walker: one line naming the flag.
  const CliRun strip = run("record --model 3d -c " + controller + " --out " + video.string() +
                           " --strip " + (kTmp / "s.png").string() + " --duration 0.5");
  EXPECT_EQ(strip.exit_code, 2);
  EXPECT_EQ(line_count(strip.err), 1) << strip.err;
  EXPECT_NE(strip.err.find("--strip"), std::string::npos) << strip.err;
  const CliRun mismatch = run("record --model 3d -c " + kAssets + "/controllers/lpd-bootstrap.json --out " +
                              video.string() + " --duration 0.5");
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_EQ(line_count(mismatch.err), 1) << mismatch.err;
  EXPECT_NE(mismatch.err.find("--model 3d"), std::string::npos) << mismatch.err;
  const CliRun two_d = run("record --model 2d -c " + controller + " --out " + video.string() + " --duration 0.5");
  EXPECT_EQ(two_d.exit_code, 2);
  EXPECT_NE(two_d.err.find("--model 2d"), std::string::npos) << two_d.err;
  // WebM: a VP8 video, and nothing on stderr that reads like a failure (FFmpeg's notice that
  // WebM has no codec tags is dropped: media_module.cpp).
  const auto webm = kTmp / "walk.webm";
  std::filesystem::remove(webm);
  const CliRun vp8 = run("record --model 3d -c " + controller + " --out " + webm.string() +
                         " --duration 0.25 --fps 20 --size 320x240 -q");
  ASSERT_EQ(vp8.exit_code, 0) << vp8.err;
  EXPECT_EQ(vp8.err.find("not supported"), std::string::npos) << vp8.err;
  EXPECT_EQ(walklab::render::read_video(webm.string()).size(), 5u);
  // A file type OpenCV would only guess at is refused before anything is written.
  const auto gif = kTmp / "walk.gif";
  const CliRun unknown = run("record -c " + controller + " --out " + gif.string() + " --duration 0.5");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(line_count(unknown.err), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("not a video type"), std::string::npos) << unknown.err;
  EXPECT_FALSE(std::filesystem::exists(gif));
  EXPECT_FALSE(std::filesystem::exists(kTmp / "walk.avi"));
  // Slow motion to whole steps of 1 ms: a tenth of real time at 60 fps asks for a frame every
  // 1.67 ms, gets one every 2 ms (evenly spaced), and says it plays 8.33 times slower.
  const CliRun slow = run("record --model 3d -c " + controller + " --out " + video.string() +
                          " --duration 0.05 --fps 60 --slowmo 10 --size 160x120 --json -q");
  ASSERT_EQ(slow.exit_code, 0) << slow.err;
  const auto s = nlohmann::json::parse(slow.out);
  EXPECT_EQ(s["frames"], 25);
  EXPECT_NEAR(s["slowmo_effective"].get<double>(), 1.0 / (60 * 0.002), 1e-9);
  EXPECT_EQ(s["slowmo"], 10.0);
  // A side view: the camera from the walker's left, another picture of the same moment; the
  // 2D walker, always seen from its side, takes no camera angles.
  const auto front = kTmp / "front.avi", side = kTmp / "side.avi";
  const std::string brief = " -c " + controller + " --duration 0.05 --fps 20 --size 160x120 -q --out ";
  ASSERT_EQ(run("record" + brief + front.string()).exit_code, 0);
  ASSERT_EQ(run("record --azimuth 90 --elevation 5" + brief + side.string()).exit_code, 0);
  const auto fa = walklab::render::read_video(front, 1), sa = walklab::render::read_video(side, 1);
  ASSERT_TRUE(fa.size() == 1 && sa.size() == 1);
  const cv::Mat &f = fa[0], &g = sa[0];
  cv::Mat d;
  cv::absdiff(f, g, d);
  EXPECT_GT(cv::sum(d)[0] + cv::sum(d)[1] + cv::sum(d)[2], 10.0 * 160 * 120);
  const CliRun flat = run("record --azimuth 90 -c " + kAssets + "/controllers/sil.json --out " +
                          (kTmp / "x.avi").string() + " --duration 0.1");
  EXPECT_EQ(flat.exit_code, 2);
  EXPECT_NE(flat.err.find("--azimuth"), std::string::npos) << flat.err;
}

// A ghost: a second walker on the same terrain, drawn paler behind the first, with its own
// trial in the report, in 2D and in 3D; a ghost of the other model and a strip alone take none.
TEST(Cli, RecordsAGhostWalkerBehindTheFirst) {
  std::filesystem::create_directories(kTmp);
  const std::string sil = kAssets + "/controllers/sil.json", fil = kAssets + "/controllers/fil-positive-work.json";
  const auto alone = kTmp / "alone.avi", with_ghost = kTmp / "ghost.avi";
  const std::string common = " -c " + sil + " --duration 0.5 --fps 10 --size 320x240 -q --no-overlays --out ";
  ASSERT_EQ(run("record" + common + alone.string()).exit_code, 0);
  const CliRun r = run("record --json --ghost " + fil + common + with_ghost.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ghost"]["controller"], fil);
  EXPECT_GT(j["ghost"]["distance_m"].get<double>(), 0.0);
  const auto ghost_pixels = [](const std::filesystem::path& video) {
    const std::vector<cv::Mat> frames = walklab::render::read_video(video, 4);
    if (frames.size() < 4) return -1;
    const cv::Mat& frame = frames[3];  // 0.3 s: both walking
    cv::Mat near;
    cv::inRange(frame, cv::Scalar(180, 145, 115), cv::Scalar(230, 195, 165), near);  // around the ghost's stance leg
    return cv::countNonZero(near);
  };
  EXPECT_GT(ghost_pixels(with_ghost), ghost_pixels(alone) + 30);
  const CliRun mixed = run("record --model 3d --ghost " + fil + " --out " + (kTmp / "g3.mp4").string() + " --duration 0.1");
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("--ghost"), std::string::npos) << mixed.err;
  const std::string rough = kAssets + "/controllers/3d-sil-rough.json";
  const auto alone3d = kTmp / "alone3d.avi", ghost3d = kTmp / "ghost3d.avi";
  const std::string common3d = " --model 3d --duration 0.3 --fps 10 --size 320x240 -q --no-overlays --out ";
  ASSERT_EQ(run("record" + common3d + alone3d.string()).exit_code, 0);
  const CliRun three_d = run("record --json --ghost " + rough + common3d + ghost3d.string());
  ASSERT_EQ(three_d.exit_code, 0) << three_d.err;
  EXPECT_GT(nlohmann::json::parse(three_d.out)["ghost"]["distance_m"].get<double>(), 0.0);
  const auto a3 = walklab::render::read_video(alone3d), g3 = walklab::render::read_video(ghost3d);
  ASSERT_TRUE(!a3.empty() && a3.size() == g3.size());
  cv::Mat d3;
  cv::absdiff(a3.back(), g3.back(), d3);
  cv::cvtColor(d3, d3, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(d3 > 10), 200);  // the ghost drawn beside the walker
}

// A 2D video without overlays (a clean frame for a paper) differs from one with them only where
// the text is; a strip of a type no image writer takes is refused before any frame is drawn.
TEST(Cli, RecordsWithoutOverlaysAndRefusesABadStripAtOnce) {
  std::filesystem::create_directories(kTmp);
  const std::string controller = kAssets + "/controllers/default.json";
  const auto with = kTmp / "with.avi", without = kTmp / "without.avi";
  const std::string common = " -c " + controller + " --duration 0.1 --fps 20 --size 320x240 -q --out ";
  ASSERT_EQ(run("record" + common + with.string()).exit_code, 0);
  const CliRun clean = run("record --no-overlays" + common + without.string());
  ASSERT_EQ(clean.exit_code, 0) << clean.err;
  const auto a = walklab::render::read_video(with, 1), b = walklab::render::read_video(without, 1);
  ASSERT_TRUE(a.size() == 1 && b.size() == 1);
  const cv::Mat &fa = a[0], &fb = b[0];
  cv::Mat diff;
  cv::absdiff(fa, fb, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  const cv::Rect text_corner(0, 0, fa.cols / 2, fa.rows / 4);  // time, distance, speed, budget
  EXPECT_GT(cv::countNonZero(diff(text_corner) > 40), 50);
  const auto strip = kTmp / "strip.xyz", video = kTmp / "strip-video.avi";
  std::filesystem::remove(video);
  const CliRun bad = run("record" + common + video.string() + " --strip " + strip.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(line_count(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("--strip"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(video));
}

TEST(Cli, EvolveThenTournamentOnATinyRun) {
  const auto dir = kTmp / "tiny-run";
  std::filesystem::remove_all(dir);
  CliRun r = run("evolve --topology LPD --population 6 --generations 2 --seed 3 --budget 200 --out " + dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "log.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "best.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.json"));
  r = run("tournament --run " + dir.string() + " --candidate-trials 2 --trials 3 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trials"], 3);
  EXPECT_TRUE(std::filesystem::exists(dir / "winner.json"));
  // Every elite's showing: the winner's is the best mean.
  ASSERT_EQ(j["standings"].size(), j["candidates"].get<std::size_t>());
  double best_mean = -1e300;
  int winner_falls = -1;
  for (const auto& s : j["standings"]) {
    best_mean = std::max(best_mean, s["mean_fitness"].get<double>());
    if (s["generation"] == j["winner"]) winner_falls = s["falls"].get<int>();
  }
  EXPECT_EQ(j["winner_mean_fitness"].get<double>(), best_mean);
  EXPECT_EQ(j["winner_candidate_falls"].get<int>(), winner_falls);
  EXPECT_EQ(j["pick"], "mean");
}

// §2.7.5's RSIL from a survival analysis: plot survival writes the mask Table 3 implies, and an
// RSIL run started with it evolves exactly those links (here a 0.95 threshold, fewer than the
// built-in 15).
TEST(Cli, RsilRunEvolvesTheLinksOfAMaskFile) {
  const auto dir = kTmp / "rsil-mask";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string mask = (dir / "mask.json").string();
  CliRun r = run("plot survival --table " + std::string(WALKLAB_TEST_DATA) + "/paper_table3.csv --threshold 0.95 --rsil-mask " +
                 mask + " --out " + (dir / "t3.png").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int kept = nlohmann::json::parse(r.out)["rsil_links"];
  EXPECT_LT(kept, 15);
  r = run("evolve --topology RSIL --from " + kAssets + "/controllers/lpd.json --mask " + mask +
          " --population 4 --generations 1 --budget 100 --out " + (dir / "run").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto best = read_json(dir / "run" / "best.json");
  int links = 0;
  for (const auto& network : best["networks"]) links += static_cast<int>(network["walk"].size());
  EXPECT_EQ(links, 18 + kept);  // 6 networks x (local angle, local rate, bias) + the mask's
  EXPECT_EQ(best["topology"], "RSIL");
  // Its files load again: the run resumes, holds its tournament, and its winner evaluates.
  r = run("evolve --resume " + (dir / "run").string() + " --generations 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("tournament --run " + (dir / "run").string() + " --candidate-trials 1 --trials 1 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("evaluate -c " + (dir / "run" / "winner.json").string() + " --trials 1 --budget 100 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A mask for any other topology is refused.
  r = run("evolve --topology FIL --from " + kAssets + "/controllers/lpd.json --mask " + mask +
          " --population 4 --generations 1 --out " + (dir / "fil").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mask"), std::string::npos) << r.err;
}

// CMA-ES through the command line: a run, a resume to a new target, a tournament of its elites,
// and what it refuses (pruning, --bootstrap-sigma).
TEST(Cli, CmaesRunResumesAndHoldsATournament) {
  const auto dir = kTmp / "cmaes-run";
  std::filesystem::remove_all(dir);
  const std::string from = kAssets + "/controllers/lpd.json";
  CliRun r = run("evolve --topology FIL --from " + from + " --optimizer cmaes --population 6 --generations 1 --budget 100 --out " +
                 dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("gen     1/2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sigma 0."), std::string::npos) << r.err;  // the progress line shows the step size
  std::ifstream checkpoint(dir / "checkpoint.json");
  const auto j = nlohmann::json::parse(checkpoint);
  EXPECT_EQ(j["config"]["optimizer"], "cmaes");
  EXPECT_EQ(j["cmaes"]["updates"], 2);
  EXPECT_EQ(j["cmaes"]["mean"].size(), 2u * 96 + 1);
  // The new target is part of the elites' provenance.
  std::ifstream best_file(dir / "best.json");
  const std::string command = nlohmann::json::parse(best_file)["provenance"]["command"];
  EXPECT_NE(command.find("--optimizer cmaes"), std::string::npos) << command;
  EXPECT_NE(command.find("--resume"), std::string::npos) << command;
  r = run("tournament --run " + dir.string() + " --candidate-trials 1 --trials 2 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["candidates"], 2);
  r = run("evolve --topology FIL --from " + from + " --optimizer cmaes --bootstrap-sigma 0.1 --out " + (kTmp / "x").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bootstrap-sigma"), std::string::npos) << r.err;
  r = run("evolve --topology FIL --from " + from + " --optimizer adam --out " + (kTmp / "y").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
}

// evolve --max-collision-angle (not the paper's rule): in the checkpoint, a resume refuses another
// value, the 3D walker has no such rule.
TEST(Cli, EvolveWithACollisionAngleKeepsItInTheRun) {
  const auto dir = kTmp / "collision-angle";
  std::filesystem::remove_all(dir);
  CliRun r = run("evolve --topology FIL --from " + kAssets + "/controllers/fil-cmaes.json --optimizer cmaes --population 4 "
                 "--generations 1 --budget 50 --max-collision-angle 0.7 --out " + dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json(dir / "checkpoint.json")["config"]["trial"]["max_collision_angle"].get<double>(), 0.7);
  r = run("evolve --resume " + dir.string() + " --generations 2 --max-collision-angle 0.5 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-collision-angle: this run's strikes have 0.7 rad"), std::string::npos) << r.err;
  ASSERT_EQ(run("evolve --resume " + dir.string() + " --generations 2 -q").exit_code, 0);
  const nlohmann::json after = read_json(dir / "checkpoint.json");
  EXPECT_EQ(after["generation"].get<int>(), 2);
  EXPECT_EQ(after["config"]["trial"]["max_collision_angle"].get<double>(), 0.7);
  r = run("evaluate -c " + kAssets + "/controllers/3d-bootstrap.json --trials 1 --max-collision-angle 0.7");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the 2D walker only"), std::string::npos) << r.err;
  // evaluate names the fall.
  r = run("evaluate -c " + kAssets + "/controllers/fil-cmaes.json --trials 2 --max-collision-angle 0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["fall_reasons"]["collision_angle"].get<int>(), 2);
  EXPECT_EQ(j["max_collision_angle_rad"].get<double>(), 0.1);
}

// evolve --roughness-max-falls (WalkLab's adaptive schedule): the progress line shows the terrain
// and the holds, the log has the roughness walked, a resume may change the limit (and says so in
// the run's command) but not the schedule itself.
TEST(Cli, EvolveWithAnAdaptiveRoughnessSchedule) {
  const auto dir = kTmp / "adaptive-roughness";
  std::filesystem::remove_all(dir);
  CliRun r = run("evolve --population 6 --generations 2 --budget 30 --roughness 0 --roughness-end 1 "
                 "--roughness-max-falls 0 --out " + dir.string() + " -q");
  EXPECT_EQ(r.exit_code, 2);  // the schedule needs its length
  EXPECT_NE(r.err.find("--roughness-generations: required"), std::string::npos) << r.err;
  r = run("evolve --population 6 --generations 2 --budget 30 --roughness-max-falls 10 --out " + dir.string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--roughness-max-falls: only with a schedule"), std::string::npos) << r.err;
  r = run("evolve --population 6 --generations 2 --budget 300 --roughness 0 --roughness-end 1 --roughness-generations 2 "
          "--roughness-max-falls 0 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("roughness 0 held"), std::string::npos) << r.err;
  nlohmann::json checkpoint = read_json(dir / "checkpoint.json");
  EXPECT_EQ(checkpoint["config"]["roughness_max_falls"].get<double>(), 0.0);
  // Untrained LPD walkers fall within 300 N m s: a limit of 0 % held the terrain flat.
  EXPECT_EQ(checkpoint["roughness_step"].get<int>(), 0);
  std::ifstream log(dir / "log.csv");
  std::string header, row;
  std::getline(log, header);
  std::getline(log, row);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "roughness");
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "0");

  // A refused resume leaves the log as it was (the run may still be going, its newest row ahead
  // of its checkpoint).
  { std::ofstream(dir / "log.csv", std::ios::app) << "2,1,1,1,0,1,0,18,0.1,18,0,0\n"; }
  r = run("evolve --resume " + dir.string() + " --generations 3 --roughness-end 2 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a resume keeps the run's schedule"), std::string::npos) << r.err;
  {
    std::ifstream in(dir / "log.csv");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("\n2,1,1,1,0,1,0,18"), std::string::npos);
  }
  r = run("evolve --resume " + dir.string() + " --generations 3 --roughness-max-falls 100 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  checkpoint = read_json(dir / "checkpoint.json");
  EXPECT_FALSE(checkpoint["config"].contains("roughness_max_falls"));  // 100: the paper's schedule
  EXPECT_EQ(checkpoint["roughness_step"].get<int>(), 1);  // generation 2 stepped on
  // The resume changed the target and the schedule: its command joins the provenance once.
  const std::string command = checkpoint["config"]["command"].get<std::string>();
  EXPECT_NE(command.find("--roughness-max-falls 100"), std::string::npos) << command;
  EXPECT_EQ(command.find("--roughness-max-falls 100"), command.rfind("--roughness-max-falls 100")) << command;
}

// evolve --flight-tolerance (not the paper's rule): the run's trials and its checkpoint carry it,
// a resume keeps it, the 3D walker has no such option.
TEST(Cli, EvolveWithAFlightToleranceKeepsItInTheRun) {
  const auto dir = kTmp / "flight-tolerant";
  std::filesystem::remove_all(dir);
  CliRun r = run("evolve --topology FIL --from " + kAssets + "/controllers/fil-cmaes.json --optimizer cmaes --population 4 "
                 "--generations 1 --budget 50 --flight-tolerance 0.05 --out " + dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto checkpoint = [&] { return read_json(dir / "checkpoint.json"); };
  EXPECT_EQ(checkpoint()["config"]["trial"]["flight_tolerance"].get<double>(), 0.05);
  r = run("evolve --resume " + dir.string() + " --generations 2 --flight-tolerance 0.02 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--flight-tolerance: this run tolerates flights of 0.05"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(checkpoint()["generation"].get<int>(), 2);
  EXPECT_EQ(checkpoint()["config"]["trial"]["flight_tolerance"].get<double>(), 0.05);
  // Without the option a run has the paper's rule and writes nothing of it.
  const auto plain = kTmp / "flight-paper";
  std::filesystem::remove_all(plain);
  ASSERT_EQ(run("evolve --topology FIL --from " + kAssets + "/controllers/fil-cmaes.json --optimizer cmaes --population 4 "
                "--generations 1 --budget 50 --out " + plain.string() + " -q").exit_code, 0);
  EXPECT_FALSE(read_json(plain / "checkpoint.json")["config"]["trial"].contains("flight_tolerance"));
  r = run("evolve --model 3d --topology SIL --from " + kAssets + "/controllers/3d-bootstrap.json --flight-tolerance 0.02 --out " +
          (kTmp / "z3f").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("2D walker only"), std::string::npos) << r.err;
}

// --search initiation: CMA-ES tunes a walker's start only; its elites walk with the --from
// walker's weights. It needs CMA-ES, a walker to start from and the 2D model.
TEST(Cli, CmaesInitiationSearchTunesTheStartOnly) {
  const auto dir = kTmp / "cmaes-initiation";
  std::filesystem::remove_all(dir);
  const std::string from = kAssets + "/controllers/rsil.json";
  CliRun r = run("evolve --topology RSIL --from " + from + " --optimizer cmaes --search initiation --population 4 --generations 1 --budget 50 --out " +
                 dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream checkpoint(dir / "checkpoint.json");
  const auto j = nlohmann::json::parse(checkpoint);
  EXPECT_EQ(j["config"]["cmaes_search"], "initiation");
  EXPECT_EQ(j["cmaes"]["mean"].size(), 33u + 1);  // rsil.json's links' initiation weights, t_init
  std::ifstream start_file(from), best_file(dir / "best.json");
  const auto start = nlohmann::json::parse(start_file), best = nlohmann::json::parse(best_file);
  ASSERT_EQ(best["networks"].size(), start["networks"].size());
  for (std::size_t n = 0; n < start["networks"].size(); ++n) EXPECT_EQ(best["networks"][n]["walk"], start["networks"][n]["walk"]) << n;
  // A resume keeps what the run searches and how many terrains it gives each individual.
  r = run("evolve --resume " + dir.string() + " --generations 2 --trials-per-individual 3 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--trials-per-individual"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 --search all -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--search"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 --search initiation -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("evolve --model 3d --topology SIL --from " + kAssets + "/controllers/3d-bootstrap.json --optimizer cmaes --search initiation --out " +
          (kTmp / "z3").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("3D"), std::string::npos) << r.err;
  r = run("evolve --topology RSIL --from " + from + " --search initiation --out " + (kTmp / "z").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--optimizer cmaes"), std::string::npos) << r.err;
  r = run("evolve --topology LPD --optimizer cmaes --search initiation --out " + (kTmp / "z").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
}

// A run on its own model (SPEC §1.4's stiff knee stop) keeps the model in its checkpoint: a
// resume walks it without --model-params and refuses to swap it; --stop-pruning needs a pruning run.
TEST(Cli, RunKeepsItsOwnModelAcrossResumes) {
  const auto dir = kTmp / "stiff-knee-run";
  std::filesystem::remove_all(dir);
  const std::string stiff = kAssets + "/models/biped2d-stiff-knee.json";
  CliRun r = run("evolve --topology LPD --model-params " + stiff + " --population 4 --generations 1 --budget 100 --out " +
                 dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto knee_stiffness = [&] {
    std::ifstream checkpoint(dir / "checkpoint.json");
    return nlohmann::json::parse(checkpoint)["config"]["model_params"]["joint_limits"]["knee"]["stiffness"];
  };
  EXPECT_EQ(knee_stiffness(), 5000);
  r = run("evolve --resume " + dir.string() + " --generations 2 --model-params " + stiff + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--model-params"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 --stop-pruning -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not pruning"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(knee_stiffness(), 5000);
  // The limits in Ct: a run records it in its trial configuration; the 3D walker refuses it.
  r = run("evolve --topology LPD --limits-in-ct --population 4 --generations 1 --budget 100 --out " + (dir / "limits").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream limits(dir / "limits" / "checkpoint.json");
  EXPECT_EQ(nlohmann::json::parse(limits)["config"]["trial"]["limits_in_budget"], true);
  r = run("evaluate -c " + kAssets + "/controllers/3d-sil.json --limits-in-ct --trials 1 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--limits-in-ct"), std::string::npos) << r.err;
  // The work budget: a run records it; it needs its budget in joules; the 3D walker refuses it.
  r = run("evolve --topology LPD --work-budget --population 4 --generations 1 --out " + (dir / "work").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("joules"), std::string::npos) << r.err;
  r = run("evolve --topology LPD --work-budget --population 4 --generations 1 --budget 100 --out " + (dir / "work").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream work(dir / "work" / "checkpoint.json");
  EXPECT_EQ(nlohmann::json::parse(work)["config"]["trial"]["budget_counts_work"], true);
  r = run("evaluate -c " + kAssets + "/controllers/3d-sil.json --work-budget --budget 100 --trials 1 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--work-budget"), std::string::npos) << r.err;
  r = run("evaluate -c " + kAssets + "/controllers/3d-sil.json --positive-work-only --trials 1 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--positive-work-only: the 2D walker only"), std::string::npos) << r.err;
  // Its positive part only: needs --work-budget; a run records it and its resume keeps it.
  r = run("evolve --topology LPD --positive-work-only --budget 100 --population 4 --generations 1 --out " +
          (dir / "positive").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--positive-work-only: only with --work-budget"), std::string::npos) << r.err;
  r = run("evolve --topology LPD --work-budget --positive-work-only --budget 100 --population 4 --generations 1 --out " +
          (dir / "positive").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream positive(dir / "positive" / "checkpoint.json");
  EXPECT_EQ(nlohmann::json::parse(positive)["config"]["trial"]["budget_counts_only_positive_work"], true);
  r = run("evolve --resume " + (dir / "positive").string() + " --generations 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream resumed(dir / "positive" / "checkpoint.json");
  EXPECT_EQ(nlohmann::json::parse(resumed)["config"]["trial"]["budget_counts_only_positive_work"], true);
  r = run("simulate -c " + kAssets + "/controllers/lpd.json --work-budget --positive-work-only --budget 200 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto spent = nlohmann::json::parse(r.out);
  EXPECT_EQ(spent["positive_work_only"], true);
  EXPECT_EQ(spent["end"], "budget_spent");
  // Pooled: needs --positive-work-only; a run records it, a resume keeps it and refuses it given again.
  r = run("evolve --topology LPD --work-budget --pooled-power --budget 100 --population 4 --generations 1 --out " +
          (dir / "pooled").string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pooled-power: only with --positive-work-only"), std::string::npos) << r.err;
  r = run("evolve --topology LPD --work-budget --positive-work-only --pooled-power --budget 100 --population 4 "
          "--generations 1 --out " + (dir / "pooled").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream pooled(dir / "pooled" / "checkpoint.json");
  const auto pooled_config = nlohmann::json::parse(pooled)["config"];
  EXPECT_EQ(pooled_config["trial"]["budget_pools_motor_power"], true);
  EXPECT_NE(pooled_config["command"].get<std::string>().find("--pooled-power"), std::string::npos);
  r = run("evolve --resume " + (dir / "pooled").string() + " --pooled-power --generations 2 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pooled-power: a resume continues the run"), std::string::npos) << r.err;
  r = run("evolve --resume " + (dir / "pooled").string() + " --generations 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream pooled_resumed(dir / "pooled" / "checkpoint.json");
  EXPECT_EQ(nlohmann::json::parse(pooled_resumed)["config"]["trial"]["budget_pools_motor_power"], true);
  r = run("simulate -c " + kAssets + "/controllers/lpd.json --work-budget --positive-work-only --pooled-power "
          "--budget 200 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto pooled_spent = nlohmann::json::parse(r.out);
  EXPECT_EQ(pooled_spent["pooled_power"], true);
  EXPECT_EQ(pooled_spent["end"], "budget_spent");
  EXPECT_GT(pooled_spent["distance_m"].get<double>(), spent["distance_m"].get<double>());  // 200 J pooled go further
  r = run("evaluate -c " + kAssets + "/controllers/3d-sil.json --pooled-power --trials 1 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pooled-power: the 2D walker only"), std::string::npos) << r.err;
  // A run on the bundled model records none.
  r = run("evolve --topology LPD --population 4 --generations 1 --budget 100 --out " + (dir / "bundled").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream bundled(dir / "bundled" / "checkpoint.json");
  EXPECT_FALSE(nlohmann::json::parse(bundled)["config"].contains("model_params"));
}

// A 3D run on its own model keeps it too: its resume and its tournament walk it, and a resume
// refuses another. The model here pulls three times harder than the Earth, so that every trial
// on it falls where the bundled model's walk.
TEST(Cli, ThreeDRunKeepsItsOwnModelAcrossResumesAndTournaments) {
  const auto dir = kTmp / "heavy-3d-run";
  std::filesystem::remove_all(dir);
  nlohmann::json heavy = read_json(kAssets + "/models/biped3d.json");
  heavy["gravity"] = 30.0;
  std::filesystem::create_directories(kTmp);
  const auto heavy_file = kTmp / "biped3d-heavy.json";
  std::ofstream(heavy_file) << heavy.dump();
  CliRun r = run("evolve --model 3d --topology SIL --from " + kAssets + "/controllers/3d-sil.json --model-params " +
                 heavy_file.string() + " --population 4 --generations 1 --duration 1 --out " + dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json(dir / "checkpoint.json")["config"]["model3d_params"]["gravity"].get<double>(), 30.0);
  r = run("evolve --resume " + dir.string() + " --generations 2 --model-params " + heavy_file.string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--model-params: a resume continues the run"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json(dir / "checkpoint.json")["config"]["model3d_params"]["gravity"].get<double>(), 30.0);
  // Every individual of both generations fell on the heavy model (a resume on the bundled one
  // walked on: the bug this guards against).
  std::ifstream log(dir / "log.csv");
  std::string line;
  std::getline(log, line);
  int rows = 0;
  while (std::getline(log, line)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream cut(line);
    for (std::string cell; std::getline(cut, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 7u) << line;
    EXPECT_EQ(std::stod(cells[6]), 100.0) << line;  // fall_percent
  }
  EXPECT_EQ(rows, 2);
  r = run("tournament --run " + dir.string() + " --candidate-trials 1 --trials 2 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto won = nlohmann::json::parse(r.out);
  EXPECT_EQ(won["fall_percent"].get<double>(), 100.0) << r.out;
  // It says what its trials walked: the run's 3D terrain and trial length.
  EXPECT_EQ(won["roughness"].get<double>(), 0.002);
  EXPECT_EQ(won["max_time_s"].get<double>(), 1.0);
  EXPECT_EQ(won["torque_budget"].get<double>(), 1000.0);
  // A checkpoint from before 3D models were kept (its command names --model-params, the model
  // is not in it): refused until resumed once with the model, which it then keeps.
  nlohmann::json old = read_json(dir / "checkpoint.json");
  old["config"].erase("model3d_params");
  std::ofstream(dir / "checkpoint.json") << old.dump();
  r = run("tournament --run " + dir.string() + " --candidate-trials 1 --trials 2 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("resume it once with the same --model-params"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("resume it once with the same --model-params"), std::string::npos) << r.err;
  r = run("evolve --resume " + dir.string() + " --generations 2 --model-params " + heavy_file.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json(dir / "checkpoint.json")["config"]["model3d_params"]["gravity"].get<double>(), 30.0);
}

// On a budget of work, simulate says the joules it spent as work and the torque cost as torque
// cost; a trial that went nowhere has no Cmt, in the text as in the JSON.
TEST(Cli, SimulateNamesTheBudgetItSpent) {
  const std::string sil = kAssets + "/controllers/sil.json";
  CliRun r = run("simulate -c " + sil + " --work-budget --budget 50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["end"], "budget_spent");
  EXPECT_NEAR(j["budget_spent_j"].get<double>(), 50.0, 0.5);
  EXPECT_EQ(j["torque_cost"], j["budget_spent_j"]);  // the budget spent, as evaluate's mean of it
  double motors = 0.0;
  for (const auto& [role, m] : j["motors"].items()) motors += m["torque_cost"].get<double>();
  EXPECT_NEAR(j["motors_torque_cost"].get<double>(), motors, 1e-9);
  EXPECT_GT(std::abs(motors - 50.0), 1.0);  // N m s, not the 50 J
  r = run("simulate -c " + sil + " --work-budget --budget 50");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("work budget spent 50."), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("torque cost 50."), std::string::npos) << r.out;
  // 10 ms: the hip sways a fraction of a millimetre, no cost of transport.
  r = run("simulate -c " + kAssets + "/controllers/default.json --duration 0.01 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["cmt"].is_null()) << r.out;
  r = run("simulate -c " + kAssets + "/controllers/default.json --duration 0.01");
  EXPECT_NE(r.out.find("Cmt none"), std::string::npos) << r.out;
  // A trajectory into /dev/stdout streams there (no part file beside a device, no rename over it).
  r = run("simulate -c " + kAssets + "/controllers/default.json --duration 0.01 --trajectory /dev/stdout");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("time,hip_x,", 0), 0u) << r.out.substr(0, 200);
  EXPECT_TRUE(std::filesystem::is_symlink("/dev/stdout"));
  EXPECT_FALSE(std::filesystem::exists("/dev/stdout.part"));
}

// A FIL run from a pruned walker says that it switches the pruned links back on; from an LPD
// winner, the paper's path (§2.7.4), it says nothing of it.
TEST(Cli, EvolveSaysWhatItsStartLacks) {
  const auto dir = kTmp / "fil-from-sil";
  std::filesystem::remove_all(dir);
  CliRun r = run("evolve --topology FIL --from " + kAssets + "/controllers/sil.json -p 4 -g 1 --budget 50 --out " +
                 dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sil.json lacks 31 links of the FIL mask; the run starts with them switched on at weight 0"),
            std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
  r = run("evolve --topology FIL --from " + kAssets + "/controllers/lpd.json -p 4 -g 1 --budget 50 --out " +
          dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("lacks"), std::string::npos) << r.err;
}

// --max-lean makes a trunk lean beyond it a fall: the LPD winner leans about 0.7 rad forward.
TEST(Cli, MaxLeanTurnsAForwardLeanIntoAFall) {
  const std::string lpd = kAssets + "/controllers/lpd.json";
  CliRun r = run("simulate -c " + lpd + " --seed 2 --duration 10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto free = nlohmann::json::parse(r.out);
  r = run("simulate -c " + lpd + " --seed 2 --duration 10 --max-lean 0.3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto strict = nlohmann::json::parse(r.out);
  EXPECT_TRUE(strict["fell"].get<bool>());
  EXPECT_LT(strict["time_s"].get<double>(), free["time_s"].get<double>());
}

}  // namespace
