#include "render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace walklab::render {

namespace {
// ledger_figure's parts of a bar, in kLedgerColours' order.
using WorkParts = std::array<double, 5>;
WorkParts ledger_parts(const trial::WorkDestination& w) {
  return {w.ground_heels, w.ground_toes, w.motors_braking, w.limits, w.rest()};
}


constexpr double kDegrees = 57.29577951308232;

// "stance_knee_angle" → "stance knee angle".
std::string readable(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

// Figure 4a's phase marks: a dashed line at each phase's start (but the first) and its name,
// centred over its span just inside the top of the data area.
void draw_phases(cv::Mat& image, const PlotArea& a, const std::vector<analysis::PhaseSpan>& phases) {
  const double k = image.cols / 1200.0;
  const cv::Scalar line{150, 150, 150};
  int previous_label_right = -1 << 20;  // a label that would overlap the one before goes a line lower
  int row = 0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const analysis::PhaseSpan& p = phases[i];
    if (i > 0) {
      const double x = a.to_pixel(p.start, a.y_min).x;
      const double dash = 8.0 * k;
      for (double y = a.rect.y; y < a.rect.y + a.rect.height; y += 2.0 * dash)
        cv::line(image, {static_cast<int>(x), static_cast<int>(y)},
                 {static_cast<int>(x), static_cast<int>(std::min<double>(y + dash, a.rect.y + a.rect.height))}, line,
                 std::max(1, static_cast<int>(std::lround(1.5 * k))), cv::LINE_AA);
    }
    std::string label = p.name;
    if (p.scale != 1.0) {
      char s[48];
      std::snprintf(s, sizeof s, " (x%.3g)", p.scale);
      label += s;
    }
    // Over the phase's middle, but inside the plot: a short last phase's label would run off
    // its right edge.
    const int half = text_width(label, 0.55 * k) / 2 + static_cast<int>(4 * k);
    const int centre = std::clamp(static_cast<int>(a.to_pixel(0.5 * (p.start + p.end), a.y_min).x),
                                  a.rect.x + half, std::max(a.rect.x + half, a.rect.x + a.rect.width - half));
    row = centre - half < previous_label_right ? row + 1 : 0;
    previous_label_right = centre + half;
    draw_text(image, label, {centre, a.rect.y + static_cast<int>((24 + 22 * row) * k)}, 0.55 * k, kFigureInk,
              Align::kCentre);
  }
}

}  // namespace

bool roughness_varies(const analysis::FitnessCurves& c) { return !c.roughness.empty(); }

