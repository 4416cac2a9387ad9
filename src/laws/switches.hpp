// Which parts of the contact model act, and which of each kind: the run's
// choice (docs/PHYSICS.md sections 2-5). Every law can be switched off on
// its own; a part switched off acts as a zero factor, never as a branch in
// the stepping path.
#pragma once

#include <string>

namespace finepack::laws {

struct LawSwitches {
  bool normal = true;
  bool damping = true;
  bool tangential = true;
  bool rolling = true;
  std::string rolling_mode = "absolute";  // a rolling part's name (model/parts.hpp)
  std::string normal_law = "hertz";       // a normal part's name (model/parts.hpp)
  bool vdw = true;                        // the Hamaker part between spheres
  bool vdw_floor = true;                  // the Hamaker part between spheres and the floor
  bool gravity = true;
};

}  // namespace finepack::laws
