// Test 5: van der Waals (docs/PHYSICS.md section 4). A pair released at rest a small
// gap apart closes it in the time the Hamaker law gives; a pair approaching
// below a capture speed sticks, above it rebounds, and the capture speed and
// the energy balance match an independent integration of the model.
#include <fmt/format.h>

#include <cmath>

#include "verify/contact_ode.hpp"
#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/measure.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;   // m, both spheres
constexpr double kCutoff = 100e-9;  // m, explicit so the reference uses the same one
constexpr double kClosingTol = 1e-3;
constexpr double kCaptureTol = 2e-2;
constexpr double kEnergyTol = 1e-2;

NormalModel model(bool floor) {
  const laws::Material mat = paper_material();
  NormalModel m;
  m.modulus = mat.contact_modulus();
  m.gamma = mat.damping;
  m.r1 = kRadius;
  m.r2 = floor ? 0.0 : kRadius;
  m.density = mat.density;
  m.hamaker = mat.hamaker;
  m.h_min = mat.min_separation;
  m.h_cut = kCutoff;
  return m;
}

// A pair on the x axis (or a sphere above the floor) at surface gap `gap`,
// approaching at relative speed v (0: at rest), with the paper's laws and an
// explicit cut-off; gravity off so that only the vdW force pulls.
ListCase vdw_case(const std::string& name, bool floor, double gap, double v) {
  const double side = 20 * kRadius, mid = 0.5 * side;
  ListCase lc(name, side, side, floor);
  lc.set("forces.gravity", false)
      .set("forces.vdw", true)
      .set("forces.vdw_floor", true)
      .set("material.vdw_cutoff", kCutoff)
      .set("run.dt", std::string("\"auto\""));
  if (floor) {
    lc.add({1, kRadius, {mid, mid, kRadius + gap}, {0.0, 0.0, -v}, {}});
  } else {
    lc.add({1, kRadius, {mid - kRadius - 0.5 * gap, mid, mid}, {0.5 * v, 0.0, 0.0}, {}});
    lc.add({2, kRadius, {mid + kRadius + 0.5 * gap, mid, mid}, {-0.5 * v, 0.0, 0.0}, {}});
  }
  return lc;
}

// 5a: released at rest at gap h0: time to touch, from the trace.
void closing_time(const Context& ctx, bool floor, double h0, CheckTable& table) {
  const NormalModel m = model(floor);
  const double t_ref = vdw_time_to_contact(m, h0);
  const std::string tag = fmt::format("{}_{:g}nm", floor ? "floor" : "pair", h0 * 1e9);
  ListCase lc = vdw_case("vdw_closing_" + tag, floor, h0, 0.0);
  lc.set("run.end_time", 1.1 * t_ref).set("output.energy_interval", 1.1 * t_ref);
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  const ParticleSeries& a = run.trace.particle(1);
  const std::vector<double> gap =
      floor ? floor_gap(a)
            : pair_gap(a, run.trace.particle(2), Domain{20 * kRadius, 20 * kRadius, false});
  const ContactWindow w = first_contact(a.t, gap);
  // The pair stays in contact (w.found is false), but it did touch.
  const double t_touch = w.first > 0 ? w.t_in : NAN;
  table.relative(
      fmt::format("{} released at {:g} nm: time to touch", floor ? "floor" : "pair", h0 * 1e9),
      t_touch, t_ref, kClosingTol, "s");
  CsvOut csv(ctx.data_dir() / fmt::format("vdw_closing_{}.csv", tag), "t_s,gap_m,reference_t_s");
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double h = gap[k];
    if (k > 0 && gap[k - 1] < 0.0) break;
    const double ref = h >= m.h_min ? vdw_time_to_gap(m, h0, std::min(h, h0)) : NAN;
    csv.row({a.t[k], h, ref});
  }
}

struct Outcome {
  bool escaped = false;
  double exit_speed = NAN;  // m/s, when it left contact
};

