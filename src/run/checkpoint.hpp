// Checkpoints: the whole state of a run (particles with forces, neighbour
// list with contact history, step, the run's own bookkeeping and the resolved
// config) in a versioned binary file with a checksum, written atomically.
// The previous checkpoint is kept as checkpoint.prev.bin, so a write that
// dies half-way, or a corrupted file, still leaves a good one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "boundary/domain.hpp"
#include "engine/simulation.hpp"
#include "insertion/pour.hpp"

namespace finepack {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the run loop needs besides the simulation state.
struct RunBookkeeping {
  double pe_initial = 0.0;  // J, for the rest criterion
  std::int32_t rest_hits = 0;
  double wall_time = 0.0;         // s spent stepping before this checkpoint
  std::vector<double> vtu_times;  // s, snapshots written so far
  std::vector<std::string> vtu_files;
  std::uint64_t events_made = 0;  // the case's [[events]] made so far
  PourState pour;                 // the pour's batches made so far
};

struct Checkpoint {
  std::string config_json;  // config_to_json of the case
  std::string build;        // the finepack that wrote it (build_description; "" before version 6)
  Domain domain;
  Simulation::Saved state;
  RunBookkeeping run;
};

// What write_checkpoint writes, by reference: nothing of the state is copied.
struct CheckpointView {
  const std::string& config_json;
  const Domain& domain;
  Simulation::SavedView state;
  const RunBookkeeping& run;
};

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.bin";

// Writes dir/checkpoint.bin atomically, moving the old one to .prev first.
void write_checkpoint(const std::filesystem::path& dir, const CheckpointView& c);

// Reads and verifies one file; throws CheckpointError (truncated, bad magic,
// unknown version, checksum mismatch).
Checkpoint read_checkpoint_file(const std::filesystem::path& file);

// The newest good checkpoint of a run folder; `note` tells when the newest
// file was bad and the previous one was used.
Checkpoint read_latest_checkpoint(const std::filesystem::path& dir, std::string& note);

}  // namespace finepack
