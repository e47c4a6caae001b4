// The geometric part of a case file -> mesh::Model (docs/case-format.md): [case], [materials],
// [mesh], [cvca] or [[region]]/[[coil]]/[[magnet]], [boundary], [sweep]. The only place where mm,
// A/mm^2 and degrees are converted to SI for the problem description.
#include "readers.hpp"

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace vca::casefile {

using namespace vca::mesh;

namespace {

using common::units::mm;

Box read_box_mm(TomlReader& r, const std::string& key) {
  const auto v = r.get_double_array(key);
  if (v.size() != 4) r.fail(key, fmt::format("expected [r0, r1, z0, z1] in mm (4 numbers), got {}", v.size()));
  const Box b{v[0] * mm, v[1] * mm, v[2] * mm, v[3] * mm};
  if (!(b.r1 > b.r0)) r.fail(key, fmt::format("r1 = {} mm must exceed r0 = {} mm", v[1], v[0]));
  if (!(b.z1 > b.z0)) r.fail(key, fmt::format("z1 = {} mm must exceed z0 = {} mm", v[3], v[2]));
  if (b.r0 < 0) r.fail(key, fmt::format("r0 = {} mm lies left of the axis (r < 0)", v[0]));
  return b;
}

double read_direction(TomlReader& r, const std::string& key, double fallback) {
  if (!r.has(key)) {
    r.accept(key);
    return fallback;
  }
  const toml::node* n = r.table().get(key);
  if (n->is_string()) {
    const std::string d = r.get_choice(key, {"+z", "-z", "+r", "-r"}, "+z");
    if (d == "+z") return std::numbers::pi / 2;
    if (d == "-z") return -std::numbers::pi / 2;
    if (d == "+r") return 0.0;
    return std::numbers::pi;
  }
  return r.get_double(key) * common::units::deg;
}

double read_sign(TomlReader& r, const std::string& key) {
  return r.get_choice(key, {"+phi", "-phi"}, "+phi") == "+phi" ? 1.0 : -1.0;
}

Polygon read_polygon(TomlReader& r, double max_segment_angle, bool& has_arcs) {
  const auto pts = r.get_double_matrix("polygon_mm");
  if (pts.size() < 2) r.fail("polygon_mm", "a polygon needs at least 3 points");
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].size() != 2) r.fail("polygon_mm", fmt::format("point {} must be [r, z] in mm", i + 1));
  const auto& first = pts.front();
  const auto& last = pts.back();
  if (first[0] != last[0] || first[1] != last[1])
    r.fail("polygon_mm", fmt::format("polygon is open: last point [{}, {}] differs from the first [{}, {}] "
                                     "(repeat the first point to close it)", last[0], last[1], first[0], first[1]));
  // Two distinct points are enough when an arc closes the shape (a half disc on the axis).
  if (pts.size() < 3 || (pts.size() == 3 && !r.has("arcs")))
    r.fail("polygon_mm", "a closed polygon needs at least 3 distinct points plus the first repeated at the end");
  const std::size_t n = pts.size() - 1;  // distinct vertices
  std::vector<double> edge_angle(n, 0.0);
  for (auto& a : r.sub_array("arcs")) {
    const long long e = a.get_int("edge");
    if (e < 1 || e > static_cast<long long>(n))
      a.fail("edge", fmt::format("edge {} does not exist (edges are numbered 1..{}, edge k joins point k to k+1)", e, n));
    const double ang = a.get_double("angle_deg");
    if (ang == 0 || std::abs(ang) >= 360) a.fail("angle_deg", "arc angle must be nonzero and within (-360, 360) degrees");
    edge_angle[static_cast<std::size_t>(e - 1)] = ang * common::units::deg;
    a.finish();
  }
  Polygon p;
  has_arcs = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point a(pts[i][0] * mm, pts[i][1] * mm);
    const Point b(pts[i + 1][0] * mm, pts[i + 1][1] * mm);
    p.vertices.push_back(a);
    if (edge_angle[i] != 0) {
      has_arcs = true;
      for (const Point& q : discretise_arc(a, b, edge_angle[i], max_segment_angle)) p.vertices.push_back(q);
    }
  }
  for (const auto& v : p.vertices)
    if (v.x() < -1e-12) r.fail("polygon_mm", fmt::format("point at r = {} mm lies left of the axis (r < 0)", v.x() / mm));
  if (p.signed_area() < 0) std::reverse(p.vertices.begin(), p.vertices.end());  // either orientation
  return p;
}