// 5b: the engine from the cut-off at speed v, stepped until the outcome is
// certain (escaped past the cut-off, or turned back towards the partner).
Outcome engine_capture(bool floor, double v) {
  Simulation sim = make_simulation(vdw_case("capture", floor, kCutoff, v));
  const Domain& box = sim.domain();
  Outcome out;
  double prev_gap = kCutoff, prev_rate = -v;
  bool touched = false;
  for (int step = 0; step < 10000000; ++step) {
    sim.step();
    const Particles& p = sim.particles();
    const std::size_t i = slot_of(p, 0);
    double gap, rate;  // surface gap and its rate (positive: separating)
    if (floor) {
      gap = p.position[i].z - p.radius[i];
      rate = p.velocity[i].z;
    } else {
      const std::size_t j = slot_of(p, 1);
      const Vec3 d = box.minimum_image(p.position[j] - p.position[i]);
      const double r = norm(d);
      gap = r - p.radius[i] - p.radius[j];
      rate = dot(p.velocity[j] - p.velocity[i], d / r);
    }
    if (gap < 0.0) touched = true;
    if (touched && prev_gap < 0.0 && gap >= 0.0) {
      const double f = -prev_gap / (gap - prev_gap);
      out.exit_speed = prev_rate + f * (rate - prev_rate);
    }
    if (touched && gap >= kCutoff && rate > 0.0) {
      out.escaped = true;
      return out;
    }
    if (prev_rate > 0.0 && rate <= 0.0) return out;  // turned back: captured
    prev_gap = gap;
    prev_rate = rate;
  }
  return out;
}

// The smallest speed found to escape, bisecting [lo, hi] in log space.
template <class Escapes>
double bisect_capture_speed(Escapes escapes, double lo, double hi, int iterations) {
  for (int k = 0; k < iterations; ++k) {
    const double mid = std::sqrt(lo * hi);
    (escapes(mid) ? hi : lo) = mid;
  }
  return hi;
}

void capture(const Context& ctx, bool floor, CheckTable& table) {
  const NormalModel m = model(floor);
  const double m_eff = m.collision().m_eff;
  const double work = m.adhesion_work();
  const double escape_speed = std::sqrt(2.0 * work / m_eff);  // from contact to the cut-off
  const double lo = 0.1 * escape_speed, hi = 20.0 * escape_speed;
  const int iterations = ctx.quick ? 16 : 20;  // resolves v_c to 8e-5 and 5e-6
  const double v_engine = bisect_capture_speed(
      [&](double v) { return engine_capture(floor, v).escaped; }, lo, hi, iterations);
  auto ode = [&](double v, double scale) { return ode_capture(m, v, scale * capture_step(m, v)); };
  const double v_ref =
      bisect_capture_speed([&](double v) { return ode(v, 1.0).escaped; }, lo, hi, iterations);
  const std::string what = floor ? "sphere on floor" : "sphere on sphere";
  table.relative(what + ": capture speed", v_engine, v_ref, kCaptureTol, "m/s");
  // The reference's own accuracy: its exit speed just above the threshold
  // with the RK4 step halved.
  table.relative(what + ": reference exit speed at v_c, RK4 step halved",
                 ode(v_ref, 0.5).exit_speed, ode(v_ref, 1.0).exit_speed, 1e-5, "m/s");
  // Energy balance at the threshold: just above it, the pair leaves contact
  // with exactly the kinetic energy needed to climb out of the vdW well,
  // m* v_exit^2 / 2 = W = int_0^h_cut F(max(h, h_min)) dh.
  const Outcome just_above = engine_capture(floor, v_engine);
  table.relative(what + ": exit energy at capture speed / W",
                 0.5 * m_eff * just_above.exit_speed * just_above.exit_speed / work, 1.0,
                 kEnergyTol, "-");

  CsvOut csv(ctx.data_dir() / fmt::format("vdw_capture_{}.csv", floor ? "floor" : "pair"),
             "speed_m_per_s,engine_exit_m_per_s,engine_escaped,rk4_exit_m_per_s,rk4_escaped,"
             "escape_speed_m_per_s,capture_speed_m_per_s,capture_speed_rk4_m_per_s");
  const int points = ctx.quick ? 6 : 16;
  for (int k = 0; k < points; ++k) {
    const double v = v_ref * std::pow(10.0, -0.5 + 1.5 * k / (points - 1));
    const Outcome e = engine_capture(floor, v);
    const CaptureOutcome r = ode(v, 1.0);
    csv.row({v, e.exit_speed, e.escaped ? 1.0 : 0.0, r.left_contact ? r.exit_speed : NAN,
             r.escaped ? 1.0 : 0.0, escape_speed, v_engine, v_ref});
  }
}

