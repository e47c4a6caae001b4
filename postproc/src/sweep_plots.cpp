// Charts of a sweep (sweep_plots.hpp). Only drawing: every plotted number is a SweepRow field
// computed in sweep.cpp / saturation.cpp, converted to output units here (x in mm, L in mH,
// H in kA/m).
#include <vca/postproc/sweep_plots.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include <vca/common/units.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

namespace vca::postproc {

namespace {

using common::units::mm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Matplotlib's tab10: distinct on white and in greyscale print.
const plot::Color palette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},  {148, 103, 189},
                               {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
plot::Color colour(std::size_t k) { return palette[k % std::size(palette)]; }
const plot::Color grey{90, 90, 90}, red{214, 39, 40};

std::vector<double> x_mm(const SweepResult& r) {
  std::vector<double> v;
  for (double x : r.x) v.push_back(x / mm);
  return v;
}

/// One value per position of current k (NaN where the row failed: a gap in the line).
template <class F>
std::vector<double> column(const SweepResult& r, std::size_t k, F&& f) {
  std::vector<double> v;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    const SweepRow& row = r.row(k, i);
    v.push_back(row.ok() ? f(row) : nan);
  }
  return v;
}

bool any_finite(const std::vector<double>& v) {
  for (double a : v)
    if (std::isfinite(a)) return true;
  return false;
}

std::string current_label(const SweepResult& r, std::size_t k) {
  return r.currents.size() > 1 ? fmt::format(", I = {:g} A", r.currents[k]) : std::string();
}

/// A horizontal line at @p y over the stroke.
plot::Series level(const SweepResult& r, const std::string& name, double y, plot::Color c) {
  const double x0 = r.x.front() / mm, x1 = r.x.back() / mm;
  return {name, {x0, x1}, {y, y}, c, 1.5, plot::Style::Dashed};
}

/// With one current the methods take the colours; with several the currents do (and the methods
/// keep their line styles).
plot::Color method_colour(const SweepResult& r, std::size_t k, std::size_t method) {
  return r.currents.size() > 1 ? colour(k) : colour(method);
}

/// A sweep that moves regions (T3.20): the force on the moving body by the stress tensor and by
/// virtual work, its detent force, and minus the coil's Lorentz force (the reaction; equal to the
/// body's force when nothing else is magnetic).
plot::Panel moving_force_panel(const SweepResult& r, const SweepPlotOptions& o) {
  std::string names;
  for (const auto& n : r.moving) names += (names.empty() ? "" : ", ") + n;
  plot::Panel p{fmt::format("Force F_z on the moving body ({})", names), "position x [mm]", "F_z [N]", {}};
  const auto x = x_mm(r);
  for (std::size_t k = 0; k < r.currents.size(); ++k) {
    const std::string I = current_label(r, k);
    p.series.push_back({"stress tensor (T3.19)" + I, x, column(r, k, [](const SweepRow& w) { return w.F_body; }),
                        method_colour(r, k, 0), 2.5, plot::Style::Line});
    p.series.push_back({"virtual work (T3.19)" + I, x, column(r, k, [](const SweepRow& w) { return w.F_body_virtual; }),
                        method_colour(r, k, 1), 3.0, plot::Style::Cross});
    p.series.push_back({"minus Lorentz on the coil" + I, x, column(r, k, [](const SweepRow& w) { return -w.F_lorentz; }),
                        method_colour(r, k, 2), 2.0, plot::Style::Dashed});
  }
  p.series.push_back({"detent (coil current zero)", x, column(r, 0, [](const SweepRow& w) { return w.F_detent; }), grey,
                      1.5, plot::Style::Dashed});
  if (o.F_required) p.series.push_back(level(r, fmt::format("requirement {:g} N", *o.F_required), *o.F_required, red));
  p.legend = plot::LegendPlace::TopRight;
  return p;
}

plot::Panel force_panel(const SweepResult& r, const SweepPlotOptions& o) {
  if (!r.moving.empty()) return moving_force_panel(r, o);
  const std::string coil = r.coil_name.empty() ? "the coil" : r.coil_name;
  plot::Panel p{fmt::format("Force F_z on {} three ways", coil), "coil position x [mm]", "F_z [N]", {}};
  const auto x = x_mm(r);
  for (std::size_t k = 0; k < r.currents.size(); ++k) {
    const std::string I = current_label(r, k);
    p.series.push_back({"Lorentz (T3.1)" + I, x, column(r, k, [](const SweepRow& w) { return w.F_lorentz; }),
                        method_colour(r, k, 0), 2.5, plot::Style::Line});
    p.series.push_back({"stress tensor (T3.2)" + I, x, column(r, k, [](const SweepRow& w) { return w.F_stress; }),
                        method_colour(r, k, 1), 2.0, plot::Style::Dashed});
    p.series.push_back({"virtual work dW'/dx (T3.5)" + I, x,
                        column(r, k, [](const SweepRow& w) { return w.F_virtual; }), method_colour(r, k, 2), 3.0,
                        plot::Style::Cross});
  }
  if (o.F_required) p.series.push_back(level(r, fmt::format("requirement {:g} N", *o.F_required), *o.F_required, red));
  p.legend = plot::LegendPlace::BottomRight;
  return p;
}

plot::Panel constant_panel(const SweepResult& r) {
  plot::Panel p{"Force constant K = F/I and back-EMF constant k_B (T3.8)", "coil position x [mm]",
                "K [N/A], k_B [V s/m]", {}};
  const auto x = x_mm(r);
  for (std::size_t k = 0; k < r.currents.size(); ++k) {
    const std::string I = current_label(r, k);
    p.series.push_back({"K = F_Lorentz / I" + I, x, column(r, k, [](const SweepRow& w) { return w.K; }),
                        method_colour(r, k, 0), 2.5, plot::Style::Line});
    if (k == 0)  // k_B is the magnet's (coil current zero): the same for every current
      p.series.push_back({"k_B = d psi_magnet / dx", x, column(r, k, [](const SweepRow& w) { return w.kB; }),
                          r.currents.size() > 1 ? grey : colour(1), 2.0, plot::Style::Dashed});
  }
  p.legend = plot::LegendPlace::BottomRight;
  return p;
}

plot::Panel inductance_panel(const SweepResult& r) {
  plot::Panel p{"Coil inductance: incremental L_inc (T2.27) and apparent L_app (T2.28)", "coil position x [mm]",
                "L [mH]", {}};
  const auto x = x_mm(r);
  for (std::size_t k = 0; k < r.currents.size(); ++k) {
    const std::string I = current_label(r, k);
    p.series.push_back({"L_inc" + I, x, column(r, k, [](const SweepRow& w) { return w.L_inc / common::units::mH; }),
                        method_colour(r, k, 0), 2.5, plot::Style::Line});
    auto La = column(r, k, [](const SweepRow& w) { return w.L_app / common::units::mH; });
    if (any_finite(La))
      p.series.push_back({"L_app" + I, x, std::move(La), method_colour(r, k, 1), 2.0, plot::Style::Dashed});
  }
  p.legend = plot::LegendPlace::BottomRight;
  return p;
}

/// Region names of the first solved row (every solved row lists the same regions in order).
const SaturationReport* first_report(const SweepResult& r) {
  for (const auto& row : r.rows)
    if (row.ok()) return &row.sat;
  return nullptr;
}

/// Value of region j (by name) in a row's report, NaN if absent.
template <class Vec, class F>
double region_value(const Vec& regions, const std::string& name, F&& f) {
  for (const auto& e : regions)
    if (e.region == name) return f(e);
  return nan;
}

std::vector<plot::Panel> iron_panels(const SweepResult& r, const SaturationReport& ref) {
  plot::Panel B{"Iron: disc-averaged maximum |B| per region (T3.11)", "coil position x [mm]", "max disc-avg |B| [T]",
                {}};
  plot::Panel f{fmt::format("Iron: volume fraction above the knee (T3.16), verdict threshold {:g}", r.post.sat_threshold),
                "coil position x [mm]", "fraction of region [-]", {}};
  const auto x = x_mm(r);
  std::size_t c = 0;
  for (std::size_t k = 0; k < r.currents.size(); ++k)
    for (const auto& ir : ref.iron) {
      const std::string name = ir.region + current_label(r, k);
      const plot::Style st = k == 0 ? plot::Style::Line : plot::Style::Dashed;
      B.series.push_back({name, x, column(r, k, [&](const SweepRow& w) {
                            return region_value(w.sat.iron, ir.region, [](const auto& e) { return e.B_avg_max_T; });
                          }), colour(c), 2.0, st});
      f.series.push_back({name, x, column(r, k, [&](const SweepRow& w) {
                            return region_value(w.sat.iron, ir.region,
                                                [](const auto& e) { return e.fraction_avg_above_knee; });
                          }), colour(c), 2.0, st});
      ++c;
    }
  std::set<double> knees;
  for (const auto& ir : ref.iron) knees.insert(ir.B_knee_T);
  for (double kn : knees) B.series.push_back(level(r, fmt::format("knee {:g} T", kn), kn, red));
  f.series.push_back(level(r, fmt::format("threshold {:g}", r.post.sat_threshold), r.post.sat_threshold, red));
  B.legend = f.legend = plot::LegendPlace::TopRight;
  return {B, f};
}

std::vector<plot::Panel> magnet_panels(const SweepResult& r, const SaturationReport& ref) {
  plot::Panel B{"Magnet: disc-averaged minimum B.d (T3.13)", "coil position x [mm]", "min B.d [T]", {}};
  plot::Panel H{"Magnet: H.d at that point against the knee", "coil position x [mm]", "H.d [kA/m]", {}};
  const auto x = x_mm(r);
  std::size_t c = 0;
  for (std::size_t k = 0; k < r.currents.size(); ++k)
    for (const auto& mr : ref.magnets) {
      const std::string name = mr.region + current_label(r, k);
      B.series.push_back({name, x, column(r, k, [&](const SweepRow& w) {
                            return region_value(w.sat.magnets, mr.region, [](const auto& e) { return e.Bd_avg_min_T; });
                          }), colour(c), 2.0, plot::Style::Line});
      H.series.push_back({name, x, column(r, k, [&](const SweepRow& w) {
                            return region_value(w.sat.magnets, mr.region, [](const auto& e) {
                              return e.Hd_at_min_A_per_m / common::units::kA_per_m;
                            });
                          }), colour(c), 2.0, plot::Style::Line});
      ++c;
    }
  for (const auto& mr : ref.magnets)
    if (mr.has_knee) {
      H.series.push_back(level(r, fmt::format("{} knee H_knee {:.0f} kA/m", mr.region, mr.H_knee_A_per_m / common::units::kA_per_m),
                               mr.H_knee_A_per_m / common::units::kA_per_m, red));
      H.series.push_back(level(r, fmt::format("{} limit (1 - margin) H_knee", mr.region),
                               mr.Hd_limit_A_per_m / common::units::kA_per_m, {255, 127, 14}));
    }
  B.legend = H.legend = plot::LegendPlace::BottomRight;
  return {B, H};
}

}  // namespace

std::vector<std::string> write_sweep_plots(common::OutputDir& out, const std::string& prefix, const SweepResult& r,
                                           const SweepPlotOptions& o) {
  std::vector<std::string> names;
  if (r.x.empty() || r.currents.empty()) return names;
  auto emit = [&](const std::string& name, std::vector<plot::Panel> panels) {
    for (auto& p : panels) p.x_margin = 0;
    plot::Figure fig{std::move(panels)};
    fig.width = fig.panels.size() > 1 ? static_cast<int>(1.6 * o.width) : o.width;
    fig.height = o.height;
    const raster::Image img = plot::render(fig).image;
    out.write(prefix + name, [&](std::ostream& os) { raster::write_png(img, os); });
    names.push_back(name);
  };
  emit("force.png", {force_panel(r, o)});
  emit("force_constant.png", {constant_panel(r)});
  emit("inductance.png", {inductance_panel(r)});
  if (const SaturationReport* ref = first_report(r)) {
    if (!ref->iron.empty()) emit("iron_saturation.png", iron_panels(r, *ref));
    if (!ref->magnets.empty()) emit("magnet.png", magnet_panels(r, *ref));
  }
  return names;
}

}  // namespace vca::postproc
