// One case of a study run over several processes: the study stays one
// process and starts `mpirun -np N` of this executable's `run` for the
// case, into the case's folder, as a user would by hand. The run's bits do
// not depend on N (docs/PARALLEL.md), so a study's table is the same.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/load_case.hpp"

namespace finepack {

struct CaseLaunch {
  int processes = 2;
  bool share_cores = false;  // other cases run beside it: no binding of processes to cores
  int threads = 0;           // per process; 0: the case's run.threads
  bool quiet = false;
  std::string base_file;            // empty: the built-in default case
  std::vector<Override> overrides;  // over the base file, in order
  std::filesystem::path out_dir;
  bool resume = false;  // continue the checkpoint in out_dir instead
};

// Throws ConfigError, before any case runs, when mpirun is not on PATH or
// would refuse to start (root without OpenMPI's two permissions).
void check_mpirun_usable();

// Runs the case and returns its summary.json. Throws RunInterrupted when a
// stop signal made it save a checkpoint, std::runtime_error when it failed.
nlohmann::json run_case_over_processes(const CaseLaunch& launch);

}  // namespace finepack
