// Case files and overrides: keys, types, values and the safe time step.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "config/param_table.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

std::string error_of(const std::string& toml, std::vector<Override> o = {}) {
  try {
    const CaseConfig c = load_case_text(toml, "case.toml", o);
    (void)prepare_case(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultIsThePapersMonosized50umCase) {
  const CaseConfig c = load_case("");
  EXPECT_EQ(c.particles.distribution, "monosized");
  EXPECT_DOUBLE_EQ(c.particles.diameter, 50e-6);
  EXPECT_EQ(c.insertion.cells[0] * c.insertion.cells[1] * c.insertion.cells[2], 4500);
  EXPECT_DOUBLE_EQ(c.material.youngs_modulus, 1e7);
  EXPECT_DOUBLE_EQ(*c.run.dt, 1e-7);
}

TEST(Config, ReadsTablesAndOverrides) {
  const CaseConfig c = load_case_text(
      "[material]\nfriction = 0.5\n[run]\ndt = \"auto\"\n", "t.toml",
      {parse_override("particles.diameter=1e-4"), parse_override("forces.vdw=false")});
  EXPECT_DOUBLE_EQ(c.material.friction, 0.5);
  EXPECT_FALSE(c.run.dt.has_value());
  EXPECT_DOUBLE_EQ(c.particles.diameter, 1e-4);
  EXPECT_FALSE(c.laws.vdw);
}

TEST(Config, UnknownKeySuggestsTheNearest) {
  const std::string e = error_of("[material]\nyoungs_modulos = 1e7\n");
  EXPECT_NE(e.find("case.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("material.youngs_modulus"), std::string::npos) << e;
}

TEST(Config, WrongTypeAndBadValuesAreNamed) {
  EXPECT_NE(
      error_of("[material]\ndensity = \"heavy\"\n").find("'material.density' expected a number"),
      std::string::npos);
  EXPECT_NE(error_of("[material]\npoisson_ratio = 0.6\n").find("(-1, 0.5)"), std::string::npos);
  EXPECT_NE(error_of("[material]\nfriction = -0.1\n").find(">= 0"), std::string::npos);
  EXPECT_NE(error_of("[particles]\ndiameter = 0\n").find("> 0"), std::string::npos);
  EXPECT_NE(error_of("x = [1,\n").find("not valid TOML"), std::string::npos);
}

TEST(Config, BimodalRatioMustGiveWholeCounts) {
  const std::string e = error_of(
      "[particles]\ndistribution = \"bimodal\"\nd1 = 5e-5\nd2 = 1e-4\nratio = [3, 7]\n"
      "[insertion]\ncells = [5, 5, 5]\n");
  EXPECT_NE(e.find("whole"), std::string::npos) << e;
}

TEST(Config, TimeStepAboveTheSafeOneIsRefusedUnlessForced) {
  const std::string toml = "[run]\ndt = 1e-6\n";
  EXPECT_NE(error_of(toml).find("above the safe time step"), std::string::npos);
  EXPECT_EQ(error_of(toml + "force_dt = true\n"), "");
}

TEST(Config, AutoTimeStepIsSafeAndExplained) {
  const PreparedCase p = prepare_case(load_case_text("[run]\ndt = \"auto\"\n", "t.toml"));
  EXPECT_EQ(p.forces.dt, p.time_step.safe_dt);
  EXPECT_GT(p.forces.dt, 1e-8);
  EXPECT_LT(p.forces.dt, 1e-6);
  EXPECT_NE(p.time_step.explanation.find("Rayleigh"), std::string::npos);
}

TEST(Config, AutoCutoffMakesTheForceAThousandthOfTheWeight) {
  const PreparedCase p = prepare_case(load_case(""));
  const double h = p.forces.reaches.cutoff;
  const double r = 25e-6, weight = 4.0 / 3.0 * 3.14159265358979 * r * r * r * 2500 * 9.81;
  const double plane = 2 * 6.5e-20 * r * r * r / (3 * h * h * (h + 2 * r) * (h + 2 * r));
  EXPECT_NEAR(plane / weight, 1e-3, 1e-9);
}

TEST(Config, EveryKeyRoundTripsThroughItsJson) {
  // The resolved config in summary.json must read back to the same values.
  const CaseConfig c = load_case(
      "", {parse_override("material.hamaker=1e-19"), parse_override("insertion.cells=[3,4,5]")});
  const nlohmann::json resolved = config_to_json(c);
  std::vector<Override> back;
  for (const auto& [k, v] : resolved.items()) back.push_back({k, v.dump()});
  const CaseConfig d = load_case("", back);
  EXPECT_EQ(config_to_json(c), config_to_json(d));
}

}  // namespace
}  // namespace finepack

namespace finepack {
namespace {

TEST(Config, DocsListEveryKeyAsTheTableDoes) {
  std::ifstream in(std::string(FINEPACK_SOURCE_DIR) + "/docs/CONFIG.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_NE(doc.str().find(params_markdown()), std::string::npos)
      << "docs/CONFIG.md is stale: regenerate it with `finepack params`";
}

// Every example case file loads and sets up (sizes, insertion, walls, time
// step): a key renamed or a bound tightened breaks the example here.
TEST(Config, EveryExampleCasePrepares) {
  namespace fs = std::filesystem;
  int cases = 0;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(FINEPACK_SOURCE_DIR) / "examples")) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("study_") || e.path().extension() != ".toml") continue;
    ++cases;
    EXPECT_NO_THROW((void)prepare_case(load_case(e.path().string()))) << name;
  }
  EXPECT_GE(cases, 12);
}

}  // namespace
}  // namespace finepack
