// Each contact law against its closed form (docs/PHYSICS.md sections 2-5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "laws/dmt.hpp"
#include "laws/hamaker.hpp"
#include "laws/hertz.hpp"
#include "laws/jkr.hpp"
#include "laws/material.hpp"
#include "laws/mindlin.hpp"
#include "laws/rolling.hpp"

namespace finepack {
namespace {

constexpr double kE = 1e7 / (1.0 - 0.09);  // Y/(1-sigma^2) for the paper's material
constexpr double kR = 12.5e-6;             // effective radius of two 50 um spheres

TEST(HertzLaw, ElasticForceIsTwoThirdsESqrtRXi32) {
  for (double xi : {1e-9, 1e-8, 3e-7, 1e-6}) {
    const auto f = laws::hertz_normal(kE, kR, xi, 0.0, 0.0);
    const double expected = 2.0 / 3.0 * kE * std::sqrt(kR) * std::pow(xi, 1.5);
    EXPECT_NEAR(f.magnitude, expected, 1e-13 * expected) << xi;
    EXPECT_FALSE(f.clamped);
  }
}

TEST(HertzLaw, StiffnessIsDerivativeOfForce) {
  const double xi = 2e-7, h = 1e-12;
  const double numeric = (laws::hertz_normal(kE, kR, xi + h, 0, 0).magnitude -
                          laws::hertz_normal(kE, kR, xi - h, 0, 0).magnitude) /
                         (2 * h);
  EXPECT_NEAR(laws::hertz_stiffness(kE, kR, xi), numeric, 1e-6 * numeric);
}

TEST(HertzLaw, ForceIsMinusGradientOfEnergy) {
  // F = dU/dxi (U grows with overlap); central difference, error O(h^2).
  for (double xi : {5e-8, 4e-7}) {
    const double h = xi * 1e-4;
    const double numeric =
        (laws::hertz_energy(kE, kR, xi + h) - laws::hertz_energy(kE, kR, xi - h)) / (2 * h);
    const double f = laws::hertz_normal(kE, kR, xi, 0, 0).magnitude;
    EXPECT_NEAR(f, numeric, 1e-7 * f);
  }
}

TEST(HertzLaw, DampingOpposesApproachAndRecession) {
  const double xi = 1e-7, gamma = 1e-6;
  const double elastic = laws::hertz_normal(kE, kR, xi, 0.0, 0.0).magnitude;
  const double approaching = laws::hertz_normal(kE, kR, xi, -0.1, gamma).magnitude;
  const double receding = laws::hertz_normal(kE, kR, xi, +0.01, gamma).magnitude;
  EXPECT_GT(approaching, elastic);
  EXPECT_LT(receding, elastic);
  EXPECT_NEAR(approaching - elastic, gamma * kE * std::sqrt(kR * xi) * 0.1, 1e-12 * approaching);
}

TEST(HertzLaw, DampingNeverMakesContactAttractive) {
  const auto f = laws::hertz_normal(kE, kR, 1e-9, 10.0, 1e-6);
  EXPECT_EQ(f.magnitude, 0.0);
  EXPECT_TRUE(f.clamped);
}

TEST(MindlinLaw, SlipRatioMatchesEq9) {
  laws::Material m;
  EXPECT_NEAR(m.slip_ratio(m.friction), 0.3 * 1.7 / 1.4, 1e-15);
  EXPECT_EQ(laws::same_material_pair(m).slip_ratio, m.slip_ratio(m.friction));
}

TEST(MindlinLaw, SticksBelowXiMaxAndMatchesEq6) {
  const double mu = 0.3, fn = 1e-6, shear_max = 1e-8;
  for (double frac : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    const Vec3 xi{frac * shear_max, 0.0, 0.0};
    const Vec3 ft = laws::mindlin_force(mu, fn, xi, shear_max);
    const double expected = frac == 0.0 ? 0.0 : mu * fn * (1.0 - std::pow(1.0 - frac, 1.5));
    EXPECT_NEAR(-ft.x, expected, 1e-15 * mu * fn) << frac;
    EXPECT_EQ(ft.y, 0.0);
  }
}

TEST(MindlinLaw, SlidesAtCoulombLimitBeyondXiMax) {
  const double mu = 0.3, fn = 2e-6, shear_max = 1e-8;
  const Vec3 n{0, 0, 1};
  Vec3 xi{};
  // Drive the contact tangentially well past shear_max.
  for (int s = 0; s < 100; ++s)
    xi = laws::advance_displacement(xi, n, {1e-3, 0, 0}, 1e-6, shear_max);
  EXPECT_NEAR(norm(xi), shear_max, 1e-20);  // clamped: |xi| stops growing
  const Vec3 ft = laws::mindlin_force(mu, fn, xi, shear_max);
  EXPECT_NEAR(norm(ft), mu * fn, 1e-15);
  EXPECT_LT(ft.x, 0.0);  // opposes the slip
}

TEST(MindlinLaw, InitialStiffnessIsThreeHalvesMuFnOverXiMax) {
  const double mu = 0.3, fn = 1e-6, shear_max = 1e-8, small = 1e-14;
  const Vec3 ft = laws::mindlin_force(mu, fn, {small, 0, 0}, shear_max);
  EXPECT_NEAR(-ft.x / small, 1.5 * mu * fn / shear_max, 1e-5 * 1.5 * mu * fn / shear_max);
}

TEST(MindlinLaw, RotationIntoTangentPlaneKeepsLength) {
  const Vec3 xi{3e-9, 0.0, 0.0};
  const Vec3 n_tilted{std::sin(0.2), 0.0, std::cos(0.2)};
  const Vec3 r = laws::rotate_into_plane(xi, n_tilted);
  EXPECT_NEAR(dot(r, n_tilted), 0.0, 1e-24);
  EXPECT_NEAR(norm(r), 3e-9, 1e-22);
}

TEST(HamakerLaw, MatchesEq10AtAGap) {
  const double H = 6.5e-20, ri = 25e-6, rj = 40e-6, h = 50e-9;
  const double a = h * h + 2 * ri * h + 2 * rj * h;
  const double b = a + 4 * ri * rj;
  const double expected =
      H / 6 * 64 * std::pow(ri, 3) * std::pow(rj, 3) * (h + ri + rj) / (a * a * b * b);
  EXPECT_NEAR(laws::hamaker_sphere_sphere(H, ri, rj, h), expected, 1e-12 * expected);
}

TEST(HamakerLaw, SmallGapLimitIsHROverSixHSquared) {
  const double H = 6.5e-20, ri = 25e-6, rj = 25e-6, h = 2e-9;
  const double r_eff = ri * rj / (ri + rj);
  const double limit = H * r_eff / (6 * h * h);
  // Relative correction is O(h/R) = 1e-4.
  EXPECT_NEAR(laws::hamaker_sphere_sphere(H, ri, rj, h) / limit, 1.0, 3e-4);
}

TEST(HamakerLaw, ForceIsMinusGradientOfEnergy) {
  const double H = 6.5e-20, ri = 25e-6, rj = 50e-6;
  for (double h : {2e-9, 3e-8, 2e-7}) {
    const double dh = h * 1e-5;
    const double dw = (laws::hamaker_energy_sphere_sphere(H, ri, rj, h + dh) -
                       laws::hamaker_energy_sphere_sphere(H, ri, rj, h - dh)) /
                      (2 * dh);
    const double f = laws::hamaker_sphere_sphere(H, ri, rj, h);
    // Attractive force magnitude equals dW/dh; tolerance set by the
    // cancellation in the energy's logarithm at small h.
    EXPECT_NEAR(f, dw, 1e-5 * f) << h;
  }
}

TEST(HamakerLaw, SpherePlaneIsLargeRadiusLimitOfSphereSphere) {
  const double H = 6.5e-20, r = 25e-6, h = 1e-8;
  const double plane = laws::hamaker_sphere_plane(H, r, h);
  const double huge = laws::hamaker_sphere_sphere(H, r, 1e3, h);
  EXPECT_NEAR(huge / plane, 1.0, 1e-6);
  const double dh = h * 1e-5;
  const double dw = (laws::hamaker_energy_sphere_plane(H, r, h + dh) -
                     laws::hamaker_energy_sphere_plane(H, r, h - dh)) /
                    (2 * dh);
  EXPECT_NEAR(plane, dw, 1e-5 * plane);
}

TEST(RollingLaw, OpposesSpinWithMuRRFn) {
  const Vec3 w{0.0, 100.0, 0.0};
  const double magnitude = 0.01 * 25e-6 * 1e-6;
  const Vec3 t = laws::rolling_torque(w, magnitude, 1.0, 1e-7);  // huge inertia: no cap
  EXPECT_NEAR(t.y, -magnitude, 1e-25);
  EXPECT_EQ(t.x, 0.0);
}

TEST(RollingLaw, CapStopsSpinWithoutReversal) {
  const double inertia = 1e-20, dt = 1e-7;
  const Vec3 w{0.0, 0.0, 1e-3};
  const Vec3 t = laws::rolling_torque(w, 1.0, inertia, dt);  // enormous torque
  EXPECT_NEAR(t.z, -inertia * 1e-3 / dt, 1e-30);
  const Vec3 w_next = w + t * (dt / inertia);
  EXPECT_NEAR(w_next.z, 0.0, 1e-18);
}

// JKR with the head-on reference case's numbers (docs/verification/lammps_jkr):
// two 50 um spheres, E = 1e7 Pa, sigma = 0.3, w = 0.06 J/m^2.
constexpr double kJkrE = 1e7 / (1.0 - 0.09) / 2.0;  // E* = E/2, E of eq. 5
constexpr double kJkrR = 12.5e-6;                   // R*
constexpr double kJkrW = 0.06;

// The overlap of JKR's contact radius a: a^2/R* - sqrt(2 pi w a / E*).
double jkr_overlap_of(double a) {
  return a * a / kJkrR - std::sqrt(2.0 * std::numbers::pi * kJkrW * a / kJkrE);
}

TEST(JkrLaw, ContactRadiusInvertsTheOverlapRelation) {
  const double d_break = laws::jkr_break_overlap(kJkrE, kJkrR, kJkrW);
  for (double delta : {d_break, 0.5 * d_break, -1e-9, 0.0, 1e-9, 1e-8, 2.2e-7, 1e-6, 5e-6}) {
    const double a = laws::jkr_contact_radius(kJkrE, kJkrR, kJkrW, delta);
    // Rounding of the cube root and square roots: a few ulps of a^2/R*.
    EXPECT_NEAR(jkr_overlap_of(a), delta, 1e-12 * a * a / kJkrR) << delta;
  }
}

TEST(JkrLaw, PullOffForceIsTheLargestPull) {
  // The largest pull over the contact's range, found by scanning the law,
  // is 3/2 pi w R*, and it is reached at the break overlap.
  const double d_break = laws::jkr_break_overlap(kJkrE, kJkrR, kJkrW);
  double least = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double delta = d_break * (1.0 - k / 20000.0) + 3e-7 * (k / 20000.0);
    least = std::min(least,
                     laws::jkr_elastic_force(kJkrE, kJkrR, kJkrW,
                                             laws::jkr_contact_radius(kJkrE, kJkrR, kJkrW, delta)));
  }
  const double pull_off = laws::jkr_pull_off_force(kJkrR, kJkrW);
  EXPECT_NEAR(pull_off, 3.534291735e-6, 1e-15);  // 1.5 pi 0.06 12.5e-6
  EXPECT_NEAR(-least, pull_off, 1e-9 * pull_off);
  const double at_break = laws::jkr_elastic_force(
      kJkrE, kJkrR, kJkrW, laws::jkr_contact_radius(kJkrE, kJkrR, kJkrW, d_break));
  EXPECT_NEAR(-at_break, pull_off, 1e-9 * pull_off);
  EXPECT_NEAR(d_break, -8.834842e-8, 1e-13);  // where LAMMPS' granular jkr breaks it
}

TEST(JkrLaw, ContactRadiusUnderLoadIsJkrs) {
  // For a load P, the overlap where the law's force is P (bisection), and
  // the radius there against JKR's closed form.
  const double pull_off = laws::jkr_pull_off_force(kJkrR, kJkrW);
  for (double load :
       {-0.9 * pull_off, -0.5 * pull_off, 0.0, pull_off, 10.0 * pull_off, 1e3 * pull_off}) {
    double lo = laws::jkr_break_overlap(kJkrE, kJkrR, kJkrW), hi = 1e-4;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double f = laws::jkr_elastic_force(kJkrE, kJkrR, kJkrW,
                                               laws::jkr_contact_radius(kJkrE, kJkrR, kJkrW, mid));
      (f < load ? lo : hi) = mid;
    }
    const double a = laws::jkr_contact_radius(kJkrE, kJkrR, kJkrW, lo);
    EXPECT_NEAR(a, laws::jkr_radius_under_load(kJkrE, kJkrR, kJkrW, load), 1e-9 * a) << load;
  }
}

