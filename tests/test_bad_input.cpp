// Every class of input mistake, through the real command line: one clear
// message naming the file, the line where known and the key, exit status 2,
// and no output that looks like a finished run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "file_fixtures.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string output;
};

Outcome run_finepack(const std::string& args) {
  const char* bin = std::getenv("FINEPACK_BIN");
  if (!bin) return {-1, "FINEPACK_BIN is not set (run through ctest)"};
  Outcome o;
  FILE* pipe = popen((std::string(bin) + " " + args + " 2>&1").c_str(), "r");
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) o.output += buf.data();
  const int raw = pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = finepack::testing::fresh_dir(
        std::string("bad_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  // Writes the case, runs it, checks status 2 and that no summary appeared;
  // returns the message.
  std::string refuse(const std::string& toml, const std::string& extra = "") {
    const fs::path file = dir_ / "case.toml";
    std::ofstream(file) << toml;
    const Outcome o = run_finepack("run " + file.string() + " --quiet --out " +
                                   (dir_ / "out").string() + " " + extra);
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
    EXPECT_NE(o.output.find("error"), std::string::npos) << o.output;
    return o.output;
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

#define EXPECT_MENTIONS(text, what) EXPECT_NE((text).find(what), std::string::npos) << (text)

TEST_F(BadInput, UnknownKeyNamesLineAndSuggests) {
  const std::string m = refuse("[material]\nfriction = 0.3\nfricton = 0.2\n");
  EXPECT_MENTIONS(m, "case.toml:3");
  EXPECT_MENTIONS(m, "did you mean 'material.friction'");
}

TEST_F(BadInput, WrongType) {
  EXPECT_MENTIONS(refuse("[run]\nend_time = \"long\"\n"), "'run.end_time' expected a number");
}

TEST_F(BadInput, MalformedToml) {
  EXPECT_MENTIONS(refuse("[run\nend_time = 1\n"), "not valid TOML");
}

TEST_F(BadInput, MissingRequiredValue) {
  write("p.csv", "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n0,1e-5,1e-4,1e-4,2e-5,0,0,0,0,0,0\n");
  EXPECT_MENTIONS(refuse("[insertion]\nmethod = \"list\"\nfile = \"p.csv\"\n"), "domain.box");
}

TEST_F(BadInput, NonPositiveAndNonFiniteValues) {
  EXPECT_MENTIONS(refuse("[material]\ndensity = -2500\n"), "'material.density' must be > 0");
  EXPECT_MENTIONS(refuse("[material]\nyoungs_modulus = nan\n"), "finite");
  EXPECT_MENTIONS(refuse("[particles]\ndiameter = 0.0\n"), "'particles.diameter' must be > 0");
}

TEST_F(BadInput, PoissonRatioOutsideRange) {
  EXPECT_MENTIONS(refuse("[material]\npoisson_ratio = 0.5\n"), "(-1, 0.5)");
}

TEST_F(BadInput, NegativeFriction) {
  EXPECT_MENTIONS(refuse("[material]\nrolling_friction = -0.01\n"),
                  "'material.rolling_friction' must be >= 0");
}

TEST_F(BadInput, BimodalSizesInWrongOrder) {
  EXPECT_MENTIONS(refuse("[particles]\ndistribution = \"bimodal\"\nd1 = 1e-4\nd2 = 5e-5\n"), "d1");
}

TEST_F(BadInput, PopulationRatioWithoutWholeCounts) {
  EXPECT_MENTIONS(refuse("[particles]\ndistribution = \"bimodal\"\nratio = [1, 6]\n"), "whole");
}

TEST_F(BadInput, GaussianRangeExcludingTheMean) {
  EXPECT_MENTIONS(
      refuse(
          "[particles]\ndistribution = \"gaussian\"\nmean = 40e-6\nd_min = 50e-6\nd_max = 60e-6\n"),
      "mean");
}

TEST_F(BadInput, BoxTooSmallForTheParticles) {
  EXPECT_MENTIONS(refuse("[insertion]\ncells = [2, 2, 3]\n"), "too small");
}

TEST_F(BadInput, LatticeCellNotLargerThanTheSpheres) {
  EXPECT_MENTIONS(refuse("[insertion]\ncell_factor = 0.9\n"), "insertion.cell_factor");
}

TEST_F(BadInput, OverlappingParticlesInAList) {
  write("p.csv",
        "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n0,2e-5,1e-4,1e-4,5e-5,0,0,0,0,0,0\n7,2e-5,1.2e-4,1e-4,"
        "5e-5,0,0,0,0,0,0\n");
  const std::string m =
      refuse("[insertion]\nmethod = \"list\"\nfile = \"p.csv\"\n[domain]\nbox = [5e-4, 5e-4]\n");
  EXPECT_MENTIONS(m, "p.csv:3");
  EXPECT_MENTIONS(m, "overlap");
}

TEST_F(BadInput, NonPositiveRadiusInAList) {
  write("p.csv", "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n0,-2e-5,1e-4,1e-4,5e-5,0,0,0,0,0,0\n");
  EXPECT_MENTIONS(
      refuse("[insertion]\nmethod = \"list\"\nfile = \"p.csv\"\n[domain]\nbox = [5e-4, 5e-4]\n"),
      "p.csv:2");
}

TEST_F(BadInput, ListSpanningAnAbsurdHeight) {
  write("p.csv",
        "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n0,2e-5,1e-4,1e-4,5e-5,0,0,0,0,0,0\n1,2e-5,1e-4,1e-4,"
        "2e45,0,0,0,0,0,0\n");
  EXPECT_MENTIONS(
      refuse("[insertion]\nmethod = \"list\"\nfile = \"p.csv\"\n[domain]\nbox = [5e-4, 5e-4]\n"),
      "in metres");
}

TEST_F(BadInput, TimeStepAboveTheSafeOne) {
  EXPECT_MENTIONS(refuse("[run]\ndt = 5e-7\n"), "above the safe time step");
}

TEST_F(BadInput, BadOverrideOnTheCommandLine) {
  EXPECT_MENTIONS(refuse("", "--set particles.diamter=1e-4"), "did you mean 'particles.diameter'");
}

// Several materials: a name nothing defines, and a constant the chosen law
// reads that a material does not give (examples/two_materials.toml, edited).
TEST_F(BadInput, MaterialsThatDoNotFit) {
  std::ifstream in(std::string(FINEPACK_SOURCE_DIR) + "/examples/two_materials.toml");
  const std::string two((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(two.empty());
  std::string stray = two;
  stray.replace(stray.find("floor_material = \"steel\""), 25, "floor_material = \"steal\"");
  EXPECT_MENTIONS(refuse(stray), "'domain.floor_material' = \"steal\" is no [[materials]] name");
  EXPECT_MENTIONS(refuse(two, "--set forces.normal_law=\\\"jkr\\\" --set forces.vdw=false"),
                  "does not give 'work_of_adhesion'");
  EXPECT_MENTIONS(refuse(two, "--set material.friction=0.5"), "cannot be used together");
}

TEST_F(BadInput, OutputFolderHoldingAnotherRun) {
  const std::string toml =
      "[insertion]\ncells = [4, 4, 2]\n[run]\nend_time = 1e-5\n[output]\nvtu_interval = 0\n";
  std::ofstream(dir_ / "case.toml") << toml;
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(run_finepack("run " + (dir_ / "case.toml").string() + " --quiet --out " + out).status,
            0);
  const Outcome again =
      run_finepack("run " + (dir_ / "case.toml").string() + " --quiet --out " + out);
  EXPECT_EQ(again.status, 2);
  EXPECT_MENTIONS(again.output, "--overwrite");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json")) << "the earlier run must be kept";
}

}  // namespace
