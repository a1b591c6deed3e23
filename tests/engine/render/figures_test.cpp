// The paper's figures: curves and maps are drawn where the data says.
#include "render/figures.hpp"
#include "support/image_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walklab::render {
namespace {

using test::colour_distance;
using test::pixel_at;

bool is_background(const cv::Vec3b& c) {
  return c[0] >= 220 && c[1] >= 220 && c[2] >= 220;
}

TEST(NiceTicks, AreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(0.0, 3000.0, 6),
            (std::vector<double>{0, 500, 1000, 1500, 2000, 2500, 3000}));
  const auto r = nice_range(0.3, 27.4, 6);
  EXPECT_EQ(r.first, 0.0);
  EXPECT_EQ(r.second, 30.0);
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(1500.0, 500.0), "1500");
  for (double t : nice_ticks(-0.6, 0.6, 5)) EXPECT_NE(tick_label(t, 0.2), "-0.0");
}

// A known log: best = 10 + g, population mean = g / 2, over 40 generations.
analysis::RunLog known_log(double offset = 0.0) {
  analysis::RunLog log;
  for (int g = 0; g < 40; ++g) log.rows.push_back({g, 10.0 + g + offset, 0.5 * g + offset});
  return log;
}

TEST(FitnessFigure, CurvesAreWhereTheDataSays) {
  const analysis::FitnessCurves curves = analysis::summarise_runs({known_log()});
  PlotArea area;
  const cv::Mat image = fitness_figure(curves, {}, &area);
  ASSERT_EQ(image.size(), cv::Size(1200, 700));
  EXPECT_EQ(area.x_min, 0.0);
  EXPECT_EQ(area.x_max, 39.0);
  EXPECT_EQ(area.y_min, 0.0);
  EXPECT_GE(area.y_max, 49.0);
  // Sample generations away from the legend (bottom right) and the frame.
  for (int g = 2; g <= 24; g += 2) {
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(g, 10.0 + g)), kBestColour), 60)
        << "best at " << g;
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(g, 0.5 * g)), kMeanColour), 60)
        << "mean at " << g;
    // Between and above the curves: nothing drawn (white or a light grid line).
    EXPECT_TRUE(is_background(pixel_at(image, area.to_pixel(g, 0.5 * (10.0 + 1.5 * g))))) << g;
    EXPECT_TRUE(is_background(pixel_at(image, area.to_pixel(g + 0.5, 15.0 + g + 0.5)))) << g;
  }
}

TEST(FitnessFigure, SeveralRunsShadeTheSdBand) {
  // Two runs 2 m apart: mean 1 m above the lower, sd √2.
  const analysis::FitnessCurves curves = analysis::summarise_runs({known_log(0.0), known_log(2.0)});
  ASSERT_NEAR(curves.best_sd[5], std::sqrt(2.0), 1e-12);
  PlotArea area;
  const cv::Mat image = fitness_figure(curves, {}, &area);
  for (int g = 4; g <= 20; g += 4) {
    const double best = 11.0 + g;
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(g, best)), kBestColour), 60);
    // Inside the band: tinted, neither white nor the line colour.
    const cv::Vec3b inside = pixel_at(image, area.to_pixel(g, best + 0.7));
    EXPECT_FALSE(is_background(inside) && inside[0] == 255 && inside[1] == 255 && inside[2] == 255);
    EXPECT_GT(colour_distance(inside, kBestColour), 150);
    EXPECT_GT(inside[0], inside[2]);  // blue tint of the best curve
    // The band's edge lines at ± sd.
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(g, best + std::sqrt(2.0))), kBestColour),
              120);
  }
}

