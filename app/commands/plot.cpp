// `walklab plot`: the paper's figures from WalkLab's own runs (issue 7). Numbers come from
// engine/analysis, drawing from engine/render.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "analysis/density_map.hpp"
#include "analysis/run_log.hpp"
#include "analysis/strides.hpp"
#include "analysis/survival.hpp"
#include "app/commands/common.hpp"
#include "core/error.hpp"
#include "io/controller_json.hpp"
#include "render/figures.hpp"

namespace walklab::app {
namespace {

cv::Size parse_size(const std::string& text, cv::Size fallback) {
  if (text.empty()) return fallback;
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X'))
    throw InputError("--size: " + text + ": expected WIDTHxHEIGHT, e.g. 1200x700");
  if (w < 200 || h < 150 || w > 10000 || h > 10000)
    throw InputError("--size: " + text +
                     ": width must be within 200 to 10000, height 150 to 10000");
  return {w, h};
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError(path + ": cannot write the figure (a .png in a writable folder?)");
}

int plot_fitness(const PlotOptions& o) {
  if (o.runs.empty())
    throw InputError("plot fitness: give at least one --run DIR (a run folder or its log.csv)");
  std::vector<analysis::RunLog> logs;
  for (const std::string& run : o.runs) logs.push_back(analysis::read_run_log(run));
  const analysis::FitnessCurves curves = analysis::summarise_runs(logs);
  render::FitnessFigureOptions figure;
  figure.size = parse_size(o.size, figure.size);
  figure.title = o.title;
  figure.scale = o.scale;
  write_png(o.out, render::fitness_figure(curves, figure));
  const std::size_t last = curves.generation.size() - 1;
  if (o.json) {
    print_json({{"path", o.out},
                {"kind", "fitness"},
                {"runs", curves.run_count},
                {"generations", curves.generation.size()},
                {"best_final", curves.best_mean[last]},
                {"mean_final", curves.mean_mean[last]}});
  } else {
    std::cout << "wrote " << o.out << ": " << curves.run_count << " run(s), generations "
              << curves.generation.front() << " to " << curves.generation.back() << "\n";
  }
  return 0;
}

int plot_density(const PlotOptions& o) {
  if (o.controller.empty()) throw InputError("plot density: give --controller FILE");
  if (o.strides < 1) throw InputError("--strides: must be at least 1");
  const biped2d::Params params = load_model_params(o.model_params);
  const control::Controller controller = io::load_controller(o.controller);
  CommonTrialOptions trial_options;
  trial_options.budget = o.budget;
  trial_options.duration = o.duration;
  analysis::StrideCollectionOptions collect;
  collect.min_strides = o.strides;
  collect.max_trials = o.max_trials;
  collect.first_seed = o.seed;
  collect.roughness = o.roughness;
  collect.include_falls = o.include_falls;
  collect.threads = o.threads;
  ProgressBar bar("strides", o.strides, o.progress);
  collect.progress = [&](int strides, int) { bar.update(std::min(strides, o.strides)); };
  const analysis::StrideCollection strides = analysis::collect_strides(
      params, controller, trial_config(trial_options, controller), collect);
  bar.finish();
  if (strides.strides.empty())
    throw InputError(o.controller + ": no strides in " + std::to_string(strides.trials) +
                     " trials (" + std::to_string(strides.fell) + " fell" +
                     (o.include_falls ? "" : "; try --include-falls") + ")");
  if (static_cast<int>(strides.strides.size()) < o.strides)
    std::cerr << "walklab: only " << strides.strides.size() << " strides in " << strides.trials
              << " trials (--max-trials)\n";
  const std::vector<analysis::DensityMap> maps = analysis::density_maps(strides.strides);
  render::DensityFigureOptions figure;
  figure.size = parse_size(o.size, figure.size);
  figure.title = o.title;
  write_png(o.out, render::density_figure(maps, figure));
  if (o.json) {
    print_json({{"path", o.out},
                {"kind", "density"},
                {"strides", strides.strides.size()},
                {"trials", strides.trials},
                {"fell", strides.fell},
                {"used_trials", strides.used_trials}});
  } else {
    std::cout << "wrote " << o.out << ": " << strides.strides.size() << " strides from "
              << strides.used_trials << " of " << strides.trials << " trials (" << strides.fell
              << " fell)\n";
  }
  return 0;
}

int plot_survival(const PlotOptions& o) {
  const int sources = !o.table.empty() + !o.controllers.empty() + !o.runs.empty();
  if (sources != 1)
    throw InputError("plot survival: give one of --table CSV, --controllers FILE..., --run DIR...");
  analysis::SurvivalTable table;
  if (!o.table.empty()) {
    table = analysis::read_survival_csv(o.table);
  } else {
    std::vector<control::Controller> controllers;
    for (const std::string& f : o.controllers) controllers.push_back(io::load_controller(f));
    for (const std::string& run : o.runs) {
      const std::filesystem::path dir(run);
      const std::filesystem::path winner = dir / "winner.json", best = dir / "best.json";
      if (std::filesystem::exists(winner))
        controllers.push_back(io::load_controller(winner));
      else if (std::filesystem::exists(best))
        controllers.push_back(io::load_controller(best));
      else
        throw InputError(run + ": no winner.json or best.json (not a run folder?)");
    }
    table = analysis::survival_from_controllers(controllers);
  }
  if (!o.csv.empty()) analysis::write_survival_csv(o.csv, table);
  cv::Mat image = render::survival_figure(table, o.title);
  if (!o.size.empty()) {
    const cv::Size size = parse_size(o.size, image.size());
    cv::Mat resized;
    cv::resize(image, resized, size, 0, 0, cv::INTER_AREA);
    image = resized;
  }
  write_png(o.out, image);
  if (o.json) {
    print_json({{"path", o.out},
                {"kind", "survival"},
                {"controllers", table.controllers},
                {"rows", table.rows()},
                {"columns", table.columns()}});
  } else {
    std::cout << "wrote " << o.out << ": " << table.rows() << " inputs x " << table.columns()
              << " networks\n";
  }
  return 0;
}

}  // namespace

int run_plot(const PlotOptions& o) {
  if (o.out.empty()) throw InputError("plot: give --out FILE.png");
  // Before any work: a figure that cannot be written should fail now, not after the trials.
  if (const auto folder = std::filesystem::path(o.out).parent_path();
      !folder.empty() && !std::filesystem::is_directory(folder))
    throw InputError(o.out + ": no such folder");
  if (o.kind == "fitness") return plot_fitness(o);
  if (o.kind == "density") return plot_density(o);
  if (o.kind == "survival") return plot_survival(o);
  throw InputError("plot: " + o.kind + ": expected fitness, density or survival");
}

}  // namespace walklab::app
