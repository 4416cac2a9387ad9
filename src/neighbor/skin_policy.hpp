// The Verlet skin, chosen afresh at each list rebuild from how far the
// fastest particle moves per step (docs/PHYSICS.md leaves the skin to the code:
// any skin gives the same forces; it sets only how often the list is
// rebuilt and how many entries each step scans).
//
// A list with skin s lives about s / (2 u) steps, u = v_max dt the largest
// displacement per step. Per particle-step it costs a s for the extra
// entries it scans (a: scan cost per unit of skin) plus R 2u / s for its
// rebuild (R: one rebuild). The sum is least at s = sqrt(2 R u / a), that
// is s = sqrt(kCostRatio d u) with kCostRatio = 2 R / (a d). kCostRatio is
// calibrated, not derived: the peers' dilute fall (bench/peer_bench.sh, u
// about 3e-5 d per step) runs fastest with a fixed skin of 0.015 d, which
// gives kCostRatio = 0.015^2 / 3e-5 ~ 8. In a settled bed u is tiny and
// the lower clamp decides. The result is clamped to
// [min_skin, max_skin]. It depends only on the state, never on timings, so
// runs stay reproducible for any thread count.
#pragma once

#include <algorithm>
#include <cmath>

namespace finepack {

struct SkinPolicy {
  bool automatic = false;
  double max_skin = 5e-6;    // m; also the fixed skin when not automatic
  double min_skin = 2.5e-7;  // m
  double diameter = 5e-5;    // m, the smallest sphere diameter (the length scale)

  static constexpr double kCostRatio = 8.0;  // 2 R / (a d), see above

  // The skin for a list built now, when the fastest particle moves at
  // v_max (m/s) and the step is dt (s).
  [[nodiscard]] double choose(double v_max, double dt) const {
    if (!automatic) return max_skin;
    const double ideal = std::sqrt(kCostRatio * diameter * v_max * dt);
    return std::clamp(ideal, std::min(min_skin, max_skin), max_skin);
  }
};

}  // namespace finepack
