// `walklab plot`: the paper's figures from WalkLab's own runs (issue 7). Numbers come from
// engine/analysis, drawing from engine/render.
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <opencv2/imgproc.hpp>

#include "analysis/density_map.hpp"
#include "analysis/roughness_sweep.hpp"
#include "analysis/run_log.hpp"
#include "analysis/strides.hpp"
#include "analysis/strides3d.hpp"
#include "analysis/survival.hpp"
#include "analysis/transitions.hpp"
#include "app/commands/common.hpp"
#include "app/commands/model3d.hpp"
#include "core/error.hpp"
#include "evolution/run_folder.hpp"
#include "io/controller_json.hpp"
#include "render/figures.hpp"
#include "render/media.hpp"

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
  if (!render::write_image(path, image)) throw InputError(path + ": cannot write the figure (a .png in a writable folder?)");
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
  // Runs of different lengths: the curves' end is the longest run's alone, which a reader
  // would otherwise take for the mean of them all.
  const std::vector<analysis::RunCountSpan> spans = analysis::run_count_spans(curves);
  if (o.json) {
    nlohmann::json runs_by_generation = nlohmann::json::array();
    for (const analysis::RunCountSpan& span : spans)
      runs_by_generation.push_back(
          {{"first_generation", span.first_generation}, {"last_generation", span.last_generation}, {"runs", span.runs}});
    print_json({{"path", o.out},
                {"kind", "fitness"},
                {"runs", curves.run_count},
                {"generations", curves.generation.size()},
                {"best_final", curves.best_mean[last]},
                {"mean_final", curves.mean_mean[last]},
                {"runs_final", curves.runs[last]},
                {"runs_by_generation", runs_by_generation}});
  } else {
    std::cout << "wrote " << o.out << ": " << curves.run_count << (curves.run_count == 1 ? " run" : " runs")
              << ", generations " << curves.generation.front() << " to " << curves.generation.back() << "\n";
    if (spans.size() > 1) {
      std::cout << "not every run has every generation, so the curves average";
      for (std::size_t i = 0; i < spans.size(); ++i)
        std::cout << (i == 0 ? " " : i + 1 == spans.size() ? " and " : ", ") << spans[i].runs
                  << (spans[i].runs == 1 ? " run" : " runs") << " over generations " << spans[i].first_generation
                  << " to " << spans[i].last_generation;
      std::cout << " (marked on the figure)\n";
    }
  }
  return 0;
}

// "LPD=runs/a,runs/b" → the phase's name and its run logs.
analysis::Phase parse_phase(const std::string& text, double lpd_scale, const std::string& option = "--phase") {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(option + ": " + text + ": expected NAME=DIR[,DIR...]");
  analysis::Phase phase;
  phase.name = text.substr(0, eq);
  std::stringstream dirs(text.substr(eq + 1));
  for (std::string dir; std::getline(dirs, dir, ',');)
    if (!dir.empty()) phase.runs.push_back(analysis::read_run_log(dir));
  if (phase.runs.empty()) throw InputError(option + ": " + text + ": no run folders");
  if (phase.name == "LPD" || phase.name == "lpd") phase.scale = lpd_scale;
  return phase;
}

