#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/curves.h"

namespace scout::report {

/// One strategy's points in a scatter plot.
struct ScatterSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
};

/// Labels of a figure.
struct Labels {
  std::string title;
  std::string x;
  std::string y;
};

/// Grouped bars: values[s][g] is series s (a strategy) in group g (an environment); none draws no
/// bar and writes "none" at its foot.
struct BarData {
  std::vector<std::string> groups;
  std::vector<std::string> series;
  std::vector<std::vector<std::optional<double>>> values;
  /// printf format of the value printed above each bar, e.g. "%.0f".
  std::string value_format = "%.2g";
};

/// One strategy's line in a parameter plot: a mean at each x with its interval (none: no bar).
struct LineSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<std::optional<std::pair<double, double>>> interval;
};

/// Draws each series as markers joined by lines, with vertical interval bars, to `stem`.svg and
/// `stem`.png (a criterion against a swept parameter). With `log_x` the x axis is logarithmic
/// (every x must then be > 0).
void line_plot(const std::string& stem, const Labels& labels, const std::vector<LineSeries>& series,
               bool log_x);

/// Draws a scatter plot (thesis Figs. 5.6–5.9) to `stem`.svg and `stem`.png, each written to a
/// temporary name and renamed. Axes span [0, 1] widened to the data. Throws std::runtime_error
/// when PLplot fails.
void scatter_plot(const std::string& stem, const Labels& labels,
                  const std::vector<ScatterSeries>& series);

/// Draws a grouped bar chart (thesis Figs. 5.4, 5.5) to `stem`.svg and `stem`.png.
void bar_chart(const std::string& stem, const Labels& labels, const BarData& data);

/// Draws curves with translucent bands (coverage against time, survival curves) to `stem`.svg and
/// `stem`.png: x from 0 to the largest x, y over [0, 1]; one colour and line style per curve.
void band_plot(const std::string& stem, const Labels& labels, const std::vector<BandCurve>& curves);

}  // namespace scout::report
