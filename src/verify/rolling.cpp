// Test 4: a sphere launched along the floor without spin slides, then rolls;
// with rolling friction it decelerates at the rate the torque law gives and
// stops without its spin chattering through zero (docs/PHYSICS.md section 5).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/measure.hpp"
#include "verify/theory.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;      // m
constexpr double kGravity = 9.81;      // m/s^2, the config default
constexpr double kBox = 20 * kRadius;  // m, periodic side

struct Scenario {
  std::string name;
  double v0;              // launch speed, m/s
  bool rolling;           // rolling friction on
  bool vdw;               // sphere-floor adhesion on
  bool spinning = false;  // launched already rolling (w = v0 / R)
};

// Closed forms of the slide-then-roll motion under the constant normal load
// N = m g + F_vdw(h_min) (derived in kDoc).
struct Expected {
  double load = 0.0;           // N
  double t_roll = 0.0;         // end of sliding, s
  double v_roll = 0.0;         // speed when rolling starts, m/s
  double decel = 0.0;          // rolling deceleration, m/s^2
  double t_stop = INFINITY;    // s
  double distance = INFINITY;  // travelled until rest, m
  double chatter = 0.0;        // spin reversal per step of an uncapped rolling torque, rad/s
};

Expected expected(const Scenario& s, double dt) {
  const laws::Material mat = paper_material();
  const double m = theory::sphere_mass(kRadius, mat.density);
  const double inertia = 0.4 * m * kRadius * kRadius;
  Expected e;
  e.load = m * kGravity +
           (s.vdw ? theory::hamaker_force_plane(mat.hamaker, kRadius, mat.min_separation) : 0.0);
  const double mu = mat.friction, mu_r = s.rolling ? mat.rolling_friction : 0.0;
  const double a = e.load / m;  // the load per unit mass
  e.t_roll = s.spinning ? 0.0 : s.v0 / (a * (3.5 * mu - 2.5 * mu_r));
  e.v_roll = s.v0 - mu * a * e.t_roll;
  e.decel = (5.0 / 7.0) * mu_r * a;
  if (mu_r > 0.0) {
    e.t_stop = e.t_roll + e.v_roll / e.decel;
    e.distance =
        s.v0 * e.t_roll - 0.5 * mu * a * e.t_roll * e.t_roll + 0.5 * e.v_roll * e.v_roll / e.decel;
  }
  e.chatter = mat.rolling_friction * kRadius * e.load * dt / inertia;
  return e;
}

ListCase scenario_case(const Scenario& s, double end) {
  ListCase lc("rolling_" + s.name, kBox, kBox, true);
  lc.set("forces.gravity", true)
      .set("forces.vdw", s.vdw)
      .set("forces.vdw_floor", s.vdw)
      .set("forces.rolling", s.rolling)
      .set("run.dt", std::string("\"auto\""))
      .set("run.end_time", end)
      .set("output.energy_interval", end);
  if (s.vdw) lc.set("material.vdw_cutoff", 100e-9);
  // Touching the floor (a particle list refuses overlaps), launched along x.
  const Vec3 w{0.0, s.spinning ? s.v0 / kRadius : 0.0, 0.0};
  lc.add({1, kRadius, {10 * kRadius, 10 * kRadius, kRadius}, {s.v0, 0.0, 0.0}, w});
  return lc;
}

double mean(const std::vector<Vec3>& a, std::size_t from, double Vec3::*c, double scale = 1.0) {
  double sum = 0.0;
  for (std::size_t k = from; k < a.size(); ++k) sum += a[k].*c;
  return scale * sum / static_cast<double>(a.size() - from);
}

// End of sliding: the contact point's velocity v - R w crosses zero. Returns
// the first sample of rolling.
std::size_t check_sliding(const ParticleSeries& p, const Expected& ex, const std::string& label,
                          CheckTable& table) {
  std::vector<double> slip(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) slip[k] = p.v[k].x - kRadius * p.w[k].y;
  std::size_t k = 1;
  while (k < p.size() && slip[k] > 0.0) ++k;
  double t_roll = NAN, v_roll = NAN;
  if (k < p.size()) {
    t_roll = crossing_time(p.t, slip, k);
    const double f = (t_roll - p.t[k - 1]) / (p.t[k] - p.t[k - 1]);
    v_roll = p.v[k - 1].x + f * (p.v[k].x - p.v[k - 1].x);
  }
  table.relative(label + ": end of sliding", t_roll, ex.t_roll, 2e-3, "s");
  table.relative(label + ": speed when rolling starts", v_roll, ex.v_roll, 1e-4, "m/s");
  return k;
}