// A run along a roughness schedule: the terrain's roughness on a right axis from 0, in grey,
// under the curves; a run on one terrain roughness keeps the narrow right margin.
TEST(FitnessFigure, RoughnessScheduleGetsARightAxis) {
  analysis::RunLog ramp = known_log();
  for (auto& row : ramp.rows) row.roughness = row.generation / 39.0;
  const analysis::FitnessCurves curves = analysis::summarise_runs({ramp});
  ASSERT_TRUE(roughness_varies(curves));
  PlotArea area;
  const cv::Mat image = fitness_figure(curves, {}, &area);
  EXPECT_EQ(area.rect.x + area.rect.width, 1200 - 100);
  for (int g = 4; g <= 24; g += 4) {
    const double r = g / 39.0;  // right axis 0 to 1 over the data area's height
    const cv::Point2d p{area.to_pixel(g, 0.0).x, area.rect.y + area.rect.height * (1.0 - r)};
    EXPECT_LT(colour_distance(pixel_at(image, p), kRoughnessColour), 60) << "roughness at " << g;
  }
  analysis::RunLog flat = known_log();
  for (auto& row : flat.rows) row.roughness = 1.0;
  const analysis::FitnessCurves flat_curves = analysis::summarise_runs({flat});
  EXPECT_FALSE(roughness_varies(flat_curves));
  fitness_figure(flat_curves, {}, &area);
  EXPECT_EQ(area.rect.x + area.rect.width, 1200 - 30);
}

TEST(FitnessFigure, PhasesAreMarkedWhereTheyBegin) {
  const analysis::StitchedCurves s =
      analysis::stitch_phases({{"LPD", {known_log()}, 1.0 / 3.0}, {"FIL", {known_log(5.0)}, 1.0}});
  FitnessFigureOptions options;
  options.phases = s.phases;
  PlotArea area;
  const cv::Mat image = fitness_figure(s.curves, options, &area);
  EXPECT_EQ(area.x_max, 79.0);
  // A dashed grey line at generation 40 (FIL's start): some of its pixels are grey, not white.
  int grey = 0;
  const int x = static_cast<int>(std::lround(area.to_pixel(40.0, 0.0).x));
  for (int y = area.rect.y + area.rect.height / 2; y < area.rect.y + area.rect.height - 5; ++y) {
    const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
    if (c[0] < 200 && std::abs(c[0] - c[2]) < 20) ++grey;
  }
  EXPECT_GT(grey, 10);
  // No such line inside a phase: the same column test at generation 60 finds none.
  int grey_inside = 0;
  const int x_inside = static_cast<int>(std::lround(area.to_pixel(60.0, 0.0).x));
  for (int y = area.rect.y + area.rect.height / 2; y < area.rect.y + area.rect.height - 5; ++y) {
    const cv::Vec3b c = image.at<cv::Vec3b>(y, x_inside);
    if (c[0] < 200 && std::abs(c[0] - c[2]) < 20) ++grey_inside;
  }
  EXPECT_LT(grey_inside, 3);
  // The LPD phase is drawn at a third: its best at generation 20 is (10 + 20) / 3.
  EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(20.0, 10.0)), kBestColour), 60);
}

// A short last phase's label stays inside the plot, and two close labels do not overprint.
TEST(FitnessFigure, PhaseLabelsStayInsideAndApart) {
  analysis::RunLog one = known_log();
  one.rows.resize(1);
  const analysis::StitchedCurves s = analysis::stitch_phases(
      {{"FIL", {known_log()}, 1.0}, {"a long phase name", {one}, 1.0}, {"another long name", {one}, 1.0}});
  FitnessFigureOptions options;
  options.phases = s.phases;
  PlotArea area;
  const cv::Mat image = fitness_figure(s.curves, options, &area);
  const int right = area.rect.x + area.rect.width;
  int ink_beyond = 0;
  for (int y = area.rect.y; y < area.rect.y + 80; ++y)
    for (int x = right + 4; x < image.cols; ++x)  // past the frame and a phase line on it
      if (!is_background(image.at<cv::Vec3b>(y, x))) ++ink_beyond;
  EXPECT_EQ(ink_beyond, 0);
  // Each label on its own line: ink in two separate bands of rows near the top right.
  std::vector<int> inked_rows;
  for (int y = area.rect.y + 2; y < area.rect.y + 80; ++y) {
    bool ink = false;
    for (int x = right - 250; x < right - 4 && !ink; ++x) ink = image.at<cv::Vec3b>(y, x)[0] < 100;
    if (ink) inked_rows.push_back(y);
  }
  ASSERT_FALSE(inked_rows.empty());
  int bands = 1;
  for (std::size_t i = 1; i < inked_rows.size(); ++i)
    if (inked_rows[i] > inked_rows[i - 1] + 1) ++bands;
  EXPECT_GE(bands, 2);
}

