// Test 2: restitution of the damped Hertz law against impact speed, compared
// with an independent RK4 integration of the two-body equation and with the
// low-speed series of Ramirez et al. (1999) / Schwager & Poeschel (2008).
#include <fmt/format.h>

#include <cmath>

#include "verify/contact_ode.hpp"
#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/theory.hpp"

namespace finepack::verify {
namespace {

constexpr double kEngineTol = 5e-3;  // absolute, on e (explained in kDoc)
constexpr double kSeriesTol = 1e-4;  // absolute, reference against the series at low speed

NormalModel model(double r1, double r2, bool clamp) {
  const laws::Material mat = paper_material();
  NormalModel m;
  m.modulus = mat.contact_modulus();
  m.gamma = mat.damping;
  m.clamp = clamp;
  m.r1 = r1;
  m.r2 = r2;
  m.density = mat.density;
  return m;
}

// The reference itself against the published expansion, where its next
// (clamp) term x^(5/2) is below the tolerance: no engine involved.
void check_reference(CheckTable& table, CsvOut& curve) {
  for (bool clamp : {false, true}) {
    const NormalModel m = model(25e-6, 25e-6, clamp);
    const double v = 1e-7;
    const double e_ode = ode_restitution(m, v);
    const double e_series = theory::restitution_series(m.modulus, m.gamma, m.collision(), v);
    table.absolute(
        fmt::format("reference RK4 ({}) vs 2-term series, v=1e-7", clamp ? "clamped" : "unclamped"),
        e_ode, e_series, kSeriesTol);
  }
  // The curves for the plot, over seven decades.
  for (int k = 0; k <= 42; ++k) {
    const double v = std::pow(10.0, -7.0 + k / 6.0);
    const NormalModel pair = model(25e-6, 25e-6, true), floor = model(25e-6, 0.0, true);
    curve.row({v, ode_restitution(pair, v), ode_restitution(model(25e-6, 25e-6, false), v),
               theory::restitution_series(pair.modulus, pair.gamma, pair.collision(), v),
               ode_restitution(floor, v),
               theory::restitution_series(floor.modulus, floor.gamma, floor.collision(), v)});
  }
}

void run(const Context& ctx, CheckTable& table) {
  CsvOut curve(ctx.data_dir() / "restitution_reference.csv",
               "speed_m_per_s,pair_rk4,pair_rk4_unclamped,pair_series,floor_rk4,floor_series");
  check_reference(table, curve);

  CsvOut csv(ctx.data_dir() / "restitution.csv",
             "floor,speed_m_per_s,dt_s,restitution,restitution_rk4,rk4_error");
  std::vector<double> speeds;
  if (ctx.quick) {
    speeds = {1e-3, 3e-2, 1.0};
  } else {
    for (int k = 0; k <= 8; ++k) speeds.push_back(std::pow(10.0, -4.0 + 0.5 * k));
  }
  for (bool floor : {false, true}) {
    for (double v : speeds) {
      if (floor && ctx.quick && v != 3e-2) continue;
      Impact imp{25e-6, floor ? 0.0 : 25e-6, v};
      imp.damping = true;
      const std::string name = fmt::format("restitution_{}_{:.3g}", floor ? "floor" : "pair", v);
      const ImpactResult r =
          measure_impact(run_traced(impact_case(name, imp), ctx.cases_dir()), imp);
      const NormalModel m = model(imp.r1, imp.r2, true);
      const double e_ref = ode_restitution(m, v);
      const double ref_err = std::fabs(e_ref - ode_restitution(m, v, 80000));
      const double e = r.rebound / r.approach;
      table.absolute(fmt::format("{} R=25um v={:.3g}: restitution", floor ? "floor" : "pair", v), e,
                     e_ref, kEngineTol);
      csv.row({floor ? 1.0 : 0.0, v, r.dt, e, e_ref, ref_err});
    }
  }
}

constexpr const char* kDoc = R"md(
Head-on collisions of two 50 um spheres (and of one on the floor) with the
paper's damping gamma = 1e-6 s, at speeds from 1e-4 to 1 m/s (four decades;
the quick suite takes three speeds), each a particle-list case at the
engine's own time step. The coefficient of restitution e (separation speed
over approach speed) of docs/PHYSICS.md eq. 5 with its clamp has no closed form. The
reference is an independent integration of the two-body equation

    m* xi'' = -max(0, (2/3) E sqrt(R) xi^1.5 + gamma E sqrt(R) sqrt(xi) xi'),   xi(0) = 0, xi'(0) = v

by classical RK4 with 40 000 steps per collision (`src/verify/contact_ode.cpp`;
halving the step changes e by less than 1e-8, listed as `rk4_error` in
data/restitution.csv), stopped when the force ends (at xi = 0, or earlier
when the clamp lets go: Schwager & Poeschel's "delayed recovery",
*Phys. Rev. E* 78, 051304, 2008).

The reference is itself checked against the published low-speed expansion
(Ramirez, Poeschel, Brilliantov & Schwager, *Phys. Rev. E* 60, 4465, 1999;
the leading terms of Schwager & Poeschel's complete series):

    e = 1 - C1 A alpha^(2/5) v^(1/5) + C2 A^2 alpha^(4/5) v^(2/5) - ...,   A = (3/2) gamma,  alpha = (2/3) E sqrt(R) / m*

with C1 = 1.15344 and C2 = 0.79826. C1 follows from the energy the viscous
force takes on the elastic path, dE = int gamma E sqrt(R xi) xi'^2 dt =
2 gamma E sqrt(R) v xi_max^(3/2) (2/5) B(3/5, 3/2), so that
1 - e = dE / (m* v^2) = C1 A alpha^(2/5) v^(1/5) with
C1 = (4/5)(5/4)^(3/5) B(3/5, 3/2) (computed, not typed in). At v = 1e-7 m/s
(x = A alpha^(2/5) v^(1/5) = 0.038) both the clamped and the unclamped
integrations agree with the two-term series to within 1e-4, the size of the
next term (the clamp first enters at order x^(5/2), as Schwager & Poeschel
find). The plot shows the series beside the integrations: it is good to
e ~ 0.8 and fails at high speed, which is why the engine is compared with the
integration.

Tolerance: 5e-3 on e. The engine evaluates the viscous force with the
half-step velocity of velocity Verlet (the force is computed between the two
half kicks), which is first order in dt for a velocity-dependent force: at
the automatic 1/50 of a collision per step this shifts e by up to 2.4e-3,
at 1 m/s (the deviations are in data/restitution.csv; test 7 measures the
order).
)md";

}  // namespace

Family restitution_family() {
  return {"restitution",
          "Viscoelastic restitution against impact speed",
          run,
          kDoc,
          {"restitution.png"}};
}

}  // namespace finepack::verify