// Rolling without friction: v = R w = (5/7) v0 from then on.
void check_free_rolling(const ParticleSeries& p, std::size_t k_roll, const Expected& ex,
                        const std::string& label, CheckTable& table) {
  const std::size_t from = std::min(p.size() - 1, k_roll + (p.size() - k_roll) / 4);
  table.relative(label + ": mean rolling speed (5/7 v0)", mean(p.v, from, &Vec3::x), ex.v_roll,
                 1e-4, "m/s");
  table.relative(label + ": mean R w (5/7 v0)", mean(p.w, from, &Vec3::y, kRadius), ex.v_roll, 1e-4,
                 "m/s");
}

// Rolling against mu_r: the deceleration (a straight line through the
// middle 80% of the rolling phase), the distance, and rest at the end.
void check_rolling_friction(const ParticleSeries& p, const Expected& ex, const std::string& label,
                            CheckTable& table) {
  std::vector<double> t_fit, v_fit;
  const double t_a = ex.t_roll + 0.1 * (ex.t_stop - ex.t_roll);
  const double t_b = ex.t_stop - 0.1 * (ex.t_stop - ex.t_roll);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.t[k] >= t_a && p.t[k] <= t_b) {
      t_fit.push_back(p.t[k]);
      v_fit.push_back(p.v[k].x);
    }
  }
  table.relative(label + ": rolling deceleration (5/7) mu_r N/m", -fitted_slope(t_fit, v_fit),
                 ex.decel, 1e-3, "m/s^2");
  table.relative(label + ": distance to rest", travelled_x(p, kBox), ex.distance, 1e-3, "m");
  // In units of the reversal an uncapped torque would cause at every step.
  table.absolute(label + ": final |w| / one-step reversal", std::fabs(p.w.back().y) / ex.chatter,
                 0.0, 1e-3);
}

// The stop itself, traced at every step. Chatter would flip the spin at
// nearly every step once the sphere stops; with the capped torque the spin
// stays below the one-step reversal and changes sign only with the slow
// ring-down of the contact's tangential spring (a few times per period).
void check_stop(const ParticleSeries& p, const Scenario& s, const Expected& ex, CheckTable& table) {
  std::size_t flips = 0, steps_after = 0;
  double spin_late = 0.0, speed_late = 0.0;
  const double t_late = p.t.back() - 0.25 * (p.t.back() - ex.t_stop);
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (p.t[k] < ex.t_stop) continue;
    ++steps_after;
    const double w0 = p.w[k - 1].y, w1 = p.w[k].y;
    if ((w1 > 0.0 && w0 < 0.0) || (w1 < 0.0 && w0 > 0.0)) ++flips;
    if (p.t[k] >= t_late) {
      spin_late = std::max(spin_late, std::fabs(w1));
      speed_late = std::max(speed_late, std::fabs(p.v[k].x));
    }
  }
  const double fraction =
      static_cast<double>(flips) / static_cast<double>(std::max<std::size_t>(steps_after, 1));
  table.absolute(s.name + ": steps with a spin reversal after the stop", fraction, 0.0, 0.05);
  table.absolute(s.name + ": largest |w| at rest / one-step reversal", spin_late / ex.chatter, 0.0,
                 0.1);
  table.absolute(s.name + ": largest |v| at rest / v0", speed_late / s.v0, 0.0, 1e-3);
}

void run_scenario(const Context& ctx, const Scenario& s, CheckTable& table) {
  // The engine's time step for this case, to size the run and the trace.
  const double dt = make_simulation(scenario_case(s, 1.0)).dt();
  const Expected ex = expected(s, dt);
  // Past the stop, long enough for the contact's tangential oscillation to
  // ring down (it has no damping of its own, docs/PHYSICS.md section 3).
  const double end = s.rolling ? (s.spinning ? 2.0 : 1.3) * ex.t_stop : 4.0 * ex.t_roll;
  ListCase lc = scenario_case(s, end);
  // The no-chatter case traces every step; the others about 20 000 samples.
  const int every = s.spinning ? 1 : std::max(1, static_cast<int>(end / dt / 20000.0));
  lc.set("output.trace_every", every);
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  const ParticleSeries& p = run.trace.particle(1);

  CsvOut csv(ctx.data_dir() / fmt::format("rolling_{}.csv", s.name),
             "t_s,v_m_per_s,r_omega_m_per_s,chatter_r_omega_m_per_s");
  const std::size_t stride = std::max<std::size_t>(1, p.size() / 4000);
  for (std::size_t k = 0; k < p.size(); k += stride) {
    csv.row({p.t[k], p.v[k].x, kRadius * p.w[k].y, kRadius * ex.chatter});
  }

  if (s.spinning) {
    check_stop(p, s, ex, table);
    return;
  }
  const std::size_t k_roll = check_sliding(p, ex, s.name, table);
  if (s.rolling) {
    check_rolling_friction(p, ex, s.name, table);
  } else {
    check_free_rolling(p, k_roll, ex, s.name, table);
  }
}

