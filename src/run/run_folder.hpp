// A run's output folder: which folders hold a run, making a new one, and
// whether the run in one finished.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

namespace finepack {

// Makes `dir` the folder of a new run: refuses one that holds a run unless
// `overwrite`, creates it, removes a stale summary (throws ConfigError).
void prepare_out_dir(const std::filesystem::path& dir, bool overwrite);

// The summary of the run in `dir` if it finished at the checkpoint's step
// (summary.json is written last, after the final checkpoint, so a summary
// whose step count matches the checkpoint's belongs to a finished run).
std::optional<nlohmann::json> finished_summary(const std::filesystem::path& dir,
                                               std::uint64_t checkpoint_steps);

}  // namespace finepack
