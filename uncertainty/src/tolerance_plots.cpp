// The charts of `vca tolerance`: histograms.png and tornado.png (vca::plot).
#include <vca/uncertainty/tolerance.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <vca/common/log.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

namespace vca::uncertainty {

namespace {

const plot::Color kBlue{31, 119, 180}, kRed{214, 39, 40}, kGrey{90, 90, 90};

std::vector<unsigned char> encode(const plot::Figure& fig, const char* name) {
  const plot::RenderedFigure pic = plot::render(fig);
  if (!pic.text) common::log::warn("{}: DejaVu Sans not found (install fonts-dejavu-core); drawn without text", name);
  return raster::encode_png(pic.image);
}

/// A vertical marker line at x over [0, top].
plot::Series marker(const std::string& name, double x, double top, plot::Color c) {
  return {name, {x, x}, {0, top}, c, 2.0, plot::Style::Dashed};
}

/// The histogram of @p y as a staircase outline: k = ceil(sqrt n) bins (at least 5, at most 40)
/// over [min, max] (a constant column gets one bin of width 1e-9 |y| or 1e-12).
plot::Panel histogram(const std::string& title, const std::vector<double>& y, double nominal) {
  plot::Panel p;
  p.title = title;
  p.xlabel = title;
  p.ylabel = "samples";
  if (y.empty()) return p;
  const auto [mn, mx] = std::minmax_element(y.begin(), y.end());
  double lo = *mn, hi = *mx;
  if (!(hi > lo)) {
    const double w = std::max(1e-9 * std::abs(lo), 1e-12);
    lo -= w, hi += w;
  }
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::sqrt(double(y.size())))), 5, 40);
  std::vector<double> count(k, 0.0);
  for (double v : y) count[std::min(k - 1, static_cast<std::size_t>((v - lo) / (hi - lo) * double(k)))] += 1;
  plot::Series s{fmt::format("{} samples", y.size()), {}, {}, kBlue, 2.0, plot::Style::Line};
  const double w = (hi - lo) / double(k);
  s.x.push_back(lo), s.y.push_back(0);
  for (std::size_t b = 0; b < k; ++b) {
    s.x.insert(s.x.end(), {lo + double(b) * w, lo + double(b + 1) * w});
    s.y.insert(s.y.end(), {count[b], count[b]});
  }
  s.x.push_back(hi), s.y.push_back(0);
  const double top = *std::max_element(count.begin(), count.end());
  p.series.push_back(s);
  if (std::isfinite(nominal)) p.series.push_back(marker("nominal", nominal, top, kGrey));
  p.y_range = plot::Range{0, 1.15 * top};
  return p;
}

std::vector<double> values(const std::vector<design::CandidateVerdict>& vs, const OutputColumn& c) {
  std::vector<double> y;
  for (std::size_t i = 1; i < vs.size(); ++i)
    if (vs[i].status != "failed" && std::isfinite(c.value(vs[i]))) y.push_back(c.value(vs[i]));
  return y;
}

}  // namespace

std::vector<unsigned char> histograms_png(const ToleranceAnalysis& a, const ToleranceStudy& /*study*/,
                                          const std::vector<design::CandidateVerdict>& vs, double F_required) {
  plot::Figure fig;
  for (const char* name : {"F_min_N", "K_ripple_pct", "L_max_mH", "sat_fraction_max"}) {
    const OutputColumn& c = *std::find_if(output_columns().begin(), output_columns().end(),
                                          [&](const OutputColumn& o) { return std::string(o.column) == name; });
    plot::Panel p = histogram(name, values(vs, c), a.output(name).nominal);
    if (std::string(name) == "F_min_N" && p.y_range)
      p.series.push_back(marker(fmt::format("required {:g} N", F_required), F_required, p.y_range->hi / 1.15, kRed));
    fig.panels.push_back(std::move(p));
  }
  fig.width = 1800;
  fig.height = 500;
  fig.require_font = false;
  return encode(fig, "histograms.png");
}

// Tornado bars: tolerance j (ranked by |SRC| of F_min, largest on top) as a horizontal bar from
// b_j (-t_j) to b_j (+t_j) at height d - rank, rank 0 on top (T7.5), drawn as a thick line; the legend names
// each bar with its SRC.
std::vector<unsigned char> tornado_png(const ToleranceAnalysis& a, const ToleranceStudy& study) {
  const OutputStats& F = a.output("F_min_N");
  std::vector<std::size_t> order = F.ranking;  // no fit (too few samples): case order, no bars
  for (std::size_t k = 0; order.empty() && k < study.spec.tolerances.size(); ++k) order.push_back(k);
  const std::size_t d = order.size();
  plot::Panel p;
  p.title = F.ranking.empty()
                ? fmt::format("F_min sensitivity: {} samples are too few for the linear fit", F.n)
                : fmt::format("F_min sensitivity (linear fit, R^2 = {:.3f}): change of F_min at -t / +t", F.r2);
  p.xlabel = "change of F_min [N]";
  p.ylabel = "tolerances, most influential on top";
  static const plot::Color palette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                        {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                                        {188, 189, 34},  {23, 190, 207}, {60, 60, 60}};
  double span = 0;
  for (std::size_t r = 0; r < d; ++r) {
    const std::size_t k = order[r];
    const double y = static_cast<double>(d - r);
    const ParameterInfo& i = info(study.spec.tolerances[k].parameter);
    p.series.push_back({fmt::format("{} (SRC {:+.2f})", i.name, F.src[k]),
                        {std::min(F.low[k], F.high[k]), std::max(F.low[k], F.high[k])},
                        {y, y},
                        palette[r % std::size(palette)],
                        std::clamp(120.0 / static_cast<double>(std::max<std::size_t>(d, 1)), 3.0, 24.0),
                        plot::Style::Line});
    if (std::isfinite(F.low[k])) span = std::max({span, std::abs(F.low[k]), std::abs(F.high[k])});
  }
  if (!(span > 0)) span = 1;
  p.series.push_back({"", {0, 0}, {0.5, static_cast<double>(d) + 0.5}, kGrey, 1.0, plot::Style::Line});
  p.x_range = plot::Range{-1.1 * span, 2.2 * span};  // the right third for the legend
  p.y_range = plot::Range{0.5, static_cast<double>(d) + 0.5};
  plot::Figure fig;
  fig.panels = {p};
  fig.width = 1100;
  fig.height = 600;
  fig.require_font = false;
  return encode(fig, "tornado.png");
}

}  // namespace vca::uncertainty
