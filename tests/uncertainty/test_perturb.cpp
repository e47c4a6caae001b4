// The built actuator of a sample (T7.2): the coil is rigid and keeps the nominal current, the
// stator parts move independently, a flush magnet follows the core, materials scale; and the
// checks before any work (check_tolerances).
#include <gtest/gtest.h>

#include <vca/casefile/case.hpp>
#include <vca/test_support/paper_case.hpp>
#include <vca/common/error.hpp>
#include <vca/uncertainty/perturb.hpp>

using namespace vca;
using namespace vca::uncertainty;

namespace {

const casefile::Case& paper() { return test::paper_case(); }

Tolerance tol(Parameter p, double t) {
  Tolerance x;
  x.parameter = p;
  x.plus_minus = t;
  return x;
}

}  // namespace

TEST(Perturb, TheCoilIsRigidAndKeepsTheNominalCurrent) {
  const mesh::CvcaParams& p = *paper().model.cvca;
  const auto& m = paper().model.base.materials;
  const std::vector<Tolerance> ts = {tol(Parameter::Gap, 5e-5), tol(Parameter::CoreRadius, 1e-4),
                                     tol(Parameter::CoilPosition, 5e-5)};
  const PerturbedDesign d = perturb(p, m, ts, {4e-5, -3e-5, 2e-5});
  const mesh::CvcaParams& q = d.cvca;
  EXPECT_TRUE(q.current_given);
  EXPECT_DOUBLE_EQ(q.current(), p.current());  // 1.8 A: the amplifier's current, not J (g - c)(l + s) / N
  // The shell's bore moved by d_g, the core by d_r, the coil by d_coil; its thickness stays.
  EXPECT_NEAR(q.r, p.r - 3e-5, 1e-15);
  EXPECT_NEAR(q.r + q.g, p.r + p.g + 4e-5, 1e-15);
  EXPECT_NEAR(q.coil_r0(), p.coil_r0() + 2e-5, 1e-15);
  EXPECT_NEAR(q.coil_r1(), p.coil_r1() + 2e-5, 1e-15);
  EXPECT_NEAR(q.g - q.c, p.g - p.c, 1e-15);
  EXPECT_DOUBLE_EQ(q.r_m, q.r);  // flush magnet follows the core
  EXPECT_NO_THROW(q.validate("test"));
}

TEST(Perturb, MaterialsScaleAndDimensionsAdd) {
  const mesh::CvcaParams& p = *paper().model.cvca;
  const auto& m = paper().model.base.materials;
  const std::vector<Tolerance> ts = {tol(Parameter::Br, 0.03), tol(Parameter::BHScale, 0.05),
                                     tol(Parameter::MagnetLength, 1.5e-4), tol(Parameter::YokeHeight, 5e-5)};
  const PerturbedDesign d = perturb(p, m, ts, {0.02, -0.04, 1e-4, -5e-5});
  EXPECT_DOUBLE_EQ(d.materials.at(p.magnet_material).Br, 1.02 * m.at(p.magnet_material).Br);
  const auto& core = d.materials.at(p.core_material), core0 = m.at(p.core_material);
  ASSERT_EQ(core.bh_B.size(), core0.bh_B.size());
  for (std::size_t i = 0; i < core.bh_B.size(); ++i) EXPECT_DOUBLE_EQ(core.bh_B[i], 0.96 * core0.bh_B[i]);
  EXPECT_EQ(core.bh_H, core0.bh_H);
  EXPECT_DOUBLE_EQ(core.B_knee, 0.96 * core0.B_knee);
  EXPECT_DOUBLE_EQ(d.cvca.l_m, p.l_m + 1e-4);
  EXPECT_DOUBLE_EQ(d.cvca.x3, p.x3 - 5e-5);
  // The nominal materials are untouched.
  EXPECT_DOUBLE_EQ(m.at(p.magnet_material).Br, paper().model.base.materials.at(p.magnet_material).Br);
}

TEST(Perturb, ChecksRefuseBadStudiesBeforeAnyWork) {
  const mesh::CvcaParams& p = *paper().model.cvca;
  const auto& m = paper().model.base.materials;
  ToleranceSpec s;
  s.tolerances = {tol(Parameter::Br, 0.03)};
  EXPECT_NO_THROW(check_tolerances(s, p, m, "f.toml"));
  s.tolerances = {tol(Parameter::Br, 0.03), tol(Parameter::Br, 0.01)};
  EXPECT_THROW(check_tolerances(s, p, m, "f.toml"), common::InputError);  // twice
  s.tolerances = {tol(Parameter::MagnetRadius, 1e-4)};
  EXPECT_THROW(check_tolerances(s, p, m, "f.toml"), common::InputError);  // flush magnet
  s.tolerances = {tol(Parameter::CoilPosition, 2e-3)};
  EXPECT_THROW(check_tolerances(s, p, m, "f.toml"), common::InputError);  // larger than the clearance
  s.tolerances = {tol(Parameter::Br, 1.5)};
  EXPECT_THROW(check_tolerances(s, p, m, "f.toml"), common::InputError);  // -150 %
  s.tolerances = {tol(Parameter::Br, 0.03)};
  s.samples = 0;
  EXPECT_THROW(check_tolerances(s, p, m, "f.toml"), common::InputError);
  s.samples = max_samples + 1;
  EXPECT_THROW(check_tolerances(s, p, m, "f.toml"), common::InputError);
}

TEST(Perturb, TheCaseSectionIsReadInCaseUnits) {
  const auto& spec = *paper().tolerance;
  EXPECT_EQ(spec.samples, 64u);
  EXPECT_EQ(spec.positions, 14u);
  ASSERT_GE(spec.tolerances.size(), 4u);
  EXPECT_EQ(spec.tolerances[0].parameter, Parameter::Br);
  EXPECT_DOUBLE_EQ(spec.tolerances[0].plus_minus, 0.03);
  EXPECT_EQ(spec.tolerances[1].parameter, Parameter::BHScale);
  EXPECT_DOUBLE_EQ(spec.tolerances[1].plus_minus, 0.05);
  EXPECT_EQ(spec.tolerances[2].parameter, Parameter::Gap);
  EXPECT_DOUBLE_EQ(spec.tolerances[2].plus_minus, 5e-5);
}