// Fitness against evaluations for each optimiser (--series NAME=DIR[,DIR...]), up to --up-to
// evaluations; the JSON gives each one's averages over its last 10 generations.
int plot_optimizers(const PlotOptions& o) {
  if (o.series.empty()) throw InputError("plot optimizers: give at least one --series NAME=DIR");
  std::vector<render::OptimizerCurves> optimizers;
  nlohmann::json summaries = nlohmann::json::array();
  for (const std::string& text : o.series) {
    analysis::Phase series = parse_phase(text, 1.0, "--series");
    long long evaluations = 0;
    for (analysis::RunLog& run : series.runs) {
      if (o.up_to > 0)
        std::erase_if(run.rows, [&](const analysis::RunLogRow& r) { return r.evaluations > o.up_to; });
      // One row a generation (the last, should a log repeat one), in generation order.
      std::map<long long, analysis::RunLogRow> by_generation;
      for (const analysis::RunLogRow& r : run.rows) by_generation[r.generation] = r;
      run.rows.clear();
      for (const auto& [generation, row] : by_generation) run.rows.push_back(row);
      if (run.rows.empty()) throw InputError("--series: " + run.source + ": no generations within --up-to");
      evaluations = std::max(evaluations, run.rows.back().evaluations);
    }
    render::OptimizerCurves curves{series.name, {}, analysis::summarise_runs(series.runs)};
    // Each generation's evaluations, looked up by generation number (a log may repeat a row
    // after a crash, or start later than 0); runs of one optimiser share λ.
    std::map<long long, long long> evaluations_at;
    for (const analysis::RunLog& run : series.runs)
      for (const analysis::RunLogRow& r : run.rows) evaluations_at[r.generation] = std::max(evaluations_at[r.generation], r.evaluations);
    for (double g : curves.curves.generation) curves.evaluations.push_back(static_cast<double>(evaluations_at[std::llround(g)]));
    // The last 10 generations of every run, averaged: a steadier number than one noisy generation.
    double best = 0.0, mean = 0.0, median = 0.0, falls = 0.0;
    int count = 0;
    std::size_t shortest = std::numeric_limits<std::size_t>::max();
    for (const analysis::RunLog& run : series.runs) shortest = std::min(shortest, run.rows.size());
    const std::size_t last = std::min<std::size_t>(10, shortest);  // the same number from every run
    for (const analysis::RunLog& run : series.runs)
      for (std::size_t i = run.rows.size() - last; i < run.rows.size(); ++i, ++count) {
        best += run.rows[i].best;
        mean += run.rows[i].mean;
        median += run.rows[i].median;
        falls += run.rows[i].fall_percent;
      }
    summaries.push_back({{"name", series.name}, {"runs", series.runs.size()}, {"evaluations", evaluations},
                         {"last10_best", best / count}, {"last10_mean", mean / count},
                         {"last10_median", median / count}, {"last10_fall_percent", falls / count},
                         {"last_generations", last}});
    optimizers.push_back(std::move(curves));
  }
  write_png(o.out, render::optimizer_figure(optimizers, parse_size(o.size, {1200, 700}), o.title));
  if (o.json) {
    print_json({{"path", o.out}, {"kind", "optimizers"}, {"series", summaries}});
  } else {
    std::cout << "wrote " << o.out << "\n";
    for (const auto& s : summaries)
      std::printf("%s: %lld evaluations; last %d generations: best %.2f m, mean %.2f m, median %.2f m, falls %.1f %%\n",
                  s["name"].get<std::string>().c_str(), s["evaluations"].get<long long>(),
                  s["last_generations"].get<int>(), s["last10_best"].get<double>(),
                  s["last10_mean"].get<double>(), s["last10_median"].get<double>(), s["last10_fall_percent"].get<double>());
  }
  return 0;
}

int plot_phases(const PlotOptions& o) {
  std::vector<analysis::Phase> phases;
  for (const std::string& text : o.phases) {
    analysis::Phase phase = parse_phase(text, o.lpd_scale);
    if (phase.name == "pruning") {
      auto [pruning, after] = analysis::split_pruning_runs(phase.runs);
      phases.push_back({"pruning", std::move(pruning), 1.0});
      if (!after.empty()) phases.push_back({"post-pruning", std::move(after), 1.0});
    } else {
      phases.push_back(std::move(phase));
    }
  }
  const analysis::StitchedCurves stitched = analysis::stitch_phases(phases);
  render::FitnessFigureOptions figure;
  figure.size = parse_size(o.size, figure.size);
  figure.title = o.title.empty() ? "Fitness through the phases of the method (Fig. 4a)" : o.title;
  figure.phases = stitched.phases;
  write_png(o.out, render::fitness_figure(stitched.curves, figure));
  nlohmann::json spans = nlohmann::json::array();
  for (const analysis::PhaseSpan& p : stitched.phases)
    spans.push_back({{"name", p.name}, {"start", p.start}, {"end", p.end}, {"scale", p.scale}});
  if (o.json) {
    print_json({{"path", o.out}, {"kind", "phases"}, {"phases", spans}});
  } else {
    std::cout << "wrote " << o.out << ":";
    for (const analysis::PhaseSpan& p : stitched.phases) std::cout << " " << p.name << " " << p.end - p.start;
    std::cout << " generations\n";
  }
  return 0;
}

