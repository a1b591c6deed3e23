// Issue 8: every file and flag WalkLab reads is validated. Each bad input exits with code 2 and
// one line naming the file, the field and the problem, and changes nothing.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::string kWalklab = WALKLAB_BINARY;
const fs::path kAssets = WALKLAB_ASSET_DIR;
const fs::path kTmp = fs::temp_directory_path() / ("walklab_bad_" + std::to_string(::getpid()));

struct Outcome {
  int exit_code;
  std::string err;
};

Outcome run(const std::string& args) {
  const auto err_path = kTmp / "stderr.txt";
  const std::string command = kWalklab + " " + args + " >/dev/null 2>" + err_path.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err_path);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, std::string(std::istreambuf_iterator<char>(in), {})};
}

Json bootstrap() {
  std::ifstream in(kAssets / "controllers/lpd-bootstrap.json");
  return Json::parse(in);
}
Json model() {
  std::ifstream in(kAssets / "models/biped2d.json");
  return Json::parse(in);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = kTmp / name;
  std::ofstream(p) << text;
  return p;
}
fs::path write(const std::string& name, const Json& j) { return write(name, j.dump(2)); }

// A bad controller file given to simulate.
struct ControllerCase {
  const char* name;
  std::function<void(Json&)> spoil;
  const char* expect;  // part of the one-line message
};

class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fs::create_directories(kTmp); }
  static void TearDownTestSuite() { fs::remove_all(kTmp); }

  static void expect_rejected(const std::string& args, const std::string& expect) {
    const Outcome o = run(args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.err;
    int lines = 0;
    for (char c : o.err) lines += c == '\n';
    EXPECT_EQ(lines, 1) << args << "\n" << o.err;
    EXPECT_NE(o.err.find(expect), std::string::npos) << args << "\nexpected: " << expect << "\ngot: " << o.err;
  }
};

TEST_F(BadInput, ControllerFiles) {
  const ControllerCase cases[] = {
      {"wrong-format", [](Json& j) { j["format"] = "something-else"; }, "format: expected \"walklab-controller\""},
      {"wrong-version", [](Json& j) { j["version"] = 7; }, "version: 7 is outside [1, 1]"},
      {"unknown-model", [](Json& j) { j["model"] = "4d"; }, "model: unknown model"},
      {"missing-topology", [](Json& j) { j.erase("topology"); }, "topology: missing"},
      {"bad-topology", [](Json& j) { j["topology"] = "XYZ"; }, "topology: unknown topology"},
      {"bad-output", [](Json& j) { j["output"] = "voltage"; }, "output: unknown output mode"},
      {"t-init-string", [](Json& j) { j["t_init"] = "soon"; }, "t_init: expected a number, found string"},
      {"t-init-range", [](Json& j) { j["t_init"] = -0.5; }, "t_init: -0.5 is outside [0, 2]"},
      {"nan-weight", [](Json& j) { j["networks"][0]["walk"]["bias"] = "NaN"; }, "networks[0].walk.bias: must be a finite number"},
      {"weight-null", [](Json& j) { j["networks"][1]["walk"]["bias"] = nullptr; }, "networks[1].walk.bias: expected a number, found null"},
      {"networks-not-array", [](Json& j) { j["networks"] = 3; }, "networks: expected an array"},
      {"five-networks", [](Json& j) { j["networks"].erase(5); }, "networks: expected 6 elements, found 5"},
      {"network-order", [](Json& j) { std::swap(j["networks"][0], j["networks"][1]); }, "networks[0].name: expected \"upper_body\""},
      {"unknown-input", [](Json& j) { j["networks"][2]["walk"]["knee_angel"] = 1.0; }, "networks[2].walk.knee_angel: unknown input"},
      {"local-link-missing", [](Json& j) { j["networks"][4]["walk"].erase("stance_ankle_rate"); }, "cannot be pruned"},
      {"init-not-connected", [](Json& j) { j["networks"][3]["init"]["body_angle"] = 1.0; }, "networks[3].init.body_angle: not connected"},
      {"topology-mismatch", [](Json& j) { j["networks"][3]["walk"]["body_angle"] = 1.0; }, "do not match topology LPD"},
      {"negative-learning-rate", [](Json& j) { j["networks"][0]["learning_rate"] = -2.0; }, "networks[0].learning_rate"},
      {"unknown-field", [](Json& j) { j["colour"] = "red"; }, "colour: unknown field"},
      {"range-reversed", [](Json& j) { j["normalisation"]["body_angle"] = {1.0, -1.0}; }, "normalisation.body_angle: max must exceed min"},
      {"range-size", [](Json& j) { j["normalisation"]["body_angle"] = {1.0}; }, "normalisation.body_angle: expected 2 elements"},
      {"range-bias", [](Json& j) { j["normalisation"]["bias"] = {0.0, 1.0}; }, "normalisation.bias: this input is not normalised"},
      {"provenance-seed", [](Json& j) { j["provenance"]["seed"] = -4; }, "provenance.seed: expected a non-negative integer"},
      {"top-level-array", [](Json& j) { j = Json::array({1, 2}); }, "(top level): expected an object"},
  };
  for (const ControllerCase& c : cases) {
    Json j = bootstrap();
    c.spoil(j);
    const fs::path file = write(std::string(c.name) + ".json", j);
    expect_rejected("simulate --controller " + file.string(), file.string() + ": ");
    expect_rejected("simulate --controller " + file.string(), c.expect);
  }
}

