#include "verify/impact_case.hpp"

#include <algorithm>

#include "verify/theory.hpp"

namespace finepack::verify {

laws::Material paper_material() { return laws::Material{}; }

namespace {

double box_side(const Impact& imp) { return 20.0 * std::max(imp.r1, imp.r2); }

}  // namespace

ListCase impact_case(const std::string& name, const Impact& imp, double dt) {
  const laws::Material mat = paper_material();
  const theory::Collision c = imp.floor() ? theory::sphere_floor(imp.r1, mat.density)
                                          : theory::sphere_sphere(imp.r1, imp.r2, mat.density);
  const double t_c = theory::hertz_duration(mat.contact_modulus(), c, imp.speed);
  const double gap = (imp.lead * t_c + imp.lead_steps * std::max(dt, 0.0)) * imp.speed;
  const double side = box_side(imp);
  ListCase lc(name, side, side, imp.floor());
  lc.set("forces.gravity", false)
      .set("forces.vdw", false)
      .set("forces.damping", imp.damping)
      .set("forces.tangential", imp.friction)
      .set("forces.rolling", false)
      // Long enough for a damped pair (restitution ~0.3) to separate again.
      .set("run.end_time", 4.0 * t_c)
      .set("output.energy_interval", 4.0 * t_c);
  if (dt > 0.0) {
    lc.set("run.dt", dt).set("run.force_dt", true);  // test 7 also runs above the safe step
  } else {
    lc.set("run.dt", std::string("\"auto\""));
  }
  const double mid = 0.5 * side;
  if (imp.floor()) {
    lc.add({1, imp.r1, {mid, mid, imp.r1 + gap}, {imp.tangential, 0.0, -imp.speed}, {}});
  } else {
    // Zero total momentum: each sphere takes its share of the relative speed.
    const double m1 = theory::sphere_mass(imp.r1, mat.density);
    const double m2 = theory::sphere_mass(imp.r2, mat.density);
    const double v1 = imp.speed * m2 / (m1 + m2), v2 = -imp.speed * m1 / (m1 + m2);
    lc.add({1, imp.r1, {mid - imp.r1 - 0.5 * gap, mid, mid}, {v1, 0.0, 0.0}, {}});
    lc.add({2, imp.r2, {mid + imp.r2 + 0.5 * gap, mid, mid}, {v2, 0.0, 0.0}, {}});
  }
  return lc;
}

ImpactResult measure_impact(const TracedRun& run, const Impact& imp) {
  ImpactResult r;
  r.dt = run.dt;
  const ParticleSeries& a = run.trace.particle(1);
  std::vector<double> gap;
  if (imp.floor()) {
    gap = floor_gap(a);
    r.approach = -a.v.front().z;
    r.rebound = a.v.back().z;
    r.vt = a.v.back().x;
    r.omega = a.w.back().y;
  } else {
    const ParticleSeries& b = run.trace.particle(2);
    const double side = box_side(imp);
    gap = pair_gap(a, b, Domain{side, side, false});
    r.approach = a.v.front().x - b.v.front().x;
    r.rebound = b.v.back().x - a.v.back().x;
  }
  r.contact = first_contact(a.t, gap);
  r.separation = gap.back();
  return r;
}

}  // namespace finepack::verify
