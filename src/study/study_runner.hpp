// Runs a study into a folder of case folders, resuming after an
// interruption: a case is finished when <dir>/<case>/summary.json exists
// (run_case writes it last). Each case runs into <case>.partial and is
// renamed when done, so a case folder always holds a whole run. A leftover
// .partial folder continues from its checkpoint (Ctrl-C writes one, runs
// also write them periodically) when it holds one of the same case, and is
// discarded otherwise.
//
// Every case is resolved and checked (config, safe time step) before the
// first one runs. A finished case whose stored config differs from the
// study's is an error: resuming into a folder made with another scale or
// other --set values would mix two studies.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/load_case.hpp"
#include "study/study.hpp"

namespace finepack {

struct StudyOptions {
  std::filesystem::path out_dir;  // the study folder
  // Cases run at once. Each runs single-threaded when jobs > 1, which uses
  // the cores better than threading one small bed (results do not depend on
  // the thread count, bit for bit).
  int jobs = 1;
  int threads = 0;  // per case; 0: all cores when jobs == 1, else 1
  // Processes per case: above 1, each case runs as `mpirun -np processes
  // finepack run` (the same results, bit for bit), `threads` each.
  int processes = 1;
  bool quiet = false;           // no progress lines (errors still)
  std::vector<Override> extra;  // --set for every case, applied last
  // Run only the cases whose names contain one of these (all when empty);
  // the table and study.json still list the whole study.
  std::vector<std::string> only;
  std::uint64_t stop_after_steps = 0;  // tests: interrupt each case after this step
};

struct StudyReport {
  std::size_t total = 0;    // cases selected to run
  std::size_t skipped = 0;  // already finished
  std::size_t ran = 0;      // finished by this invocation
  std::vector<std::string> failed;
  bool interrupted = false;  // SIGINT/SIGTERM: the running cases saved checkpoints
};

StudyReport run_study(const Study& study, const StudyOptions& options);

// The first config key whose value differs between a finished case's
// summary config and the study's resolved config, as "key: a vs b"; empty
// when they agree. Keys that do not change results (threads, progress,
// output folder, checkpoint intervals) and keys only one side knows are
// ignored.
std::string config_difference(const nlohmann::json& stored, const nlohmann::json& wanted);

}  // namespace finepack
