// Issue 8: an evolution run killed with SIGKILL in the middle of a generation resumes from its
// checkpoint and ends with the same log and best controller as a run that was never stopped.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;
const std::string kWalklab = WALKLAB_BINARY;
const fs::path kTmp = fs::temp_directory_path() / ("walklab_crash_" + std::to_string(::getpid()));

std::vector<std::string> evolve_args(const fs::path& out) {
  return {kWalklab, "evolve", "--population", "12", "--generations", "8", "--seed", "21", "--budget", "600",
          "--threads", "2", "--quiet", "--out", out.string()};
}

int log_rows(const fs::path& log) {
  std::ifstream in(log);
  int rows = -1;  // the header
  for (std::string line; std::getline(in, line);) rows += !line.empty();
  return rows;
}

// log.csv without the wall-clock column (8), which differs between any two runs.
std::string log_without_wall_time(const fs::path& log) {
  std::ifstream in(log);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    int column = 0;
    for (std::string cell; std::getline(row, cell, ','); ++column)
      if (column != 8) out << cell << ',';
    out << '\n';
  }
  return out.str();
}

// A controller file without its provenance command line (it names the run folder).
std::string read_without_command(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);)
    if (line.find("\"command\":") == std::string::npos) out << line << '\n';
  return out.str();
}