int plot_density(const PlotOptions& o) {
  if (o.controller.empty()) throw InputError("plot density: give --controller FILE");
  if (o.strides < 1) throw InputError("--strides: must be at least 1");
  const control::Controller controller = io::load_controller(o.controller);
  const bool three_d = controller.model == "3d";  // Figure 8: the 3D walker's strides
  CommonTrialOptions trial_options;
  trial_options.budget = o.budget;
  trial_options.duration = o.duration;
  trial_options.roughness = o.roughness;
  trial_options.roughness_given = o.roughness_given;
  analysis::StrideCollectionOptions collect;
  collect.min_strides = o.strides;
  collect.max_trials = o.max_trials;
  collect.first_seed = o.seed;
  collect.roughness = three_d ? roughness_3d(trial_options) : o.roughness;
  collect.include_falls = o.include_falls;
  collect.threads = o.threads;
  ProgressBar bar("strides", o.strides, o.progress);
  collect.progress = [&](int strides, int) { bar.update(std::min(strides, o.strides)); };
  const analysis::StrideCollection strides =
      three_d ? analysis::collect_strides_3d(load_model3d_params(o.model_params), controller,
                                             trial_config_3d(trial_options), collect)
              : analysis::collect_strides(load_model_params(o.model_params), controller,
                                          trial_config(trial_options, controller), collect);
  bar.finish();
  if (strides.strides.empty())
    throw InputError(o.controller + ": no strides in " + std::to_string(strides.trials) +
                     " trials (" + std::to_string(strides.fell) + " fell" +
                     (o.include_falls ? "" : "; try --include-falls") + ")");
  if (static_cast<int>(strides.strides.size()) < o.strides)
    std::cerr << "walklab: only " << strides.strides.size() << " strides in " << strides.trials
              << " trials (--max-trials)\n";
  const std::vector<analysis::DensityMap> maps =
      three_d ? analysis::density_maps(strides.strides, {}, analysis::kKinematicNames3d)
              : analysis::density_maps(strides.strides);
  render::DensityFigureOptions figure;
  if (three_d) figure.size.width = figure.size.width * 5 / 4;  // five columns for nine maps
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

// One trial's steps, as the desktop's Step to step tab shows them (2D), run as `simulate` runs it.
int plot_transitions(const PlotOptions& o) {
  const CommonTrialOptions& t = o.trial;
  const control::Controller controller = io::load_controller(t.controller);
  if (controller.model == "3d")
    throw InputError("plot transitions: " + t.controller + " is a 3D controller; the transitions are the 2D walker's");
  const biped2d::Params params = load_model_params(t.model_params);
  terrain::RoughTerrainSpec spec;
  spec.roughness = t.roughness;
  const analysis::RecordedSteps r = analysis::record_transitions(
      params, terrain::make_rough_terrain(t.seed, spec), controller, trial_config(t, controller));
  char walked[96];
  std::snprintf(walked, sizeof walked, "%.2f m, %s", r.result.distance,
                trial::status_words(r.result).c_str());
  if (r.steps.empty())
    throw InputError(t.controller + ": no whole step on terrain " + std::to_string(t.seed) + " (" + walked + ")");
  render::TransitionsFigureOptions figure;
  figure.size = parse_size(o.size, figure.size);
  figure.title = o.title;
  write_png(o.out, render::transitions_figure(r.steps, params, figure));
  const analysis::TransitionSummary m = analysis::summarise(r.steps, params, r.flights);
  if (o.json) {
    print_json({{"path", o.out},
                {"kind", "transitions"},
                {"controller", t.controller},
                {"seed", t.seed},
                {"distance_m", r.result.distance},
                {"fell", r.result.fell()},
                {"transitions", transitions_json(m)}});
  } else {
    std::cout << "wrote " << o.out << ": terrain " << t.seed << " (" << walked << ")\n";
    print_transitions(m);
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
      // Table 3 counts the links pruning runs kept: a run whose links are fixed pruned nothing.
      if (const control::Topology t = controllers.back().topology; t == control::Topology::kLPD || t == control::Topology::kFIL) {
        // A pruning run that has not pruned a link yet still walks its FIL walker.
        if (std::filesystem::exists(dir / "checkpoint.json"))
          if (const evolution::RunState state = evolution::RunFolder::open(dir).read(); state.config.pruning.enabled)
            throw InputError(run + ": a pruning run that has pruned no link yet (generation " +
                             std::to_string(state.generation) + "); let it run further");
        throw InputError(run + ": its walker is " + control::to_string(t) +
                         ", whose links are fixed: give pruning runs' folders (walklab prune), or --controllers for one "
                         "walker's links");
      }
    }
    table = analysis::survival_from_controllers(controllers);
  }
  if (!o.csv.empty()) analysis::write_survival_csv(o.csv, table);
  const analysis::ConnectionMask mask = analysis::rsil_mask(table, o.threshold);
  if (!o.rsil_mask.empty()) analysis::write_mask_json(o.rsil_mask, mask);
  int rsil_links = 0;  // non-fixed links the mask keeps
  for (int n = 0; n < table.columns(); ++n)
    for (int i = 0; i < table.rows(); ++i) rsil_links += !table.is_fixed(i, n) && table.at(i, n) >= o.threshold;
  cv::Mat image = render::survival_figure(table, o.title, o.threshold);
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
                {"rsil_links", rsil_links},
                {"threshold", o.threshold},
                {"rows", table.rows()},
                {"columns", table.columns()}});
  } else {
    std::cout << "wrote " << o.out << ": " << table.rows() << " inputs x " << table.columns()
              << " networks\n";
  }
  return 0;
}