TEST_F(BadInput, BrokenFiles) {
  const fs::path empty = write("empty.json", std::string("  \n"));
  expect_rejected("simulate -c " + empty.string(), "file is empty");
  const fs::path truncated = write("truncated.json", bootstrap().dump(2).substr(0, 300));
  expect_rejected("simulate -c " + truncated.string(), "not valid JSON");
  const fs::path binary = write("binary.json", std::string("\x7f" "ELF\x01\x02", 6));
  expect_rejected("simulate -c " + binary.string(), "not valid JSON");
  const fs::path overflow = write("overflow.json", std::string(R"({"t_init": 1e999})"));
  expect_rejected("simulate -c " + overflow.string(), "not valid JSON");
  fs::create_directories(kTmp / "a-folder.json");
  expect_rejected("calibrate -c " + bootstrap().dump().substr(0, 0) + (kAssets / "controllers/lpd-bootstrap.json").string() +
                      " --model-params " + (kTmp / "a-folder.json").string() + " --out x.json", "a-folder.json");
  // A very large file is refused before it is read.
  {
    std::ofstream big(kTmp / "big.json");
    big << "[";
    const std::string chunk(1 << 20, ' ');
    for (int i = 0; i < 70; ++i) big << chunk;
    big << "]";
  }
  expect_rejected("simulate -c " + (kTmp / "big.json").string(), "allowed");
}

TEST_F(BadInput, ModelParameterFiles) {
  struct Case {
    const char* name;
    std::function<void(Json&)> spoil;
    const char* expect;
  };
  const Case cases[] = {
      {"negative-mass", [](Json& j) { j["thigh"]["mass"] = -7.0; }, "thigh.mass: must be positive"},
      {"missing-damping", [](Json& j) { j["contact"].erase("damping"); }, "contact.damping: missing"},
      {"typo", [](Json& j) { j["joint_limits"]["knee"]["stifness"] = 1; }, "joint_limits.knee.stifness: unknown field"},
      {"limits-reversed", [](Json& j) { j["joint_limits"]["hip"]["min"] = 2.0; }, "joint_limits.hip.min: must not exceed max"},
      {"huge-step", [](Json& j) { j["time_step"] = 0.5; }, "time_step: 0.5 is outside"},
      {"friction", [](Json& j) { j["contact"]["kinetic_friction"] = 2.0; }, "contact.kinetic_friction: must not exceed static_friction"},
  };
  const std::string controller = (kAssets / "controllers/lpd-bootstrap.json").string();
  for (const Case& c : cases) {
    Json j = model();
    c.spoil(j);
    const fs::path file = write(std::string(c.name) + "-model.json", j);
    expect_rejected("simulate -c " + controller + " --model-params " + file.string(), c.expect);
  }
}

TEST_F(BadInput, InitialStateFiles) {
  const std::string controller = (kAssets / "controllers/lpd-bootstrap.json").string();
  Json state = {{"coordinates", {{"hip_x", 0.0}, {"hip_y", 0.92}}}};
  expect_rejected("simulate -c " + controller + " --initial-state " + write("s1.json", state).string(),
                  "coordinates.body_angle: missing");
  Json full = Json::object();
  for (const char* n : {"hip_x", "hip_y", "body_angle", "right_thigh_angle", "right_shank_angle", "right_foot_angle",
                        "left_thigh_angle", "left_shank_angle", "left_foot_angle"})
    full[n] = 0.0;
  full["hip_z"] = 1.0;
  expect_rejected("simulate -c " + controller + " --initial-state " + write("s2.json", Json{{"coordinates", full}}).string(),
                  "coordinates.hip_z: unknown coordinate name");
  // The 3D walker's pose needs every coordinate too.
  expect_rejected("simulate -c " + (kAssets / "controllers/3d-sil.json").string() + " --initial-state " +
                      write("s3.json", Json{{"coordinates", {{"hip_x", 0.0}}}}).string(),
                  "coordinates.hip_y: missing");
}

