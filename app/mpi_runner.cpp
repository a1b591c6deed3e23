#include "app/mpi_runner.hpp"

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "app/batch_codec.hpp"
#include "io/biped3d_json.hpp"
#include "trial/trial3d.hpp"

namespace walklab::app::mpi {
namespace {

static_assert(std::is_trivially_copyable_v<trial::TrialResult>, "results travel between ranks as bytes");

enum Message : std::int64_t { kBatch = 0, kStop = 1, kBatch3D = 2 };

int g_rank = 0;
int g_size = 1;

// Task k of a batch runs on rank k % size: interleaving spreads long and short trials evenly.
std::vector<std::size_t> my_tasks(std::size_t count, int rank, int size) {
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(rank); k < count; k += static_cast<std::size_t>(size)) mine.push_back(k);
  return mine;
}

// Runs this rank's share of a batch and returns it in task order: 2D trials, or 3D trials of
// `params3d` when given.
std::vector<trial::TrialResult> run_share(const biped2d::Params& params, const trial::TrialBatch& batch, int threads,
                                          const biped3d::Params* params3d = nullptr) {
  trial::TrialBatch share = batch;
  share.tasks.clear();
  for (std::size_t k : my_tasks(batch.tasks.size(), g_rank, g_size)) share.tasks.push_back(batch.tasks[k]);
  if (params3d) return trial::Trial3DBatchRunner(*params3d, threads).run(params, share);
  return trial::run_tasks(params, share, 0, share.tasks.size(), threads);
}

// Gathers every rank's share at rank 0, in the batch's task order.
std::vector<trial::TrialResult> gather(const std::vector<trial::TrialResult>& share, std::size_t task_count) {
  const int bytes = static_cast<int>(share.size() * sizeof(trial::TrialResult));
  std::vector<int> counts(static_cast<std::size_t>(g_size)), offsets(static_cast<std::size_t>(g_size));
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<trial::TrialResult> by_rank;
  if (g_rank == 0) {
    int total = 0;
    for (int r = 0; r < g_size; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += counts[static_cast<std::size_t>(r)];
    }
    by_rank.resize(static_cast<std::size_t>(total) / sizeof(trial::TrialResult));
  }
  MPI_Gatherv(share.data(), bytes, MPI_BYTE, by_rank.data(), counts.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
  if (g_rank != 0) return {};
  std::vector<trial::TrialResult> results(task_count);
  std::size_t next = 0;
  for (int r = 0; r < g_size; ++r)
    for (std::size_t k : my_tasks(task_count, r, g_size)) results[k] = by_rank[next++];
  return results;
}

void broadcast_bytes(std::string& bytes) {
  std::int64_t length = static_cast<std::int64_t>(bytes.size());
  MPI_Bcast(&length, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(static_cast<std::size_t>(length));
  MPI_Bcast(bytes.data(), static_cast<int>(length), MPI_BYTE, 0, MPI_COMM_WORLD);
}

class MpiBatchRunner : public trial::BatchRunner {
 public:
  explicit MpiBatchRunner(int threads, std::optional<biped3d::Params> params3d = std::nullopt)
      : threads_(threads), params3d_(std::move(params3d)) {
    if (params3d_) params3d_text_ = io::to_json(*params3d_).dump();
  }
  std::vector<trial::TrialResult> run(const biped2d::Params& params, const trial::TrialBatch& batch,
                                      const trial::BatchProgress& progress, const std::atomic<bool>*) override {
    std::int64_t message = params3d_ ? kBatch3D : kBatch;
    MPI_Bcast(&message, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
    if (params3d_) broadcast_bytes(params3d_text_);
    std::string text = encode_batch(params, batch, threads_);
    broadcast_bytes(text);
    auto results = gather(run_share(params, batch, threads_, params3d_ ? &*params3d_ : nullptr), batch.tasks.size());
    if (progress) progress(static_cast<int>(results.size()), static_cast<int>(results.size()));
    return results;
  }

 private:
  int threads_;
  std::optional<biped3d::Params> params3d_;
  std::string params3d_text_;
};

}  // namespace

bool available() { return true; }

int initialise(int& argc, char**& argv, int& size) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  size = g_size;
  return g_rank;
}

void finalise() {
  if (g_rank == 0) {
    std::int64_t message = kStop;
    MPI_Bcast(&message, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  }
  MPI_Finalize();
}

int worker_loop() {
  for (;;) {
    std::int64_t message = kStop;
    MPI_Bcast(&message, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
    if (message == kStop) return 0;
    std::optional<biped3d::Params> params3d;
    if (message == kBatch3D) {
      std::string params_text;
      broadcast_bytes(params_text);
      params3d = io::biped3d_params_from_json(io::Field(nlohmann::json::parse(params_text), "(3D model from rank 0)"));
    }
    std::string text;
    broadcast_bytes(text);
    biped2d::Params params;
    trial::TrialBatch batch;
    int threads = 0;
    decode_batch(text, params, batch, threads);
    gather(run_share(params, batch, threads, params3d ? &*params3d : nullptr), batch.tasks.size());
  }
}

std::unique_ptr<trial::BatchRunner> make_runner(int threads) { return std::make_unique<MpiBatchRunner>(threads); }

std::unique_ptr<trial::BatchRunner> make_runner_3d(int threads, const biped3d::Params& params) {
  return std::make_unique<MpiBatchRunner>(threads, params);
}

}  // namespace walklab::app::mpi