cv::Mat fitness_figure(const analysis::FitnessCurves& c, const FitnessFigureOptions& o,
                       PlotArea* area) {
  const bool several = c.run_count > 1;
  auto scaled = [&](const std::vector<double>& v) {
    std::vector<double> out(v);
    for (double& x : out) x *= o.scale;
    return out;
  };
  auto band = [&](const std::vector<double>& mean, const std::vector<double>& sd, double sign) {
    std::vector<double> out(mean.size());
    for (std::size_t i = 0; i < mean.size(); ++i) out[i] = o.scale * (mean[i] + sign * sd[i]);
    return out;
  };
  LinePlot plot;
  plot.x_label = "generation";
  plot.y_label = o.y_label;
  char title[128];
  if (o.title.empty()) {
    std::snprintf(title, sizeof title, "Fitness per generation%s", several ? "" : " (one run)");
    if (several)
      std::snprintf(title, sizeof title, "Fitness per generation, mean of %d runs", c.run_count);
    plot.title = title;
  } else {
    plot.title = o.title;
  }
  auto line = [&](const std::vector<double>& y, const cv::Scalar& colour, const char* label) {
    PlotSeries s;
    s.x = c.generation;
    s.y = scaled(y);
    s.colour = colour;
    s.thickness = 3;
    s.label = label;
    return s;
  };
  PlotSeries best = line(c.best_mean, kBestColour, several ? "best (mean over runs)" : "best");
  PlotSeries mean = line(c.mean_mean, kMeanColour,
                         several ? "population mean (mean over runs)" : "population mean");
  if (several) {
    best.band_low = band(c.best_mean, c.best_sd, -1.0);
    best.band_high = band(c.best_mean, c.best_sd, 1.0);
    best.band_label = "best +/- sd across runs";
    mean.band_low = band(c.mean_mean, c.mean_sd, -1.0);
    mean.band_high = band(c.mean_mean, c.mean_sd, 1.0);
    mean.band_label = "mean +/- sd across runs";
  }
  plot.series = {best, mean};
  plot.legend = Corner::kBottomRight;  // rising curves leave the lower right empty
  // Fitness is a distance: start the axis at 0 unless something went below.
  double lowest = 0.0;
  for (const PlotSeries& s : plot.series)
    for (const auto* v : {&s.y, &s.band_low})
      for (double x : *v) lowest = std::min(lowest, x);
  if (lowest >= 0.0) plot.y_min = 0.0;
  if (!c.generation.empty() && c.generation.front() == c.generation.back())
    plot.x_max = c.generation.front() + 1.0;
  if (o.scale != 1.0) {
    char note[64];
    std::snprintf(note, sizeof note, "fitness scaled by %g", o.scale);
    plot.note = note;
  }
  if (!o.phases.empty()) plot.x_label = "generation (phases one after another)";
  // A run along a roughness schedule (§3.5.2, evolve --roughness-end): the terrain it walked.
  if (roughness_varies(c)) {
    RightAxis right;
    right.series.x = c.generation;
    right.series.y = c.roughness;
    right.series.colour = kRoughnessColour;
    right.series.thickness = 2;
    right.series.label = several ? "terrain roughness (mean over runs; right axis)" : "terrain roughness (right axis)";
    right.label = "terrain roughness";
    right.y_min = 0.0;
    plot.right = right;
  }
  cv::Mat image(o.size, CV_8UC3);
  const PlotArea a = draw_line_plot(plot, image);
  // Runs of different lengths: where the curves average fewer runs, marked as phases are.
  const std::vector<analysis::PhaseSpan> counts = analysis::run_count_marks(c);
  draw_phases(image, a, !o.phases.empty() || counts.size() < 2 ? o.phases : counts);
  if (area) *area = a;
  return image;
}

cv::Mat optimizer_figure(const std::vector<OptimizerCurves>& optimizers, cv::Size size, const std::string& title) {
  // Blue for the first (the paper's ES), orange for the second, then green and purple (BGR).
  static const cv::Scalar palette[] = {kBestColour, kMeanColour, {60, 150, 40}, {150, 60, 140}};
  LinePlot plot;
  plot.title = title.empty() ? "Fitness against evaluations" : title;
  plot.x_label = "evaluations";
  plot.y_label = "fitness: distance walked [m]";
  plot.legend = Corner::kBottomRight;
  plot.y_min = 0.0;
  for (std::size_t i = 0; i < optimizers.size(); ++i) {
    const OptimizerCurves& o = optimizers[i];
    const cv::Scalar colour = palette[i % std::size(palette)];
    PlotSeries mean{o.evaluations, o.curves.mean_mean, colour, 3, o.name + ": population mean", {}, {}, {}};
    PlotSeries best{o.evaluations, o.curves.best_mean, colour, 1, o.name + ": best", {}, {}, {}};
    plot.series.push_back(std::move(mean));
    plot.series.push_back(std::move(best));
  }
  for (const PlotSeries& s : plot.series)
    for (double y : s.y) plot.y_min = std::min(*plot.y_min, y);
  cv::Mat image(size, CV_8UC3);
  draw_line_plot(plot, image);
  return image;
}

cv::Scalar roughness_curve_colour(std::size_t index) {
  // Blue, orange, green, purple, red, teal (BGR), then again; grey is the targets'.
  static const cv::Scalar palette[] = {kBestColour, kMeanColour, {60, 150, 40}, {150, 60, 140}, {40, 40, 200}, {150, 140, 20}};
  return palette[index % std::size(palette)];
}

