#pragma once
// The recorded trajectory of a live trial (DESIGN.md § Threads): a sample every
// kSampleInterval of simulated time, written by the simulation thread and read by the GUI
// (telemetry, the network diagram, scrubbing). Every call locks briefly. The 2D walker's
// samples are widgets::SimSample, the 3D walker's widgets::SimSample3D.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace walklab::gui {

template <class Sample>
class SampleHistory {
 public:
  static constexpr double kSampleInterval = 0.01;    ///< [s] simulated time between samples
  static constexpr std::size_t kMaxSamples = 60000;  ///< 10 min of simulated time

  /// Samples [from, size()) of epoch `epoch`; empty with the current epoch in `epoch_out` when
  /// the history was cleared or cut since (the reader then starts again from 0).
  std::vector<Sample> read(std::size_t from, std::uint64_t epoch, std::uint64_t* epoch_out) const {
    std::lock_guard lock(mutex_);
    if (epoch_out) *epoch_out = epoch_;
    if (epoch != epoch_ || from >= samples_.size()) return {};
    return {samples_.begin() + static_cast<std::ptrdiff_t>(from), samples_.end()};
  }
  /// Every sample, as one consistent read (File → Export telemetry).
  std::vector<Sample> all() const {
    std::lock_guard lock(mutex_);
    return samples_;
  }
  std::optional<Sample> at(std::size_t index) const {
    std::lock_guard lock(mutex_);
    if (index >= samples_.size()) return std::nullopt;
    return samples_[index];
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return samples_.size();
  }
  std::uint64_t epoch() const {
    std::lock_guard lock(mutex_);
    return epoch_;
  }

  /// A reader's place in the history (a default one has read nothing).
  struct Cursor {
    std::size_t next = 0;
    std::uint64_t epoch = ~0ull;
  };
  /// The samples `cursor` has not seen, moving it on. When the history was cleared or cut since
  /// (a new trial, a branch), `restarted` is set and the samples start again from the first.
  std::vector<Sample> read_new(Cursor& cursor, bool* restarted) const {
    std::uint64_t epoch = 0;
    std::vector<Sample> fresh = read(cursor.next, cursor.epoch, &epoch);
    if (restarted) *restarted = epoch != cursor.epoch;
    if (epoch != cursor.epoch) {
      cursor = Cursor{0, epoch};
      fresh = read(0, epoch, &epoch);
    }
    cursor.next += fresh.size();
    return fresh;
  }

  // Simulation thread only.
  void append(const Sample& sample) {
    std::lock_guard lock(mutex_);
    if (samples_.size() < kMaxSamples) samples_.push_back(sample);
  }
  void clear() {
    std::lock_guard lock(mutex_);
    samples_.clear();
    ++epoch_;
  }
  void truncate(std::size_t size) {
    std::lock_guard lock(mutex_);
    if (size < samples_.size()) samples_.resize(size);
    ++epoch_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<Sample> samples_;
  std::uint64_t epoch_ = 0;
};

}  // namespace walklab::gui