TEST(DensityFigure, BrightWhereTheWalkerWasDarkElsewhere) {
  // Every stride holds variable 0 at 0.2 rad for the first half and -0.2 rad after.
  std::vector<analysis::Stride> strides(10);
  for (analysis::Stride& s : strides) {
    s.duration = 0.5;
    s.phase = {0.0, 0.499, 0.501, 1.0};
    analysis::KinematicValues up{}, down{};
    up[0] = 0.2;
    down[0] = -0.2;
    s.values = {up, up, down, down};
  }
  analysis::DensityOptions o;
  o.range = std::make_pair(-0.4, 0.4);
  const std::vector<analysis::DensityMap> maps = analysis::density_maps(strides, o);
  std::vector<PlotArea> areas;
  const cv::Mat image = density_figure(maps, {}, &areas);
  ASSERT_EQ(areas.size(), 7u);
  const PlotArea& a = areas[0];
  EXPECT_NEAR(a.y_max, 0.4 * 180.0 / M_PI, 1e-9);
  const double deg = 0.2 * 180.0 / M_PI;
  for (double p : {10.0, 30.0, 45.0}) {
    EXPECT_GT(pixel_at(image, a.to_pixel(p, deg))[0], 240) << p;
    EXPECT_LT(pixel_at(image, a.to_pixel(p, -deg))[0], 15) << p;
  }
  for (double p : {60.0, 80.0, 95.0}) {
    EXPECT_GT(pixel_at(image, a.to_pixel(p, -deg))[0], 240) << p;
    EXPECT_LT(pixel_at(image, a.to_pixel(p, deg))[0], 15) << p;
  }
}

// Three known steps: each series' points where its joules say, in its colour.
TEST(TransitionsFigure, EachStepsWorkIsWhereTheDataSays) {
  std::vector<analysis::Transition> steps(3);
  for (int i = 0; i < 3; ++i) {
    analysis::Transition& t = steps[static_cast<std::size_t>(i)];
    t.start_time = i * 0.6;
    t.toe_off_time = t.start_time + 0.6;
    t.com_advance = 0.8;
    t.half_inter_leg_angle = 0.45;
    t.stance_ankle_work_before_strike = 10.0 + 10.0 * i;  // 10, 20, 30
    t.stance_ankle_work_after_strike = 90.0;
    t.ground_work_double_support = -60.0;
    t.com_velocity_at_strike = {1.9, -0.4};  // faster than the step's 1.33 m/s
  }
  const biped2d::Params params;
  PlotArea area;
  const cv::Mat image = transitions_figure(steps, params, {}, &area);
  ASSERT_EQ(image.size(), cv::Size(1200, 700));
  EXPECT_EQ(area.x_min, 0.5);
  EXPECT_EQ(area.x_max, 3.5);
  const cv::Scalar green{119, 158, 27}, orange{2, 95, 217}, grey{60, 60, 60};
  for (int i = 0; i < 3; ++i) {
    const double x = i + 1.0;
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(x, 10.0 + 10.0 * i)), green), 60) << i;
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(x, 60.0)), grey), 60) << i;
  }
  EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(1.5, 90.0)), orange), 60);
  // Nothing between the after-strike line and the loss's away from the references.
  const double strike_loss = analysis::simplest_walker_work(steps[0], params).heel_strike_first;
  const double strike_loss_at_strike = analysis::simplest_walker_work_at_strike(steps[0], params).heel_strike_first;
  ASSERT_GT(strike_loss_at_strike, strike_loss + 20.0);
  for (const double y : {70.0, 105.0}) {
    if (std::abs(y - strike_loss) > 8.0 && std::abs(y - strike_loss_at_strike) > 8.0) {
      EXPECT_TRUE(is_background(pixel_at(image, area.to_pixel(1.5, y)))) << y;
    }
  }
  // The strike loss at the strike's speed: a dashed grey line at its joules, not 15 J off it.
  const auto grey_pixels_along = [&](double joules) {
    const cv::Point from = area.to_pixel(1.2, joules), to = area.to_pixel(2.8, joules);
    int grey_count = 0;
    for (int x = from.x; x <= to.x; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        if (colour_distance(pixel_at(image, cv::Point2d(x, from.y + dy)), cv::Scalar{150, 150, 150}) < 40) {
          ++grey_count;
          break;
        }
    return static_cast<double>(grey_count) / (to.x - from.x + 1);
  };
  EXPECT_GT(grey_pixels_along(strike_loss_at_strike), 0.3);
  EXPECT_LT(grey_pixels_along(strike_loss_at_strike), 0.85);  // dashed: gaps a solid line would not have
  EXPECT_LT(grey_pixels_along(strike_loss_at_strike + 15.0), 0.05);
  EXPECT_LT(grey_pixels_along(strike_loss_at_strike - 15.0), 0.05);
}

