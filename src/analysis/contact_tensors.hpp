// The bed's stress and fabric tensors from its interactions.
//
// Stress (Love-Weber): sigma_ab = -(1/V) sum over the spheres p and their
// interactions c of (x_c - x_p)_a f_b, f the force on p (contact, friction
// and Hamaker's), x_c where it acts. A pair's two terms add up to its branch
// vector, l = x_j - x_i (minimum image), with the force on i; a wall's
// contact acts at the wall's nearest point. Compression is positive. For a
// bed at rest on the floor, sigma_zz V = sum of m g z and sigma_zx =
// sigma_zy = 0 (the floor's x_c has z = 0 and each sphere's forces balance
// its weight): a test checks it. The tensor need not be symmetric (sigma_xz
// holds the shear a poured, periodic bed locks in).
//
// Fabric: F_ab = (1/N_c) sum over the N_c touching sphere pairs of n_a n_b,
// n the unit branch vector (trace 1; 1/3 on the diagonal when isotropic).
#pragma once

#include <array>
#include <cstddef>
#include <functional>

#include "boundary/domain.hpp"
#include "state/pair_record.hpp"
#include "state/particles.hpp"

namespace finepack {

using Tensor3 = std::array<std::array<double, 3>, 3>;

struct ContactTensors {
  Tensor3 stress{};                 // Pa, row a: the branch's direction, column b: the force's
  Tensor3 fabric{};                 // -
  std::size_t sphere_contacts = 0;  // touching sphere pairs (the fabric's N_c)
};

// `pairs` calls its visitor with every interacting pair and sphere-wall
// pair of the state (Simulation::for_each_pair); `volume` (m^3) the
// region's, > 0.
[[nodiscard]] ContactTensors contact_tensors(const Particles& particles, const Domain& domain,
                                             const std::function<void(const PairVisitor&)>& pairs,
                                             double volume);

}  // namespace finepack