TEST_F(BadInput, RunFoldersAndCheckpoints) {
  fs::create_directories(kTmp / "not-a-run");
  expect_rejected("evolve --resume " + (kTmp / "not-a-run").string(), "has no checkpoint.json");
  fs::create_directories(kTmp / "shipped-run");  // as assets/runs keeps them: compressed
  write("shipped-run/checkpoint.json.gz", std::string("\x1f\x8b"));
  expect_rejected("tournament --run " + (kTmp / "shipped-run").string(), "gunzip -k");
  fs::create_directories(kTmp / "corrupt-run");
  write("corrupt-run/checkpoint.json", std::string(R"({"format": "walklab-checkpoint", "version": 1, "config": {}})"));
  expect_rejected("evolve --resume " + (kTmp / "corrupt-run").string(), "config.model: missing");
  expect_rejected("tournament --run " + (kTmp / "missing-run").string(), "no such run folder");
  // A run folder that exists is never overwritten by a new run.
  const fs::path run_dir = kTmp / "run";
  ASSERT_EQ(run("evolve -p 4 -g 1 --budget 50 --out " + run_dir.string() + " -q").exit_code, 0);
  const auto before = fs::last_write_time(run_dir / "checkpoint.json");
  expect_rejected("evolve -p 4 -g 1 --out " + run_dir.string(), "already holds a run");
  EXPECT_EQ(fs::last_write_time(run_dir / "checkpoint.json"), before);
  // Nor is one that holds only a compressed checkpoint (as shipped) or only a finished run's log:
  // a new log would cut it.
  expect_rejected("evolve -p 4 -g 1 --out " + (kTmp / "shipped-run").string(), "already holds a run (its checkpoint.json.gz)");
  fs::create_directories(kTmp / "logged-run");
  write("logged-run/log.csv", std::string("generation,best\n0,1.5\n1,2.5\n"));
  expect_rejected("evolve -p 4 -g 1 --out " + (kTmp / "logged-run").string(), "already holds a run (its log.csv)");
  EXPECT_EQ(fs::file_size(kTmp / "logged-run/log.csv"), 28u);
  // A winner's file that could not be written is refused before the tournament's trials, and
  // nothing is left beside it.
  expect_rejected("tournament --run " + run_dir.string() + " --trials 2 --out " + (kTmp / "no-such/w.json").string(),
                  "no such folder");
  expect_rejected("tournament --run " + run_dir.string() + " --trials 2 --out " + run_dir.string(), "is a folder");
  // Nor over one of the run's own files: its checkpoint stays a checkpoint.
  expect_rejected("tournament --run " + run_dir.string() + " --trials 2 --out " + (run_dir / "checkpoint.json").string(),
                  "is one of the run's own files");
  EXPECT_EQ(fs::last_write_time(run_dir / "checkpoint.json"), before);
  // A folder no file can be made in is refused before the work too (/proc takes no new files,
  // whoever asks).
  expect_rejected("tournament --run " + run_dir.string() + " --trials 2 --out /proc/w.json", "cannot write in /proc");
  expect_rejected("simulate -c " + (kAssets / "controllers/default.json").string() + " --trajectory /proc/t.csv",
                  "cannot write in /proc");
  // A video named by its type alone (".mp4", a hidden file with no type) is refused, not
  // written as ".mp4.mp4".
  expect_rejected("record -c " + (kAssets / "controllers/default.json").string() + " --out " + (kTmp / ".mp4").string(),
                  "is a type without a name");
  EXPECT_FALSE(fs::exists(kTmp / ".mp4.mp4"));
  EXPECT_FALSE(fs::exists(run_dir.string() + ".tmp"));
  expect_rejected("prune --from " + run_dir.string() + " --out " + (kTmp / "pruned").string(), "at least 50 generations");
  // A resume keeps its checkpoint's run: options that would make another run are refused, and so
  // is a target the run has passed; the checkpoint stays as it was.
  expect_rejected("evolve --resume " + run_dir.string() + " --topology FIL", "--topology: a resume continues the run");
  expect_rejected("evolve --resume " + run_dir.string() + " --seed 9 -g 3", "--seed: a resume continues the run");
  expect_rejected("evolve --resume " + run_dir.string() + " -p 8", "--population: a resume continues the run");
  ASSERT_EQ(run("evolve --resume " + run_dir.string() + " -g 2 -q").exit_code, 0);
  const auto at_two = fs::last_write_time(run_dir / "checkpoint.json");
  expect_rejected("evolve --resume " + run_dir.string() + " -g 1", "already at generation 2");
  EXPECT_EQ(fs::last_write_time(run_dir / "checkpoint.json"), at_two);
  // A pruning run's length is its stop rule's and prune's: a resume refuses a --generations target.
  const fs::path fil = kTmp / "fil", pruned = kTmp / "pruned-run";
  ASSERT_EQ(run("evolve --topology FIL --from " + (kAssets / "controllers/lpd-bootstrap.json").string() +
                " -p 4 -g 50 --budget 30 -j 1 -q --out " + fil.string()).exit_code, 0);
  const auto pruning = run("prune --from " + fil.string() + " --out " + pruned.string() + " --max-generations 1 --after 1 -j 1");
  ASSERT_EQ(pruning.exit_code, 0) << pruning.err;
  // Its progress says when and why pruning stopped (a long run's target had moved from 914 to
  // 580 without a word).
  EXPECT_NE(pruning.err.find("pruning stopped after generation 50: WalkLab's cap of 1 pruning generations; "
                             "1 generations without pruning follow"),
            std::string::npos) << pruning.err;
  expect_rejected("evolve --resume " + pruned.string() + " -g 500", "--generations: a pruning run's length");
  // Its pruning ended: the way on is a SIL run, not --stop-pruning (which says it is not pruning).
  expect_rejected("evolve --resume " + pruned.string() + " -g 500", "start a SIL run from its walker");
  // Pruned once: pruning the pruning run again is refused.
  expect_rejected("prune --from " + pruned.string() + " --out " + (kTmp / "pruned-twice").string(),
                  "a pruning run already");
  // Table 3's survival counts links pruning kept: an unpruned FIL run's are all there by rule.
  expect_rejected("plot survival --run " + fil.string() + " --out " + (kTmp / "survival.png").string(),
                  "whose links are fixed");
  // A pruning run goes into a folder of its own, never into the run it prunes.
  expect_rejected("prune --from " + fil.string() + " --out " + fil.string(), "is the run pruned");
}

