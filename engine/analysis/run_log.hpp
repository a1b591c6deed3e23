#pragma once
// Evolution run logs (a run folder's log.csv, one row a generation) and their summary across
// runs: best and mean fitness per generation, each with its standard deviation across runs, as
// the paper plots them (Figures 4 and 7: "maximum fitness ± the standard deviation of maximum
// fitness values", the same for the mean).
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace walklab::analysis {

struct RunLogRow {
  long long generation = 0;
  double best = 0.0;  ///< [m] best fitness of the generation
  double mean = 0.0;  ///< [m] population mean
  double median = 0.0;
  double sd = 0.0;  ///< population standard deviation
  double elite_fitness = 0.0;
  double fall_percent = 0.0;
  long long evaluations = 0;
  double wall_seconds = 0.0;
  int connections = 0;
  bool pruning = false;
  /// The terrain roughness the generation walked; NaN in logs from before the column.
  double roughness = std::numeric_limits<double>::quiet_NaN();
};

struct RunLog {
  std::string source;           ///< the file read
  std::vector<RunLogRow> rows;  ///< in file order
};

/// Reads a log.csv, finding columns by the header's names (generation, best and mean are
/// required, the others default to 0). Takes a run folder or the file itself. InputError naming
/// the file and line on a missing file, a missing column or a value that is not a number.
RunLog read_run_log(const std::filesystem::path& folder_or_csv);

/// Fitness per generation across runs. Index i of every vector is one generation.
struct FitnessCurves {
  std::vector<double> generation;
  std::vector<double> best_mean, best_sd;  ///< mean and sample sd (n - 1) of the runs' best
  std::vector<double> mean_mean, mean_sd;  ///< the same for the runs' population means
  std::vector<int> runs;                   ///< runs that reached this generation
  /// The terrain roughness, averaged over the runs whose logs have it (NaN where none does);
  /// empty unless some run's roughness changes over its generations (a schedule): runs on
  /// different fixed terrains do not make one.
  std::vector<double> roughness;
  int run_count = 0;
};

/// Aligns runs by generation number; a generation's statistics use the runs that have it (the sd
/// is 0 where only one does). Generations in increasing order.
FitnessCurves summarise_runs(const std::vector<RunLog>& runs);

/// One phase of Figure 4a: runs of one kind (the LPD runs, the FIL runs, ...) whose fitness is
/// multiplied by `scale` (the paper shows LPD fitness by 1/3: it had three times the budget).
struct Phase {
  std::string name;
  std::vector<RunLog> runs;
  double scale = 1.0;
};

/// Where a phase lies on the stitched generation axis: [start, end).
struct PhaseSpan {
  std::string name;
  double start = 0.0, end = 0.0;
  double scale = 1.0;
};

/// Generations over which the curves average the same number of runs.
struct RunCountSpan {
  long long first_generation = 0, last_generation = 0;  ///< both in the curves
  int runs = 0;
};

/// Runs of different lengths average fewer runs where the shorter ones have ended (or a later
/// one has not begun, or a log lacks a row): the spans of generations over which the number of
/// runs stays the same, in order. One span when every run has every generation.
std::vector<RunCountSpan> run_count_spans(const FitnessCurves& curves);

/// The same as the figure's marks: each span named "N runs" (or "1 run"), its dashed line
/// halfway between the last generation of the span before and its own first.
std::vector<PhaseSpan> run_count_marks(const FitnessCurves& curves);

struct StitchedCurves {
  FitnessCurves curves;  ///< over the stitched axis; `generation` counts from 0
  std::vector<PhaseSpan> phases;
};

/// Figure 4a: phases drawn one after another. Within a phase every run counts its own
/// generations from its first row, and each run is resampled linearly to the phase's mean length,
/// as the paper did with pruning phases of 353 to 854 generations shown at their mean of 564
/// (§3.1); runs of equal length are left as they are. InputError for an empty phase or run.
StitchedCurves stitch_phases(const std::vector<Phase>& phases);

/// Splits pruning runs (`walklab prune` logs) at their last pruning generation into the pruning
/// phase and the post-pruning phase that follows it (§2.7.5: 200 generations without pruning).
/// The pruning part ends with the last generation that removed links, so the post-pruning part
/// includes the up to 9 generations before the stop rule fired. InputError for a log without
/// pruning generations.
std::pair<std::vector<RunLog>, std::vector<RunLog>> split_pruning_runs(const std::vector<RunLog>& runs);

}  // namespace walklab::analysis
