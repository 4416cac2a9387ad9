// Test 3: oblique impact of a sphere on the floor with Mindlin-Deresiewicz
// friction, from sticking near normal incidence to gross sliding at grazing
// incidence (Chung & Ooi 2011, tests 5-6; Maw, Barber & Fawcett 1976).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "verify/contact_ode.hpp"
#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;     // m
constexpr double kNormalSpeed = 0.1;  // m/s
// Absolute, in units of vn: 1e-2, but at most 10% of vt near normal
// incidence (the O(dt) error of the first contact step, see kDoc).
double velocity_tolerance(double tan_in) { return std::min(1e-2, 0.1 * tan_in); }
constexpr double kImpulseTol = 2e-3;  // relative, on J_t / (mu J_n) in gross sliding

void run(const Context& ctx, CheckTable& table) {
  const laws::Material mat = paper_material();
  const double mu = mat.friction;
  // Gross sliding throughout needs the contact point still slipping when the
  // normal impulse (1 + e) m vn is spent: vt > (7/2) mu (1 + e) vn, e = 1.
  const double sliding_from = 3.5 * mu * 2.0;
  const std::vector<double> tangents =
      ctx.quick ? std::vector<double>{0.1, 0.5, 1.5, 4.0}
                : std::vector<double>{0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.75, 1.0,
                                      1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0,  10.0};
  CsvOut csv(ctx.data_dir() / "oblique_impact.csv",
             "tan_incidence,dt_s,slip_over_vn,slip_rk4_over_vn,spin_over_vn,spin_rk4_over_vn,"
             "impulse_ratio,impulse_ratio_rk4");
  for (double tan_in : tangents) {
    Impact imp{kRadius, 0.0, kNormalSpeed, tan_in * kNormalSpeed};
    imp.friction = true;
    const std::string name = fmt::format("oblique_{:g}", tan_in);
    const ImpactResult r = measure_impact(run_traced(impact_case(name, imp), ctx.cases_dir()), imp);
    const ObliqueRebound ref = ode_oblique_floor(mat, false, kRadius, kNormalSpeed, imp.tangential);
    const double vn = kNormalSpeed;
    const double slip = (r.vt - kRadius * r.omega) / vn;
    const double spin = kRadius * r.omega / vn;
    const double ratio = (imp.tangential - r.vt) / (r.approach + r.rebound);
    const std::string label = fmt::format("vt/vn={:g}", tan_in);
    const double tol = velocity_tolerance(tan_in);
    table.absolute(label + ": rebound slip (vt - R w)/vn", slip, ref.slip / vn, tol);
    table.absolute(label + ": rebound spin R w/vn", spin, kRadius * ref.omega / vn, tol);
    if (tan_in >= 1.2 * sliding_from) {
      // Sliding throughout: J_t = mu J_n, so vt' = vt - 2 mu vn, R w' = 5 mu vn.
      table.relative(label + ": J_t/J_n (gross sliding)", ratio, mu, kImpulseTol);
      table.absolute(label + ": R w/vn = 5 mu (gross sliding)", spin, 5.0 * mu, tol);
    }
    csv.row({tan_in, r.dt, slip, ref.slip / vn, spin, kRadius * ref.omega / vn, ratio,
             ref.impulse_ratio});
  }
  // The reference curve for the plot.
  CsvOut curve(ctx.data_dir() / "oblique_reference.csv",
               "tan_incidence,slip_rk4_over_vn,spin_rk4_over_vn,impulse_ratio_rk4");
  for (int k = 0; k <= 120; ++k) {
    const double tan_in = 0.02 * std::pow(10.0, k / 40.0);  // 0.02 .. 20
    const ObliqueRebound ref =
        ode_oblique_floor(mat, false, kRadius, kNormalSpeed, tan_in * kNormalSpeed, 5000);
    curve.row(
        {tan_in, ref.slip / kNormalSpeed, kRadius * ref.omega / kNormalSpeed, ref.impulse_ratio});
  }
}