CvcaParams read_cvca(TomlReader r) {
  CvcaParams p;
  p.r = r.get_positive("r_mm") * mm;
  p.g = r.get_positive("g_mm") * mm;
  p.r_m = r.get_positive("r_m_mm", p.r / mm) * mm;
  p.l_m = r.get_positive("l_m_mm") * mm;
  p.l = r.get_positive("l_mm") * mm;
  p.c = r.get_nonnegative("c_mm") * mm;
  p.c_in = r.get_nonnegative("c_in_mm", p.c / 2 / mm) * mm;
  p.s = r.get_positive("s_mm") * mm;
  p.N = r.get_positive("N");
  if (r.has("J_A_per_mm2") && r.has("I_A")) r.fail("I_A", "give J_A_per_mm2 or I_A, not both");
  if (!r.has("J_A_per_mm2") && !r.has("I_A")) r.fail("J_A_per_mm2", "missing: give J_A_per_mm2 (gross) or I_A");
  if (r.has("I_A")) {
    p.I = r.get_double("I_A");
    p.current_given = true;
    r.accept("J_A_per_mm2");
  } else {
    p.J = r.get_double("J_A_per_mm2") * common::units::A_per_mm2;
    r.accept("I_A");
  }
  p.x1 = r.get_positive("x1_mm") * mm;
  p.x2 = r.get_positive("x2_mm") * mm;
  p.x3 = r.get_positive("x3_mm") * mm;
  p.x = r.get_double("x_mm", 0.0) * mm;
  p.core_material = r.get_string("core_material", p.core_material);
  p.magnet_material = r.get_string("magnet_material", p.magnet_material);
  p.coil_material = r.get_string("coil_material", p.coil_material);
  p.direction = read_direction(r, "magnetisation", p.direction);
  p.coil_sign = read_sign(r, "current_direction");
  r.finish();
  return p;
}

void read_regions(TomlReader& top, Problem& pb, double max_seg) {
  for (auto& r : top.sub_array("region")) {
    Region reg;
    reg.name = r.get_string("name");
    reg.material = r.get_string("material");
    if (r.has("rect_mm") == r.has("polygon_mm"))
      r.fail(r.has("rect_mm") ? "polygon_mm" : "rect_mm", "give exactly one of rect_mm or polygon_mm");
    if (r.has("rect_mm")) {
      reg.boundary = Polygon::rectangle(read_box_mm(r, "rect_mm"));
      r.accept("polygon_mm");
      r.accept("arcs");
    } else {
      reg.boundary = read_polygon(r, max_seg, reg.has_arcs);
      r.accept("rect_mm");
    }
    reg.mesh_size = r.get_positive("mesh_size_mm", 0.0) * mm;
    reg.moves = r.get_bool("moves", false);
    r.finish();
    pb.regions.push_back(std::move(reg));
  }
  for (auto& r : top.sub_array("coil")) {
    Coil c;
    const std::string region = r.get_string("region");
    c.region = pb.region_index(region);
    if (c.region < 0) r.fail("region", fmt::format("no region named '{}'", region));
    c.name = r.get_string("name", region);
    c.turns = r.get_positive("turns", 1.0);
    const double sign = read_sign(r, "direction");
    if (r.has("window_mm")) c.window = read_box_mm(r, "window_mm");
    else r.accept("window_mm");
    c.moves = r.get_bool("moves", false);
    if (r.has("current_A") == r.has("J_A_per_mm2"))
      r.fail("current_A", "give exactly one of current_A (per turn) or J_A_per_mm2 (gross current density)");
    const double area = c.window ? c.window->area()
                                 : pb.regions[static_cast<std::size_t>(c.region)].boundary.signed_area();
    if (r.has("current_A")) {
      c.current = sign * r.get_double("current_A");
      r.accept("J_A_per_mm2");
    } else {
      // Gross current density J = N I / A  =>  I = J A / N.
      c.current = sign * r.get_double("J_A_per_mm2") * common::units::A_per_mm2 * area / c.turns;
      r.accept("current_A");
    }
    r.finish();
    pb.coils.push_back(c);
  }
  for (auto& r : top.sub_array("magnet")) {
    Magnet m;
    const std::string region = r.get_string("region");
    m.region = pb.region_index(region);
    if (m.region < 0) r.fail("region", fmt::format("no region named '{}'", region));
    m.direction = read_direction(r, "direction", std::numbers::pi / 2);
    r.finish();
    pb.magnets.push_back(m);
  }
}

