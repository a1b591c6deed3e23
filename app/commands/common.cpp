#include "app/commands/common.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cerrno>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

#include "io/biped2d_json.hpp"

namespace {
std::atomic<bool> g_interrupted{false};
const char* g_interrupt_note = nullptr;
std::size_t g_interrupt_note_length = 0;
}  // namespace

extern "C" void walklab_on_interrupt(int) { g_interrupted.store(true); }

// Says the note (write(2) is safe in a handler), then dies of the signal as it would have.
extern "C" void walklab_say_and_stop(int signal_number) {
  if (g_interrupt_note) {
    const ssize_t written = ::write(STDERR_FILENO, g_interrupt_note, g_interrupt_note_length);
    (void)written;
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

namespace walklab::app {

void catch_interrupts() {
  std::signal(SIGINT, walklab_on_interrupt);
  std::signal(SIGTERM, walklab_on_interrupt);
}

const std::atomic<bool>& interrupted() { return g_interrupted; }

void say_when_interrupted(const char* note) {
  g_interrupt_note = note;
  g_interrupt_note_length = std::strlen(note);
  std::signal(SIGINT, walklab_say_and_stop);
  std::signal(SIGTERM, walklab_say_and_stop);
}

bool writes_in_place(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(path, ec);
  return !ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status);
}

void check_output_file(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a file");
  // A device, a pipe or a link (/dev/stdout) is written as it is: it only has to take writing.
  if (writes_in_place(path)) {
    if (::access(path.c_str(), W_OK) != 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
    return;
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) throw InputError(path + ": no such folder");
  // Permissions alone do not say it (root may "write" /proc, a read-only mount says yes): a file
  // made and removed again does.
  const std::string where = folder.empty() ? std::string(".") : folder.string();
  std::string probe = where + "/.walklab-probe-XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) throw InputError(path + ": cannot write in " + where + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

std::string cmt_text(const trial::TrialResult& r) {
  if (r.distance < trial::kMinCostOfTransportDistance) return "none";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", r.cmt);
  return text;
}

double motors_torque_cost(const trial::TrialResult& r) {
  double sum = 0.0;
  for (double c : r.motors.torque_cost) sum += c;
  return sum;
}

std::filesystem::path partial_path(const std::filesystem::path& path) {
  return path.parent_path() / (path.stem().string() + ".part" + path.extension().string());
}

std::string asset_path(const std::string& relative) {
  if (const char* env = std::getenv("WALKLAB_ASSETS"); env && *env)
    return (std::filesystem::path(env) / relative).string();
  return (std::filesystem::path(WALKLAB_ASSET_DIR) / relative).string();
}

biped2d::Params load_model_params(const std::string& path) {
  return io::load_biped2d_params(path.empty() ? asset_path("models/biped2d.json") : path);
}

trial::TrialConfig trial_config(const CommonTrialOptions& o, const control::Controller& c) {
  trial::TrialConfig config;
  config.torque_budget = o.budget.value_or(trial::paper_torque_budget(c.topology));
  if (o.duration) config.max_time = *o.duration;
  if (o.max_lean) config.max_body_lean = *o.max_lean;
  config.limits_in_budget = o.limits_in_ct;
  if (o.work_budget && !o.budget) throw InputError("--work-budget: give the budget in joules with --budget");
  config.budget_counts_work = o.work_budget;
  if (o.positive_work_only && !o.work_budget) throw InputError("--positive-work-only: only with --work-budget");
  config.budget_counts_only_positive_work = o.positive_work_only;
  if (o.pooled_power && !o.positive_work_only) throw InputError("--pooled-power: only with --positive-work-only");
  config.budget_pools_motor_power = o.pooled_power;
  config.flight_tolerance = o.flight_tolerance;
  if (o.max_collision_angle) config.max_collision_angle = *o.max_collision_angle;
  return config;
}

namespace {
// Per motor role: its share of Ct and W+, its net work, and what its joint limit carried.
nlohmann::json motors_json(const trial::MotorCosts& m) {
  nlohmann::json j = nlohmann::json::object();
  for (int role = 0; role < m.roles; ++role)
    j[trial::kMotorRoleNames[role]] = {{"torque_cost", m.torque_cost[role]},
                                       {"positive_work_j", m.positive_work[role]},
                                       {"net_work_j", m.net_work[role]},
                                       {"limit_torque_cost", m.limit_torque_cost[role]},
                                       {"limit_work_j", m.limit_work[role]}};
  return j;
}
}  // namespace

nlohmann::json to_json(const trial::TrialResult& r) {
  return {{"distance_m", r.distance},
          {"fitness", r.fitness},
          {"fell", r.fell()},
          {"fall_reason", trial::to_string(r.fall_reason)},
          {"end", trial::to_string(r.end)},
          {"time_s", r.time},
          {"integration_steps", r.integration_steps},
          {"torque_cost", r.torque_cost},
          {"positive_work_j", r.positive_work},
          // No cost per distance without a distance (trial::kMinCostOfTransportDistance).
          {"cmt", mean_or_null(r.distance >= trial::kMinCostOfTransportDistance, r.cmt)},
          {"pooled_positive_work_j", r.pooled_positive_work},
          {"cmt_pooled", mean_or_null(r.distance >= trial::kMinCostOfTransportDistance, r.cmt_pooled)},
          {"steps", r.heel_strikes},
          {"step_length_m", r.step_length},
          {"speed_mps", r.speed},
          {"double_stance_percent", r.double_stance_percent},
          {"max_knee_hyperextension_rad", r.max_knee_hyperextension},
          {"longest_flight_s", r.longest_flight},
          {"motors", motors_json(r.motors)}};
}

// Per-step means of the step-to-step transitions (analysis/transitions.hpp).
nlohmann::json transitions_json(const analysis::TransitionSummary& t) {
  return {{"steps", t.steps},
          {"steps_with_flight_left_out", t.flights},
          {"step_length_m", t.step_length},
          {"speed_mps", t.speed},
          {"half_inter_leg_angle_rad", t.half_inter_leg_angle},
          {"double_support_s", t.double_support_time},
          {"stance_ankle_work_before_strike_j", t.stance_ankle_work_before_strike},
          {"stance_ankle_work_after_strike_j", t.stance_ankle_work_after_strike},
          {"ground_work_double_support_j", t.ground_work_double_support},
          {"positive_work_j", t.positive_work},
          {"com_redirection_rad", t.redirection},
          {"point_mass_strike_loss_j", t.point_mass_strike_loss},
          {"strike_velocity_pitch_rad", t.strike_velocity_pitch},
          {"collision_angle_rad", t.collision_angle},
          {"com_speed_at_strike_mps", t.com_speed_at_strike},
          {"cmt", t.cmt},
          {"simplest_walker_cmt", {{"pre_emptive_push_off", t.simplest.pre_emptive_push_off},
                                   {"heel_strike_first", t.simplest.heel_strike_first}}},
          {"simplest_walker_cmt_at_strike_speed", {{"pre_emptive_push_off", t.simplest_at_strike.pre_emptive_push_off},
                                                   {"heel_strike_first", t.simplest_at_strike.heel_strike_first}}}};
}

void print_transitions(const analysis::TransitionSummary& t) {
  if (t.steps == 0) return;
  // Three decimals whatever the stream's state (plot transitions prints nothing before it).
  const std::ios_base::fmtflags flags = std::cout.flags();
  const std::streamsize precision = std::cout.precision();
  std::cout << std::fixed << std::setprecision(3) << t.steps << " whole steps: Cmt " << t.cmt << " against the simplest walker's "
            << t.simplest.pre_emptive_push_off << " (push-off before the strike) to " << t.simplest.heel_strike_first
            << " (after it) at the mean speed " << t.speed << " m/s, " << t.simplest_at_strike.pre_emptive_push_off << " to "
            << t.simplest_at_strike.heel_strike_first << " at the " << t.com_speed_at_strike
            << " m/s the centre of mass meets the ground with; stance ankle W+ " << t.stance_ankle_work_before_strike << " J before the strike, "
            << t.stance_ankle_work_after_strike << " J after, ground " << t.ground_work_double_support
            << " J in double support, a step; collision angle " << t.collision_angle << " rad (alpha "
            << t.half_inter_leg_angle << ")" << (t.flights > 0 ? " (" + std::to_string(t.flights) + " steps with a flight left out)" : "")
            << "\n";
  std::cout.flags(flags);
  std::cout.precision(precision);
}

nlohmann::json work_destination_json(const trial::WorkDestination& w) {
  return {{"positive", w.positive},         {"ground_heels", w.ground_heels},
          {"ground_toes", w.ground_toes},   {"ground_tangential", w.ground_tangential},
          {"motors_braking", w.motors_braking}, {"limits", w.limits},
          {"rest", w.rest()}};
}

std::string describe_work_destination(const trial::WorkDestination& w, const std::string& unit) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "ground " << w.ground_heels + w.ground_toes << unit << " (heels "
      << w.ground_heels << ", toes " << w.ground_toes << "; " << w.ground_tangential
      << " of it tangential), motors braking " << w.motors_braking << unit << ", limit stops " << w.limits << unit
      << ", the rest " << w.rest() << unit << " (kept as the walker's energy, or the integrator's error)";
  return out.str();
}

nlohmann::json energy_json(const trial::EnergyLedger& e, nlohmann::json ground_by_point) {
  return {{"start_j", e.start},           {"end_j", e.end},
          {"change_j", e.end - e.start},  {"motors_net_j", e.motors},
          {"limits_net_j", e.limits},     {"contacts_j", e.contacts()},
          {"ground_measured_j", e.ground}, {"ground_by_point_j", std::move(ground_by_point)}};
}

namespace {
trial::BatchRunner* g_cluster_runner = nullptr;
}
trial::BatchRunner* cluster_runner() { return g_cluster_runner; }
void set_cluster_runner(trial::BatchRunner* runner) { g_cluster_runner = runner; }

NamedWeight parse_named_weight(const control::Controller& c, const std::string& text, const std::string& flag) {
  const auto dot = text.find('.'), eq = text.find('=');
  if (dot == std::string::npos || eq == std::string::npos || eq < dot)
    throw InputError(flag + ": expected NETWORK.INPUT=VALUE, e.g. " + c.network_names[0] + "." + c.input_names[0] +
                     "=0.5, got \"" + text + "\"");
  const std::string network = text.substr(0, dot), input = text.substr(dot + 1, eq - dot - 1);
  auto names = [](const auto& list, int count) {
    std::string all;
    for (int k = 0; k < count; ++k) all += (k ? ", " : "") + list[k];
    return all;
  };
  NamedWeight w;
  for (int k = 0; k < c.network_count; ++k)
    if (c.network_names[k] == network) w.network = k;
  for (int k = 0; k < c.input_count; ++k)
    if (c.input_names[k] == input) w.input = k;
  if (w.network < 0)
    throw InputError(flag + ": unknown network \"" + network + "\" (networks: " + names(c.network_names, c.network_count) + ")");
  if (w.input < 0)
    throw InputError(flag + ": unknown input \"" + input + "\" (inputs: " + names(c.input_names, c.input_count) + ")");
  if (!c.networks[w.network].mask[w.input])
    throw InputError(flag + ": " + network + " has no link from " + input + " in this " + control::to_string(c.topology) +
                     " network");
  const std::string number = text.substr(eq + 1);
  std::size_t used = 0;
  try {
    w.value = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || !std::isfinite(w.value))
    throw InputError(flag + ": \"" + number + "\" is not a number");
  return w;
}

void print_json(const nlohmann::json& j) { std::cout << j.dump() << std::endl; }

nlohmann::json walked_metrics_json(const trial::EvaluationSummary& s) {
  const bool walked = s.walked() > 0, forward = s.cmt_trials > 0;
  return {{"cmt_mean", mean_or_null(forward, s.cmt_mean)},
          {"cmt_std", mean_or_null(forward, s.cmt_std)},
          {"cmt_pooled_mean", mean_or_null(forward, s.cmt_pooled_mean)},
          {"speed_mean", mean_or_null(walked, s.speed_mean)},
          {"step_length_mean", mean_or_null(walked, s.step_length_mean)},
          {"double_stance_percent", mean_or_null(walked, s.double_stance_percent)}};
}

std::string describe_walked_metrics(const trial::EvaluationSummary& s) {
  if (s.walked() == 0) return "over trials that did not fall: none, every trial fell";
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "over trials that did not fall: Cmt ";
  if (s.cmt_trials > 0)
    out << s.cmt_mean << " ± " << s.cmt_std;
  else
    out << "none (no trial got forward)";
  out << ", speed " << s.speed_mean << " m/s, step length " << s.step_length_mean
      << " m, double stance " << s.double_stance_percent << " %";
  return out.str();
}

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressBar::ProgressBar(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO)), start_(now_seconds()) {}

void ProgressBar::update(int done) {
  if (!enabled_ || total_ <= 0) return;
  const double fraction = static_cast<double>(done) / total_;
  const double elapsed = now_seconds() - start_;
  const double eta = done > 0 ? elapsed * (total_ - done) / done : 0.0;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d  %.0f s left ", label_.c_str(), filled,
                 "##############################", width - filled, "", done, total_, eta);
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s %d/%d (%.0f s left)\n", label_.c_str(), done, total_, eta);
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace walklab::app
