#pragma once
// Deterministic parallel loops: work item i always computes the same thing whichever thread
// runs it, and results are stored by index, so any thread count gives the same answer.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace walklab {

/// Threads to use when the user asks for 0 ("all cores").
inline int default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

/// Calls body(i) for i in [0, count) on `threads` threads (0 = all cores). The first exception
/// thrown by a body is rethrown here after all threads stop; `cancel`, when set, stops handing
/// out new items.
inline void parallel_for(int count, int threads, const std::function<void(int)>& body,
                         const std::atomic<bool>* cancel = nullptr) {
  if (threads <= 0) threads = default_thread_count();
  threads = std::max(1, std::min(threads, count));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (;;) {
      if (cancel && cancel->load()) return;
      const int i = next.fetch_add(1);
      if (i >= count) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(count);
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace walklab
