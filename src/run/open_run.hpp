// Opening a run: a case, or the newest good checkpoint of a run's folder,
// made ready to step: its config, its prepared case, its thread count, and
// the simulation of this process's share (the whole run without mpirun).
// The command line (`finepack run`, `run --resume`) and the Python module
// open runs through these two functions, so they check and refuse alike.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "config/case_config.hpp"
#include "engine/simulation.hpp"
#include "run/checkpoint.hpp"
#include "setup/case_setup.hpp"

namespace finepack {

struct OpenRun {
  CaseConfig config;
  PreparedCase prep;
  std::optional<Checkpoint> resumed;  // the checkpoint a continued run starts from
  std::unique_ptr<Simulation> sim;
};

// The case set up and its simulation built: every mistake of the input
// (ConfigError) before any file is touched. threads: as run_threads.
OpenRun open_case(const CaseConfig& config, int threads);

// The run in `dir` from its newest good checkpoint (the previous one when
// the newest is truncated or corrupted: `note` says so). A run that
// finished at its checkpoint is not reopened: `finished` holds its summary
// and `run` is empty. Throws CheckpointError for a folder without a
// checkpoint that can be read.
struct Reopened {
  std::optional<OpenRun> run;
  std::optional<nlohmann::json> finished;
  std::uint64_t steps = 0;  // the checkpoint's
  std::string note;
};
Reopened open_checkpoint(const std::filesystem::path& dir, int threads);

}  // namespace finepack
