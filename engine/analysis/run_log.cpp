#include "analysis/run_log.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/csv.hpp"
#include "core/error.hpp"

namespace walklab::analysis {

namespace {

double number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw InputError(where + ": \"" + text + "\" is not a number");
  return value;
}

}  // namespace

RunLog read_run_log(const std::filesystem::path& folder_or_csv) {
  const std::filesystem::path path =
      std::filesystem::is_directory(folder_or_csv) ? folder_or_csv / "log.csv" : folder_or_csv;
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the run log");
  RunLog log;
  log.source = path.string();
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty run log (no header)");
  const std::vector<std::string> header = split_csv_line(line);
  auto column = [&](const char* name, bool required) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    if (required) throw InputError(path.string() + ": header: no \"" + name + "\" column");
    return -1;
  };
  const int generation = column("generation", true), best = column("best", true),
            mean = column("mean", true);
  const int median = column("median", false), sd = column("sd", false),
            elite = column("elite_fitness", false);
  const int falls = column("fall_percent", false), evaluations = column("evaluations", false);
  const int wall = column("wall_seconds", false), connections = column("connections", false);
  const int pruning = column("pruning", false), roughness = column("roughness", false);
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split_csv_line(line);
    const std::string where = path.string() + ": line " + std::to_string(line_number);
    // The last row cut short, its line unfinished: what a crash or a full disk leaves while a
    // row is appended. RunFolder's resume drops it; so does this reader, so that a crashed run
    // can be plotted before it is resumed.
    if (cells.size() < header.size() && in.eof()) break;
    if (cells.size() < header.size())
      throw InputError(where + ": " + std::to_string(cells.size()) + " values, the header has " +
                       std::to_string(header.size()));
    auto get = [&](int c) { return c < 0 ? 0.0 : number(cells[c], where + ": " + header[c]); };
    RunLogRow row;
    row.generation = static_cast<long long>(get(generation));
    row.best = get(best);
    row.mean = get(mean);
    row.median = get(median);
    row.sd = get(sd);
    row.elite_fitness = get(elite);
    row.fall_percent = get(falls);
    row.evaluations = static_cast<long long>(get(evaluations));
    row.wall_seconds = get(wall);
    row.connections = static_cast<int>(get(connections));
    row.pruning = get(pruning) != 0.0;
    if (roughness >= 0) row.roughness = get(roughness);
    log.rows.push_back(row);
  }
  if (log.rows.empty()) throw InputError(path.string() + ": no generations in the run log");
  return log;
}

FitnessCurves summarise_runs(const std::vector<RunLog>& runs) {
  // Per generation: n, Σ and Σ² of best and of mean.
  struct Sums {
    int n = 0;
    double best = 0.0, best2 = 0.0, mean = 0.0, mean2 = 0.0;
    int rough_n = 0;
    double roughness = 0.0;
  };
  bool any_schedule = false;  // some run's own roughness changes: a schedule, not runs apart
  std::map<long long, Sums> by_generation;
  for (const RunLog& run : runs) {
    std::map<long long, const RunLogRow*> last;  // a resumed log repeats nothing, but be safe
    for (const RunLogRow& row : run.rows) last[row.generation] = &row;
    double lowest = 1e300, highest = -1e300;
    for (const auto& [g, row] : last)
      if (std::isfinite(row->roughness)) lowest = std::min(lowest, row->roughness), highest = std::max(highest, row->roughness);
    any_schedule = any_schedule || highest > lowest;
    for (const auto& [g, row] : last) {
      Sums& s = by_generation[g];
      ++s.n;
      s.best += row->best;
      s.best2 += row->best * row->best;
      s.mean += row->mean;
      s.mean2 += row->mean * row->mean;
      if (std::isfinite(row->roughness)) {
        ++s.rough_n;
        s.roughness += row->roughness;
      }
    }
  }
  FitnessCurves c;
  c.run_count = static_cast<int>(runs.size());
  auto sd = [](double sum, double sum2, int n) {
    if (n < 2) return 0.0;
    return std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)));
  };
  for (const auto& [g, s] : by_generation) {
    c.generation.push_back(static_cast<double>(g));
    c.best_mean.push_back(s.best / s.n);
    c.best_sd.push_back(sd(s.best, s.best2, s.n));
    c.mean_mean.push_back(s.mean / s.n);
    c.mean_sd.push_back(sd(s.mean, s.mean2, s.n));
    c.runs.push_back(s.n);
    if (any_schedule)
      c.roughness.push_back(s.rough_n ? s.roughness / s.rough_n : std::numeric_limits<double>::quiet_NaN());
  }
  return c;
}

