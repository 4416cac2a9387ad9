// Live edits: keys of a case changed while it runs (an [[events]] entry,
// or Simulation.set from Python), through the same checks as a case file.
// A running case may change its laws' switches (but the normal law), its
// materials' constants (but density, sizes, names and fractions), the
// pairs' constants and gravity; the spheres, the box, the walls, the time
// step and the run's schedule stay as they started.
#pragma once

#include <string>
#include <vector>

#include "config/case_config.hpp"
#include "config/load_case.hpp"

namespace finepack {

// `now` with `set` on top, every key checked as in a case file (throws
// ConfigError naming the override's origin).
[[nodiscard]] CaseConfig edited_config(const CaseConfig& now, const std::vector<Override>& set);

// Throws ConfigError, naming `origin`, for the first key that `next`
// changes from `now` and a running case cannot change, saying why.
void check_live_change(const CaseConfig& now, const CaseConfig& next, const std::string& origin);

// An [[events]] entry's keys as overrides.
[[nodiscard]] std::vector<Override> event_overrides(const EventEntry& e);

// Each [[events]] entry of `config` in turn: its keys known, their values
// valid, and each a key a running case may change (throws ConfigError
// naming the entry).
void check_events(const CaseConfig& config);

}  // namespace finepack