void run(const Context& ctx, CheckTable& table) {
  closing_time(ctx, false, 10e-9, table);
  if (!ctx.quick) {
    closing_time(ctx, false, 40e-9, table);
    closing_time(ctx, true, 10e-9, table);
    closing_time(ctx, true, 40e-9, table);
  }
  capture(ctx, false, table);
  if (!ctx.quick) capture(ctx, true, table);
}

constexpr const char* kDoc = R"md(
Two 50 um spheres (and one sphere and the floor) with the paper's
H_a = 6.5e-20 J and h_min = 2 nm, gravity off, an explicit cut-off
h_cut = 100 nm so that the references use the same one.

*Closing a gap.* Released at rest at gaps h0 = 10 and 40 nm, the pair is
pulled together by eq. 10 (the floor by the sphere-plane law). Energy
conservation of the relative motion, m* h'^2 / 2 = W(h0) - W(h), with
Hamaker's (1937) interaction energies W (their derivatives are docs/PHYSICS.md eq. 10
and the sphere-plane force of section 4; `src/verify/theory.cpp` writes them
out independently of `src/laws`), gives the time to reach a gap h >= h_min,

    t(h) = int_h^h0 dh' / sqrt(2 (W(h0) - W(h')) / m*),

evaluated by Gauss-Legendre quadrature after h' = h0 - s^2 removes the
square-root singularity at the release point. Below h_min the force is held
at F(h_min) (docs/PHYSICS.md section 4), so the last h_min takes
2 h_min / (v1 + sqrt(v1^2 + 2 a h_min)) with a = F(h_min)/m* and v1 the speed
at h_min. The engine's time to touch is the gap's first zero crossing in the
trace of the run (`finepack run` driver, engine time step). Tolerance 1e-3:
the slow approach is resolved by hundreds of steps, the last few nanometres
by a few, and the deviations are below 1e-4. (The pair and the floor close in
nearly the same time: near contact the pair's force H R*/(6 h^2) on m* and
the floor's H R/(6 h^2) on m give the same acceleration.)

*Capture.* A pair approaching from the cut-off at speed v, now with the
damping of eq. 5, either escapes (passes the cut-off again moving apart) or
is captured (turns back). Outside contact the motion is conservative, so a
pair that leaves contact at speed v_exit escapes exactly when

    m* v_exit^2 / 2 >= W = int_0^h_cut F(max(h, h_min)) dh = F(h_min) h_min + W(h_cut) - W(h_min),

the work of the adhesion from the cut-off to touching (1.34e-16 J for the
pair). The energy the contact takes (damping, with the constant pull
F(h_min) acting all through the contact and deepening it) has no closed form,
so the capture speed v_c is found by bisection twice: on the engine (the
case through the config path into a `Simulation`, stepped until the outcome
is certain) and on an independent RK4 integration of the 1-D equation

    m* xi'' = -max(0, (2/3) E sqrt(R) xi^1.5 + gamma E sqrt(R xi) xi') + F(max(-xi, h_min)),   F = 0 beyond h_cut,

with 10 000 steps per collision and 100 across h_min at the exit speed.
Checks: the engine's v_c against the RK4 one; the reference's exit speed at
v_c with its step halved (its own accuracy); and the energy balance at the
engine's threshold, m* v_exit^2 / (2 W) = 1, with W from the closed form.
The capture speed, 4.7 mm/s for the pair, is 2.6 times the speed
sqrt(2 W / m*) = 1.8 mm/s needed to climb out of the well: the pair enters
contact at 5.0 mm/s and leaves with 0.36 of it, against e = 0.70 without
adhesion at that speed, because the constant pull F(h_min) deepens and
lengthens the contact.

Tolerances: 2e-2 on the capture speed: at its automatic step the engine
resolves the contact by about 40 steps and the crossing of the h_min zone at
the exit speed by about 3, and its v_c moves by a few 1e-3, not
monotonically, as dt changes (0.6% and 0.3% here; it converges to the RK4
value with dt). 1e-2 on the energy balance (deviations 1e-3 and 5e-4), 1e-5
on the reference's own step dependence.
)md";

}  // namespace

Family van_der_waals_family() {
  return {"van_der_waals",
          "Van der Waals: closing a gap, capture",
          run,
          kDoc,
          {"vdw_closing.png", "vdw_capture.png"}};
}

}  // namespace finepack::verify