void run(const Context& ctx, CheckTable& table) {
  std::vector<Scenario> scenarios{{"slide_roll", 0.01, false, false},
                                  {"rolling_friction", 0.005, true, false},
                                  {"stop", 2e-4, true, false, true}};
  if (!ctx.quick) scenarios.push_back({"rolling_friction_vdw", 0.1, true, true});
  for (const Scenario& s : scenarios) run_scenario(ctx, s, table);
}

constexpr const char* kDoc = R"md(
A 50 um sphere is launched along the floor at v0 without spin (gravity on,
damping on, vdW off unless stated, the paper's mu = 0.3 and mu_r = 0.01),
each a particle-list case at the engine's time step, traced.

*Closed forms.* Under a constant normal load N the friction mu N opposes the
slip of the contact point, u = v - R w, while the rolling torque mu_r R N
opposes w (docs/PHYSICS.md eqs. 11-12):

    m dv/dt = -mu N,   I dw/dt = (mu - mu_r) R N   =>   du/dt = -(N/m)(3.5 mu - 2.5 mu_r)     (I = 0.4 m R^2)

so sliding ends at t_roll = v0 m / (N (3.5 mu - 2.5 mu_r)) with
v_roll = v0 - mu (N/m) t_roll; without rolling friction v_roll = (5/7) v0
(the angular momentum about the contact point, m v R + I w, is conserved
because the friction acts there). Rolling, with the static friction f needed
to keep u = 0 (a = R dw/dt, m a = f, I dw/dt = -R f - mu_r R N), or taking
moments about the contact point with I_c = I + m R^2 = (7/5) m R^2:

    a = -mu_r (N/m) / (1 + I/(m R^2)) = -(5/7) mu_r N/m

(the static friction, (2/7) mu_r N, is far below mu N), until it stops at
t_stop = t_roll + v_roll/|a| after v0 t_roll - mu (N/m) t_roll^2/2 +
v_roll^2/(2|a|). N = m g, or with sphere-floor adhesion N = m g + F(h_min),
43 m g for this sphere (F(h_min) = 2 H R^3/(3 h_min^2 (h_min + 2R)^2)): the
contact force that the rolling torque uses balances both.

*No chatter.* Once the sphere stops, a constant torque mu_r R N would reverse
w by dw = mu_r R N dt / I at every step; docs/PHYSICS.md section 5 caps it at
I |w| / dt. The `stop` case (launched rolling at 0.2 mm/s, traced at every
step) checks the fraction of steps after the stop at which w changes sign
(chatter: nearly all), the largest |w| in the last quarter of the run against
dw, and that the sphere stays at rest; the longer runs check that w ends at
zero.

*What the trace shows besides.* The sphere starts touching the floor (a
particle list refuses overlaps) and settles into its static overlap within
0.2 ms, a damped normal oscillation whose vertical impulse averages to N t.
When sticking begins, the contact's tangential spring, which has no damping
of its own (docs/PHYSICS.md section 3), rings with about 2% of the rolling speed (v
and R w in antiphase), and after the stop it rings down slowly: the few sign
changes of w (0.7% of the steps) are this oscillation, not chatter. The
measurements average over it (a straight-line fit of v over the middle 80%
of the rolling phase, the distance travelled, the mean speeds).

Tolerances, about 5 to 10 times the largest deviation seen: 2e-3 on the end
of sliding (interpolated between trace samples a few steps apart; the
initial settling shifts it by up to 3e-4), 1e-4 on the speeds, 1e-3 on the
deceleration and the distance, a residual spin of at most 1e-3 dw at the end
and 0.1 dw at rest, and at most 5% of the steps with a spin reversal.
)md";

}  // namespace

Family rolling_family() {
  return {"rolling", "Sliding to rolling, rolling friction", run, kDoc, {"rolling.png"}};
}

}  // namespace finepack::verify
