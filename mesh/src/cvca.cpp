#include <vca/mesh/cvca.hpp>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace vca::mesh {

void check_in_stroke(double x, double s, const std::string& file, const std::string& key) {
  if (!std::isfinite(x))
    throw common::InputError(file, key, 0, fmt::format("coil position {} is not a finite number of mm", x / common::units::mm));
  if (x < -1e-12 || x > s * (1 + 1e-12))
    throw common::InputError(file, key, 0,
                     fmt::format("coil position {} mm lies outside the stroke [0, {}] mm", x / common::units::mm, s / common::units::mm));
}

void CvcaParams::validate(const std::string& file) const {
  auto need_pos = [&](double v, const char* key) {
    if (!(v > 0)) throw common::InputError(file, fmt::format("cvca.{}", key), 0, fmt::format("must be positive (got {})", v / common::units::mm));
  };
  need_pos(r, "r_mm");
  need_pos(g, "g_mm");
  need_pos(r_m, "r_m_mm");
  need_pos(l_m, "l_m_mm");
  need_pos(l, "l_mm");
  need_pos(s, "s_mm");
  need_pos(x1, "x1_mm");
  need_pos(x2, "x2_mm");
  need_pos(x3, "x3_mm");
  if (c < 0) throw common::InputError(file, "cvca.c_mm", 0, "must not be negative");
  if (!(N > 0)) throw common::InputError(file, "cvca.N", 0, "must be positive");
  // Paper constraint g7: 0 < r_m <= r.
  if (r_m > r * (1 + 1e-12))
    throw common::InputError(file, "cvca.r_m_mm", 0,
                     fmt::format("magnet radius {} mm exceeds the core radius r = {} mm (paper g7: r_m <= r)",
                                 r_m / common::units::mm, r / common::units::mm));
  // Paper constraint g8: g - c > 0 (the coil has a thickness).
  if (!(g - c > 0))
    throw common::InputError(file, "cvca.c_mm", 0,
                     fmt::format("clearance c = {} mm leaves no coil in the gap g = {} mm (paper g8: g - c > 0)",
                                 c / common::units::mm, g / common::units::mm));
  if (c_in < 0 || c_in > c)
    throw common::InputError(file, "cvca.c_in_mm", 0, fmt::format("must lie in [0, c] = [0, {}] mm", c / common::units::mm));
  // The coil (length l + s) must fit between the bottom plate and the pole face at x = 0.
  if (x3 + l_m < s * (1 - 1e-12))
    throw common::InputError(file, "cvca.s_mm", 0,
                     fmt::format("stroke s = {} mm exceeds x3 + l_m = {} mm: the coil would hit the bottom plate at x = 0",
                                 s / common::units::mm, (x3 + l_m) / common::units::mm));
  check_in_stroke(x, s, file, "cvca.x_mm");
  if (current_given && !(std::abs(I) >= 0)) throw common::InputError(file, "cvca.I_A", 0, "must be a number");
  if (!(N <= max_turns)) throw common::InputError(file, "cvca.N", 0, fmt::format("{:g} turns exceed the limit of {:g}", N, max_turns));
  const double J_gross = current_given ? N * I / coil_area() : J;
  if (!(std::abs(J_gross) <= max_current_density))
    throw common::InputError(file, current_given ? "cvca.I_A" : "cvca.J_A_per_mm2", 0,
                             fmt::format("current density {:.4g} A/mm^2 is above the physical limit {:g} A/mm^2",
                                         J_gross / common::units::A_per_mm2, max_current_density / common::units::A_per_mm2));
  // Lengths between 1 um and 10 m: the mesher's proportions (mesh_bounds.hpp) need the parts
  // within a factor 1e6 of each other, and nothing outside this range is a voice-coil actuator.
  const std::pair<double, const char*> lengths[] = {{r, "r_mm"}, {g, "g_mm"}, {r_m, "r_m_mm"}, {l_m, "l_m_mm"},
                                                    {l, "l_mm"}, {s, "s_mm"}, {x1, "x1_mm"}, {x2, "x2_mm"},
                                                    {x3, "x3_mm"}};
  for (const auto& [v, key] : lengths)
    if (v < 1e-6 || v > 10)
      throw common::InputError(file, fmt::format("cvca.{}", key), 0,
                               fmt::format("{:g} mm is outside the sane range [0.001, 10000] mm", v / common::units::mm));
}

// Regions of paper_cvca.md, "Regions". Magnet along +z by default; coil moves with x.
Problem build_cvca(const CvcaParams& p, double x, CoilModel model) {
  Problem pb;
  pb.name = "cvca";
  const double zm0 = p.x1 + p.x3;       // magnet bottom
  const double zm1 = zm0 + p.l_m;       // magnet top = pole bottom
  const double LA = p.L_A();
  auto add = [&](const std::string& name, const std::string& mat, const Box& b) {
    Region reg;
    reg.name = name;
    reg.material = mat;
    reg.boundary = Polygon::rectangle(b);
    pb.regions.push_back(std::move(reg));
    return static_cast<int>(pb.regions.size()) - 1;
  };
  add("bottom_plate", p.core_material, {0, p.R_A(), 0, p.x1});
  add("lower_yoke", p.core_material, {0, p.r, p.x1, zm0});
  const int magnet = add("magnet", p.magnet_material, {0, p.r_m, zm0, zm1});
  if (p.r_m < p.r * (1 - 1e-12)) add("magnet_ring", "air", {p.r_m, p.r, zm0, zm1});
  add("pole", p.core_material, {0, p.r, zm1, LA});
  add("shell", p.core_material, {p.r + p.g, p.R_A(), p.x1, LA});

  Coil coil;
  coil.name = "coil";
  coil.turns = p.N;
  coil.current = p.coil_sign * p.current();
  if (model == CoilModel::Conforming) {
    coil.region = add("coil", p.coil_material, p.coil_box(x));
  } else {
    coil.region = add("coil_band", p.coil_material, p.coil_band());
    coil.window = p.coil_box(x);
  }
  pb.coils.push_back(coil);
  pb.magnets.push_back({magnet, p.direction});

  // Mesh size defaults, from the solver's refinement study (docs/validation.md, "Solver"): with
  // P2 elements, g/3 in the coil (or its band) and (L_A + s)/15 elsewhere in the regions keep the
  // coil's Lorentz force and flux linkage within 0.05 % of their mesh-converged values over the
  // whole stroke (requirement 0.5 %), for both coil models; halving every size changes them by
  // less than 0.04 %.
  pb.mesh.region_size["coil"] = p.g / 3;
  pb.mesh.region_size["coil_band"] = p.g / 3;
  pb.mesh.size = (p.L_A() + p.s) / 15;
  return pb;
}

}  // namespace vca::mesh
