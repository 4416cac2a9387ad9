// The constants of a material (docs/PHYSICS.md section 6) and of a pair of
// materials, the values every part of the contact model reads. A pair's
// constants are mixed from its two materials once per pair of materials
// (never per contact): a sphere pair, or a sphere and a wall.
#pragma once

#include <cmath>
#include <optional>

namespace finepack::laws {

struct Material {
  double density = 2500.0;         // rho, kg/m^3
  double youngs_modulus = 1e7;     // Y, Pa
  double poisson_ratio = 0.3;      // sigma
  double damping = 1e-6;           // gamma, s
  double friction = 0.3;           // mu, sliding
  double rolling_friction = 0.01;  // mu_r, dimensionless
  double hamaker = 6.5e-20;        // H_a, J
  double min_separation = 2e-9;    // h_min, m
  double work_of_adhesion = 0.06;  // w, J/m^2 (JKR, DMT)

  // E = Y / (1 - sigma^2), the modulus of eq. 5.
  [[nodiscard]] double contact_modulus() const {
    return youngs_modulus / (1.0 - poisson_ratio * poisson_ratio);
  }
  // shear_max / xi_n of eq. 9 for sliding friction mu: mu (2 - sigma) / (2 (1 - sigma)).
  [[nodiscard]] double slip_ratio(double mu) const {
    return mu * (2.0 - poisson_ratio) / (2.0 * (1.0 - poisson_ratio));
  }
  [[nodiscard]] double shear_modulus() const {
    return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  }
  bool operator==(const Material&) const = default;
  // Whether the two have the same constants but for their density, which
  // no pair's constant reads.
  [[nodiscard]] bool same_contact_constants(Material other) const {
    other.density = density;
    return *this == other;
  }
};

// What an explicit pair table sets for two materials in place of the mixing
// rules ([[material_pairs]] in a case file).
struct PairOverrides {
  std::optional<double> friction, rolling_friction, damping;
};

// The constants of a pair of materials, as the parts read them.
struct MaterialPair {
  double modulus;           // E of eq. 5 for the pair, Pa (2 E*)
  double slip_ratio;        // shear_max / xi_n: mu (2 - sigma) / (2 (1 - sigma)) for one material
  double damping;           // gamma, s
  double friction;          // mu
  double rolling_friction;  // mu_r
  double hamaker;           // H, J
  double min_separation;    // h_min, m
  double work_of_adhesion;  // w, J/m^2
  bool operator==(const MaterialPair&) const = default;
};

// The pair of one material with itself: its own constants, exactly as the
// one-material formulas give them.
inline MaterialPair same_material_pair(const Material& m, const PairOverrides& o = {}) {
  const double mu = o.friction.value_or(m.friction);
  return {m.contact_modulus(),
          m.slip_ratio(mu),
          o.damping.value_or(m.damping),
          mu,
          o.rolling_friction.value_or(m.rolling_friction),
          m.hamaker,
          m.min_separation,
          m.work_of_adhesion};
}

// Two materials, by the usual rules (docs/PHYSICS.md section 6): the
// effective modulus E* = 1 / ((1 - s1^2) / Y1 + (1 - s2^2) / Y2) (so
// E = 2 E*), Mindlin's shear_max / (mu xi_n) = E* / (4 G*) with
// 1 / G* = (2 - s1) / G1 + (2 - s2) / G2, H12 = sqrt(H1 H2) and
// w12 = sqrt(w1 w2) (Berthelot's rule, as for surface energies), h_min the
// mean of the two; friction, rolling friction and the damping time the
// geometric means (as LAMMPS' granular pair styles mix them), unless the
// pair table gives them. Two equal materials
// give same_material_pair's bits.
inline MaterialPair mix_materials(const Material& a, const Material& b,
                                  const PairOverrides& o = {}) {
  if (a == b) return same_material_pair(a, o);
  const double inv_e_star = (1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                            (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus;
  const double inv_g_star =
      (2.0 - a.poisson_ratio) / a.shear_modulus() + (2.0 - b.poisson_ratio) / b.shear_modulus();
  const double mu = o.friction.value_or(std::sqrt(a.friction * b.friction));
  return {2.0 / inv_e_star,
          mu * inv_g_star / (4.0 * inv_e_star),
          o.damping.value_or(std::sqrt(a.damping * b.damping)),
          mu,
          o.rolling_friction.value_or(std::sqrt(a.rolling_friction * b.rolling_friction)),
          std::sqrt(a.hamaker * b.hamaker),
          0.5 * (a.min_separation + b.min_separation),
          std::sqrt(a.work_of_adhesion * b.work_of_adhesion)};
}

}  // namespace finepack::laws