// Starts walklab with `args` (args[0] the binary) without waiting for it.
// Starts walklab with `args` (args[0] the binary) without waiting for it; its stderr into
// `stderr_file` when one is given.
pid_t spawn(std::vector<std::string> args, const fs::path& stderr_file = {}) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stderr_file.empty())
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, kWalklab.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int run_to_end(std::vector<std::string> args) {
  std::string command;
  for (const auto& a : args) command += a + " ";
  const int status = std::system((command + ">/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CrashSafety, KilledRunResumesToTheSameResult) {
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  ASSERT_EQ(run_to_end(evolve_args(kTmp / "whole")), 0);

  // Start the same run and kill it once a few generations are in, while it evaluates.
  const fs::path part = kTmp / "part";
  const pid_t pid = spawn(evolve_args(part));
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (log_rows(part / "log.csv") < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed; make it longer";
  const int rows_at_kill = log_rows(part / "log.csv");
  EXPECT_LT(rows_at_kill, 8);

  // Resume and compare.
  ASSERT_EQ(run_to_end({kWalklab, "evolve", "--resume", part.string(), "--quiet"}), 0);
  EXPECT_EQ(log_rows(part / "log.csv"), 8);
  EXPECT_EQ(log_without_wall_time(kTmp / "whole" / "log.csv"), log_without_wall_time(part / "log.csv"));
  EXPECT_EQ(read_without_command(kTmp / "whole" / "best.json"), read_without_command(part / "best.json"));
  fs::remove_all(kTmp);
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Ctrl-C of a pruning run gives the command that resumes it, to paste: evolve's (prune has no
// --resume), its folder one shell word. It had said "resume with --resume P 3".
TEST(CrashSafety, InterruptedPruningSaysTheCommandThatResumesIt) {
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  const fs::path fil = kTmp / "fil", pruning = kTmp / "P 3", said = kTmp / "stderr.txt";
  // A FIL run of the 50 generations pruning needs, of short trials.
  ASSERT_EQ(run_to_end({kWalklab, "evolve", "--topology", "FIL", "--from",
                        std::string(WALKLAB_ASSET_DIR) + "/controllers/lpd.json", "--population", "4", "--generations",
                        "50", "--duration", "0.5", "--seed", "1", "--quiet", "--out", fil.string()}),
            0);
  const pid_t pid = spawn({kWalklab, "prune", "--from", fil.string(), "--out", pruning.string(), "--threads", "1", "--quiet"},
                          said);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (log_rows(pruning / "log.csv") < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string text = file_bytes(said);
  EXPECT_NE(text.find("resume with walklab evolve --resume '" + pruning.string() + "'\n"), std::string::npos) << text;
  fs::remove_all(kTmp);
}

// Ctrl-C while a new run makes its folder (the first checkpoint of a large population takes a
// second or more) waits for the folder to be whole and stops the run as in a generation: the
// folder resumes. It had killed the process with a log and no checkpoint, a folder that neither
// --resume nor a new start with its --out would take.
TEST(CrashSafety, InterruptedStartLeavesAFolderThatResumes) {
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  const fs::path run = kTmp / "run";
  const fs::path said = kTmp / "stderr.txt";
  const pid_t pid = spawn({kWalklab, "evolve", "--population", "10000", "--generations", "1", "--seed", "3",
                           "--threads", "1", "--quiet", "--out", run.string()},
                          said);
  ASSERT_GT(pid, 0);
  // The folder is taken (its lock file made) before its checkpoint is written.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(run / ".writer") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_FALSE(fs::exists(run / "checkpoint.json")) << "the start was over before Ctrl-C; make the population larger";
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "Ctrl-C killed the start";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(fs::exists(run / "checkpoint.json"));
  EXPECT_NE(file_bytes(said).find("--resume " + run.string()), std::string::npos) << file_bytes(said);
  fs::remove_all(kTmp);
}

// Ctrl-C during `record` finishes the video so far under its partial name (a playable MP4: its
// index, the moov box, is written at the end) and leaves an earlier take of the name as it was.
struct Interrupted {
  bool written = false;  ///< the file reached its size within a minute (then Ctrl-C was sent)
  bool exited = false;   ///< the process ended by itself, not by the signal
  int exit_code = -1;
};

// Waits, a minute at most, for `file` to reach `bytes`, then sends Ctrl-C to `pid` and waits for
// it to end.
Interrupted interrupt_once_written(pid_t pid, const fs::path& file, std::uintmax_t bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto size_of = [](const fs::path& p) {
    std::error_code ec;
    const auto n = fs::file_size(p, ec);
    return ec ? std::uintmax_t{0} : n;
  };
  while (size_of(file) < bytes && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  Interrupted result;
  result.written = size_of(file) >= bytes;
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exited = WIFEXITED(status);
  if (result.exited) result.exit_code = WEXITSTATUS(status);
  return result;
}

TEST(CrashSafety, InterruptedRecordingKeepsTheEarlierVideo) {
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  const fs::path video = kTmp / "walk.mp4", partial = kTmp / "walk.part.mp4";
  const std::string controller = std::string(WALKLAB_ASSET_DIR) + "/controllers/default.json";
  ASSERT_EQ(run_to_end({kWalklab, "record", "-c", controller, "--duration", "0.2", "--size", "320x240", "-q",
                        "--out", video.string()}),
            0);
  if (!fs::exists(video)) GTEST_SKIP() << "no H.264 encoder here: the take went to walk.avi";
  const std::string before = file_bytes(video);
  ASSERT_NE(before.find("moov"), std::string::npos);
  ASSERT_FALSE(fs::exists(partial));
  // A recording refused on its input touches no file of the name.
  EXPECT_EQ(run_to_end({kWalklab, "record", "-c", std::string(WALKLAB_ASSET_DIR) + "/controllers/3d-sil.json",
                        "--roughness", "0.5", "--out", video.string()}),
            2);
  EXPECT_TRUE(file_bytes(video) == before) << "a refused recording changed the earlier take";
  EXPECT_FALSE(fs::exists(partial));

  // Long enough to be stopped: a terrain it walks its whole budget on (README), in slow motion.
  const pid_t pid = spawn({kWalklab, "record", "-c", controller, "--seed", "2", "--duration", "60", "--slowmo", "20",
                           "--size", "320x240", "-q", "--out", video.string()});
  ASSERT_GT(pid, 0);
  // Frames in: the encoder has written past the container's 48-byte header (its handler for
  // Ctrl-C is installed before the file is opened).
  const Interrupted stopped = interrupt_once_written(pid, partial, 4096);
  ASSERT_TRUE(stopped.written) << "no frames were written within a minute";
  ASSERT_TRUE(stopped.exited) << "killed by the signal instead of stopping";
  EXPECT_EQ(stopped.exit_code, 130);
  EXPECT_TRUE(file_bytes(video) == before) << "the earlier take was changed";
  ASSERT_TRUE(fs::exists(partial));
  EXPECT_NE(file_bytes(partial).find("moov"), std::string::npos) << "the partial video was not finished";
  fs::remove_all(kTmp);
}

// simulate --trajectory writes its rows under a part name: Ctrl-C leaves the earlier file of
// the name alone and keeps the rows so far beside it, each row whole; a finished trial's file
// takes the name.
TEST(CrashSafety, InterruptedTrajectoryKeepsTheEarlierFile) {
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  const fs::path csv = kTmp / "walk.csv", partial = kTmp / "walk.part.csv";
  const std::string controller = std::string(WALKLAB_ASSET_DIR) + "/controllers/default.json";
  ASSERT_EQ(run_to_end({kWalklab, "simulate", "-c", controller, "--duration", "0.05", "--trajectory", csv.string()}), 0);
  ASSERT_FALSE(fs::exists(partial));
  const std::string before = file_bytes(csv);
  ASSERT_GT(before.size(), 100u);
  // A trial that would go on for hours on a budget it never spends, every step a row.
  const pid_t pid = spawn({kWalklab, "simulate", "-c", controller, "--duration", "100000", "--budget", "1e9",
                           "--trajectory", csv.string(), "--trajectory-rate", "5000"});
  ASSERT_GT(pid, 0);
  const Interrupted stopped = interrupt_once_written(pid, partial, 100000);
  ASSERT_TRUE(stopped.written) << "no rows were written within a minute";
  ASSERT_TRUE(stopped.exited) << "killed by the signal instead of stopping";
  EXPECT_EQ(stopped.exit_code, 130);
  EXPECT_TRUE(file_bytes(csv) == before) << "the earlier trajectory was changed";
  std::ifstream rows(partial);
  std::string header, row, last;
  std::getline(rows, header);
  const auto cells = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  while (std::getline(rows, row)) last = row;
  EXPECT_EQ(cells(last), cells(header)) << "the last row was cut: " << last;
  fs::remove_all(kTmp);
}

// A command that writes its result at its end (evaluate) still stops at Ctrl-C as the signal
// stops it, but says first that nothing was written.
TEST(CrashSafety, InterruptedEvaluationSaysNothingWasWritten) {
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  const fs::path said = kTmp / "stderr.txt";
  const std::string controller = std::string(WALKLAB_ASSET_DIR) + "/controllers/default.json";
  const pid_t pid = spawn({kWalklab, "evaluate", "-c", controller, "--trials", "100000", "-j", "1", "-q"}, said);
  ASSERT_GT(pid, 0);
  // Once it catches SIGINT (the kernel's mask of caught signals says so), not before.
  const auto catches_sigint = [pid] {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("SigCgt:", 0) == 0) return ((std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1u) != 0;
    return false;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!catches_sigint() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(catches_sigint()) << "it never caught SIGINT";
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "it should die of the signal, as before";
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_NE(file_bytes(said).find("walklab evaluate: interrupted; nothing was written"), std::string::npos)
      << file_bytes(said);
  fs::remove_all(kTmp);
}

}  // namespace
