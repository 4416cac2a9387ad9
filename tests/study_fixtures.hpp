// A tiny two-case study for the study tests: 36 spheres, 1 ms simulated.
#pragma once

#include "file_fixtures.hpp"
#include "study/study_file.hpp"

namespace finepack::testing {

inline Study tiny_study() {
  return load_study_text(R"(
name = "tiny"
[set]
insertion.cells = [3, 3, 4]
run.end_time = 1e-3
output.vtu_interval = 5e-4
[[case]]
name = "a"
[[case]]
name = "b"
particles.distribution = "bimodal"
particles.d2 = 60e-6
particles.ratio = [5, 5]
run.dt = "auto"
)",
                         "tiny.toml", "");
}

}  // namespace finepack::testing
