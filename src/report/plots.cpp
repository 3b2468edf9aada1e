#include "report/plots.h"

#include <plplot.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace scout::report {
namespace {

/// Okabe–Ito colours, distinguishable with the common colour-vision deficiencies; index 0 is
/// the white background and 1 the black of axes and text in PLplot's cmap0.
constexpr std::array<std::array<int, 3>, 8> kPalette = {{{0, 114, 178},
                                                         {230, 159, 0},
                                                         {0, 158, 115},
                                                         {213, 94, 0},
                                                         {204, 121, 167},
                                                         {86, 180, 233},
                                                         {240, 228, 66},
                                                         {90, 90, 90}}};
constexpr int kFirstSeriesColour = 2;
constexpr int kGridColour = kFirstSeriesColour + static_cast<int>(kPalette.size());
/// The series colours again, faint, for bands.
constexpr int kFirstBandColour = kGridColour + 1;
constexpr int kColourCount = kFirstBandColour + static_cast<int>(kPalette.size());
/// Marker glyphs per series, paired with the colours so that print in grey still separates them.
constexpr std::array<const char*, 8> kMarkers = {"●", "■", "▲", "◆", "▼", "★", "⬟", "✚"};

int series_colour(std::size_t i) {
  return kFirstSeriesColour + static_cast<int>(i % kPalette.size());
}

int band_colour(std::size_t i) {
  return kFirstBandColour + static_cast<int>(i % kPalette.size());
}

/// PLplot treats '#' as the start of an escape sequence: "##" is a literal '#'.
std::string plot_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

/// The first message PLplot reported through plabort during the current figure.
std::string& abort_message() {
  static std::string message;
  return message;
}

void on_abort(const char* message) {
  if (abort_message().empty()) abort_message() = message ? message : "PLplot error";
}

/// One PLplot stream drawing to a temporary file, renamed into place by finish(); series colours
/// get opacity `alpha`.
class Figure {
 public:
  Figure(const std::string& device, std::string path, double alpha) : path_(std::move(path)) {
    temp_ = path_ + ".tmp." + std::to_string(::getpid());
    abort_message().clear();
    plsabort(on_abort);
    PLINT stream = 0;
    plmkstrm(&stream);
    plsdev(device.c_str());
    plsfnam(temp_.c_str());
    plspage(0.0, 0.0, 1000, 700, 0, 0);
    plscmap0n(kColourCount);
    plscolbg(255, 255, 255);
    plscol0(1, 0, 0, 0);
    for (std::size_t i = 0; i < kPalette.size(); ++i) {
      plscol0a(series_colour(i), kPalette[i][0], kPalette[i][1], kPalette[i][2], alpha);
    }
    plscol0(kGridColour, 215, 215, 215);
    for (std::size_t i = 0; i < kPalette.size(); ++i) {
      plscol0a(band_colour(i), kPalette[i][0], kPalette[i][1], kPalette[i][2], 0.18);
    }
    plinit();
    plfontld(1);
    pladv(0);
  }
  ~Figure() {
    if (open_) plend1();
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  void finish() {
    plend1();
    open_ = false;
    if (!abort_message().empty())
      throw std::runtime_error("plotting " + path_ + ": " + abort_message());
    std::error_code ec;
    if (!std::filesystem::exists(temp_, ec) || std::filesystem::file_size(temp_, ec) == 0) {
      throw std::runtime_error("plotting " + path_ + ": PLplot wrote nothing");
    }
    std::filesystem::rename(temp_, path_, ec);
    if (ec)
      throw std::runtime_error("cannot rename " + temp_ + " to " + path_ + ": " + ec.message());
  }

 private:
  std::string path_;
  std::string temp_;
  bool open_ = true;
};

/// The viewport, window, light grid, box and labels shared by both kinds of figure.
void frame(const Labels& labels, double x0, double x1, double y0, double y1, const char* xopt) {
  plschr(0.0, 1.25);
  plvpor(0.14, 0.70, 0.14, 0.90);
  plwind(x0, x1, y0, y1);
  plcol0(kGridColour);
  plwidth(1.0);
  const bool log_x = std::string_view(xopt).find('l') != std::string_view::npos;
  plbox(xopt[0] == 'g' ? (log_x ? "gl" : "g") : "", 0.0, 0, "g", 0.0, 0);
  plcol0(1);
  plbox(xopt[0] == 'g' ? (log_x ? "bcnstl" : "bcnst") : "bc", 0.0, 0, "bcnstv", 0.0, 0);
  pllab(plot_text(labels.x).c_str(), plot_text(labels.y).c_str(), plot_text(labels.title).c_str());
}

/// How a legend entry shows its series.
enum class Key { symbol, box, line };

/// A legend of `names` outside the viewport on the right: symbols, colour boxes or lines.
void legend(const std::vector<std::string>& names, Key key) {
  const PLINT n = static_cast<PLINT>(names.size());
  if (n == 0) return;
  std::vector<PLINT> opt(n, key == Key::box    ? PL_LEGEND_COLOR_BOX
                            : key == Key::line ? PL_LEGEND_LINE
                                               : PL_LEGEND_SYMBOL);
  std::vector<PLINT> colours(n);
  std::vector<std::string> texts(n);
  std::vector<const char*> text_ptrs(n);
  std::vector<const char*> symbols(n);
  for (PLINT i = 0; i < n; ++i) {
    colours[i] = series_colour(i);
    texts[i] = plot_text(names[i]);
    text_ptrs[i] = texts[i].c_str();
    symbols[i] = kMarkers[i % kMarkers.size()];
  }
  std::vector<PLINT> text_colours(n, 1);
  std::vector<PLINT> patterns(n, 0);
  std::vector<PLFLT> box_scales(n, 0.8);
  std::vector<PLFLT> box_widths(n, 1.0);
  std::vector<PLINT> line_styles(n);
  for (PLINT i = 0; i < n; ++i) line_styles[i] = 1 + i % 8;
  std::vector<PLFLT> line_widths(n, 2.5);
  std::vector<PLFLT> symbol_scales(n, 1.0);
  std::vector<PLINT> symbol_numbers(n, 1);
  PLFLT width = 0.0;
  PLFLT height = 0.0;
  plschr(0.0, 1.1);
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.02, 0.0, 0.04, 0, 1, 1,
           0, 0, n, opt.data(), 1.0, 1.0, 2.0, 0.0, text_colours.data(), text_ptrs.data(),
           colours.data(), patterns.data(), box_scales.data(), box_widths.data(), colours.data(),
           line_styles.data(), line_widths.data(), colours.data(), symbol_scales.data(),
           symbol_numbers.data(), symbols.data());
}

/// [lo, hi] padded by 5 % on each side.
std::pair<double, double> padded(double lo, double hi) {
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

void draw_scatter(const std::string& device, const std::string& path, const Labels& labels,
                  const std::vector<ScatterSeries>& series) {
  std::vector<double> xs;
  std::vector<double> ys;
  for (const ScatterSeries& s : series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  // Completeness and accuracy lie in [0, 1]; zoom to the data but keep a readable span.
  double x_lo = 1.0, x_hi = 0.0, y_lo = 1.0, y_hi = 0.0;
  for (const double v : xs) x_lo = std::min(x_lo, v), x_hi = std::max(x_hi, v);
  for (const double v : ys) y_lo = std::min(y_lo, v), y_hi = std::max(y_hi, v);
  if (xs.empty()) x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;
  const auto widen = [](double& lo, double& hi) {
    if (hi - lo < 0.05) {
      const double mid = 0.5 * (lo + hi);
      lo = mid - 0.025;
      hi = mid + 0.025;
    }
  };
  widen(x_lo, x_hi);
  widen(y_lo, y_hi);
  const auto [x0, x1] = padded(x_lo, x_hi);
  const auto [y0, y1] = padded(y_lo, y_hi);
  Figure figure(device, path, 0.7);  // translucent: dense clouds show their density
  frame(labels, x0, x1, y0, y1, "g");
  plschr(0.0, 0.75);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const ScatterSeries& s = series[i];
    names.push_back(s.label);
    plcol0(series_colour(i));
    if (!s.x.empty()) {
      plstring(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data(),
               kMarkers[i % kMarkers.size()]);
    }
  }
  legend(names, Key::symbol);
  figure.finish();
}

void draw_bars(const std::string& device, const std::string& path, const Labels& labels,
               const BarData& data) {
  const std::size_t groups = data.groups.size();
  const std::size_t k = data.series.size();
  double top = 0.0;
  for (const auto& row : data.values) {
    for (const auto& v : row) {
      if (v) top = std::max(top, *v);
    }
  }
  if (top <= 0.0) top = 1.0;
  Figure figure(device, path, 1.0);
  frame(labels, 0.0, static_cast<double>(groups), 0.0, top * 1.15, "b");
  // Group labels under the axis, centred on each group.
  plschr(0.0, 1.1);
  for (std::size_t g = 0; g < groups; ++g) {
    const double centre = (static_cast<double>(g) + 0.5) / static_cast<double>(groups);
    plmtex("b", 1.6, centre, 0.5, plot_text(data.groups[g]).c_str());
  }
  const double slot = 0.8 / static_cast<double>(std::max<std::size_t>(k, 1));
  plschr(0.0, 0.8);
  for (std::size_t s = 0; s < k; ++s) {
    for (std::size_t g = 0; g < groups; ++g) {
      const double left = static_cast<double>(g) + 0.1 + slot * static_cast<double>(s);
      const double right = left + slot * 0.9;
      const double mid = 0.5 * (left + right);
      const std::optional<double> v = data.values[s][g];
      plcol0(1);
      if (!v) {
        plptex(mid, top * 0.015, 1.0, 0.0, 0.5, "none");
        continue;
      }
      PLFLT bx[4] = {left, right, right, left};
      PLFLT by[4] = {0.0, 0.0, *v, *v};
      plcol0(series_colour(s));
      plfill(4, bx, by);
      plcol0(1);
      PLFLT ox[5] = {left, right, right, left, left};
      PLFLT oy[5] = {0.0, 0.0, *v, *v, 0.0};
      plline(5, ox, oy);
      char text[64];
      std::snprintf(text, sizeof text, data.value_format.c_str(), *v);
      plptex(mid, *v + top * 0.03, 1.0, 0.0, 0.5, text);
    }
  }
  legend(data.series, Key::box);
  figure.finish();
}

void draw_bands(const std::string& device, const std::string& path, const Labels& labels,
                const std::vector<BandCurve>& curves) {
  double x_hi = 0.0;
  for (const BandCurve& c : curves) {
    for (const double x : c.x) x_hi = std::max(x_hi, x);
  }
  if (x_hi <= 0.0) x_hi = 1.0;
  Figure figure(device, path, 1.0);
  // A little room above 1 so that a curve at 1 is not hidden by the frame.
  frame(labels, 0.0, x_hi, 0.0, 1.03, "g");
  // Bands first, so that no band hides a curve.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const BandCurve& c = curves[i];
    if (c.x.size() < 2) continue;
    std::vector<PLFLT> px(c.x.begin(), c.x.end());
    std::vector<PLFLT> py;
    for (const double v : c.high) py.push_back(std::clamp(v, 0.0, 1.0));
    for (std::size_t k = c.x.size(); k-- > 0;) {
      px.push_back(c.x[k]);
      py.push_back(std::clamp(c.low[k], 0.0, 1.0));
    }
    plcol0(band_colour(i));
    plfill(static_cast<PLINT>(px.size()), px.data(), py.data());
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const BandCurve& c = curves[i];
    names.push_back(c.label);
    if (c.x.empty()) continue;
    plcol0(series_colour(i));
    pllsty(static_cast<PLINT>(1 + i % 8));
    plwidth(2.5);
    plline(static_cast<PLINT>(c.x.size()), c.x.data(), c.y.data());
  }
  pllsty(1);
  plwidth(1.0);
  legend(names, Key::line);
  figure.finish();
}

void draw_lines(const std::string& device, const std::string& path, const Labels& labels,
                const std::vector<LineSeries>& series, bool log_x) {
  const auto to_x = [log_x](double x) { return log_x ? std::log10(x) : x; };
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;
  bool any = false;
  for (const LineSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      double lo = s.y[i], hi = s.y[i];
      if (s.interval[i])
        lo = std::min(lo, s.interval[i]->first), hi = std::max(hi, s.interval[i]->second);
      const double x = to_x(s.x[i]);
      if (!any) x_lo = x_hi = x, y_lo = lo, y_hi = hi;
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, lo), y_hi = std::max(y_hi, hi);
      any = true;
    }
  }
  if (x_hi - x_lo <= 0.0) x_lo -= 0.5, x_hi += 0.5;
  if (y_hi - y_lo <= 1e-9)
    y_lo -= 0.5 * std::max(1e-3, std::fabs(y_lo)),
        y_hi = y_lo + 1.0 * std::max(1e-3, std::fabs(y_hi));
  const auto [x0, x1] = padded(x_lo, x_hi);
  const auto [y0, y1] = padded(y_lo, y_hi);
  Figure figure(device, path, 1.0);
  frame(labels, x0, x1, y0, y1, log_x ? "gl" : "g");
  std::vector<std::string> names;
  // Series side by side around each x, so that their bars do not hide one another.
  const double step = 0.012 * (x1 - x0);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const LineSeries& s = series[k];
    names.push_back(s.label);
    const double shift =
        (static_cast<double>(k) - 0.5 * static_cast<double>(series.size() - 1)) * step;
    std::vector<double> xs;
    for (const double x : s.x) xs.push_back(to_x(x) + shift);
    plcol0(series_colour(k));
    plwidth(2.0);
    if (xs.size() > 1) plline(static_cast<PLINT>(xs.size()), xs.data(), s.y.data());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (!s.interval[i]) continue;
      PLFLT bx[2] = {xs[i], xs[i]};
      PLFLT by[2] = {s.interval[i]->first, s.interval[i]->second};
      plline(2, bx, by);
    }
    plwidth(1.0);
    plschr(0.0, 0.9);
    if (!xs.empty()) {
      plstring(static_cast<PLINT>(xs.size()), xs.data(), s.y.data(), kMarkers[k % kMarkers.size()]);
    }
  }
  legend(names, Key::symbol);
  figure.finish();
}

}  // namespace

void band_plot(const std::string& stem, const Labels& labels,
               const std::vector<BandCurve>& curves) {
  draw_bands("svgcairo", stem + ".svg", labels, curves);
  draw_bands("pngcairo", stem + ".png", labels, curves);
}

void line_plot(const std::string& stem, const Labels& labels, const std::vector<LineSeries>& series,
               bool log_x) {
  draw_lines("svgcairo", stem + ".svg", labels, series, log_x);
  draw_lines("pngcairo", stem + ".png", labels, series, log_x);
}

void scatter_plot(const std::string& stem, const Labels& labels,
                  const std::vector<ScatterSeries>& series) {
  draw_scatter("svgcairo", stem + ".svg", labels, series);
  draw_scatter("pngcairo", stem + ".png", labels, series);
}

void bar_chart(const std::string& stem, const Labels& labels, const BarData& data) {
  draw_bars("svgcairo", stem + ".svg", labels, data);
  draw_bars("pngcairo", stem + ".png", labels, data);
}

}  // namespace scout::report