TEST(JkrLaw, WeakAdhesionIsHertz) {
  const double modulus = 2.0 * kJkrE;
  for (double delta : {1e-8, 1e-7, 1e-6}) {
    const double a = laws::jkr_contact_radius(kJkrE, kJkrR, 1e-12, delta);
    EXPECT_NEAR(a, std::sqrt(kJkrR * delta), 1e-4 * a) << delta;
    const double hertz = laws::hertz_force(modulus, kJkrR, delta, 0.0, 0.0);
    EXPECT_NEAR(laws::jkr_elastic_force(kJkrE, kJkrR, 1e-12, a), hertz, 1e-3 * hertz) << delta;
  }
}

// The cube root the laws use (core/lanes.hpp) against the library's, over
// the decades a law meets (1e-60 to 1e60) and at zero; and four lanes give
// the bits of one at a time.
TEST(Lanes, CubeRootIsWithinFiveUlps) {
  double worst = 0.0;
  for (int k = -6000; k <= 6000; ++k) {
    const double x = std::pow(10.0, k / 100.0) * (1.0 + 0.37 * std::sin(k));
    const double exact = std::cbrt(x);
    worst = std::max(worst, std::fabs(lanes::cbrt(x) - exact) / exact);
  }
  EXPECT_LT(worst, 5.0 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(lanes::cbrt(0.0), 0.0);
  EXPECT_EQ(lanes::cbrt(27.0), 3.0);
#if defined(__AVX2__)
  const __m256d four = _mm256_setr_pd(1e-20, 0.3, 8.0, 7.7e13);
  alignas(32) double lanes_out[4];
  _mm256_store_pd(lanes_out, lanes::cbrt(four));
  const double in[4] = {1e-20, 0.3, 8.0, 7.7e13};
  for (int q = 0; q < 4; ++q) EXPECT_EQ(lanes_out[q], lanes::cbrt(in[q])) << q;
#endif
}

// DMT (laws/dmt.hpp): Hertz less a constant pull of 2 pi w R* in contact.
TEST(DmtLaw, ForceIsHertzLessTheConstantPull) {
  const double modulus = 2.0 * kJkrE, pull = 2.0 * std::numbers::pi * kJkrW * kJkrR;
  const laws::Dmt::Constants c{modulus, 0.0, kJkrW};
  for (double delta : {1e-10, 1e-8, 2e-7, 1e-6}) {
    const laws::NormalTerms<double> t = laws::Dmt::terms(c, true, delta, kJkrR, 0.0);
    const double hertz = 4.0 / 3.0 * kJkrE * std::sqrt(kJkrR) * std::pow(delta, 1.5);
    EXPECT_NEAR(t.force, hertz - pull, 1e-12 * (hertz + pull)) << delta;
    EXPECT_NEAR(t.load, hertz + pull, 1e-12 * (hertz + pull)) << delta;  // |F_e + 2 F_po|
    EXPECT_EQ(t.adhesion, pull);
    EXPECT_EQ(t.slip_overlap, delta);
  }
  EXPECT_NEAR(laws::dmt_force(modulus, kJkrR, kJkrW, 0.0), -pull, 1e-15 * pull);
  // Apart, nothing; and it acts only while touching (no reach, no hysteresis).
  const laws::NormalTerms<double> apart = laws::Dmt::terms(c, false, -1e-9, kJkrR, 0.0);
  EXPECT_EQ(apart.force, 0.0);
  EXPECT_EQ(apart.load, 0.0);
  EXPECT_FALSE(laws::Dmt::in_contact(c, -1e-12, kJkrR, true));
  EXPECT_EQ(laws::Dmt::reach(c, kJkrR), 0.0);
  EXPECT_EQ(laws::Dmt::pull_off(c, kJkrR), pull);
}

TEST(DmtLaw, WithoutAdhesionIsHertzBitForBit) {
  const double modulus = 2.0 * kJkrE;
  for (double vn : {-0.1, 0.0, 0.3}) {
    const laws::NormalTerms<double> dmt =
        laws::Dmt::terms(laws::Dmt::Constants{modulus, 1e-6, 0.0}, true, 3e-7, kJkrR, vn);
    const laws::NormalTerms<double> hertz =
        laws::Hertz::terms(laws::Hertz::Constants{modulus, 1e-6}, true, 3e-7, kJkrR, vn);
    EXPECT_EQ(dmt.force, hertz.force) << vn;
    EXPECT_EQ(dmt.load, hertz.load) << vn;
    EXPECT_EQ(dmt.clamped, hertz.clamped) << vn;
  }
}

}  // namespace
}  // namespace finepack
