#include "evolution/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <string>
#include <vector>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/controller_json.hpp"
#include "io/run_json.hpp"

namespace walklab::evolution {

const char* RunFolder::log_header() {
  return "generation,best,mean,median,sd,elite_fitness,fall_percent,evaluations,wall_seconds,connections,pruning,"
         "roughness";
}

// Whether log.csv holds a generation's row: a log of its header alone is what a start cut short
// before its first checkpoint left (WalkLab before begin() wrote the log first), no run to keep.
static bool log_has_rows(const std::filesystem::path& log) {
  std::ifstream in(log);
  int lines = 0;
  for (std::string line; std::getline(in, line);) lines += !line.empty();
  return lines > 1;
}

RunFolderLock RunFolder::take_new(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw InputError(dir.string() + ": exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the run folder: " + ec.message());
  // Taken before the checks and the log, so that two runs started on one folder cannot both
  // pass them and truncate each other's log.
  RunFolderLock lock = RunFolder(dir).lock_for_writing();
  // Any of a run's files, not just a checkpoint to resume: a shipped run keeps its checkpoint
  // compressed, a finished one may keep only its log and winner, and a new log would cut them.
  // A log without rows beside no checkpoint is a start that never got its checkpoint: taken.
  const bool checkpointed =
      std::filesystem::exists(dir / "checkpoint.json") || std::filesystem::exists(dir / "checkpoint.json.gz");
  for (const char* file : {"checkpoint.json", "checkpoint.json.gz", "log.csv", "best.json", "winner.json"})
    if (std::filesystem::exists(dir / file) &&
        (std::string(file) != "log.csv" || checkpointed || log_has_rows(dir / file)))
      throw InputError(dir.string() + ": already holds a run (its " + file +
                       "); resume it with --resume, or choose another --out");
  return lock;
}

void RunFolder::write_log_header() const {
  std::ofstream log(log_path(), std::ios::trunc);
  if (!log) throw InputError(log_path().string() + ": cannot write");
  log << log_header() << '\n';
  log.flush();
  if (!log) throw InputError(log_path().string() + ": write failed (disk full?)");
}

RunFolder RunFolder::create(const std::filesystem::path& dir, RunFolderLock* writing) {
  RunFolderLock lock = take_new(dir);
  RunFolder(dir).write_log_header();
  if (writing) *writing = std::move(lock);
  return RunFolder(dir);
}

RunFolder RunFolder::begin(const std::filesystem::path& dir, const RunState& state, RunFolderLock* writing,
                           const control::Controller* start) {
  // Made here only if this mkdir made it: `!exists(dir)` is no proof, since "typo/../results"
  // does not exist while "typo" is missing, yet names "results" once "typo" is made (a failed
  // start then removed the user's "results").
  std::error_code made_error;
  if (dir.has_parent_path()) std::filesystem::create_directories(dir.parent_path(), made_error);
  const bool made_here = std::filesystem::create_directory(dir, made_error);
  const bool had_lock_file = std::filesystem::exists(dir / ".writer");
  RunFolderLock lock = take_new(dir);
  const RunFolder folder(dir);
  try {
    if (start) io::save_controller(dir / kStartFile, *start);
    folder.checkpoint(state);
    folder.write_log_header();
  } catch (...) {
    // Left as it was, so that a half-made run does not hold the name: the next start would be
    // refused, and a resume finds no checkpoint. Only the files written here go from a folder
    // that was there (the log a cut start left among them).
    // Never remove_all: only these files, then the folder if this start made it and it is
    // empty again.
    std::error_code ignored;
    for (const char* file : {"checkpoint.json", "checkpoint.json.tmp", "log.csv"})
      std::filesystem::remove(dir / file, ignored);
    if (start)
      for (const std::string& file : {std::string(kStartFile), std::string(kStartFile) + ".tmp"})
        std::filesystem::remove(dir / file, ignored);
    if (!had_lock_file || made_here) {
      lock = RunFolderLock();  // released before its file goes
      std::filesystem::remove(dir / ".writer", ignored);
    }
    if (made_here) std::filesystem::remove(dir, ignored);  // only if empty
    throw;
  }
  if (writing) *writing = std::move(lock);
  return folder;
}

RunFolder RunFolder::open(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": no such run folder");
  if (!std::filesystem::exists(dir / "checkpoint.json")) {
    // The runs shipped in assets/runs keep their checkpoints compressed.
    if (std::filesystem::exists(dir / "checkpoint.json.gz"))
      throw InputError(dir.string() + ": its checkpoint is compressed; unpack it first (gunzip -k " +
                       (dir / "checkpoint.json.gz").string() + ")");
    // What a start cut short before its first checkpoint leaves (before begin() wrote the log
    // last): nothing to resume, and a new start takes the folder.
    if (std::filesystem::exists(dir / "log.csv") && !log_has_rows(dir / "log.csv"))
      throw InputError(dir.string() + ": has no checkpoint.json: its run stopped before its first one, so there is "
                       "nothing to resume; start it again with --out " + dir.string());
    throw InputError(dir.string() + ": has no checkpoint.json (not a run folder?)");
  }
  return RunFolder(dir);
}

