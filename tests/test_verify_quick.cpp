// The quick verification suite (`finepack verify --quick`, docs/VERIFICATION.md)
// run in-process: every check of every test family must pass. One test per
// family, so that ctest runs them side by side and names the one that fails.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "file_fixtures.hpp"
#include "laws/hamaker.hpp"
#include "laws/hertz.hpp"
#include "setup/time_step.hpp"
#include "verify/report.hpp"
#include "verify/suite.hpp"
#include "verify/theory.hpp"

namespace finepack {
namespace {

// Every family of the suite, by id.
const std::vector<std::string> kFamilies{"elastic_impact", "restitution",   "oblique_impact",
                                         "rolling",        "van_der_waals", "conservation",
                                         "convergence",    "jkr",           "dmt",
                                         "walls",          "mesh_walls"};

class VerifyQuick : public ::testing::TestWithParam<std::string> {};

TEST_P(VerifyQuick, AllChecksPass) {
  verify::SuiteOptions options;
  options.quick = true;
  options.only = {GetParam()};
  options.out_dir = testing::fresh_dir("verify_" + GetParam());
  options.echo = false;
  const verify::SuiteResult result = verify::run_suite(options);
  ASSERT_EQ(result.families.size(), 1u) << "no family named " << GetParam();
  EXPECT_GT(result.table.rows().size(), 0u);
  EXPECT_TRUE(result.table.all_passed()) << verify::failures_text(result.table);
  std::filesystem::remove_all(options.out_dir);
}

INSTANTIATE_TEST_SUITE_P(Families, VerifyQuick, ::testing::ValuesIn(kFamilies),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// The family ids above are the suite's: a family added later must be added here.
TEST(VerifySuite, EveryFamilyIsTested) {
  std::vector<std::string> ids;
  for (const verify::Family& f : verify::all_families()) ids.push_back(f.id);
  EXPECT_EQ(ids, kFamilies);
}

// The suite's yardsticks are written out independently of src/laws; the two
// transcriptions must agree.
TEST(VerifyTheory, AgreesWithTheEngineLaws) {
  const double h_values[] = {2e-9, 1e-8, 1e-7};
  for (double h : h_values) {
    const double a = verify::theory::hamaker_force_spheres(6.5e-20, 25e-6, 40e-6, h);
    const double b = laws::hamaker_sphere_sphere(6.5e-20, 25e-6, 40e-6, h);
    EXPECT_NEAR(a, b, 1e-9 * b) << h;
    const double c = verify::theory::hamaker_force_plane(6.5e-20, 25e-6, h);
    const double d = laws::hamaker_sphere_plane(6.5e-20, 25e-6, h);
    EXPECT_NEAR(c, d, 1e-9 * d) << h;
  }
  const laws::Material mat;
  const verify::theory::Collision pair = verify::theory::sphere_sphere(25e-6, 25e-6, mat.density);
  // hertz_collision_time uses Johnson's rounded 2.868.
  const double t_engine =
      laws::hertz_collision_time(mat.contact_modulus(), pair.r_eff, pair.m_eff, 0.1);
  const double t_theory = verify::theory::hertz_duration(mat.contact_modulus(), pair, 0.1);
  EXPECT_NEAR(t_engine, t_theory, 2e-4 * t_theory);
}

TEST(VerifyTable, ToleranceKinds) {
  verify::CheckTable t;
  t.relative("rel pass", 1.0005, 1.0, 1e-3);
  t.relative("rel fail", 1.002, 1.0, 1e-3);
  t.absolute("abs pass", 0.5, 0.0, 0.5);
  t.absolute("nan fails", NAN, 0.0, 1.0);
  t.at_least("bound pass", 3.0, 2.0);
  t.at_least("bound fail", 1.0, 2.0);
  ASSERT_EQ(t.rows().size(), 6u);
  EXPECT_TRUE(t.rows()[0].passed());
  EXPECT_FALSE(t.rows()[1].passed());
  EXPECT_TRUE(t.rows()[2].passed());
  EXPECT_FALSE(t.rows()[3].passed());
  EXPECT_TRUE(t.rows()[4].passed());
  EXPECT_FALSE(t.rows()[5].passed());
  EXPECT_EQ(t.failures(), 3u);
}

}  // namespace
}  // namespace finepack