void read_boundary(TomlReader& top, BoundarySpec& b) {
  // The case format's default boundary is the open one (the spherical shell, T2.15-T2.18):
  // docs/validation.md, "Outer boundary". A rectangle (box_mm) cannot carry the shell, so a
  // rectangular domain keeps A = 0. (mesh::BoundarySpec itself defaults to A = 0, the kind
  // every hand-made mesh supports.)
  auto opt = top.sub_opt("boundary");
  if (!opt) {
    b.kind = BoundaryKind::Open;
    return;
  }
  TomlReader& r = *opt;
  const bool rectangle = r.has("box_mm") || (r.has("shape") && r.get_string("shape") == "rectangle");
  const std::string type = r.get_choice("type", {"dirichlet", "open", "uniform_field"}, rectangle ? "dirichlet" : "open");
  b.kind = type == "dirichlet" ? BoundaryKind::Dirichlet
                               : (type == "open" ? BoundaryKind::Open : BoundaryKind::UniformField);
  const std::string shape = r.get_choice("shape", {"semicircle", "rectangle"}, r.has("box_mm") ? "rectangle" : "semicircle");
  b.shape = shape == "semicircle" ? DomainShape::Semicircle : DomainShape::Rectangle;
  if (b.kind == BoundaryKind::Open && b.shape != DomainShape::Semicircle)
    r.fail("shape", "the open boundary needs a semicircular domain");
  b.radius = r.get_positive("radius_mm", 0.0) * mm;
  if (r.has("center_z_mm")) b.center_z = r.get_double("center_z_mm") * mm;
  if (r.has("box_mm")) {
    if (b.shape != DomainShape::Rectangle) r.fail("box_mm", "box_mm needs shape = \"rectangle\"");
    b.box = read_box_mm(r, "box_mm");
    if (b.box->r0 != 0) r.fail("box_mm", "the domain box must start on the axis (r0 = 0)");
  } else {
    r.accept("box_mm");
  }
  if (b.shape == DomainShape::Rectangle && r.has("radius_mm")) r.fail("radius_mm", "radius_mm needs shape = \"semicircle\"");
  b.padding_factor = r.get_positive("padding_factor", b.padding_factor);
  if (r.has("padding_factor") && b.padding_factor <= 1) r.fail("padding_factor", "must exceed 1 (the domain must enclose the model)");
  b.shell_ratio = r.get_positive("shell_ratio", b.shell_ratio);
  if (b.shell_ratio <= 1) r.fail("shell_ratio", "r_out / r_in must exceed 1");
  b.B0 = r.get_double("B0_T", 0.0);
  if (b.kind != BoundaryKind::UniformField && b.B0 != 0) r.fail("B0_T", "B0_T needs type = \"uniform_field\"");
  r.finish();
}

void read_mesh(TomlReader& top, MeshControls& m) {
  auto opt = top.sub_opt("mesh");
  if (!opt) return;
  TomlReader& r = *opt;
  m.size = r.get_positive("size_mm", m.size / mm) * mm;
  m.min_angle_deg = r.get_positive("min_angle_deg", m.min_angle_deg);
  // CGAL's Delaunay refinement terminates for bounds up to about 20.7 deg (B = sqrt 2) in theory
  // and in practice somewhat beyond; 30 deg is the limit we allow.
  if (m.min_angle_deg > 30) r.fail("min_angle_deg", "must not exceed 30 degrees (refinement may not terminate)");
  m.grading = r.get_positive("grading", m.grading);
  m.max_size = r.get_positive("max_size_mm", m.max_size / mm) * mm;
  m.max_segment_deg = r.get_positive("max_segment_deg", m.max_segment_deg);
  if (m.max_segment_deg > 45) r.fail("max_segment_deg", "must not exceed 45 degrees");
  // 0.01 deg = 18 000 segments per half circle; finer arcs only cost time (mesh_bounds.hpp).
  if (m.max_segment_deg < 0.01) r.fail("max_segment_deg", fmt::format("must be at least 0.01 degrees (got {})", m.max_segment_deg));
  m.max_elements = r.get_positive("max_elements", m.max_elements);
  const long long order = r.get_int("order", m.order);
  if (order != 1 && order != 2) r.fail("order", fmt::format("element order must be 1 or 2 (got {})", order));
  m.order = static_cast<int>(order);
  if (auto rs = r.sub_opt("region_size_mm")) {
    for (const auto& [k, v] : rs->table()) {
      const std::string name(k.str());
      m.region_size[name] = rs->get_positive(name) * mm;
    }
    rs->finish();
  }
  for (auto& f : r.sub_array("refine")) {
    MeshControls::Refine ref;
    ref.box = read_box_mm(f, "box_mm");
    ref.size = f.get_positive("size_mm") * mm;
    f.finish();
    m.refine.push_back(ref);
  }
  r.finish();
}