TEST(LedgerFigure, EachPartIsAsLongAsItsShare) {
  // Two walkers: the first's Cmt 0.10 is 0.04 at the heels, 0.01 at the toes, 0.03 braking, 0.01
  // in the limits and 0.01 kept; the second loses 0.16 at the heels alone.
  trial::WorkDestination first;
  first.positive = 0.10;
  first.ground_heels = 0.04;
  first.ground_toes = 0.01;
  first.motors_braking = 0.03;
  first.limits = 0.01;
  trial::WorkDestination second;
  second.positive = 0.16;
  second.ground_heels = 0.16;
  LedgerFigureOptions options;
  options.reference = 0.044;
  options.reference_label = "paper";
  PlotArea area;
  const cv::Mat image = ledger_figure({{"first", first}, {"second", second}}, options, &area);
  ASSERT_EQ(image.cols, 1400);
  EXPECT_GE(area.x_max, 0.16);
  const double top = 1.5, bottom = 0.5;  // bar i at y = bars - i - 0.5
  // The middle of each part of the first bar has its colour, in order; past its end, paper.
  const double middles[] = {0.02, 0.045, 0.065, 0.085, 0.095};
  for (std::size_t p = 0; p < kLedgerColours.size(); ++p)
    EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(middles[p], top)), kLedgerColours[p]), 10) << p;
  EXPECT_TRUE(is_background(pixel_at(image, area.to_pixel(0.13, top))));
  // The second bar is heel all the way to 0.16, and nothing after it (its value written there).
  EXPECT_LT(colour_distance(pixel_at(image, area.to_pixel(0.15, bottom)), kLedgerColours[0]), 10);
  EXPECT_FALSE(colour_distance(pixel_at(image, area.to_pixel(0.15, top)), kLedgerColours[0]) < 10);
  EXPECT_TRUE(is_background(pixel_at(image, area.to_pixel(0.19, bottom))));

  // A walker whose every trial fell has no bar (not one of length 0 that reads as the cheapest),
  // and a short image still lays out its bars inside it.
  const cv::Mat fell = ledger_figure({{"first", first}, {"fell", second, 0}}, options, &area);
  for (const cv::Scalar& c : kLedgerColours)
    EXPECT_FALSE(colour_distance(pixel_at(fell, area.to_pixel(0.02, bottom - 0.25)), c) < 10);  // under its text
  EXPECT_LT(colour_distance(pixel_at(fell, area.to_pixel(0.02, top - 0.25)), kLedgerColours[0]), 10);  // the other's bar
  options.size = {1400, 200};
  const cv::Mat small = ledger_figure({{"first", first}, {"second", second}}, options, &area);
  EXPECT_EQ(small.size(), cv::Size(1400, 200));
  EXPECT_GT(area.rect.height, 20);
  EXPECT_LE(area.rect.y + area.rect.height, 200);
  EXPECT_LT(colour_distance(pixel_at(small, area.to_pixel(0.15, bottom)), kLedgerColours[0]), 10);
}

// A walker that falls everywhere has no cost to plot: the cost panel has only its target line,
// and still a range around it to draw on.
TEST(RoughnessFigure, NoCostAnywhereStillDraws) {
  analysis::RoughnessCurve walker{"walker", {}};
  for (const double r : {0.0, 1.0}) {
    analysis::RoughnessPoint p{r, {}};
    p.summary.trials = p.summary.falls = 10;
    p.summary.fall_percent = 100.0;
    walker.points.push_back(p);
  }
  std::vector<PlotArea> areas;
  RoughnessFigureOptions options;
  options.cmt_target = 0.06;
  const cv::Mat image = roughness_figure({walker}, options, &areas);
  ASSERT_EQ(areas.size(), 2u);
  EXPECT_LT(areas[1].y_min, 0.06);
  EXPECT_GT(areas[1].y_max, 0.06);
  int drawn = 0;  // the target's dashed line, within a pixel of where it lies
  for (double x = 0.05; x < 0.95; x += 0.01)
    for (int dy = -1; dy <= 1; ++dy) drawn += !is_background(pixel_at(image, areas[1].to_pixel(x, 0.06) + cv::Point2d(0.0, dy)));
  EXPECT_GT(drawn, 20);
}