cv::Mat roughness_figure(const std::vector<analysis::RoughnessCurve>& curves, const RoughnessFigureOptions& o,
                         std::vector<PlotArea>* areas) {
  const cv::Size size = o.size;
  cv::Mat image(size, CV_8UC3, kFigurePaper);
  const double k = size.width / 1600.0;
  const int title_height = static_cast<int>(std::lround(50.0 * k));
  draw_text(image, o.title.empty() ? "Falls and cost against terrain roughness" : o.title,
            {size.width / 2, title_height * 2 / 3}, 0.8 * k, kFigureInk, Align::kCentre, 2);
  double x_max = 0.0;
  for (const auto& c : curves)
    for (const auto& p : c.points) x_max = std::max(x_max, p.roughness);
  if (!(x_max > 0.0)) x_max = 1.0;
  for (int panel = 0; panel < 2; ++panel) {
    const bool falls = panel == 0;
    LinePlot plot;
    plot.x_label = o.x_label;
    plot.y_label = falls ? "trials that fell [%]" : "Cmt of the trials that did not fall";
    plot.legend = falls ? Corner::kTopLeft : Corner::kBottomRight;
    plot.x_min = 0.0;
    plot.x_max = x_max;
    // A little room under 0 % and over 100 %, so that lines there stay off the frame.
    plot.y_min = falls ? -3.0 : 0.0;
    if (falls) plot.y_max = 103.0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      PlotSeries s;
      s.colour = roughness_curve_colour(i);
      s.thickness = 3;
      s.marker = 5;
      s.label = curves[i].name;
      for (const analysis::RoughnessPoint& p : curves[i].points) {
        const trial::EvaluationSummary& summary = p.summary;
        s.x.push_back(p.roughness);
        // No walked trial, no cost: no point (the plot leaves out what is not finite).
        s.y.push_back(falls ? summary.fall_percent
                            : summary.cmt_trials > 0 ? summary.cmt_mean : std::nan(""));
      }
      plot.series.push_back(std::move(s));
    }
    // The cost panel reaches a little over its highest value, the target's included, so that a
    // line there stays off the frame.
    if (!falls) {
      double highest = std::isfinite(o.cmt_target) ? o.cmt_target : 0.0;
      for (const PlotSeries& s : plot.series)
        for (const double v : s.y)
          if (std::isfinite(v)) highest = std::max(highest, v);
      if (highest > 0.0) plot.y_max = nice_range(0.0, 1.1 * highest).second;
    }
    // The target last, so that it is drawn under the walkers (and its value is in the range).
    if (const double target = falls ? o.falls_target : o.cmt_target; std::isfinite(target)) {
      PlotSeries line{{0.0, x_max}, {target, target}, {150, 150, 150}, 1, "", {}, {}, {}};
      char label[64];
      std::snprintf(label, sizeof label, falls ? "target: %g %%" : "target: %g", target);
      line.label = label;
      line.dashed = true;
      plot.series.push_back(std::move(line));
    }
    const cv::Rect rect(panel * size.width / 2, title_height, size.width / 2, size.height - title_height);
    cv::Mat part = image(rect);
    PlotArea a = draw_line_plot(plot, part);
    a.rect.x += rect.x;
    a.rect.y += rect.y;
    if (areas) areas->push_back(a);
  }
  return image;
}

