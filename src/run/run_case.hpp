// A whole run of one case: prepare, advance with outputs and the rest
// criterion, analyse the final packing, write every output file.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "config/case_config.hpp"
#include "engine/simulation.hpp"

namespace finepack {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: config.output.dir
  bool quiet = false;
  bool overwrite = false;
  int threads = 0;  // 0: the config's run.threads
  // Tests: behave as if interrupted right after this step (0: never).
  std::uint64_t stop_after_steps = 0;
};

// A run stopped by SIGINT/SIGTERM (or stop_after_steps) after saving its
// checkpoint.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunResult {
  nlohmann::json summary;  // what summary.json holds
  std::filesystem::path out_dir;
  bool already_finished = false;  // resume_run found a finished run and left it as it was
};

RunResult run_case(const CaseConfig& config, const RunOptions& options);

class RunLoop;
struct PreparedCase;
// The files of a run's end in `dir`: particles.csv, the analysis files and
// summary.json (written last), and, in the loop's own folder, the final
// energy row, snapshot and checkpoint; elsewhere a one-snapshot
// particles.pvd. Returns the summary.
nlohmann::json write_final_outputs(const CaseConfig& config, const PreparedCase& prep,
                                   Simulation& sim, RunLoop& loop, bool resumed,
                                   const std::filesystem::path& dir);

// Continues the run in `dir` from its newest good checkpoint (the previous
// one when the newest is truncated or corrupted), appending to its outputs.
// The result is bit-identical to an uninterrupted run, for any thread count.
// A run that already finished is left untouched: its summary is returned
// with `already_finished` set.
RunResult resume_run(const std::filesystem::path& dir, const RunOptions& options);

// An evaluation of a state's interacting pairs that can be repeated, each
// time giving the same records in the same order (Simulation::for_each_pair).
using PairSource = std::function<void(const PairVisitor&)>;

// The measurements of a final state (also `finepack analyze`): porosity,
// coordination, RDF and, when `pairs` is given, the force distributions and
// contacts.csv, written to out_dir (empty: no files); returns their summary
// fields. `pairs` is null when the forces are unknown.
nlohmann::json analyze_state(const Particles& particles, const Domain& domain,
                             const PairSource* pairs, const CaseConfig& config,
                             const std::filesystem::path& out_dir);

}  // namespace finepack