std::vector<double> read_positions(TomlReader& r, const std::string& file) {
  if (r.has("x_mm")) {
    if (r.has("x_start_mm") || r.has("x_stop_mm") || r.has("x_step_mm"))
      r.fail("x_start_mm", "give x_mm or x_start_mm/x_stop_mm/x_step_mm, not both");
    auto v = r.get_double_array("x_mm");
    if (v.empty()) r.fail("x_mm", "is empty: give at least one position in mm (or leave x_mm out for the default)");
    if (v.size() > 100000) r.fail("x_mm", fmt::format("{} positions: give at most 100000", v.size()));
    for (auto& x : v) x *= mm;
    return v;
  }
  r.accept("x_mm");
  if (!r.has("x_start_mm") && !r.has("x_stop_mm") && !r.has("x_step_mm")) return {};
  const double a = r.get_double("x_start_mm"), b = r.get_double("x_stop_mm"), h = r.get_positive("x_step_mm");
  if (b < a) r.fail("x_stop_mm", "must not be below x_start_mm");
  const double count = std::floor((b - a) / h + 1e-9) + 1;  // may be inf for x_stop_mm = 1e308
  if (!(count <= 100000)) throw common::InputError(file, "sweep.x_step_mm", r.line_of("x_step_mm"), fmt::format("{:.3g} positions: give at most 100000", count));
  const long n = std::lround(count);
  std::vector<double> v;
  for (long i = 0; i < n; ++i) v.push_back((a + h * static_cast<double>(i)) * mm);
  return v;
}

}  // namespace

