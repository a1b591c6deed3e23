#pragma once
// A run folder: log.csv (a row per generation), best.json (the latest elite, with provenance),
// checkpoint.json (everything needed to resume), elites/ is not kept: the checkpoint carries the
// last 50 elites for the tournament. Every file that matters is written atomically.
#include <filesystem>

#include "control/controller.hpp"
#include "evolution/strategy.hpp"

namespace walklab::evolution {

/// The right to write a run folder, held by one process (or desktop run) at a time: an advisory
/// lock (flock) on DIR/.writer. The system drops it when its holder ends, a crash included, so
/// no stale lock outlives a run. Two writers would interleave their log rows and overwrite each
/// other's checkpoints; readers (a tournament, the run browser) take no lock.
class RunFolderLock {
 public:
  RunFolderLock() = default;  ///< holds nothing
  RunFolderLock(RunFolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunFolderLock& operator=(RunFolderLock&& other) noexcept;
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;
  ~RunFolderLock();
  bool held() const { return fd_ >= 0; }

 private:
  friend class RunFolder;
  explicit RunFolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

class RunFolder {
 public:
  /// Creates `dir` for a new run; InputError if it already holds a run (use resume), or if
  /// another run is writing it. With `writing`, the folder is taken for writing (RunFolderLock)
  /// before anything is written in it, and stays taken in *writing: what a run does.
  static RunFolder create(const std::filesystem::path& dir, RunFolderLock* writing = nullptr);
  /// Makes `dir` a new run (create's checks) holding `state` as its checkpoint, and `start`, when
  /// given, as kStartFile. The checkpoint is written before the log, so that a start killed
  /// half-way leaves no log.csv to be taken for a run, only files a new start passes over. On
  /// failure (a full disk) the folder is left as it was, removed if made here, and the error
  /// thrown: a failed start holds no name. With `writing`, the folder stays taken in *writing.
  static RunFolder begin(const std::filesystem::path& dir, const RunState& state, RunFolderLock* writing = nullptr,
                         const control::Controller* start = nullptr);
  /// Opens an existing run folder; InputError if it has no valid checkpoint.
  static RunFolder open(const std::filesystem::path& dir);

  /// Loads the checkpoint and trims log.csv to the generations it covers, so that a run killed
  /// between the two files resumes exactly. For a resume only: it rewrites the log.
  RunState load() const;
  /// The trimming half of load(): keeps log.csv's rows of the generations `state` has seen (a
  /// resume that checks its options on read() first, then trims).
  void trim_log(const RunState& state) const;
  /// Reads the checkpoint and leaves the log alone: for readers of a run that may still be going
  /// (a tournament, a pruning run's source, the desktop's run browser), which must not race the
  /// running process's log.
  RunState read() const;
  /// Writes a generation: its log row, best.json, then the checkpoint.
  void record(const GenerationStats& stats, const RunState& state) const;
  /// Writes the checkpoint alone (a new run's generation 0).
  void checkpoint(const RunState& state) const;
  /// Takes the folder for writing (RunFolderLock), before a run goes on in it; InputError
  /// naming the folder if another run (a `walklab evolve` or `prune`, or a desktop run) has it.
  RunFolderLock lock_for_writing() const;

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path log_path() const { return dir_ / "log.csv"; }
  std::filesystem::path best_path() const { return dir_ / "best.json"; }
  std::filesystem::path checkpoint_path() const { return dir_ / "checkpoint.json"; }

  static const char* log_header();
  /// Where a desktop run keeps the walker it started from.
  static constexpr const char* kStartFile = "start.json";

 private:
  explicit RunFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  // Makes `dir` if needed and takes it for writing; InputError if it holds a run.
  static RunFolderLock take_new(const std::filesystem::path& dir);
  // Starts the log: its header alone.
  void write_log_header() const;
  std::filesystem::path dir_;
};

}  // namespace walklab::evolution