constexpr const char* kDoc = R"md(
A 50 um sphere without spin hits the floor at normal speed vn = 0.1 m/s and
tangential speed vt, for vt/vn from 0.05 (near normal incidence) to 10
(grazing), with damping, gravity and vdW off (normal restitution 1) and the
paper's mu = 0.3, sigma = 0.3: the oblique-impact benchmark of Chung & Ooi
(2011, tests 5 and 6, after Maw, Barber & Fawcett, *Wear* 38, 101, 1976 and
*J. Lubr. Technol.* 103, 74, 1981), with our material and size. Measured after
the rebound, over vn: the tangential velocity of the contact point
vt' - R w' and the spin R w'; and the ratio of the tangential to the normal
impulse.

*Analytic limit (gross sliding).* While the contact point slips, the
friction is mu Fn, the tangential impulse is mu times the normal impulse
(1 + e) m vn, and with I = 0.4 m R^2

    vt' = vt - mu (1 + e) vn,   R w' = (5/2) mu (1 + e) vn = 1.5 vn,   vt' - R w' = vt - (7/2) mu (1 + e) vn.

Rigid-body theory keeps the contact slipping while the last expression is
positive, vt/vn > 7 mu = 2.1; with tangential compliance gross slip persists
a little below that (Maw et al. 1981 note the same: the range of gross slip
exceeds the simple theory's), because xi_max shrinks with xi_n during
restitution and holds |xi_t| at the Coulomb limit (in the reference
J_t/J_n = mu holds down to vt/vn = 2, and no longer at 1.5). J_t/J_n = mu and
R w'/vn = 5 mu are checked for vt/vn >= 2.5.

*Stick regime.* Below, the contact sticks for part of the impact and the
rebound depends on the tangential compliance of eqs. 6-9: the contact point
leaves with its tangential velocity reversed (vt' - R w' < 0) for
vt/vn between about 0.36 and 2.05, the signature of this test in Maw et al.
(Psi2 < 0 where simple theory predicts rolling) and in Chung & Ooi's
figures; near normal incidence the sphere's tangential spring completes
nearly a whole oscillation (k_t/k_n = 2(1 - sigma)/(2 - sigma) and the
contact point's reduced mass m/3.5, so omega_t/omega_n = 1.70) and the
contact point leaves with most of its incident slip (0.95 of it in the
no-slip limit vt/vn -> 0, 0.91 at vt/vn = 0.05). The published curves
use the Mindlin-Deresiewicz incremental loading paths, which differ from
eq. 6 in the stick regime, so the reference over the whole range is an
independent RK4 integration of this model's equations: Hertz normal force,
eq. 6 for Ft with xi_t integrated from the contact-point velocity and held at
xi_max = mu (2 - sigma)/(2(1 - sigma)) xi_n (eqs. 7-9), the torque
(-R n) x Ft (eq. 12), 20 000 steps per collision (`src/verify/contact_ode.cpp`).

*Tolerances.* 1e-2 vn on the velocities, and at most 10% of vt near normal
incidence. The engine runs at about 1/50 of a collision per step. When the
sphere touches the floor inside a step, the first contact step adds a whole
v_t dt to xi_t although the contact existed for only part of it: an O(dt)
error which, near normal incidence, reaches about 6% of vt at 50 steps per
collision (0.005 vn at vt/vn = 0.1; the spin there is itself a few percent
of vt, so its relative error is large); it halves with dt, and vanishes when
the touch falls on a step boundary (test 7 measures the order). 2e-3
relative on J_t/J_n in gross sliding, where only the first and last contact
steps are not at the Coulomb limit (the measured ratio is mu to 1e-13).
)md";

}  // namespace

Family oblique_impact_family() {
  return {"oblique_impact",
          "Oblique impact with Mindlin-Deresiewicz friction",
          run,
          kDoc,
          {"oblique_impact.png"}};
}

}  // namespace finepack::verify
