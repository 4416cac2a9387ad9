// Parameters of the contact and adhesion laws (docs/PHYSICS.md sections 2-6), as
// plain structs that the law functions take by value or const reference.
#pragma once

namespace finepack {

enum class RollingMode { kAbsolute, kRelative };

// The normal contact law: Hertz (the paper's, eq. 5) or JKR adhesion.
enum class NormalLaw { kHertz, kJkr };

struct MaterialParams {
  double youngs_modulus = 1e7;     // Y, Pa
  double poisson_ratio = 0.3;      // sigma
  double density = 2500.0;         // rho, kg/m^3
  double friction = 0.3;           // mu, sliding
  double rolling_friction = 0.01;  // mu_r, dimensionless
  double damping = 1e-6;           // gamma, s
  double hamaker = 6.5e-20;        // H_a, J
  double min_separation = 2e-9;    // h_min, m
  double vdw_cutoff = 0.0;         // h_cut, m (resolved, > 0 when vdW is on)
  double work_of_adhesion = 0.06;  // w, J/m^2 (JKR)
  double jkr_reach =
      0.0;  // m, -delta_b (JKR's break overlap) of the largest pair or the floor (resolved, JKR)

  // E = Y / (1 - sigma^2), the modulus of eq. 5.
  [[nodiscard]] double contact_modulus() const {
    return youngs_modulus / (1.0 - poisson_ratio * poisson_ratio);
  }
  // shear_max / xi_n of eq. 9: mu (2 - sigma) / (2 (1 - sigma)).
  [[nodiscard]] double slip_ratio() const {
    return friction * (2.0 - poisson_ratio) / (2.0 * (1.0 - poisson_ratio));
  }
};

// Which laws act. Every law can be switched off independently.
struct LawSwitches {
  bool normal = true;
  bool damping = true;
  bool tangential = true;
  bool rolling = true;
  RollingMode rolling_mode = RollingMode::kAbsolute;
  NormalLaw normal_law = NormalLaw::kHertz;
  bool vdw = true;
  bool vdw_floor = true;
  bool gravity = true;
};

}  // namespace finepack
