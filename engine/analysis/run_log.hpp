#pragma once
// Evolution run logs (a run folder's log.csv, one row a generation) and their summary across
// runs: best and mean fitness per generation, each with its standard deviation across runs, as
// the paper plots them (Figures 4 and 7: "maximum fitness ± the standard deviation of maximum
// fitness values", the same for the mean).
#include <filesystem>
#include <string>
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
  int run_count = 0;
};

/// Aligns runs by generation number; a generation's statistics use the runs that have it (the sd
/// is 0 where only one does). Generations in increasing order.
FitnessCurves summarise_runs(const std::vector<RunLog>& runs);

}  // namespace walklab::analysis