RunState RunFolder::read() const {
  const io::Json json = io::read_json_file(checkpoint_path(), 1u << 30);
  return io::run_state_from_json(io::Field(json, checkpoint_path().string()));
}

RunState RunFolder::load() const {
  RunState state = read();
  trim_log(state);
  return state;
}

void RunFolder::trim_log(const RunState& state) const {
  // Keep the header and the rows of generations the checkpoint has seen. The rows of a log from
  // before the roughness column (as many cells as its header) get it: those runs' schedules took
  // a step every generation. A row the log cannot hold (a first cell that is not a generation,
  // another count of cells than the header's) is refused with its line, so that the log stays
  // one every reader takes; only the last line may be cut, by a crash while it was appended,
  // and is dropped.
  auto cells = [](const std::string& row) { return std::count(row.begin(), row.end(), ',') + 1; };
  std::ifstream in(log_path());
  std::vector<std::string> lines;
  std::vector<int> line_numbers;  // in the file, blank lines counted
  int number = 0;
  for (std::string line; std::getline(in, line);)
    if (++number, !line.empty()) {
      lines.push_back(line);
      line_numbers.push_back(number);
    }
  std::ostringstream kept;
  kept.precision(17);
  bool header = true;
  long old_columns = -1;  // the header's cell count when it lacks the roughness column
  long header_columns = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (header) {
      if (line.rfind("generation,", 0) != 0)
        throw InputError(log_path().string() + ": line " + std::to_string(line_numbers[i]) +
                         " is not this log's header (it starts \"generation,\"); mend it, then resume again");
      header_columns = cells(line);
      if (line.find(",roughness") == std::string::npos) old_columns = header_columns;
      kept << log_header() << '\n';
      header = false;
      continue;
    }
    int generation = -1;
    const char* const first = line.data();
    const char* const comma = first + std::min(line.size(), line.find(','));
    const auto [end, error] = std::from_chars(first, comma, generation);
    // Under an old header, rows a later WalkLab appended have the roughness column already.
    const long n = cells(line);
    const bool fits = n == header_columns || (old_columns >= 0 && n == old_columns + 1);
    if (error != std::errc() || end != comma || generation < 0 || !fits) {
      if (i + 1 == lines.size()) break;  // the row a crash cut short
      const std::string why = fits ? "its first value is not a generation"
                                   : std::to_string(n) + " values, the header has " + std::to_string(header_columns);
      throw InputError(log_path().string() + ": line " + std::to_string(line_numbers[i]) + " is not a row of this log (" +
                       why + "); mend or remove it, then resume again");
    }
    if (generation >= state.generation) continue;
    kept << line;
    if (n == old_columns) kept << ',' << roughness_at(state.config, generation);
    kept << '\n';
  }
  if (header) kept << log_header() << '\n';
  const auto temporary = log_path().string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << kept.str();
  }
  std::filesystem::rename(temporary, log_path());
}

void RunFolder::record(const GenerationStats& g, const RunState& state) const {
  {
    std::ofstream log(log_path(), std::ios::app);
    if (!log) throw InputError(log_path().string() + ": cannot append");
    log.precision(17);
    log << g.generation << ',' << g.best << ',' << g.mean << ',' << g.median << ',' << g.sd << ','
        << g.elite_fitness << ',' << g.fall_percent << ',' << g.evaluations << ',' << g.wall_seconds << ','
        << g.connections << ',' << (g.pruning ? 1 : 0) << ',' << g.roughness << '\n';
  }
  if (!state.elites.empty()) io::save_controller(best_path(), state.elites.back().controller);
  checkpoint(state);
}

void RunFolder::checkpoint(const RunState& state) const {
  io::write_json_file_atomically(checkpoint_path(), io::to_json(state));
}

RunFolderLock& RunFolderLock::operator=(RunFolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases its flock
}

RunFolderLock RunFolder::lock_for_writing() const {
  const std::filesystem::path path = dir_ / ".writer";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path.string() + ": cannot open the run's lock file: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK)
      throw InputError(dir_.string() + ": another run is writing this folder (a walklab evolve or prune, or a "
                       "desktop run); wait for it or stop it first");
    throw InputError(path.string() + ": cannot lock the run folder: " + std::strerror(error));
  }
  return RunFolderLock(fd);
}

}  // namespace walklab::evolution