// The legend's labels: each file's name, with its folder where two names are the same
// (runs/a/winner.json and runs/b/winner.json: "a/winner", "b/winner").
std::vector<std::string> default_labels(const std::vector<std::string>& files) {
  std::vector<std::string> labels;
  for (const std::string& f : files) labels.push_back(std::filesystem::path(f).stem().string());
  for (std::size_t i = 0; i < files.size(); ++i)
    if (std::count(labels.begin(), labels.end(), std::filesystem::path(files[i]).stem().string()) > 1) {
      const std::filesystem::path path(files[i]);
      labels[i] = (path.parent_path().filename() / path.stem()).string();
    }
  return labels;
}

// The walkers of plot roughness and plot ledger: at least one, and a label for each or none.
void check_walkers(const PlotOptions& o, const std::string& command) {
  if (o.walkers.empty()) throw InputError(command + ": give at least one --controller FILE");
  if (!o.labels.empty() && o.labels.size() != o.walkers.size())
    throw InputError(command + ": " + std::to_string(o.labels.size()) + " --label for " +
                     std::to_string(o.walkers.size()) + " --controller: give one each, or none");
}

// Falls and Cmt against terrain roughness for one or more walkers (analysis::sweep_roughness).
int plot_roughness(const PlotOptions& o) {
  check_walkers(o, "plot roughness");
  check_output_file(o.csv);
  std::vector<control::Controller> controllers;
  for (const std::string& file : o.walkers) controllers.push_back(io::load_controller(file));
  const bool three_d = controllers.front().model == "3d";
  for (std::size_t i = 1; i < controllers.size(); ++i)
    if ((controllers[i].model == "3d") != three_d)
      throw InputError("plot roughness: " + o.walkers[i] + " is a " + controllers[i].model + " controller and " +
                       o.walkers.front() + " a " + controllers.front().model +
                       " one; their roughness means different terrains (SPEC §2), so sweep them apart");
  std::vector<double> values = o.roughness_values;
  if (values.empty())
    values = three_d ? std::vector<double>{0.0, 0.002, 0.005, 0.01, 0.015, 0.02}
                     : std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  for (double r : values)
    if (!(r >= 0.0 && r <= 10.0)) throw InputError("--roughness-values: " + std::to_string(r) + ": expected 0 to 10");
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  const double total_trials = static_cast<double>(o.trials) * static_cast<double>(values.size() * controllers.size());
  if (total_trials > 1e9) throw InputError("plot roughness: more than 10^9 trials; fewer --trials or values");
  const int total = static_cast<int>(total_trials);
  const biped2d::Params params = load_model_params(three_d ? "" : o.trial.model_params);
  const std::unique_ptr<trial::BatchRunner> runner3d = three_d ? make_batch_runner_3d(o.trial.model_params, o.threads) : nullptr;
  const std::vector<std::string> labels = o.labels.empty() ? default_labels(o.walkers) : o.labels;
  ProgressBar bar("trials", total, o.progress);
  std::vector<analysis::RoughnessCurve> curves;
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    trial::EvaluationSpec spec;
    spec.trials = o.trials;
    spec.seed = o.trial.seed;
    spec.threads = o.threads;
    spec.config = three_d ? trial_config_3d(o.trial) : trial_config(o.trial, controllers[i]);
    const int before = o.trials * static_cast<int>(values.size() * i);
    std::mutex bar_mutex;
    curves.push_back(analysis::sweep_roughness(params, controllers[i], values, spec, [&](int done, int) {
      std::lock_guard lock(bar_mutex);
      bar.update(before + done);
    }, runner3d ? runner3d.get() : cluster_runner()));
    curves.back().name = labels[i];
  }
  bar.finish();
  // The targets where every walker shares them: LPD's, or FIL, SIL and RSIL's (2D).
  render::RoughnessFigureOptions figure;
  figure.size = parse_size(o.size, figure.size);
  figure.title = o.title;
  if (three_d) {
    figure.x_label = "terrain scale r (Appendix A; the paper's tournament: 0.01)";
  } else {
    const auto lpd = [](const control::Controller& c) { return c.topology == control::Topology::kLPD; };
    if (std::all_of(controllers.begin(), controllers.end(), lpd)) figure.falls_target = 25.0, figure.cmt_target = 0.22;
    else if (std::none_of(controllers.begin(), controllers.end(), lpd)) figure.falls_target = 15.0, figure.cmt_target = 0.06;
  }
  write_png(o.out, render::roughness_figure(curves, figure));
  if (!o.csv.empty()) {
    std::ofstream csv(o.csv);
    csv << analysis::roughness_csv(curves);
    if (!csv) throw InputError(o.csv + ": cannot write the curves");
  }
  nlohmann::json walkers = nlohmann::json::array();
  for (std::size_t i = 0; i < curves.size(); ++i) {
    nlohmann::json points = nlohmann::json::array();
    for (const analysis::RoughnessPoint& p : curves[i].points) {
      const trial::EvaluationSummary& s = p.summary;
      const bool walked = s.walked() > 0;
      points.push_back({{"roughness", p.roughness},
                        {"fall_percent", s.fall_percent},
                        {"cmt_mean", mean_or_null(s.cmt_trials > 0, s.cmt_mean)},
                        {"speed_mean", mean_or_null(walked, s.speed_mean)},
                        {"cmt_all_mean", mean_or_null(s.cmt_all_trials > 0, s.cmt_all_mean)},
                        {"cmt_all_trials", s.cmt_all_trials},
                        {"distance_mean", s.distance_mean}});
    }
    walkers.push_back({{"label", curves[i].name}, {"controller", o.walkers[i]}, {"points", std::move(points)}});
  }
  if (o.json) {
    print_json({{"path", o.out}, {"kind", "roughness"}, {"trials", o.trials}, {"seed", o.trial.seed}, {"walkers", walkers}});
  } else {
    std::cout << "wrote " << o.out << ": " << curves.size() << " walker(s) at " << values.size() << " roughness values, "
              << count_of(o.trials, "trial") << " each\n";
    for (const analysis::RoughnessCurve& c : curves) {
      std::cout << c.name << ":";
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const analysis::RoughnessPoint& p = c.points[i];
        std::printf("%s %.3g: %.1f %% falls", i == 0 ? "" : ";", p.roughness, p.summary.fall_percent);
        if (p.summary.cmt_trials > 0) std::printf(", Cmt %.3f", p.summary.cmt_mean);
      }
      std::printf("\n");
    }
  }
  return 0;
}