TEST(RoughnessFigure, FallsAndCostAreWhereTheDataSays) {
  // One walker: 10 %, 50 % and 100 % falls at roughness 0, 0.5 and 1, Cmt 0.1 and 0.2 where
  // some trials walked; at 1 every trial fell, so it has no cost.
  analysis::RoughnessCurve walker{"walker", {}};
  const double roughness[] = {0.0, 0.5, 1.0}, falls[] = {1, 5, 10}, cmt[] = {0.1, 0.2, 0.0};
  for (int i = 0; i < 3; ++i) {
    analysis::RoughnessPoint p{roughness[i], {}};
    p.summary.trials = 10;
    p.summary.falls = static_cast<int>(falls[i]);
    p.summary.fall_percent = 10.0 * falls[i];
    p.summary.cmt_mean = cmt[i];
    p.summary.cmt_trials = p.summary.walked();
    walker.points.push_back(p);
  }
  std::vector<PlotArea> areas;
  RoughnessFigureOptions options;
  options.falls_target = 15.0;
  options.cmt_target = 0.06;
  const cv::Mat image = roughness_figure({walker}, options, &areas);
  ASSERT_EQ(image.size(), cv::Size(1600, 650));
  ASSERT_EQ(areas.size(), 2u);
  EXPECT_LT(areas[0].rect.x + areas[0].rect.width, areas[1].rect.x);  // side by side
  EXPECT_GE(areas[0].y_max, 100.0);
  const cv::Scalar colour = roughness_curve_colour(0);
  // Along the falls line, halfway between the points: 30 % at 0.25, 75 % at 0.75.
  EXPECT_LT(colour_distance(pixel_at(image, areas[0].to_pixel(0.25, 30.0)), colour), 80);
  EXPECT_LT(colour_distance(pixel_at(image, areas[0].to_pixel(0.75, 75.0)), colour), 80);
  EXPECT_LT(colour_distance(pixel_at(image, areas[1].to_pixel(0.25, 0.15)), colour), 80);
  // Where every trial fell the cost has no point, and the line does not go on to one.
  EXPECT_TRUE(is_background(pixel_at(image, areas[1].to_pixel(0.75, 0.19))));
  EXPECT_TRUE(is_background(pixel_at(image, areas[1].to_pixel(0.95, 0.19))));
  EXPECT_TRUE(is_background(pixel_at(image, areas[1].to_pixel(0.75, 0.1))));
  // The targets, dashed grey: 15 % falls, Cmt 0.06; dashes, so grey along part of the way.
  for (int panel = 0; panel < 2; ++panel) {
    const PlotArea& a = areas[static_cast<std::size_t>(panel)];
    int grey = 0;
    for (int x = a.rect.x + a.rect.width / 2; x < a.rect.x + a.rect.width - 5; ++x) {
      const cv::Vec3b c = image.at<cv::Vec3b>(static_cast<int>(std::lround(a.to_pixel(0.0, panel ? 0.06 : 15.0).y)), x);
      grey += c[0] < 200 && std::abs(c[0] - c[2]) < 10 && std::abs(c[0] - c[1]) < 10;
    }
    EXPECT_GT(grey, a.rect.width / 10) << panel;
    EXPECT_LT(grey, a.rect.width / 2 - 5) << panel;  // not a solid line
  }
  // Without targets, nothing grey there.
  const cv::Mat bare = roughness_figure({walker}, {}, nullptr);
  int grey = 0;
  for (int x = areas[1].rect.x + areas[1].rect.width / 2; x < areas[1].rect.x + areas[1].rect.width - 5; ++x) {
    const cv::Vec3b c = bare.at<cv::Vec3b>(static_cast<int>(std::lround(areas[1].to_pixel(0.0, 0.06).y)), x);
    grey += c[0] < 200 && std::abs(c[0] - c[2]) < 10;
  }
  EXPECT_EQ(grey, 0);
}