mesh::Model detail::read_model(TomlReader& top, const std::filesystem::path& file, SweepSpec& sweep,
                               MeshSpec& as_read) {
  Model c;
  c.source = file.string();
  const std::string fname = file.string();
  c.name = file.stem().string();
  if (auto meta = top.sub_opt("case")) {
    c.name = meta->get_string("name", c.name);
    c.description = meta->get_string("description", "");
    meta->finish();
  }

  // Materials: the library, then the case's own (which may override by name).
  Problem& pb = c.base;
  pb.materials = casefile::material_library();
  if (auto mats = top.sub_opt("materials")) {
    for (const auto& [k, v] : mats->table()) {
      const std::string name(k.str());
      TomlReader r = mats->sub(name);
      pb.materials[name] = detail::read_material(r, name, file.parent_path(), false);
    }
    mats->finish();
  }

  // Mesh controls are read before the geometry (arc discretisation needs max_segment_deg).
  MeshControls user_mesh;
  read_mesh(top, user_mesh);
  as_read.controls = user_mesh;

  if (top.has("cvca") && (top.has("region") || top.has("coil") || top.has("magnet")))
    top.fail("cvca", "give either a [cvca] block or [[region]]/[[coil]]/[[magnet]] tables, not both");
  if (top.has("cvca")) {
    c.cvca = read_cvca(top.sub("cvca"));
    c.cvca->validate(fname);
    const MeshControls defaults = build_cvca(*c.cvca, c.cvca->x).mesh;
    pb = [&] {
      Problem p = build_cvca(*c.cvca, c.cvca->x);
      p.materials = std::move(pb.materials);
      return p;
    }();
    // User controls override the CVCA defaults key by key.
    pb.mesh = user_mesh;
    for (const auto& [k, v] : defaults.region_size) pb.mesh.region_size.try_emplace(k, v);
    if (user_mesh.size == 0) pb.mesh.size = defaults.size;
    if (user_mesh.refine.empty()) pb.mesh.refine = defaults.refine;
  } else {
    read_regions(top, pb, user_mesh.max_segment_deg * common::units::deg);
    pb.mesh = user_mesh;
    top.accept("cvca");
  }
  pb.name = c.name;
  for (const auto& [name, size] : pb.mesh.region_size)
    if (pb.region_index(name) < 0 && !(c.cvca && (name == "coil" || name == "coil_band")))
      throw common::InputError(fname, "mesh.region_size_mm." + name, 0, fmt::format("no region named '{}'", name));
  for (auto& reg : pb.regions)
    if (reg.mesh_size > 0) pb.mesh.region_size[reg.name] = reg.mesh_size;

  read_boundary(top, pb.boundary);
  as_read.boundary = pb.boundary;

  // Sweep positions and currents.
  if (auto sw = top.sub_opt("sweep")) {
    sweep.x = read_positions(*sw, fname);
    if (sw->has("currents_A") && sw->has("J_A_per_mm2")) sw->fail("J_A_per_mm2", "give currents_A or J_A_per_mm2, not both");
    if (sw->has("currents_A")) sweep.currents = sw->get_double_array("currents_A");
    if (sw->has("J_A_per_mm2")) {
      if (!c.cvca) sw->fail("J_A_per_mm2", "only a [cvca] case converts J to a current; give currents_A");
      for (double j : sw->get_double_array("J_A_per_mm2"))
        sweep.currents.push_back(j * common::units::A_per_mm2 * c.cvca->coil_area() / c.cvca->N);
    }
    if (sw->has("moving")) {
      // (issue 19) Regions and coils that move with x: the same as `moves = true` on each.
      if (c.cvca) sw->fail("moving", "a [cvca] case moves its coil; `moving` is for [[region]] cases");
      for (const std::string& name : sw->get_string_array("moving")) {
        bool found = false;
        for (auto& reg : pb.regions)
          if (reg.name == name) reg.moves = found = true;
        for (auto& cl : pb.coils)
          if (cl.name == name) {
            if (!cl.window && !found)
              sw->fail("moving", fmt::format("coil '{}' has no window_mm: move its region instead", name));
            cl.moves = found = true;
          }
        if (!found) sw->fail("moving", fmt::format("no region or coil named '{}'", name));
      }
    }
    sweep.error_estimate = sw->get_bool("error_estimate", sweep.error_estimate);
    const long long np = sw->get_int("error_positions", static_cast<long long>(sweep.error_positions));
    if (np < 1) sw->fail("error_positions", fmt::format("must be at least 1 (got {})", np));
    sweep.error_positions = static_cast<std::size_t>(np);
    sw->accept("currents_A");
    sw->accept("J_A_per_mm2");
    sw->finish();
  }
  if (sweep.x.empty()) {
    if (c.cvca) {
      // Default: the whole stroke in 0.5 mm steps (paper Fig. 8, 9): 131 positions for s = 65 mm.
      const long n = std::lround(c.cvca->s / (0.5 * mm));
      for (long i = 0; i <= n; ++i) sweep.x.push_back(std::min(c.cvca->s, static_cast<double>(i) * 0.5 * mm));
    } else {
      sweep.x = {0.0};
    }
  }
  for (double x : sweep.x) c.check_position(x, "sweep");

  // The domain is fixed from the extent over the whole sweep (the coil band for a CVCA, the
  // moving regions at every position for a generic case).
  Box model = pb.model_box();
  if (c.cvca) {
    const Problem band = build_cvca(*c.cvca, 0.0, CoilModel::Band);
    model = band.model_box();
  } else {
    for (double x : sweep.x) {
      const Problem px = c.problem_at(x);
      const Box b = px.model_box();
      model = {std::min(model.r0, b.r0), std::max(model.r1, b.r1), std::min(model.z0, b.z0), std::max(model.z1, b.z1)};
    }
  }
  complete_domain(pb, model, fname);
  // Every position of the sweep must give a valid problem (no overlaps as regions move).
  if (!c.cvca)
    for (double x : sweep.x) c.problem_at(x);
  return c;
}

}  // namespace vca::casefile
