// The paper's 36 cases (docs/PHYSICS.md section 7) as the study defines them.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "config/config_error.hpp"
#include "setup/case_setup.hpp"
#include "study/paper_study.hpp"

namespace finepack {
namespace {

bool has_case(const Study& s, const std::string& name) {
  return std::any_of(s.cases.begin(), s.cases.end(),
                     [&](const StudyCase& c) { return c.name == name; });
}

TEST(StudyPaper, ThirtySixCasesInThreeFamilies) {
  const Study s = paper_study(PaperScale::kQuick);
  ASSERT_EQ(s.cases.size(), 36u);
  std::map<std::string, int> families;
  for (const StudyCase& c : s.cases) ++families[resolve_study_case(s, c).particles.distribution];
  EXPECT_EQ(families["monosized"], 6);
  EXPECT_EQ(families["bimodal"], 15);
  EXPECT_EQ(families["gaussian"], 15);
  EXPECT_NO_THROW(check_case_names(s));
  for (const char* name : {"mono50", "mono100", "bi50-60_2-8", "bi50-80_4-6", "bi50-100_8-2",
                           "gauss55_S1", "gauss65_S3", "gauss75_S5"})
    EXPECT_TRUE(has_case(s, name)) << name;
}

TEST(StudyPaper, CasesCarryThePapersParameters) {
  const Study s = paper_study(PaperScale::kFull);
  const auto find = [&](const std::string& name) {
    for (const StudyCase& c : s.cases)
      if (c.name == name) return resolve_study_case(s, c);
    throw std::runtime_error("no case " + name);
  };
  const CaseConfig mono = find("mono70");
  EXPECT_EQ(mono.name, "mono70");
  EXPECT_DOUBLE_EQ(mono.particles.diameter, 70e-6);
  ASSERT_TRUE(mono.run.dt.has_value());
  EXPECT_DOUBLE_EQ(*mono.run.dt, 1e-7);  // the paper's step
  EXPECT_DOUBLE_EQ(mono.run.end_time, 0.1);

  const CaseConfig bi = find("bi50-80_4-6");
  EXPECT_EQ(bi.particles.distribution, "bimodal");
  EXPECT_DOUBLE_EQ(bi.particles.d1, 50e-6);
  EXPECT_DOUBLE_EQ(bi.particles.d2, 80e-6);
  EXPECT_EQ(bi.particles.ratio, (std::vector<double>{4.0, 6.0}));
  EXPECT_FALSE(bi.run.dt.has_value());  // "auto"
  EXPECT_DOUBLE_EQ(bi.run.end_time, 0.12);

  const CaseConfig g = find("gauss65_S3");
  EXPECT_EQ(g.particles.distribution, "gaussian");
  EXPECT_DOUBLE_EQ(g.particles.mean, 65e-6);
  EXPECT_DOUBLE_EQ(g.particles.deviation, 3e-6);
  EXPECT_DOUBLE_EQ(g.particles.d_min, 50e-6);
  EXPECT_DOUBLE_EQ(g.particles.d_max, 80e-6);
  EXPECT_DOUBLE_EQ(g.run.end_time, 0.1);
  EXPECT_EQ(g.insertion.cells, (std::array<int, 3>{15, 15, 20}));
}

// Every quick case builds: whole bimodal counts, a box of at least 2.5
// largest diameters, a time step the engine accepts.
TEST(StudyPaper, QuickCasesAllPrepare) {
  const Study s = paper_study(PaperScale::kQuick);
  for (const StudyCase& c : s.cases) {
    const CaseConfig config = resolve_study_case(s, c);
    EXPECT_EQ(config.insertion.cells, (std::array<int, 3>{6, 6, 20})) << c.name;
    EXPECT_DOUBLE_EQ(config.run.end_time, 0.05) << c.name;
    const PreparedCase prep = prepare_case(config);
    EXPECT_EQ(prep.particles.size(), 720u) << c.name;
    EXPECT_GE(std::min(prep.domain.lx, prep.domain.ly), 2.5 * 2.0 * prep.r_max) << c.name;
  }
}

TEST(StudyPaper, ScaleNames) {
  EXPECT_EQ(parse_paper_scale("quick"), PaperScale::kQuick);
  EXPECT_EQ(parse_paper_scale("full"), PaperScale::kFull);
  EXPECT_THROW(parse_paper_scale("medium"), ConfigError);
  EXPECT_EQ(paper_study(PaperScale::kFull).name, "paper-full");
}

}  // namespace
}  // namespace finepack
