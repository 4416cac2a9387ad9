// A small cohesive packing through the whole run path: it settles on the
// floor, nothing sinks into it or leaves the box, and every output is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "file_fixtures.hpp"
#include "insertion/particle_csv.hpp"
#include "run/health_check.hpp"
#include "run/run_case.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

using testing::fresh_dir;

TEST(EnginePacking, SmallCohesivePackingSettlesOnTheFloor) {
  const CaseConfig c = load_case(
      "",
      {{"insertion.cells", "[5, 5, 6]"}, {"run.end_time", "0.05"}, {"output.vtu_interval", "0"}});
  RunOptions o;
  o.out_dir = fresh_dir("packing");
  o.quiet = true;
  const RunResult r = run_case(c, o);
  const nlohmann::json& s = r.summary;
  EXPECT_EQ(s["n_particles"], 150);
  EXPECT_TRUE(s["settled"].get<bool>()) << "KE " << s["kinetic_energy"];
  EXPECT_EQ(s["history_lost"], 0);

  const Particles p = read_particle_csv(o.out_dir / "particles.csv", 2500.0);
  const double top_start = 6 * 1.1 * 50e-6;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Contact overlaps under a few particle weights are nanometres.
    EXPECT_GT(p.position[i].z - p.radius[i], -0.01 * p.radius[i])
        << "particle " << i << " sank into the floor";
    EXPECT_LT(p.position[i].z, top_start) << "particle " << i << " rose above the start";
    EXPECT_GE(p.position[i].x, 0.0);
    EXPECT_LT(p.position[i].x, s["box_lengths"][0].get<double>());
  }
  // A loose cohesive bed: porosity well above random close packing's 0.36
  // and below a gas; coordination between a chain (2) and dense packing (6).
  EXPECT_GT(s["porosity"].get<double>(), 0.40);
  EXPECT_LT(s["porosity"].get<double>(), 0.75);
  EXPECT_GT(s["coordination_number"].get<double>(), 2.0);
  EXPECT_LT(s["coordination_number"].get<double>(), 6.5);
  for (const char* f :
       {"summary.json", "particles.csv", "contacts.csv", "rdf.csv", "coordination.csv",
        "forces.csv", "energy.csv", "particles.pvd", "particles_0000.vtu", "particles_0001.vtu"}) {
    EXPECT_TRUE(fs::exists(o.out_dir / f)) << f;
  }
}

TEST(EnginePacking, SameSeedSameNumbersDifferentSeedDifferent) {
  auto porosity_of = [](const std::string& seed, const std::string& tag) {
    const CaseConfig c = load_case("", {{"insertion.cells", "[4, 4, 3]"},
                                        {"run.end_time", "0.004"},
                                        {"insertion.seed", seed},
                                        {"output.vtu_interval", "0"}});
    RunOptions o;
    o.out_dir = fresh_dir("seed" + tag);
    o.quiet = true;
    return run_case(c, o).summary["kinetic_energy"].get<double>();
  };
  const double a = porosity_of("5", "a");
  const double b = porosity_of("5", "b");
  const double c = porosity_of("6", "c");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(EnginePacking, NumericalFailureNamesTheContactAndKeepsTheState) {
  const CaseConfig c = load_case("", {{"insertion.cells", "[5, 5, 6]"},
                                      {"run.dt", "1e-5"},
                                      {"run.force_dt", "true"},
                                      {"output.vtu_interval", "0"}});
  RunOptions o;
  o.out_dir = fresh_dir("failure");
  o.quiet = true;
  try {
    run_case(c, o);
    FAIL() << "a 60x too large time step must fail";
  } catch (const NumericalFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("overlap"), std::string::npos) << what;
    EXPECT_NE(what.find("above the safe"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::exists(o.out_dir / "failed_state.csv"));
  EXPECT_TRUE(fs::exists(o.out_dir / "failure.json"));
  EXPECT_FALSE(fs::exists(o.out_dir / "summary.json")) << "a failed run must not look finished";
}

TEST(EnginePacking, OutputFolderHoldingARunIsRefusedUnlessOverwrite) {
  const CaseConfig c = load_case(
      "",
      {{"insertion.cells", "[4, 4, 2]"}, {"run.end_time", "1e-5"}, {"output.vtu_interval", "0"}});
  RunOptions o;
  o.out_dir = fresh_dir("refuse");
  o.quiet = true;
  run_case(c, o);
  EXPECT_THROW(run_case(c, o), ConfigError);
  o.overwrite = true;
  EXPECT_NO_THROW(run_case(c, o));
}

}  // namespace
}  // namespace finepack
