// The paper's 36 cases (docs/PHYSICS.md section 7) as data: 6 monosized, 15
// bimodal, 15 Gaussian, each the built-in default case plus overrides.
#pragma once

#include <string>

#include "study/study.hpp"

namespace finepack {

// full: the paper's set-up (15 x 15 x 20 = 4500 spheres, 0.1 s simulated,
// 0.12 s for bimodal beds). quick: the same physics, lattice cell, column
// height and fall on a narrower bed (6 x 6 x 20 = 720 spheres, a whole count
// for every bimodal ratio) and at most 0.05 s (runs stop once at rest), so
// that all 36 cases finish well within an hour on one core.
enum class PaperScale { kQuick, kFull };

// "quick" or "full"; ConfigError otherwise.
PaperScale parse_paper_scale(const std::string& text);
std::string to_string(PaperScale scale);

Study paper_study(PaperScale scale);

}  // namespace finepack