std::vector<RunCountSpan> run_count_spans(const FitnessCurves& curves) {
  std::vector<RunCountSpan> spans;
  for (std::size_t i = 0; i < curves.generation.size(); ++i) {
    const long long g = std::llround(curves.generation[i]);
    if (spans.empty() || curves.runs[i] != spans.back().runs)
      spans.push_back({g, g, curves.runs[i]});
    else
      spans.back().last_generation = g;
  }
  return spans;
}

std::vector<PhaseSpan> run_count_marks(const FitnessCurves& curves) {
  const std::vector<RunCountSpan> spans = run_count_spans(curves);
  std::vector<PhaseSpan> marks;
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const RunCountSpan& s = spans[i];
    const double start = i == 0 ? static_cast<double>(s.first_generation)
                                : 0.5 * static_cast<double>(spans[i - 1].last_generation + s.first_generation);
    const double end = i + 1 < spans.size()
                           ? 0.5 * static_cast<double>(s.last_generation + spans[i + 1].first_generation)
                           : static_cast<double>(s.last_generation) + 1.0;
    marks.push_back({std::to_string(s.runs) + (s.runs == 1 ? " run" : " runs"), start, end, 1.0});
  }
  return marks;
}

namespace {

// Mean ± sample sd of values (two passes: equal values give exactly 0).
void mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  double sum = 0.0;
  for (double x : v) sum += x;
  const double n = static_cast<double>(v.size());
  mean = sum / n;
  double squares = 0.0;
  for (double x : v) squares += (x - mean) * (x - mean);
  sd = v.size() < 2 ? 0.0 : std::sqrt(squares / (n - 1.0));
}

// Value of `rows`' field at fractional row position p (linear between rows).
double at_position(const std::vector<RunLogRow>& rows, double p, double RunLogRow::*field) {
  const std::size_t below = std::min(rows.size() - 1, static_cast<std::size_t>(std::floor(p)));
  const std::size_t above = std::min(rows.size() - 1, below + 1);
  const double f = p - static_cast<double>(below);
  return (1.0 - f) * rows[below].*field + f * rows[above].*field;
}

}  // namespace

StitchedCurves stitch_phases(const std::vector<Phase>& phases) {
  StitchedCurves out;
  FitnessCurves& c = out.curves;
  double offset = 0.0;
  for (const Phase& phase : phases) {
    if (phase.runs.empty()) throw InputError("phase " + phase.name + ": no runs");
    double total = 0.0;
    for (const RunLog& run : phase.runs) {
      if (run.rows.empty()) throw InputError(run.source + ": no generations in the log");
      total += static_cast<double>(run.rows.size());
    }
    const int length = std::max(1, static_cast<int>(std::lround(total / phase.runs.size())));
    for (int k = 0; k < length; ++k) {
      std::vector<double> best, mean;
      for (const RunLog& run : phase.runs) {
        const double p = length == 1 ? 0.0
                                     : static_cast<double>(k) * static_cast<double>(run.rows.size() - 1) /
                                           static_cast<double>(length - 1);
        best.push_back(phase.scale * at_position(run.rows, p, &RunLogRow::best));
        mean.push_back(phase.scale * at_position(run.rows, p, &RunLogRow::mean));
      }
      double bm = 0.0, bs = 0.0, mm = 0.0, ms = 0.0;
      mean_sd(best, bm, bs);
      mean_sd(mean, mm, ms);
      c.generation.push_back(offset + k);
      c.best_mean.push_back(bm);
      c.best_sd.push_back(bs);
      c.mean_mean.push_back(mm);
      c.mean_sd.push_back(ms);
      c.runs.push_back(static_cast<int>(phase.runs.size()));
    }
    out.phases.push_back({phase.name, offset, offset + length, phase.scale});
    offset += length;
    c.run_count = std::max(c.run_count, static_cast<int>(phase.runs.size()));
  }
  return out;
}

std::pair<std::vector<RunLog>, std::vector<RunLog>> split_pruning_runs(const std::vector<RunLog>& runs) {
  std::pair<std::vector<RunLog>, std::vector<RunLog>> parts;
  for (const RunLog& run : runs) {
    std::size_t last = run.rows.size();
    for (std::size_t i = 0; i < run.rows.size(); ++i)
      if (run.rows[i].pruning) last = i;
    if (last == run.rows.size())
      throw InputError(run.source + ": no pruning generations (a `walklab prune` run folder?)");
    RunLog pruning{run.source, {run.rows.begin(), run.rows.begin() + static_cast<std::ptrdiff_t>(last + 1)}};
    RunLog after{run.source, {run.rows.begin() + static_cast<std::ptrdiff_t>(last + 1), run.rows.end()}};
    parts.first.push_back(std::move(pruning));
    if (!after.rows.empty()) parts.second.push_back(std::move(after));
  }
  return parts;
}

}  // namespace walklab::analysis