cv::Mat ledger_figure(const std::vector<LedgerBar>& bars, const LedgerFigureOptions& o, PlotArea* area_out) {
  const int rows = std::max<int>(1, static_cast<int>(bars.size()));
  // Layout at 1400 px wide, scaled to the size asked (its height too, when given).
  constexpr double kPitch = 56.0, kTop = 90.0, kBottom = 130.0;
  const double natural_height = kTop + rows * kPitch + kBottom;
  const double k = o.size.height > 0 ? std::min(o.size.width / 1400.0, o.size.height / natural_height)
                                     : o.size.width / 1400.0;
  const int top = static_cast<int>(std::lround(kTop * k)), bottom = static_cast<int>(std::lround(kBottom * k));
  const cv::Size size(o.size.width,
                      o.size.height > 0 ? o.size.height : static_cast<int>(std::lround(natural_height * k)));
  cv::Mat image(size, CV_8UC3, kFigurePaper);
  const double text = 0.55 * k;
  draw_text(image, o.title.empty() ? "Where the positive work goes, a metre" : o.title,
            {size.width / 2, top / 2}, 0.8 * k, kFigureInk, Align::kCentre, 2);
  // The axis reaches the longest bar: its Cmt, or the sum of its losses where they exceed it
  // (the walker ended with less energy than it started with).
  double x_max = std::isfinite(o.reference) ? o.reference : 0.0;
  int label_width = 0;
  for (const LedgerBar& b : bars) {
    double losses = 0.0;
    for (const double part : ledger_parts(b.cmt)) losses += std::max(0.0, part);
    x_max = std::max({x_max, b.cmt.positive, losses});
    label_width = std::max(label_width, text_width(b.label, text));
  }
  const auto [x0, x1] = nice_range(0.0, x_max > 0.0 ? 1.05 * x_max : 0.1);
  PlotArea area;
  // Room on the left for the longest label, within a sixth and a half of the width.
  const int left = std::clamp(label_width + static_cast<int>(24 * k), size.width / 6, size.width / 2);
  area.rect = cv::Rect(left, top, size.width - left - static_cast<int>(0.06 * size.width),
                       std::max(1, size.height - top - bottom));
  area.x_min = x0;
  area.x_max = x1;
  area.y_min = 0.0;  // bar i at y = rows - i - 0.5: the first on top
  area.y_max = rows;
  draw_axes(image, area, nice_ticks(x0, x1), {}, text, true);
  draw_text(image, "Cmt: positive work a metre over the walker's weight",
            {area.rect.x + area.rect.width / 2, area.rect.y + area.rect.height + static_cast<int>(62 * k)}, 0.6 * k,
            kFigureInk, Align::kCentre);
  const int half = std::max(1, static_cast<int>(std::lround(0.32 * area.rect.height / rows)));
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double centre = area.to_pixel(0.0, rows - static_cast<double>(i) - 0.5).y;
    const int y = static_cast<int>(std::lround(centre));
    draw_text(image, bars[i].label, {area.rect.x - static_cast<int>(10 * k), y}, text, kFigureInk, Align::kRight, 1, true);
    if (bars[i].walked == 0) {  // no trial to average: no bar, rather than one of length 0
      draw_text(image, "every trial fell", {area.rect.x + static_cast<int>(8 * k), y}, text, kFigureInk, Align::kLeft, 1,
                true);
      continue;
    }
    const WorkParts parts = ledger_parts(bars[i].cmt);
    double from = 0.0;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const double to = from + std::max(0.0, parts[p]);
      const int x_from = static_cast<int>(std::lround(area.to_pixel(from, 0.0).x));
      const int x_to = static_cast<int>(std::lround(area.to_pixel(to, 0.0).x));
      if (x_to > x_from) cv::rectangle(image, {x_from, y - half}, {x_to - 1, y + half}, kLedgerColours[p], cv::FILLED);
      from = to;
    }
    char value[32];
    std::snprintf(value, sizeof value, "%.3f", bars[i].cmt.positive);
    draw_text(image, value, {static_cast<int>(std::lround(area.to_pixel(from, 0.0).x)) + static_cast<int>(8 * k), y},
              text, kFigureInk, Align::kLeft, 1, true);
  }
  if (std::isfinite(o.reference)) {
    const int x = static_cast<int>(std::lround(area.to_pixel(o.reference, 0.0).x));
    for (int y = area.rect.y; y < area.rect.y + area.rect.height; y += 12) {
      cv::line(image, {x, y}, {x, std::min(y + 6, area.rect.y + area.rect.height)}, kFigureInk, 1);
    }
    draw_text(image, o.reference_label, {x, area.rect.y - static_cast<int>(8 * k)}, text, kFigureInk, Align::kCentre);
  }
  // The legend: the parts in order, under the axis.
  static const char* const names[] = {"ground at the heels", "ground at the toes", "motors braking", "limit stops",
                                      "the rest (the walker's energy)"};
  const int box = static_cast<int>(16 * k), gap = static_cast<int>(30 * k), pad = static_cast<int>(6 * k);
  int legend_width = -gap;
  for (const char* name : names) legend_width += box + pad + text_width(name, text) + gap;
  int x = std::max(0, (size.width - legend_width) / 2);  // centred under the figure
  const int legend_y = size.height - static_cast<int>(28 * k);
  for (std::size_t p = 0; p < kLedgerColours.size(); ++p) {
    cv::rectangle(image, {x, legend_y - box / 2}, {x + box, legend_y + box / 2}, kLedgerColours[p], cv::FILLED);
    draw_text(image, names[p], {x + box + pad, legend_y}, text, kFigureInk, Align::kLeft, 1, true);
    x += box + pad + text_width(names[p], text) + gap;
  }
  if (area_out) *area_out = area;
  return image;
}