TEST(LinePlot, AMissingValueBreaksTheLine) {
  // 1, 2, missing, 4, 5 along x: the line must not bridge x = 1 to 3.
  PlotSeries s{{0, 1, 2, 3, 4}, {1, 2, std::nan(""), 4, 5}, {200, 50, 50}, 3, "", {}, {}, {}};
  LinePlot plot;
  plot.series = {s};
  plot.y_min = 0.0;
  plot.y_max = 6.0;
  cv::Mat image(700, 1200, CV_8UC3);
  const PlotArea a = draw_line_plot(plot, image);
  EXPECT_LT(colour_distance(pixel_at(image, a.to_pixel(0.5, 1.5)), s.colour), 60);
  EXPECT_LT(colour_distance(pixel_at(image, a.to_pixel(3.5, 4.5)), s.colour), 60);
  EXPECT_TRUE(is_background(pixel_at(image, a.to_pixel(2.0, 3.0))));  // where the bridge would run
}

// A title wider than the image shrinks to fit: its ink stays clear of both edges.
TEST(LinePlot, ALongTitleStaysInsideTheImage) {
  LinePlot plot;
  plot.series = {PlotSeries{{0, 1}, {0, 1}, {200, 50, 50}, 3, "", {}, {}, {}}};
  plot.title = std::string(150, 'W');
  cv::Mat image(700, 1200, CV_8UC3);
  draw_line_plot(plot, image);
  int ink_left = image.cols, ink_right = -1;
  for (int y = 0; y < 55; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (!is_background(image.at<cv::Vec3b>(y, x))) ink_left = std::min(ink_left, x), ink_right = std::max(ink_right, x);
  ASSERT_GE(ink_right, 0) << "no title drawn";
  EXPECT_GE(ink_left, 5);
  EXPECT_LE(ink_right, image.cols - 6);
  EXPECT_GT(ink_right - ink_left, image.cols / 2);  // shrunk to fit, not to nothing
}

TEST(SurvivalFigure, CellColoursFollowTheValues) {
  analysis::SurvivalTable t;
  t.inputs = {"a", "b"};
  t.networks = {"n1", "n2", "n3"};
  t.values = {0.0, 0.5, 1.0, 0.25, 0.75, 0.1};
  t.fixed.assign(6, false);
  const cv::Mat image = survival_figure(t);
  ASSERT_FALSE(image.empty());
  // Each value's colour appears in the image (the cell backgrounds).
  for (double v : t.values) {
    const cv::Scalar c = survival_colour(v);
    cv::Mat mask;
    cv::inRange(image, c - cv::Scalar(1, 1, 1), c + cv::Scalar(1, 1, 1), mask);
    EXPECT_GT(cv::countNonZero(mask), 1500) << v;
  }
  EXPECT_GT(colour_distance(cv::Vec3b(255, 255, 255), survival_colour(1.0)), 300);
}

// One controller's figure is its links, kept or pruned: no RSIL frames (a fraction of one run
// says nothing of RSIL), while a table of several runs frames the links most of them kept.
TEST(SurvivalFigure, OneControllerShowsKeptAndPrunedWithoutRsilFrames) {
  analysis::SurvivalTable t;
  t.inputs = {"a", "b"};
  t.networks = {"n1", "n2"};
  t.values = {1.0, 0.0, 1.0, 1.0};
  t.fixed.assign(4, false);
  const auto rsil_pixels = [](const cv::Mat& image) {
    cv::Mat mask;
    cv::inRange(image, cv::Scalar(0, 139, 254), cv::Scalar(1, 141, 255), mask);
    return cv::countNonZero(mask);
  };
  t.controllers = 5;
  EXPECT_GT(rsil_pixels(survival_figure(t)), 500);
  t.controllers = 1;
  const cv::Mat one = survival_figure(t);
  EXPECT_EQ(rsil_pixels(one), 0);
  for (double v : {0.0, 1.0}) {
    const cv::Scalar c = survival_colour(v);
    cv::Mat mask;
    cv::inRange(one, c - cv::Scalar(1, 1, 1), c + cv::Scalar(1, 1, 1), mask);
    EXPECT_GT(cv::countNonZero(mask), 1500) << v;
  }
}

}  // namespace
}  // namespace walklab::render
