// Test 1: elastic normal impact (Hertz, damping off) of two spheres and of a
// sphere on the floor, against Hertz theory; Chung & Ooi (2011) tests 1-2.
#include <fmt/format.h>

#include <cmath>

#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/theory.hpp"

namespace finepack::verify {
namespace {

// Tolerances, explained in the doc text below.
constexpr double kDurationTol = 1e-3;
constexpr double kOverlapTol = 1e-3;
constexpr double kRestitutionTol = 2e-4;

void run(const Context& ctx, CheckTable& table) {
  const laws::Material mat = paper_material();
  std::vector<Impact> impacts;
  const std::vector<double> speeds =
      ctx.quick ? std::vector<double>{0.01, 1.0} : std::vector<double>{0.01, 0.1, 1.0};
  const std::vector<std::pair<double, double>> radii =
      ctx.quick ? std::vector<std::pair<double, double>>{{25e-6, 50e-6}, {25e-6, 0.0}}
                : std::vector<std::pair<double, double>>{
                      {25e-6, 25e-6}, {50e-6, 50e-6}, {25e-6, 50e-6}, {25e-6, 0.0}, {50e-6, 0.0}};
  for (const auto& [r1, r2] : radii)
    for (double v : speeds) impacts.push_back({r1, r2, v});

  CsvOut csv(ctx.data_dir() / "elastic_impact.csv",
             "floor,r1_m,r2_m,speed_m_per_s,dt_s,duration_s,duration_hertz_s,max_overlap_m,"
             "max_overlap_hertz_m,restitution");
  for (const Impact& imp : impacts) {
    const std::string label =
        imp.floor()
            ? fmt::format("floor R={:g}um v={:g}", imp.r1 * 1e6, imp.speed)
            : fmt::format("pair R={:g}+{:g}um v={:g}", imp.r1 * 1e6, imp.r2 * 1e6, imp.speed);
    const std::string name =
        fmt::format("elastic_{}_{:g}_{:g}_{:g}", imp.floor() ? "floor" : "pair", imp.r1 * 1e6,
                    imp.r2 * 1e6, imp.speed);
    const ImpactResult r = measure_impact(run_traced(impact_case(name, imp), ctx.cases_dir()), imp);
    const theory::Collision c = imp.floor() ? theory::sphere_floor(imp.r1, mat.density)
                                            : theory::sphere_sphere(imp.r1, imp.r2, mat.density);
    const double t_hertz = theory::hertz_duration(mat.contact_modulus(), c, imp.speed);
    const double xi_hertz = theory::hertz_max_overlap(mat.contact_modulus(), c, imp.speed);
    const double e = r.rebound / r.approach;
    const double duration = r.contact.found ? r.contact.duration() : NAN;
    table.relative(label + ": contact duration", duration, t_hertz, kDurationTol, "s");
    table.relative(label + ": max overlap", r.contact.max_overlap, xi_hertz, kOverlapTol, "m");
    table.absolute(label + ": restitution", e, 1.0, kRestitutionTol);
    csv.row({imp.floor() ? 1.0 : 0.0, imp.r1, imp.r2, imp.speed, r.dt, duration, t_hertz,
             r.contact.max_overlap, xi_hertz, e});
  }
}

constexpr const char* kDoc = R"md(
Two spheres approach head-on (sphere on sphere, equal and unequal radii), or
one sphere falls on the floor, with the viscous part of eq. 5, friction,
gravity and vdW switched off: the collision is Hertz's elastic impact
(Johnson, *Contact Mechanics*, 1985, section 11.4; the benchmark tests 1 and 2
of Chung & Ooi, *Granular Matter* 13, 643, 2011, here with the paper's
material). docs/PHYSICS.md eq. 5 is Hertz's law F = (4/3) E* sqrt(R) xi^1.5 with
E* = E/2 (two bodies of the same material, the floor included), so for
reduced mass m* and radius R at approach speed v:

    xi_max = (15 m* v^2 / (16 E* sqrt(R)))^(2/5)
    t_c    = 2 (xi_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) xi_max / v = 2.9433 xi_max / v

(the energy integral of the approach, B the Beta function; Johnson's
2.868 (m*^2 / (R E*^2 v))^(1/5) is the same number rounded). Each case is a
particle list run with `run.dt = "auto"`, so at the engine's own time step
(1/50 of the shortest Hertz collision at the largest expected speed). The
contact duration is measured between the gap's zero crossings (linear
interpolation between steps), the peak overlap from a parabola through the
three deepest samples, and the restitution from the speeds before and after.

Every case has the same relative error: the Hertz impact is self-similar in
R and v, and the automatic time step is a fixed fraction of the collision
time, so the engine reproduces the scaling exactly (2.6e-4 on the duration,
2.1e-4 on the overlap, 2.8e-5 on the restitution at 43 steps per collision
for an equal pair; 1.6e-4, 1.5e-4 and 2.4e-5 at 58 for the others).

Tolerances: velocity Verlet's trajectory error is O((dt/t_c)^2), 4e-4 at 50
steps per collision; 1e-3 on the duration and the peak overlap is about 4
times the largest deviation. The integrator is symplectic: an elastic
collision ends with its initial energy up to the O(dt^2) error of the contact
onset and release, so the restitution is 1 within 2e-4.

Engine note: the automatic time step takes the largest particle speed as the
impact speed, so for two spheres approaching head-on (relative speed twice
that) it gives 43.5 rather than 50 steps per collision.
)md";

}  // namespace

Family elastic_impact_family() {
  return {"elastic_impact", "Elastic normal impact (Hertz)", run, kDoc, {"elastic_impact.png"}};
}

}  // namespace finepack::verify