cv::Mat transitions_figure(const std::vector<analysis::Transition>& steps, const biped2d::Params& params,
                           const TransitionsFigureOptions& o, PlotArea* area) {
  // The desktop chart's colours (BGR): green before the strike, orange after, grey the ground.
  const cv::Scalar before{119, 158, 27}, after{2, 95, 217}, ground{60, 60, 60};
  PlotSeries push_before{{}, {}, before, 3, "trailing ankle W+ before the strike", {}, {}, {}};
  PlotSeries push_after{{}, {}, after, 3, "trailing ankle W+ after the strike", {}, {}, {}};
  PlotSeries loss{{}, {}, ground, 3, "lost in the strike (ground, strike to toe-off)", {}, {}, {}};
  PlotSeries point_mass{{}, {}, {179, 112, 117}, 2, "a point mass arriving so: 1/2 m u^2", {}, {}, {}};
  PlotSeries model_loss{{}, {}, {150, 150, 150}, 1, "simplest walker: strike loss 1/2 m v^2 sin^2 2a", {}, {}, {}};
  PlotSeries model_push{{}, {}, {150, 200, 110}, 1, "simplest walker: push-off before it 1/2 m v^2 tan^2 a", {}, {}, {}};
  // Its v is where the model's point mass meets the ground; the walker's centre of mass arrives
  // faster than it walks (analysis::simplest_walker_work_at_strike), so the figure at that speed too.
  PlotSeries model_loss_at_strike{{}, {}, {150, 150, 150}, 1, "... its strike loss at the strike's speed", {}, {}, {}};
  model_loss_at_strike.dashed = true;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const analysis::Transition& t = steps[i];
    const analysis::SimplestWalkerWork model = analysis::simplest_walker_work(t, params);
    const analysis::SimplestWalkerWork model_at_strike = analysis::simplest_walker_work_at_strike(t, params);
    const double number = static_cast<double>(i + 1);
    const std::pair<PlotSeries*, double> points[] = {{&push_before, t.stance_ankle_work_before_strike},
                                                     {&push_after, t.stance_ankle_work_after_strike},
                                                     {&loss, -t.ground_work_double_support},
                                                     {&point_mass, t.point_mass_strike_loss(params.total_mass())},
                                                     {&model_loss, model.heel_strike_first},
                                                     {&model_push, model.pre_emptive_push_off},
                                                     {&model_loss_at_strike, model_at_strike.heel_strike_first}};
    for (const auto& [series, joules] : points) {
      series->x.push_back(number);
      series->y.push_back(joules);
    }
  }
  LinePlot plot;
  char text[200];
  if (steps.empty()) {
    std::snprintf(text, sizeof text, "Step to step: no whole step");
  } else {
    const analysis::TransitionSummary m = analysis::summarise(steps, params);
    std::snprintf(text, sizeof text,
                  "Step to step, %zu steps: Cmt %.3f, simplest walker %.3f to %.3f (%.3f to %.3f at the strike's speed)",
                  steps.size(), m.cmt, m.simplest.pre_emptive_push_off, m.simplest.heel_strike_first,
                  m.simplest_at_strike.pre_emptive_push_off, m.simplest_at_strike.heel_strike_first);
  }
  plot.title = o.title.empty() ? text : o.title;
  plot.x_label = "step";
  plot.y_label = "work [J]";
  plot.legend = Corner::kTopRight;
  plot.series = {push_after, push_before, loss, point_mass, model_loss, model_loss_at_strike, model_push};
  plot.x_min = 0.5;
  plot.x_max = std::max<double>(2.0, static_cast<double>(steps.size())) + 0.5;
  plot.y_min = 0.0;
  double top = 10.0;
  for (const PlotSeries& series : plot.series)
    for (const double y : series.y) {
      plot.y_min = std::min(*plot.y_min, y);
      top = std::max(top, y);
    }
  plot.y_max = 1.85 * top;  // room for the seven-line legend above the data
  cv::Mat image(o.size, CV_8UC3);
  const PlotArea drawn = draw_line_plot(plot, image);
  if (area) *area = drawn;
  return image;
}