// Where each walker's positive work goes a metre (evaluate --ledger's numbers as bars).
int plot_ledger(const PlotOptions& o) {
  check_walkers(o, "plot ledger");
  std::vector<control::Controller> controllers;
  for (const std::string& file : o.walkers) {
    controllers.push_back(io::load_controller(file));
    if (controllers.back().model == "3d") throw InputError("plot ledger: " + file + ": the 2D walker's only");
  }
  const biped2d::Params params = load_model_params(o.trial.model_params);
  const double weight = params.total_mass() * params.gravity;
  if (static_cast<double>(o.trials) * static_cast<double>(controllers.size()) > 1e9)
    throw InputError("plot ledger: more than 10^9 trials; fewer --trials or walkers");
  const std::vector<std::string> labels = o.labels.empty() ? default_labels(o.walkers) : o.labels;
  ProgressBar bar("trials", o.trials * static_cast<int>(controllers.size()), o.progress);
  std::vector<render::LedgerBar> bars;
  nlohmann::json walkers = nlohmann::json::array();
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    trial::EvaluationSpec spec;
    spec.trials = o.trials;
    spec.seed = o.trial.seed;
    spec.roughness = o.trial.roughness;
    spec.threads = o.threads;
    spec.config = trial_config(o.trial, controllers[i]);
    spec.config.measure_contact_work = true;
    const int before = o.trials * static_cast<int>(i);
    std::mutex bar_mutex;
    const trial::EvaluationSummary s = trial::summarise(trial::evaluate(params, controllers[i], spec, [&](int done, int) {
      std::lock_guard lock(bar_mutex);
      bar.update(before + done);
    }, nullptr, cluster_runner()));
    bars.push_back({labels[i], s.work_per_metre * (1.0 / weight), s.cmt_trials});
    walkers.push_back({{"label", labels[i]},
                       {"controller", o.walkers[i]},
                       {"trials", s.trials},
                       {"falls", s.falls},
                       {"budget", spec.config.torque_budget},
                       {"work_budget", spec.config.budget_counts_work},
                       {"positive_work_only", spec.config.budget_counts_only_positive_work},
                       {"work_destination_cmt", s.cmt_trials > 0 ? work_destination_json(bars.back().cmt) : nlohmann::json()}});
  }
  bar.finish();
  // The paper's mean Cmt (Table 4): LPD's 0.218 if all are LPD walkers, FIL's 0.044 if none is
  // (its SIL 0.047 and RSIL 0.043 are as good).
  render::LedgerFigureOptions figure;
  figure.size = parse_size(o.size, figure.size);
  figure.title = o.title;
  const auto lpd = [](const control::Controller& c) { return c.topology == control::Topology::kLPD; };
  if (std::all_of(controllers.begin(), controllers.end(), lpd))
    figure.reference = 0.218, figure.reference_label = "the paper's LPD (Table 4): 0.218";
  else if (std::none_of(controllers.begin(), controllers.end(), lpd))
    figure.reference = 0.044, figure.reference_label = "the paper's FIL (Table 4): 0.044";
  write_png(o.out, render::ledger_figure(bars, figure));
  if (o.json) {
    print_json({{"path", o.out}, {"kind", "ledger"}, {"trials", o.trials}, {"seed", o.trial.seed},
                {"roughness", o.trial.roughness}, {"walkers", walkers}});
  } else {
    std::cout << "wrote " << o.out << ": " << bars.size() << " walker(s), " << count_of(o.trials, "trial") << " each\n";
    for (const render::LedgerBar& b : bars)
      if (b.walked == 0) std::cout << b.label << ": no trial got forward without a fall\n";
      else std::cout << b.label << ": Cmt " << std::fixed << std::setprecision(3) << b.cmt.positive << ": "
                << describe_work_destination(b.cmt, "") << "\n";
  }
  return 0;
}

}  // namespace

int run_plot(const PlotOptions& o) {
  say_when_interrupted("walklab plot: interrupted; no figure was written\n");
  if (o.out.empty()) throw InputError("plot: give --out FILE.png");
  // Before any work: a figure that cannot be written should fail now, not after the trials.
  check_output_file(o.out);
  // And its type, as record checks its strip: density and roughness had said so only after
  // their trials.
  if (!render::can_write_image(o.out))
    throw InputError("--out: " + o.out + ": not an image type WalkLab writes; give .png");
  if (o.kind == "fitness") return plot_fitness(o);
  if (o.kind == "phases") return plot_phases(o);
  if (o.kind == "optimizers") return plot_optimizers(o);
  if (o.kind == "density") return plot_density(o);
  if (o.kind == "survival") return plot_survival(o);
  if (o.kind == "transitions") return plot_transitions(o);
  if (o.kind == "roughness") return plot_roughness(o);
  if (o.kind == "ledger") return plot_ledger(o);
  throw InputError("plot: " + o.kind + ": expected fitness, phases, optimizers, density, survival, transitions, roughness or ledger");
}

}  // namespace walklab::app
