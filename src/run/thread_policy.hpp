// How many OpenMP threads a run takes, and a warning when the run's
// processes and threads outnumber the machine's cores.
#pragma once

#include <cstddef>
#include <string>

#include "config/case_config.hpp"

namespace finepack {

// The OpenMP thread count of a run of n spheres: `requested`, else the
// config's run.threads; automatic (0) means one thread below a few thousand
// spheres, where a step is too short for the threads' start-up and
// barriers to pay off, else all `available`.
int run_threads(const CaseConfig& config, int requested, std::size_t n, int available);
// Sets it for this process, all its threads available.
void use_threads(const CaseConfig& config, int requested, std::size_t n);

// The cores this machine has online.
int machine_cores();

// Empty when `processes` x `threads` (the run's processes on this machine,
// each with its threads) fit in `cores`; else what happens and what to do.
// Oversubscribed, a step's barriers and hand-offs wait for threads the
// system has taken off their cores: a run can be a hundred times slower.
std::string oversubscription_warning(int processes, int threads, int cores);

}  // namespace finepack
