#pragma once
// The paper's figures from WalkLab's own data (issue 7): fitness per generation (Figures 4 and 7),
// kinematic density maps (Figures 6 and 8) and the connection survival table (Table 3).
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "analysis/density_map.hpp"
#include "analysis/roughness_sweep.hpp"
#include "analysis/run_log.hpp"
#include "analysis/survival.hpp"
#include "analysis/transitions.hpp"
#include "render/plot.hpp"

namespace walklab::render {

/// Curve colours (BGR) of the fitness figure.
inline const cv::Scalar kBestColour{170, 80, 20};   ///< best fitness: blue
inline const cv::Scalar kMeanColour{30, 100, 230};  ///< population mean: orange
inline const cv::Scalar kRoughnessColour{110, 110, 110};  ///< terrain roughness (right axis): grey

struct FitnessFigureOptions {
  cv::Size size{1200, 700};
  std::string title;  ///< default: "Fitness per generation" with the run count
  std::string y_label = "fitness: distance walked [m]";
  double scale = 1.0;  ///< multiplies every fitness (Fig. 4a shows LPD fitness scaled by 1/3)
  /// Figure 4a's phases (analysis::stitch_phases): a dashed line where each begins and its name
  /// (with its scale when not 1) along the top of the chart.
  std::vector<analysis::PhaseSpan> phases;
};

/// Whether the curves' terrain roughness changes over the generations (a roughness schedule):
/// analysis::summarise_runs keeps a roughness only then.
bool roughness_varies(const analysis::FitnessCurves& curves);

/// Best and mean fitness per generation; with several runs, each ± its sd across runs as a
/// shaded band with edge lines (Figures 4 and 7). Along a roughness schedule the terrain
/// roughness too, on a right axis. `area`, when given, receives the data area.
cv::Mat fitness_figure(const analysis::FitnessCurves& curves,
                       const FitnessFigureOptions& options = {}, PlotArea* area = nullptr);

/// One optimiser's runs for the comparison figure (`walklab plot optimizers`).
struct OptimizerCurves {
  std::string name;
  std::vector<double> evaluations;  ///< x: evaluations so far at each generation's end
  analysis::FitnessCurves curves;   ///< y: best and population mean (averaged over runs)
};

/// Fitness against evaluations, one colour per optimiser: its population mean thick, its best
/// thin, so that optimisers with different population sizes compare at equal cost.
cv::Mat optimizer_figure(const std::vector<OptimizerCurves>& optimizers, cv::Size size = {1200, 700},
                         const std::string& title = "");

struct DensityFigureOptions {
  cv::Size size{1600, 800};
  std::string title;   ///< default names the strides counted
  double gamma = 0.6;  ///< brightness = density^gamma: faint paths stay visible
};

/// One panel per map (angle in degrees against stride phase in %), white where the walker passed
/// most often within each time slice, on black (Figure 6). `areas` receives each panel's data
/// area (x: 0..100 %, y: degrees).
cv::Mat density_figure(const std::vector<analysis::DensityMap>& maps,
                       const DensityFigureOptions& options = {},
                       std::vector<PlotArea>* areas = nullptr);

/// Table 3 as a heat map: inputs down, networks across, each cell's colour and number its
/// survival fraction; fixed links (local, bias) framed dark, links kept in at least
/// `rsil_threshold` of runs (the RSIL set, §2.7.5) framed orange.
cv::Mat survival_figure(const analysis::SurvivalTable& table, const std::string& title = "",
                        double rsil_threshold = 0.8);

struct TransitionsFigureOptions {
  cv::Size size{1200, 700};
  std::string title;  ///< default: the step count, the steps' Cmt and the simplest walker's
};

/// A trial's steps one by one, as the desktop's Step to step tab draws them: the trailing
/// ankle's W⁺ before and after each heel strike, the strike's loss in the ground, and, thin, the
/// simplest walker's strike loss ½ m v² sin²2α and pre-emptive push-off ½ m v² tan²α for that
/// step (analysis::simplest_walker_work), dashed the same strike loss at the speed the centre of
/// mass meets the ground with (analysis::simplest_walker_work_at_strike), and what a point mass
/// arriving with the centre of mass's velocity would lose on a rigid leading leg
/// (Transition::point_mass_strike_loss).
cv::Mat transitions_figure(const std::vector<analysis::Transition>& steps, const biped2d::Params& params,
                           const TransitionsFigureOptions& options = {}, PlotArea* area = nullptr);

/// One colour per walker of the roughness figure (BGR), in the order the curves come.
cv::Scalar roughness_curve_colour(std::size_t index);

struct RoughnessFigureOptions {
  cv::Size size{1600, 650};
  std::string title;  ///< default: "Falls and cost against terrain roughness"
  std::string x_label = "terrain roughness (1 = the paper's)";
  /// Dashed reference lines, e.g. the targets for FIL, SIL and RSIL (15 %, 0.06); NaN:
  /// none.
  double falls_target = std::nan("");
  double cmt_target = std::nan("");
};

/// `walklab plot roughness`: two panels against the terrain roughness, the share of trials that
/// fell (left) and the Cmt of those that did not (right; a roughness at which every trial fell
/// has no point, and the line breaks there), one line per walker with a dot at each roughness
/// measured. `areas`, when given, receives both panels' data areas (in the whole image's pixels).
cv::Mat roughness_figure(const std::vector<analysis::RoughnessCurve>& curves, const RoughnessFigureOptions& options = {},
                         std::vector<PlotArea>* areas = nullptr);

/// One walker's bar in ledger_figure: where its positive work went a metre, as Cmt.
struct LedgerBar {
  std::string label;
  trial::WorkDestination cmt;  ///< per metre over m g (evaluate --ledger's work_destination_cmt)
  int walked = 1;              ///< trials averaged; 0: every trial fell, and there is no bar
};

struct LedgerFigureOptions {
  cv::Size size{1400, 0};  ///< height 0: enough for the bars
  std::string title;       ///< default: "Where the positive work goes, a metre"
  /// A dashed reference line, e.g. the paper's FIL mean Cmt 0.044 (Table 4); NaN: none.
  double reference = std::nan("");
  std::string reference_label;
};

/// `walklab plot ledger`: one horizontal bar per walker, cut into where the positive work went
/// (the heels, the toes, the motors' braking, the limit stops, the rest), and so as long as its
/// Cmt, which is written at its end; a negative rest (the walker ended with less energy than it
/// started with) is not drawn, and the losses drawn then add up to more. `area` gets the bars'
/// data area: x in Cmt, bar i (from the top) centred at y = bars − i − 0.5.
cv::Mat ledger_figure(const std::vector<LedgerBar>& bars, const LedgerFigureOptions& options = {},
                      PlotArea* area = nullptr);
/// The colours of ledger_figure's parts, in their order (BGR).
inline const std::array<cv::Scalar, 5> kLedgerColours{
    cv::Scalar{43, 57, 192}, cv::Scalar{96, 134, 244}, cv::Scalar{170, 110, 40}, cv::Scalar{60, 160, 60},
    cv::Scalar{190, 190, 190}};

/// The cell colour of a survival fraction in [0, 1] (white to dark blue).
cv::Scalar survival_colour(double value);

}  // namespace walklab::render
