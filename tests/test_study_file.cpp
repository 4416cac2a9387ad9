// Study files: listed cases, sweeps, common overrides, and their errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "config/config_error.hpp"
#include "setup/case_setup.hpp"
#include "study/study.hpp"
#include "study/study_file.hpp"

namespace finepack {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)load_study_text(text, "s.toml", "");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string value_of(const StudyCase& c, const std::string& key) {
  std::string v;
  for (const Override& o : c.overrides)
    if (o.key == key) v = o.value;  // the last one wins, as in load_case
  return v;
}

TEST(StudyFile, ListedCasesWithCommonOverrides) {
  const Study s = load_study_text(R"(
name = "sizes"
[set]
"run.end_time" = 0.02
insertion.cells = [5, 5, 6]
[[case]]
name = "d50"
"particles.diameter" = 50e-6
[[case]]
name = "d60"
particles.diameter = 6e-5
run.end_time = 0.03
)",
                                  "s.toml", "");
  EXPECT_EQ(s.name, "sizes");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "d50");
  EXPECT_EQ(value_of(s.cases[0], "run.end_time"), "0.02");
  EXPECT_EQ(value_of(s.cases[0], "insertion.cells"), "[5, 5, 6]");
  EXPECT_EQ(value_of(s.cases[1], "run.end_time"), "0.03");  // the case wins over [set]
  const CaseConfig c = resolve_study_case(s, s.cases[1]);
  EXPECT_EQ(c.name, "d60");
  EXPECT_DOUBLE_EQ(c.particles.diameter, 6e-5);
  EXPECT_DOUBLE_EQ(c.run.end_time, 0.03);
  EXPECT_EQ(c.insertion.cells, (std::array<int, 3>{5, 5, 6}));
}

TEST(StudyFile, SweepIsACartesianProduct) {
  const Study s = load_study_text(R"(
[sweep]
"material.min_separation" = [4e-10, 2e-9]
"particles.diameter" = [50e-6, 60e-6, 70e-6]
)",
                                  "hmin.toml", "");
  EXPECT_EQ(s.name, "hmin");  // the file's stem
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.cases[0].name, "min_separation-4e-10_diameter-5e-05");
  EXPECT_EQ(s.cases[1].name, "min_separation-4e-10_diameter-6e-05");  // the last key varies fastest
  EXPECT_EQ(s.cases[5].name, "min_separation-2e-09_diameter-7e-05");
  const CaseConfig c = resolve_study_case(s, s.cases[4]);
  EXPECT_DOUBLE_EQ(c.material.min_separation, 2e-9);
  EXPECT_DOUBLE_EQ(c.particles.diameter,
                   60e-6);  // exact: floats round-trip through the override text
}

TEST(StudyFile, SweepCrossesListedCasesAndNamesByPattern) {
  const Study s = load_study_text(R"(
[[case]]
name = "mono"
[[case]]
name = "bi"
particles.distribution = "bimodal"
[sweep]
name = "r{particles.ratio}"
particles.ratio = [[2, 8], [5, 5]]
)",
                                  "s.toml", "");
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.cases[0].name, "mono_r2-8");
  EXPECT_EQ(s.cases[3].name, "bi_r5-5");
  EXPECT_EQ(value_of(s.cases[3], "particles.ratio"), "[5, 5]");
  EXPECT_EQ(value_of(s.cases[3], "particles.distribution"), "\"bimodal\"");
}

TEST(StudyFile, PaperCasesUnderCommonOverrides) {
  const Study s = load_study_text("paper = \"quick\"\n[set]\n\"material.min_separation\" = 4e-10\n",
                                  "h04.toml", "");
  ASSERT_EQ(s.cases.size(), 36u);
  const CaseConfig c = resolve_study_case(s, s.cases[0]);
  EXPECT_EQ(c.name, "mono50");
  EXPECT_DOUBLE_EQ(c.material.min_separation, 4e-10);
  EXPECT_EQ(c.insertion.cells, (std::array<int, 3>{6, 6, 20}));
}

TEST(StudyFile, BaseIsRelativeToTheStudyFile) {
  const Study s =
      load_study_text("base = \"../examples/small.toml\"\n", "studies/s.toml", "studies");
  EXPECT_EQ(s.base_file, "examples/small.toml");
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_EQ(s.cases[0].name, "s");
}

TEST(StudyFile, ErrorsNameTheProblem) {
  EXPECT_NE(error_of("[set]\n\"particles.diametr\" = 5e-5\n").find("s.toml:2"), std::string::npos);
  EXPECT_NE(error_of("[set]\n\"particles.diametr\" = 5e-5\n").find("particles.diameter"),
            std::string::npos);
  EXPECT_NE(error_of("[[case]]\n\"run.end_time\" = 0.1\n").find("needs a name"), std::string::npos);
  EXPECT_NE(
      error_of("[[case]]\nname = \"a\"\n[[case]]\nname = \"a\"\n").find("two cases are named 'a'"),
      std::string::npos);
  EXPECT_NE(error_of("[[case]]\nname = \"a/b\"\n").find("folder name"), std::string::npos);
  EXPECT_NE(error_of("[sweep]\n\"run.end_time\" = 0.1\n").find("non-empty array"),
            std::string::npos);
  EXPECT_NE(error_of("[sweep]\n\"run.end_time\" = []\n").find("non-empty array"),
            std::string::npos);
  EXPECT_NE(error_of("[sweep]\nname = \"x{run.dt}\"\n\"run.end_time\" = [0.1]\n").find("not swept"),
            std::string::npos);
  EXPECT_NE(error_of("cases = 3\n").find("unknown study key 'cases'"), std::string::npos);
  EXPECT_NE(error_of("paper = \"medium\"\n").find("quick or full"), std::string::npos);
  EXPECT_NE(error_of("[set]\nname = \"x\"\n").find("cannot set 'name'"), std::string::npos);
  EXPECT_NE(error_of("x = [1,\n").find("not valid TOML"), std::string::npos);
}

}  // namespace
}  // namespace finepack

namespace finepack {
namespace {

TEST(StudyFile, SeedsKey) {
  EXPECT_EQ(load_study_text("seeds = 4\n", "s.toml", "").seeds, 4);
  EXPECT_EQ(load_study_text("name = \"x\"\n", "s.toml", "").seeds, 1);
  for (const char* bad : {"seeds = 0\n", "seeds = 2.5\n", "seeds = \"five\"\n"}) {
    try {
      (void)load_study_text(bad, "s.toml", "");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("s.toml:1: 'seeds' must be a whole number"),
                std::string::npos)
          << e.what();
    }
  }
}

// Every study file in examples/ loads, and each of its cases resolves to a
// configuration that sets up (sizes, lattice, time step): a key renamed or
// a bound tightened breaks the example here, not in a user's long run.
TEST(StudyFile, EveryExampleStudyPreparesEachCase) {
  namespace fs = std::filesystem;
  int studies = 0;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(FINEPACK_SOURCE_DIR) / "examples")) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("study_") || e.path().extension() != ".toml") continue;
    ++studies;
    const Study study = load_study_file(e.path());
    EXPECT_FALSE(study.cases.empty()) << name;
    for (const StudyCase& c : study.cases) {
      EXPECT_NO_THROW((void)prepare_case(resolve_study_case(study, c))) << name << ": " << c.name;
    }
  }
  EXPECT_GE(studies, 6);
}

}  // namespace
}  // namespace finepack
