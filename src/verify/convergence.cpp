// Test 7: convergence. Halving the time step changes a collision's outcome at
// the order the integration promises: second order for velocity Verlet on
// the conservative Hertz force; first order where the engine evaluates a
// velocity-dependent force with the half-step velocity (damping) or starts a
// contact's tangential history with a whole step (a touch inside a step).
#include <fmt/format.h>

#include <cmath>

#include "verify/contact_ode.hpp"
#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/theory.hpp"

namespace finepack::verify {
namespace {

constexpr double kOrderTol = 0.25;  // on the measured order (see kDoc)

struct Study {
  std::string name;
  Impact impact;
  double expected_order;
  const char* observable;
  double (*measure)(const ImpactResult& r, const Impact& imp);
  double reference = NAN;  // the converged value where the RK4 reference gives it
};

// The gap at the end of the run over the Hertz peak overlap (dimensionless).
double separation(const ImpactResult& r, const Impact& imp) {
  const laws::Material mat = paper_material();
  return r.separation /
         theory::hertz_max_overlap(mat.contact_modulus(),
                                   theory::sphere_sphere(imp.r1, imp.r2, mat.density), imp.speed);
}
double restitution(const ImpactResult& r, const Impact&) { return r.rebound / r.approach; }
double slip(const ImpactResult& r, const Impact& imp) {
  return (r.vt - imp.r1 * r.omega) / imp.speed;
}

void run_study(const Context& ctx, std::size_t index, const Study& s, CheckTable& table,
               CsvOut& csv) {
  const laws::Material mat = paper_material();
  const Impact& imp = s.impact;
  const theory::Collision c = imp.floor() ? theory::sphere_floor(imp.r1, mat.density)
                                          : theory::sphere_sphere(imp.r1, imp.r2, mat.density);
  const double t_c = theory::hertz_duration(mat.contact_modulus(), c, imp.speed);
  // Steps per collision; multiples of 5 so that the contact starts 0.2 t_c
  // (plus lead_steps) into the run, on the same phase of a step for all dt.
  const std::vector<int> per_collision =
      ctx.quick ? std::vector<int>{25, 50, 100} : std::vector<int>{25, 50, 100, 200, 400};
  std::vector<double> q;
  for (int n : per_collision) {
    const double dt = t_c / n;
    const ImpactResult r =
        measure_impact(run_traced(impact_case(fmt::format("convergence_{}_{}", s.name, n), imp, dt),
                                  ctx.cases_dir()),
                       imp);
    q.push_back(s.measure(r, imp));
  }
  // The error at each step: against the reference where there is one, else
  // the difference to the next halving (Richardson); it shrinks by 2^p when
  // dt halves.
  std::vector<double> err;
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (!std::isnan(s.reference)) {
      err.push_back(std::fabs(q[k] - s.reference));
    } else if (k + 1 < q.size()) {
      err.push_back(std::fabs(q[k] - q[k + 1]));
    }
  }
  for (std::size_t k = 0; k < err.size(); ++k) {
    csv.row({static_cast<double>(index), s.expected_order, static_cast<double>(per_collision[k]),
             q[k], err[k]});
  }
  // The finest halving is the one nearest the asymptotic range.
  const std::size_t last = err.size() - 1;
  table.absolute(fmt::format("{}: order of {} (steps/collision {}-{})", s.name, s.observable,
                             per_collision[last - 1], per_collision.back()),
                 std::log2(err[last - 1] / err[last]), s.expected_order, kOrderTol);
}

void run(const Context& ctx, CheckTable& table) {
  Impact elastic{25e-6, 25e-6, 0.1};
  elastic.lead = 0.2;
  Impact damped = elastic;
  damped.damping = true;
  damped.lead_steps = 0.5;                // a touch inside a step, the usual case
  Impact oblique{25e-6, 0.0, 0.1, 0.02};  // vt/vn = 0.2, near normal incidence
  oblique.friction = true;
  oblique.lead = 0.2;
  Impact oblique_mid = oblique;
  oblique_mid.lead_steps = 0.5;  // the touch falls in the middle of a step
  const laws::Material mat = paper_material();
  NormalModel normal;
  normal.modulus = mat.contact_modulus();
  normal.gamma = mat.damping;
  normal.r1 = normal.r2 = 25e-6;
  normal.density = mat.density;
  const double e_ref = ode_restitution(normal, damped.speed, 80000);
  const double slip_ref =
      ode_oblique_floor(mat, false, oblique.r1, oblique.speed, oblique.tangential, 80000).slip /
      oblique.speed;
  const std::vector<Study> studies{
      {"elastic pair", elastic, 2.0, "the gap 4 t_c after release", separation},
      {"damped pair, touch mid-step", damped, 1.0, "restitution", restitution, e_ref},
      {"oblique, touch on a step", oblique, 2.0, "rebound slip", slip, slip_ref},
      {"oblique, touch mid-step", oblique_mid, 1.0, "rebound slip", slip, slip_ref},
  };
  CsvOut csv(ctx.data_dir() / "convergence.csv",
             "study,expected_order,steps_per_collision,value,difference_to_next");
  for (std::size_t k = 0; k < studies.size(); ++k) {
    run_study(ctx, k, studies[k], table, csv);
  }
}

constexpr const char* kDoc = R"md(
Collisions run with an explicit time step of 1/25 to 1/400 of the Hertz
collision time (1/25 to 1/100 in the quick suite), everything else as in
tests 1-3, each through the `finepack run` driver with its trace. The order p
is measured from the last halving, p = log2(err(dt) / err(dt/2)), with err
the distance to the RK4 reference of tests 2 and 3 where there is one, and
otherwise the change from one halving to the next (Richardson). The
contact starts 0.2 t_c into the run (plus half a step in the mid-step
cases), so its phase within a step is the same for every dt.

| study | observable | expected order | why |
|---|---|---|---|
| elastic pair (Hertz only) | gap 4 t_c after release, over xi_max | 2 | velocity Verlet is second order for a position-dependent force |
| damped pair, touch mid-step | restitution | 1 | the viscous force is evaluated between the two half kicks, with the half-step velocity: O(dt) for a velocity-dependent force |
| oblique impact vt/vn = 0.2, touch on a step | rebound slip over vn | 2 | the tangential history (displacement integrated with the half-step velocity) is second order |
| oblique impact vt/vn = 0.2, touch mid-step | rebound slip over vn | 1 | the first contact step adds a whole v_t dt to xi_t, although the contact existed for only part of the step |

The two first-order cases are what the engine does now, as most DEM codes
do (LAMMPS' granular pair styles also use the half-step velocity and a
whole first step of shear history), and what the engine notes of tests 2
and 3 measure at the automatic step: up to 2.4e-3 on e, and up to 6% of vt
near normal incidence.
Tolerance 0.25 on the order: over the halvings used the measured orders
are within 0.06 of their asymptotic value in the full suite and within 0.15
in the quick one, whose steps are coarser (see the plot).
)md";

}  // namespace

Family convergence_family() {
  return {"convergence", "Convergence with the time step", run, kDoc, {"convergence.png"}};
}

}  // namespace finepack::verify
