// What summary.json says of a run besides the packing's measurements: the
// run's facts, and under mpirun what each process cost.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>

#include "config/case_config.hpp"
#include "engine/simulation.hpp"
#include "parallel/partition.hpp"
#include "setup/case_setup.hpp"

namespace finepack {

// Steps, times, the last step's statistics, the resolved config and the
// units of the summary's keys. memory_stepping: the peak resident memory at
// the end of the stepping (B); `pour`, where a [pour] stands.
nlohmann::json run_summary(const CaseConfig& config, const PreparedCase& prep,
                           const Simulation& sim, const Energy& e, double wall, bool settled,
                           bool resumed, std::size_t memory_stepping, std::size_t snapshots,
                           const PourState& pour = {});

// What each process of a run over several cost (on the root; null
// elsewhere): its particles, its copies of its neighbours', the wall time
// it spent exchanging them and waiting for the others, and the imbalance,
// the slowest process's work (stepping less exchange and waiting) over the
// mean. Collective.
nlohmann::json share_costs(const parallel::Partition& share, double wall);

}  // namespace finepack
