// `finepack plot` end to end on the tiny study: the executable finds the
// script, Debian's Python draws the figures. Skipped where the executable
// (FINEPACK_BIN, set by ctest) or numpy and matplotlib are missing.
#include <gtest/gtest.h>

#include <cstdlib>

#include "study/child_program.hpp"
#include "study/plot_launcher.hpp"
#include "study/study_runner.hpp"
#include "study_fixtures.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

TEST(StudyPlot, DrawsTheFiguresOfATinyStudy) {
  const char* bin = std::getenv("FINEPACK_BIN");
  if (!bin || !fs::exists(bin)) GTEST_SKIP() << "FINEPACK_BIN not set (run through ctest)";
  if (run_program({plot_interpreter(), "-c", "import numpy, matplotlib"}) != 0)
    GTEST_SKIP() << plot_interpreter() << " lacks numpy or matplotlib";

  const fs::path dir = testing::fresh_dir("plot");
  StudyOptions o;
  o.out_dir = dir;
  o.threads = 1;
  o.quiet = true;
  run_study(testing::tiny_study(), o);
  ASSERT_EQ(run_program({bin, "plot", dir.string(), "--formats", "png"}), 0);
  for (const char* f :
       {"fig01_packing_a.png", "fig04_monosized.png", "fig05_bimodal.png",
        "fig07_rdf_monosized.png", "fig08_rdf_bimodal.png", "fig10_forces_monosized_contact.png",
        "fig11_forces_bimodal_particle.png"}) {
    EXPECT_TRUE(fs::exists(dir / "figures" / f)) << f;
  }
}

TEST(StudyPlot, FindsTheScript) {
  const fs::path script = find_plot_script();
  EXPECT_EQ(script.filename(), "plot_study.py");
  EXPECT_TRUE(fs::exists(script));
}

}  // namespace
}  // namespace finepack
