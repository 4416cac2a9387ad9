// Checkpoints: a run interrupted at an arbitrary step and resumed (with
// another thread count) ends bit-identical to an uninterrupted one; a bad
// newest checkpoint falls back to the previous one.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/load_case.hpp"
#include "file_fixtures.hpp"
#include "run/checkpoint.hpp"
#include "run/run_case.hpp"
#include "run_fixtures.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

using testing::quiet;
using testing::slurp;

fs::path fresh(const std::string& name) { return testing::fresh_dir("ckpt_" + name); }

CaseConfig small_case() {
  // 75 spheres, 3 ms: they fall, touch the floor and each other.
  return load_case("", {{"insertion.cells", "[5, 5, 3]"},
                        {"run.end_time", "0.003"},
                        {"run.checkpoint_interval", "0.0005"},
                        {"output.vtu_interval", "0.001"}});
}

TEST(Checkpoint, ResumedRunIsBitIdenticalForAnotherThreadCount) {
  const CaseConfig c = small_case();
  const fs::path whole = fresh("whole");
  run_case(c, quiet(whole, 1));

  const fs::path cut = fresh("cut");
  RunOptions o = quiet(cut, 2);
  o.stop_after_steps = 12345;  // not a multiple of any output interval
  EXPECT_THROW(run_case(c, o), RunInterrupted);
  EXPECT_FALSE(fs::exists(cut / "summary.json"));
  resume_run(cut, quiet(cut, 1));
  omp_set_num_threads(2);

  EXPECT_EQ(slurp(whole / "particles.csv"), slurp(cut / "particles.csv"));
  EXPECT_EQ(slurp(whole / "energy.csv"), slurp(cut / "energy.csv"));
  EXPECT_EQ(slurp(whole / "contacts.csv"), slurp(cut / "contacts.csv"));
  EXPECT_EQ(slurp(whole / "particles.pvd"), slurp(cut / "particles.pvd"));
}

TEST(Checkpoint, ResumingAFinishedRunLeavesItUntouched) {
  const fs::path dir = fresh("finished");
  run_case(small_case(), quiet(dir, 1));
  const std::string particles = slurp(dir / "particles.csv");
  const std::string summary = slurp(dir / "summary.json");
  const std::string energy = slurp(dir / "energy.csv");
  const auto summary_time = fs::last_write_time(dir / "summary.json");
  const RunResult r = resume_run(dir, quiet(dir, 2));
  omp_set_num_threads(2);
  EXPECT_TRUE(r.already_finished);
  EXPECT_EQ(r.summary.value("steps", 0), nlohmann::json::parse(summary).value("steps", 0));
  EXPECT_EQ(particles, slurp(dir / "particles.csv"));
  EXPECT_EQ(summary, slurp(dir / "summary.json"));
  EXPECT_EQ(energy, slurp(dir / "energy.csv"));
  EXPECT_EQ(summary_time, fs::last_write_time(dir / "summary.json"));
}

TEST(Checkpoint, SettledRunIsFinishedToo) {
  // A run that came to rest stops before end_time: its last checkpoint is
  // not at end_time, and resuming it must not step it further.
  const fs::path dir = fresh("settled");
  CaseConfig c = small_case();
  c.run.end_time = 1.0;
  c.run.settle_check_interval = 0.001;
  c.run.settle_min_time = 0.002;
  c.run.settle_ke_fraction = 1e3;  // at rest at the first checks after settle_min_time
  run_case(c, quiet(dir, 1));
  const std::string particles = slurp(dir / "particles.csv");
  const std::string summary = slurp(dir / "summary.json");
  ASSERT_TRUE(nlohmann::json::parse(summary).value("settled", false));
  EXPECT_TRUE(resume_run(dir, quiet(dir, 1)).already_finished);
  EXPECT_EQ(particles, slurp(dir / "particles.csv"));
  EXPECT_EQ(summary, slurp(dir / "summary.json"));
}

TEST(Checkpoint, CorruptedNewestFallsBackToThePrevious) {
  const CaseConfig c = small_case();
  const fs::path whole = fresh("whole2");
  run_case(c, quiet(whole, 1));
  const fs::path cut = fresh("corrupt");
  RunOptions o = quiet(cut, 1);
  o.stop_after_steps = 17001;
  EXPECT_THROW(run_case(c, o), RunInterrupted);
  ASSERT_TRUE(fs::exists(cut / kPreviousCheckpointFile));
  {
    std::fstream f(cut / kCheckpointFile, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x5a');  // one flipped byte in the payload
  }
  std::string note;
  EXPECT_THROW(read_checkpoint_file(cut / kCheckpointFile), CheckpointError);
  (void)read_latest_checkpoint(cut, note);
  EXPECT_NE(note.find("checksum"), std::string::npos) << note;
  resume_run(cut, quiet(cut, 1));
  // Resuming from an earlier checkpoint replays the same steps exactly.
  EXPECT_EQ(slurp(whole / "particles.csv"), slurp(cut / "particles.csv"));
}

TEST(Checkpoint, TruncatedFileIsReported) {
  const fs::path cut = fresh("trunc");
  RunOptions o = quiet(cut, 1);
  o.stop_after_steps = 500;
  EXPECT_THROW(run_case(small_case(), o), RunInterrupted);
  const std::string bytes = slurp(cut / kCheckpointFile);
  {
    std::ofstream f(cut / kCheckpointFile, std::ios::binary | std::ios::trunc);
    f << bytes.substr(0, bytes.size() / 2);
  }
  try {
    read_checkpoint_file(cut / kCheckpointFile);
    FAIL() << "a truncated checkpoint must be refused";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace finepack