TEST_F(BadInput, ThreeDimensionalWalker) {
  const std::string walker = (kAssets / "controllers/3d-sil.json").string();
  // --roughness is the 3D terrain's scale r there, not the 2D walker's factor of up to 10.
  expect_rejected("simulate -c " + walker + " --roughness 0.5", "r is at most 0.1");
  // evaluate too, before its trials (it had walked them all, 100 % falls, on --roughness 5).
  expect_rejected("evaluate -c " + walker + " --trials 2 --roughness 5", "r is at most 0.1");
  expect_rejected("evolve --model 3d --topology SIL --from " + walker + " --roughness 5 -p 4 -g 1 --out " +
                      (kTmp / "r3d").string(),
                  "r is at most 0.1");
  EXPECT_FALSE(fs::exists(kTmp / "r3d"));
  // The 3D walker has no initiation weights to edit.
  expect_rejected("controller edit " + walker + " --init --set upper_body.bias=1 --out " + (kTmp / "e3.json").string(),
                  "--init: the 3D walker");
  EXPECT_FALSE(fs::exists(kTmp / "e3.json"));
}

// `walklab FILE.json` refuses a file that will not load, display or none.
TEST_F(BadInput, ABrokenFileToOpenIsRefusedWithoutADisplay) {
  const fs::path broken = write("broken.json", std::string("{\"model\": "));
  const std::string command =
      "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + kWalklab + " " + broken.string() + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

TEST_F(BadInput, Flags) {
  const std::string c = "-c " + (kAssets / "controllers/lpd-bootstrap.json").string();
  expect_rejected("simulate", "--controller is required");
  expect_rejected("simulate " + c + " --roughness 11", "roughness");
  expect_rejected("simulate " + c + " --budget -3", "budget");
  expect_rejected("simulate " + c + " --duration 0", "--duration: 0 is not > 0");
  expect_rejected("simulate " + c + " --seed -1", "--seed: '-1' is not a seed");
  expect_rejected("plot density " + c + " --seed -1 --out " + (kTmp / "d.png").string(), "--seed: '-1' is not a seed");
  expect_rejected("simulate " + c + " --seed 1.5", "'1.5' is not a seed");
  expect_rejected("simulate " + c + " --seed 99999999999999999999", "larger than the largest seed");
  expect_rejected("plot fitness --run x --out " + (kTmp / "f.png").string() + " --scale nan", "--scale");
  expect_rejected("evolve -p 4 -g 1 --bootstrap-sigma 0.1 --out " + (kTmp / "bs").string(), "--bootstrap-sigma");
  expect_rejected("simulate " + c + " --roughness abc", "--roughness: 'abc' is not a number");
  expect_rejected("simulate " + c + " --max-lean 2", "--max-lean: 2 is not between 0.05 and 1.5707963267948966");
  expect_rejected("prune --from x --out y --after -5", "--after: -5 is not between 0 and");
  // A population whose checkpoint would pass the size a checkpoint is read at (86000 FIL).
  expect_rejected("evolve -p 30000 -g 1 --out " + (kTmp / "huge").string(), "--population: 30000 is not between 2 and 20000");
  expect_rejected("prune --from x --out y --max-generations 0", "--max-generations: 0 is not between 1 and");
  expect_rejected("tournament --run x -j -1", "--threads: -1 is not between 0 and 1024");
  expect_rejected("evaluate " + c + " --threads 5000", "threads");
  expect_rejected("evaluate " + c + " --trials many", "trials");
  expect_rejected("evolve --topology QQQ --out " + (kTmp / "q").string(), "--topology: unknown topology");
  expect_rejected("evolve --model 5d --out " + (kTmp / "q5").string(), "--model");
  // SIL starts from a pruned walker: its advice without --from agrees with its refusal of an LPD one.
  expect_rejected("evolve --topology SIL -p 6 -g 2 --out " + (kTmp / "s1").string(), "give a pruned walker");
  expect_rejected("evolve --topology SIL --from " + (kAssets / "controllers/lpd.json").string() + " -p 6 -g 2 --out " +
                      (kTmp / "s2").string(),
                  "is an LPD walker");
  EXPECT_FALSE(fs::exists(kTmp / "s1"));
  // Counts are the command's, in the walker's words, too many as too few (not CLI11's "At Most 7").
  expect_rejected("controller from-pd --kp 1 2 3 --kd 1 2 3 4 5 6 --set-points 1 2 3 4 5 6 --out x.json",
                  "--kp: expected 6 values (networks upper_body");
  expect_rejected("controller from-pd --kp 1 2 3 4 5 6 7 8 --kd 1 2 3 4 5 6 --set-points 1 2 3 4 5 6 --out x.json",
                  "--kp: expected 6 values");
  expect_rejected("controller from-pd --model 3d --kp 1 2 3 4 5 6 --kd 1 2 3 4 5 6 7 --set-points 1 2 3 4 5 6 7 "
                  "--out x.json",
                  "--kp: expected 7 values for the 3D walker");
  expect_rejected("controller from-pd --kp 1 2 3 4 5 6 --kd 1 2 3 4 5 6 --set-points 1 2 3 4 5 6 --init-set-points 1 "
                  "--out x.json",
                  "--init-set-points: expected 6 values");
  expect_rejected("controller from-pd --kp 1 2 3 4 5 6 --kd 1 2 3 4 5 6 --set-points 1 2 3 4 5 6 --t-init 5 --out " +
                      (kTmp / "x.json").string(), "--t-init");
  EXPECT_FALSE(fs::exists(kTmp / "x.json"));
  // A walker no command could load again is not written at all (an infinite set point, a gain
  // that overflows the weights).
  expect_rejected("controller from-pd --kp 300 300 300 300 300 300 --kd 30 30 30 30 30 30 --set-points 0.3 0.7 0.1 "
                  "-0.6 -0.1 inf --out " + (kTmp / "x.json").string(),
                  "would not load");
  expect_rejected("controller from-pd --kp 1e308 300 300 300 300 300 --kd 30 30 30 30 30 30 --set-points 0 0 0 0 0 0 "
                  "--out " + (kTmp / "x.json").string(),
                  "outside");
  EXPECT_FALSE(fs::exists(kTmp / "x.json"));
  EXPECT_FALSE(fs::exists(kTmp / "x.json.tmp"));
  // A folder given for a controller file is said to be one, and nothing is left beside it.
  expect_rejected("controller edit " + (kAssets / "controllers/sil.json").string() + " --name x --out " + kTmp.string(),
                  "is a folder");
  EXPECT_FALSE(fs::exists(kTmp.string() + ".tmp"));
}

}  // namespace
