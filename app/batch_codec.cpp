#include "app/batch_codec.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "io/biped2d_json.hpp"
#include "io/controller_json.hpp"
#include "io/run_json.hpp"

namespace walklab::app {
namespace {

// A batch as bytes. A JSON header carries the model, the trial settings and one controller as a
// template (names, model); then every controller's numeric genome (t_init, normalisation,
// networks: all trivially copyable) and the tasks follow as raw bytes. A 150-strong FIL
// population is about 0.5 MB and encodes in well under a millisecond, where JSON would take tens.
static_assert(std::is_trivially_copyable_v<control::Network>);
static_assert(std::is_trivially_copyable_v<control::Normalisation>);
static_assert(std::is_trivially_copyable_v<trial::TrialTask>);

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <class T>
T take(const std::string& in, std::size_t& at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  at += sizeof(T);
  return value;
}

}  // namespace

std::string encode_batch(const biped2d::Params& params, const trial::TrialBatch& batch, int threads) {
  const std::string header = io::Json{{"params", io::to_json(params)}, {"config", io::to_json(batch.config)},
                                      {"roughness", batch.roughness}, {"threads", threads},
                                      {"template", io::to_json(batch.controllers.front())}}.dump();
  std::string out;
  out.reserve(header.size() + batch.controllers.size() * sizeof(control::Controller) + batch.tasks.size() * 16);
  put(out, static_cast<std::uint64_t>(header.size()));
  out += header;
  put(out, static_cast<std::uint64_t>(batch.controllers.size()));
  for (const control::Controller& c : batch.controllers) {
    put(out, c.t_init);
    put(out, c.normalisation);
    put(out, c.networks);
  }
  put(out, static_cast<std::uint64_t>(batch.tasks.size()));
  for (const trial::TrialTask& t : batch.tasks) put(out, t);
  return out;
}

void decode_batch(const std::string& in, biped2d::Params& params, trial::TrialBatch& batch, int& threads) {
  std::size_t at = 0;
  const auto header_size = take<std::uint64_t>(in, at);
  const io::Json j = io::Json::parse(in.substr(at, header_size));
  at += header_size;
  const io::Field root(j, "MPI batch");
  params = io::biped2d_params_from_json(root["params"]);
  batch.config = io::trial_config_from_json(root["config"]);
  batch.roughness = root["roughness"].number();
  threads = static_cast<int>(root["threads"].integer(0, 1024));
  const control::Controller prototype = io::controller_from_json(root["template"]);
  batch.controllers.assign(take<std::uint64_t>(in, at), prototype);
  for (control::Controller& c : batch.controllers) {
    c.t_init = take<double>(in, at);
    c.normalisation = take<control::Normalisation>(in, at);
    c.networks = take<decltype(c.networks)>(in, at);
  }
  batch.tasks.resize(take<std::uint64_t>(in, at));
  for (trial::TrialTask& t : batch.tasks) t = take<trial::TrialTask>(in, at);
}

}  // namespace walklab::app