cv::Mat density_figure(const std::vector<analysis::DensityMap>& maps, const DensityFigureOptions& o,
                       std::vector<PlotArea>* areas) {
  cv::Mat image(o.size, CV_8UC3, kFigurePaper);
  if (areas) areas->clear();
  const int n = static_cast<int>(maps.size());
  if (n == 0) return image;
  const double k = std::min(o.size.width / 1600.0, o.size.height / 800.0);
  const double tick_scale = 0.5 * k, label_scale = 0.6 * k;
  const int columns = n <= 4 ? n : (n + 1) / 2;
  const int rows = (n + columns - 1) / columns;
  const int top = static_cast<int>(60 * k);
  const int cell_w = o.size.width / columns, cell_h = (o.size.height - top) / rows;
  const int left = static_cast<int>(75 * k), right = static_cast<int>(15 * k);
  const int head = static_cast<int>(34 * k), foot = static_cast<int>(60 * k);

  std::string title = o.title;
  if (title.empty()) {
    char t[160];
    std::snprintf(
        t, sizeof t,
        "Joint angles over %d strides (each time slice normalised to its most frequent angle)",
        maps.front().strides);
    title = t;
  }
  draw_text(image, title, {o.size.width / 2, static_cast<int>(38 * k)}, 0.75 * k, kFigureInk,
            Align::kCentre, std::max(1, static_cast<int>(std::lround(k))));

  for (int m = 0; m < n; ++m) {
    const analysis::DensityMap& map = maps[m];
    const int cx = (m % columns) * cell_w, cy = top + (m / columns) * cell_h;
    PlotArea area;
    area.rect = cv::Rect(cx + left, cy + head, cell_w - left - right, cell_h - head - foot);
    area.x_min = 0.0;
    area.x_max = 100.0;
    area.y_min = map.value_min * kDegrees;
    area.y_max = map.value_max * kDegrees;

    // Cells to an 8-bit image, highest value row at the top, brightness density^gamma.
    cv::Mat cells(map.value_bins, map.phase_bins, CV_8UC1);
    for (int b = 0; b < map.value_bins; ++b)
      for (int j = 0; j < map.phase_bins; ++j)
        cells.at<unsigned char>(map.value_bins - 1 - b, j) = static_cast<unsigned char>(
            std::lround(255.0 * std::pow(std::clamp(map.at(b, j), 0.0, 1.0), o.gamma)));
    cv::Mat scaled, colour;
    cv::resize(cells, scaled, area.rect.size(), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(scaled, colour, cv::COLOR_GRAY2BGR);
    colour.copyTo(image(area.rect));

    draw_axes(image, area, nice_ticks(0.0, 100.0, 4), nice_ticks(area.y_min, area.y_max, 5),
              tick_scale, false);
    draw_text(image, map.name, {area.rect.x + area.rect.width / 2, cy + static_cast<int>(24 * k)},
              label_scale, kFigureInk, Align::kCentre, std::max(1, static_cast<int>(std::lround(k))));
    draw_text(image, "stride [%]",
              {area.rect.x + area.rect.width / 2, cy + cell_h - static_cast<int>(10 * k)},
              tick_scale, kFigureInk, Align::kCentre);
    draw_vertical_text(image, "angle [deg]",
                       {cx + static_cast<int>(16 * k), area.rect.y + area.rect.height / 2},
                       tick_scale, kFigureInk);
    if (areas) areas->push_back(area);
  }

  // A spare panel slot holds the brightness scale and what a stride is.
  if (n < rows * columns) {
    const int cx = (n % columns) * cell_w, cy = top + (n / columns) * cell_h;
    const cv::Rect bar(cx + left, cy + head + static_cast<int>(20 * k), cell_w - left - right,
                       static_cast<int>(24 * k));
    for (int x = 0; x < bar.width; ++x) {
      const int g = static_cast<int>(
          std::lround(255.0 * std::pow(x / std::max(1.0, bar.width - 1.0), o.gamma)));
      cv::line(image, {bar.x + x, bar.y}, {bar.x + x, bar.y + bar.height - 1}, cv::Scalar(g, g, g),
               1);
    }
    cv::rectangle(image, bar, kFigureInk, 1);
    const int below = bar.y + bar.height + static_cast<int>(22 * k),
              line = static_cast<int>(24 * k);
    draw_text(image, "frequency within each time slice", {bar.x, bar.y - static_cast<int>(12 * k)},
              tick_scale, kFigureInk);
    draw_text(image, "never", {bar.x, below}, tick_scale, kFigureInk);
    draw_text(image, "most often", {bar.x + bar.width, below}, tick_scale, kFigureInk, Align::kRight);
    const char* notes[] = {"A stride runs from a heel strike", "to the other foot's heel strike;",
                           "stance is the leg that struck first."};
    int y = below + 2 * line;
    for (const char* note : notes) {
      draw_text(image, note, {bar.x, y}, tick_scale, kFigureInk);
      y += line;
    }
  }
  return image;
}

cv::Scalar survival_colour(double v) {
  v = std::clamp(v, 0.0, 1.0);
  const cv::Scalar lo(252, 250, 247), hi(115, 50, 8);  // near white to dark blue
  return lo + (hi - lo) * v;
}

cv::Mat survival_figure(const analysis::SurvivalTable& t, const std::string& title,
                        double rsil_threshold) {
  const int rows = t.rows(), columns = t.columns();
  const int label_w = 250, cell_w = 120, cell_h = 36, top = 120, bottom = 130, margin = 30;
  const cv::Size size(margin + label_w + columns * cell_w + margin, top + rows * cell_h + bottom);
  cv::Mat image(size, CV_8UC3, kFigurePaper);
  const cv::Scalar fixed_frame(40, 40, 40), rsil_frame(0, 140, 255);

  // One controller's figure is its network's links, kept or pruned: no fractions, no RSIL.
  const bool one = t.controllers == 1;
  std::string heading = title;
  if (heading.empty()) {
    heading = one ? "The controller's links: kept or pruned" : "Connections remaining after pruning";
    if (t.controllers > 1) heading += " (" + std::to_string(t.controllers) + " runs)";
  }
  draw_text(image, heading, {size.width / 2, 40}, 0.8, kFigureInk, Align::kCentre, 2);

  const int x0 = margin + label_w, y0 = top;
  // Column headers: network number and name, as Table 3's "Net 1 (upper-body)".
  for (int n = 0; n < columns; ++n) {
    const int cx = x0 + n * cell_w + cell_w / 2;
    draw_text(image, "net " + std::to_string(n + 1), {cx, y0 - 42}, 0.55, kFigureInk, Align::kCentre, 1);
    draw_text(image, readable(t.networks[n]), {cx, y0 - 16}, 0.5, kFigureInk, Align::kCentre);
  }
  char text[32];
  for (int i = 0; i < rows; ++i) {
    const int y = y0 + i * cell_h;
    draw_text(image, readable(t.inputs[i]), {x0 - 12, y + cell_h / 2}, 0.55, kFigureInk, Align::kRight, 1,
              true);
    for (int n = 0; n < columns; ++n) {
      const double v = t.at(i, n);
      const cv::Rect cell(x0 + n * cell_w, y, cell_w, cell_h);
      cv::rectangle(image, cell, survival_colour(v), cv::FILLED);
      if (one)
        std::snprintf(text, sizeof text, "%s", v > 0.5 ? "kept" : "pruned");
      else
        std::snprintf(text, sizeof text, "%.2f", v);
      const bool fixed = t.is_fixed(i, n);
      const cv::Scalar ink = v > 0.55 ? kFigurePaper : kFigureInk;
      draw_text(image, text, {cell.x + cell_w / 2, cell.y + cell_h / 2}, 0.55, ink, Align::kCentre,
                fixed ? 2 : 1, true);
    }
  }
  // Frames over the cells: thin grid, then the fixed and RSIL marks.
  for (int i = 0; i <= rows; ++i)
    cv::line(image, {x0, y0 + i * cell_h}, {x0 + columns * cell_w, y0 + i * cell_h},
             cv::Scalar(215, 215, 215), 1);
  for (int n = 0; n <= columns; ++n)
    cv::line(image, {x0 + n * cell_w, y0}, {x0 + n * cell_w, y0 + rows * cell_h},
             cv::Scalar(215, 215, 215), 1);
  for (int i = 0; i < rows; ++i)
    for (int n = 0; n < columns; ++n) {
      const cv::Rect cell(x0 + n * cell_w + 2, y0 + i * cell_h + 2, cell_w - 4, cell_h - 4);
      if (t.is_fixed(i, n))
        cv::rectangle(image, cell, fixed_frame, 2);
      else if (!one && t.at(i, n) >= rsil_threshold - 1e-9)
        cv::rectangle(image, cell, rsil_frame, 3);
    }
  cv::rectangle(image, cv::Rect(x0, y0, columns * cell_w, rows * cell_h), kFigureInk, 1);

  // Legend: the colour scale and what the frames mean.
  const int ly = y0 + rows * cell_h + 40;
  const int bar_w = 300, bar_h = 16;
  if (one) {
    const int sw = 36;
    cv::rectangle(image, cv::Rect(x0, ly - 4, sw, 22), survival_colour(1.0), cv::FILLED);
    draw_text(image, "kept", {x0 + sw + 10, ly + 7}, 0.5, kFigureInk, Align::kLeft, 1, true);
    cv::rectangle(image, cv::Rect(x0 + 130, ly - 4, sw, 22), survival_colour(0.0), cv::FILLED);
    cv::rectangle(image, cv::Rect(x0 + 130, ly - 4, sw, 22), kFigureInk, 1);
    draw_text(image, "pruned", {x0 + 130 + sw + 10, ly + 7}, 0.5, kFigureInk, Align::kLeft, 1, true);
    cv::rectangle(image, cv::Rect(x0 + 280, ly - 4, sw, 22), fixed_frame, 2);
    draw_text(image, "local or bias: never pruned", {x0 + 280 + sw + 10, ly + 7}, 0.5, kFigureInk,
              Align::kLeft, 1, true);
    return image;
  }
  for (int x = 0; x < bar_w; ++x)
    cv::line(image, {x0 + x, ly}, {x0 + x, ly + bar_h}, survival_colour(x / (bar_w - 1.0)), 1);
  cv::rectangle(image, cv::Rect(x0, ly, bar_w, bar_h), kFigureInk, 1);
  draw_text(image, "0", {x0, ly + bar_h + 20}, 0.5, kFigureInk, Align::kCentre);
  draw_text(image, "0.5", {x0 + bar_w / 2, ly + bar_h + 20}, 0.5, kFigureInk, Align::kCentre);
  draw_text(image, "1", {x0 + bar_w, ly + bar_h + 20}, 0.5, kFigureInk, Align::kCentre);
  draw_text(image, "fraction of runs keeping the link", {x0 - 12, ly + bar_h / 2}, 0.5, kFigureInk,
            Align::kRight, 1, true);
  const int kx = x0 + bar_w + 40;
  cv::rectangle(image, cv::Rect(kx, ly - 4, 36, 22), fixed_frame, 2);
  draw_text(image, "local or bias: never pruned", {kx + 46, ly + 7}, 0.5, kFigureInk, Align::kLeft, 1,
            true);
  cv::rectangle(image, cv::Rect(kx, ly + 30, 36, 22), rsil_frame, 3);
  std::snprintf(text, sizeof text, "%.0f", 100.0 * rsil_threshold);
  draw_text(image, std::string("kept in >= ") + text + " % of runs (RSIL)", {kx + 46, ly + 41}, 0.5,
            kFigureInk, Align::kLeft, 1, true);
  return image;
}

}  // namespace walklab::render
