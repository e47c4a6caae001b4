#include <vca/solver/material_law.hpp>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>

#include <cmath>
#include <map>

#include <fmt/format.h>

namespace vca::solver {

// (T2.3)-(T2.7), (T2.14), (T2.17).
Constitutive evaluate(const MaterialLaw& law, const Eigen::Vector2d& B, double r, double z) {
  Constitutive c;
  switch (law.kind) {
    case LawKind::Linear:
      c.H = law.nu * B;
      c.w = 0.5 * law.nu * B.squaredNorm();
      c.D = law.nu * Eigen::Matrix2d::Identity();
      c.nu_secant = law.nu;
      break;
    case LawKind::Magnet:
      c.H = law.nu * (B - law.Br);
      c.w = 0.5 * law.nu * B.squaredNorm() - law.nu * law.Br.dot(B);
      c.D = law.nu * Eigen::Matrix2d::Identity();
      c.nu_secant = law.nu;
      break;
    case LawKind::Nonlinear: {
      const double b2 = B.squaredNorm();
      const ReluctivityEval e = law.curve->eval(b2);
      c.H = e.nu * B;
      c.w = e.w;
      c.D = e.nu * Eigen::Matrix2d::Identity() + 2 * e.dnu_db2 * B * B.transpose();
      c.nu_secant = e.nu;
      break;
    }
    case LawKind::Shell: {
      const Eigen::Matrix2d N = law.nu * law.shell.tensor(r, z);
      c.H = N * B;
      c.w = 0.5 * B.dot(c.H);
      c.D = N;
      c.nu_secant = law.nu;
      break;
    }
  }
  return c;
}

std::vector<MaterialLaw> build_material_laws(const mesh::Problem& problem, const mesh::TriMesh& mesh,
                                             const std::string& file) {
  std::vector<MaterialLaw> laws;
  std::map<std::string, std::shared_ptr<const BHCurve>> curves;  // one curve per material
  for (std::size_t i = 0; i < mesh.regions.size(); ++i) {
    const mesh::MeshRegion& reg = mesh.regions[i];
    const auto it = problem.materials.find(reg.material);
    if (it == problem.materials.end())
      throw common::InputError(file, fmt::format("region '{}'", reg.name), 0,
                       fmt::format("material '{}' is not defined", reg.material));
    const mesh::MaterialSpec& spec = it->second;
    MaterialLaw law;
    law.material = reg.material;
    law.iron = spec.is_iron();
    switch (spec.kind) {
      case mesh::MaterialKind::Linear:
        if (!(spec.mu_r > 0))
          throw common::InputError(file, fmt::format("material '{}'", spec.name), 0,
                           fmt::format("mu_r must be positive (got {})", spec.mu_r));
        law.kind = LawKind::Linear;
        law.nu = common::constants::nu0 / spec.mu_r;
        break;
      case mesh::MaterialKind::Nonlinear: {
        law.kind = LawKind::Nonlinear;
        auto& curve = curves[reg.material];
        if (!curve) {
          try {
            curve = std::make_shared<const BHCurve>(spec.bh_H, spec.bh_B);
          } catch (const std::invalid_argument& e) {
            throw common::InputError(file, fmt::format("material '{}'", spec.name), 0, e.what());
          }
        }
        law.curve = curve;
        law.nu = curve->eval(0.0).nu;
        break;
      }
      case mesh::MaterialKind::PermanentMagnet: {
        if (!(spec.mu_r > 0))
          throw common::InputError(file, fmt::format("material '{}'", spec.name), 0,
                           fmt::format("recoil mu_r must be positive (got {})", spec.mu_r));
        law.kind = LawKind::Magnet;
        law.nu = common::constants::nu0 / spec.mu_r;
        const mesh::Magnet* mag = nullptr;
        for (const auto& m : problem.magnets)
          if (m.region == static_cast<int>(i)) mag = &m;
        if (mag == nullptr)
          throw common::InputError(file, fmt::format("region '{}'", reg.name), 0,
                           fmt::format("region of magnet material '{}' has no magnet entry (direction)", spec.name));
        law.Br = spec.Br * Eigen::Vector2d(std::cos(mag->direction), std::sin(mag->direction));
        break;
      }
    }
    if (reg.kind == mesh::RegionKind::Shell) {
      if (law.kind != LawKind::Linear)
        throw common::InputError(file, fmt::format("region '{}'", reg.name), 0,
                         "the open-boundary shell must be a linear material (air)");
      if (!mesh.shell.present || !(mesh.shell.r_out > mesh.shell.r_in) || !(mesh.shell.r_in > 0))
        throw common::InputError(file, fmt::format("region '{}'", reg.name), 0,
                         "shell region without valid shell geometry (r_in < r_out)");
      law.kind = LawKind::Shell;
      law.shell = {mesh.shell.z_c, mesh.shell.r_in, mesh.shell.r_out};
    }
    laws.push_back(std::move(law));
  }
  return laws;
}

}  // namespace vca::solver
