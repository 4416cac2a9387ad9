// Walls: a sphere's elastic impact on a tilted plane and on the inside of
// a cylinder, a sphere on an incline (rolling, sliding, held by rolling
// friction), a sphere on an oscillating plate, the Hamaker attraction
// of a tilted plane and a servo plate pressing a sphere; each against its
// closed form.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/list_case.hpp"
#include "verify/measure.hpp"
#include "verify/theory.hpp"
#include "verify/wall_cases.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;  // m
constexpr double kSide = 2e-3;     // m, the periodic box (the walls are not periodic)
constexpr double kG = 9.81;        // m/s^2

// Tolerances, explained in the doc text below.
constexpr double kDurationTol = 1e-3;
constexpr double kOverlapTol = 1e-3;
constexpr double kRestitutionTol = 2e-4;
constexpr double kAccelerationTol = 5e-4;
constexpr double kRestSpeed = 1e-6;  // m/s
constexpr double kPhaseTol = 0.02;   // rad
constexpr double kForceTol = 1e-12;

std::string vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

std::string plane(const std::string& name, const Vec3& point, const Vec3& normal,
                  const std::string& extra = "") {
  return fmt::format("[[walls]]\nname = \"{}\"\ntype = \"plane\"\npoint = {}\nnormal = {}\n{}\n",
                     name, vec(point), vec(normal), extra);
}

struct Impact {
  std::string label, name;
  bool cylinder;
  double speed;
};

// Elastic impact along the unit vector e: on a plane of normal -e through
// the centre, or on the inside of a cylinder about x of 200 um radius.
void impact(const Context& ctx, const Impact& imp, CheckTable& table, CsvOut& csv) {
  const laws::Material mat;
  const theory::Collision c = theory::sphere_floor(kRadius, mat.density);
  const double t_c = theory::hertz_duration(mat.contact_modulus(), c, imp.speed);
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  const Vec3 e{0.0, 0.6, 0.8};
  const double lead = 0.5 * t_c * imp.speed;  // the gap at the start
  constexpr double kTube = 200e-6;
  ListCase lc = elastic_impact_case(imp.name, kSide, t_c);
  Vec3 start;
  if (imp.cylinder) {
    start = mid + (kTube - kRadius - lead) * e;
    lc.section(fmt::format(
        "[[walls]]\nname = \"tube\"\ntype = \"cylinder\"\npoint = {}\naxis = [1, 0, 0]\n"
        "radius = {}\nlength = {}\n",
        vec(mid - Vec3{0.25 * kSide, 0.0, 0.0}), kTube, 0.5 * kSide));
  } else {
    start = mid - (kRadius + lead) * e;
    lc.section(plane("slope", mid, -1.0 * e));
  }
  lc.add({1, kRadius, start, imp.speed * e, {}});
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  const ParticleSeries& a = run.trace.particle(1);
  std::vector<double> gap;
  for (const Vec3& x : a.x) {
    const Vec3 d = x - mid;
    if (imp.cylinder) {
      gap.push_back(kTube - std::hypot(d.y, d.z) - kRadius);
    } else {
      gap.push_back(-dot(d, e) - kRadius);
    }
  }
  const ContactWindow w = first_contact(a.t, gap);
  const double t_hertz = t_c;
  const double xi_hertz = theory::hertz_max_overlap(mat.contact_modulus(), c, imp.speed);
  const double restitution = -dot(a.v.back(), e) / imp.speed;
  const double duration = w.found ? w.duration() : NAN;
  table.relative(imp.label + ": contact duration", duration, t_hertz, kDurationTol, "s");
  table.relative(imp.label + ": max overlap", w.max_overlap, xi_hertz, kOverlapTol, "m");
  table.absolute(imp.label + ": restitution", restitution, 1.0, kRestitutionTol);
  csv.row({imp.cylinder ? 1.0 : 0.0, imp.speed, run.dt, duration, t_hertz, w.max_overlap, xi_hertz,
           restitution});
}

struct Incline {
  std::string label, name;
  double degrees;
  bool rolling_friction;
  double mu_r = 0.1;
};

// A sphere set on a plane of slope theta at rest: its acceleration down the
// slope, from a line through its speed over the second half of 5 ms.
void incline(const Context& ctx, const Incline& inc, CheckTable& table, CsvOut& csv) {
  const laws::Material mat;
  const double theta = inc.degrees * std::numbers::pi / 180.0;
  const Vec3 n{std::sin(theta), 0.0, std::cos(theta)};
  const Vec3 down{std::cos(theta), 0.0, -std::sin(theta)};
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  ListCase lc = one_sphere(inc.name, kSide);
  lc.set("forces.gravity", true)
      .set("forces.rolling", inc.rolling_friction)
      .set("material.rolling_friction", inc.mu_r)
      .set("run.end_time", 5e-3)
      .set("output.energy_interval", 5e-3)
      .set("output.trace_every", 10);
  lc.section(plane("slope", mid, n));
  lc.add({1, kRadius, mid + kRadius * n, {}, {}});
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  const ParticleSeries& a = run.trace.particle(1);
  std::vector<double> t, speed;
  for (std::size_t k = a.size() / 2; k < a.size(); ++k) {
    t.push_back(a.t[k]);
    speed.push_back(dot(a.v[k], down));
  }
  const double accel = fitted_slope(t, speed);
  const double s = std::sin(theta), c = std::cos(theta);
  const double mu = mat.friction;
  // Rolls without slipping where tan theta <= 7/2 mu; else slides.
  double expected = 0.0;
  std::string regime;
  if (inc.rolling_friction) {
    expected = std::tan(theta) > inc.mu_r ? 5.0 / 7.0 * kG * (s - inc.mu_r * c) : 0.0;
    regime = expected > 0.0 ? "rolls against rolling friction" : "held by rolling friction";
  } else if (std::tan(theta) <= 3.5 * mu) {
    expected = 5.0 / 7.0 * kG * s;
    regime = "rolls";
  } else {
    expected = kG * (s - mu * c);
    regime = "slides";
  }
  const std::string label = fmt::format("{} ({})", inc.label, regime);
  if (expected > 0.0) {
    table.relative(label + ": acceleration", accel, expected, kAccelerationTol, "m/s^2");
  } else {
    table.absolute(label + ": speed at 5 ms", std::abs(dot(a.v.back(), down)), 0.0, kRestSpeed,
                   "m/s");
  }
  csv.row({inc.degrees, inc.rolling_friction ? inc.mu_r : 0.0, accel, expected});
}

// A sphere on a plate oscillating vertically at 50 Hz with peak
// acceleration gamma g: above g it leaves the plate at the phase
// asin(1 / gamma); below, it never does.
void plate(const Context& ctx, double gamma, CheckTable& table, CsvOut& csv) {
  const double f = 50.0, omega = 2.0 * std::numbers::pi * f;
  const double amplitude = gamma * kG / (omega * omega);
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  ListCase lc = one_sphere(fmt::format("walls_plate_{:g}", gamma), kSide);
  const double end = gamma > 1.0 ? 0.25 / f : 1.0 / f;
  lc.set("forces.gravity", true)
      .set("run.end_time", end)
      .set("output.energy_interval", end)
      .set("output.trace_every", 5);
  lc.section(plane("plate", mid, {0.0, 0.0, 1.0},
                   fmt::format("oscillation = {{ direction = [0, 0, 1], amplitude = {}, "
                               "frequency = {} }}",
                               amplitude, f)));
  // At rest on the plate, moving with it.
  lc.add({1, kRadius, mid + Vec3{0.0, 0.0, kRadius}, {0.0, 0.0, amplitude * omega}, {}});
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  const ParticleSeries& a = run.trace.particle(1);
  std::vector<double> gap;
  for (std::size_t k = 0; k < a.size(); ++k)
    gap.push_back(a.x[k].z - mid.z - kRadius - amplitude * std::sin(omega * a.t[k]));
  // The first sample clear of the plate after the first tenth of the
  // quarter period (the contact forms in the first microseconds).
  double phase = NAN;
  for (std::size_t k = 1; k < gap.size(); ++k) {
    if (a.t[k] > 0.025 / f && gap[k] > 0.0 && gap[k - 1] <= 0.0) {
      phase = omega * crossing_time(a.t, gap, k);
      break;
    }
  }
  const std::string label = fmt::format("plate at {:g} g", gamma);
  if (gamma > 1.0) {
    table.absolute(label + ": phase of lift-off", phase, std::asin(1.0 / gamma), kPhaseTol, "rad");
  } else {
    table.absolute(label + ": lifts off", std::isnan(phase) ? 0.0 : 1.0, 0.0, 0.0);
  }
  csv.row({gamma, amplitude, phase, gamma > 1.0 ? std::asin(1.0 / gamma) : NAN});
}

// The Hamaker force of a tilted plane on a sphere at rest at surface gap h.
void attraction(const Context& /*ctx*/, double h, CheckTable& table, CsvOut& csv) {
  const laws::Material mat;
  constexpr double kCutoff = 100e-9;
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  const Vec3 n = Vec3{0.0, -0.28, 0.96};
  ListCase lc = one_sphere(fmt::format("walls_vdw_{:g}nm", h * 1e9), kSide);
  lc.set("forces.vdw", true)  // the Hamaker part, here between the sphere and the wall only
      .set("forces.vdw_floor", true)
      .set("material.vdw_cutoff", kCutoff)
      .set("run.end_time", 1e-7)
      .set("output.energy_interval", 1e-7);
  lc.section(plane("slope", mid, n));
  const Vec3 x = mid + (kRadius + h) * n;
  lc.add({1, kRadius, x, {}, {}});
  const Simulation sim = make_simulation(lc);
  const double pull = -dot(sim.particles().force[0], n);
  // The gap as the positions give it, clipped at h_min: the closed form
  // 2 H R^3 / (3 h^2 (h + 2R)^2) within the cut-off, none beyond.
  const double gap = dot(sim.particles().position[0] - mid, n) - kRadius;
  const double expected =
      theory::hamaker_pull_plane(mat.hamaker, mat.min_separation, kCutoff, kRadius, gap);
  const std::string label = fmt::format("Hamaker pull of a tilted plane at h = {:g} nm", h * 1e9);
  if (expected > 0.0) {
    table.relative(label, pull, expected, kForceTol, "N");
  } else {
    table.absolute(label + " (beyond the cut-off)", pull, 0.0, 0.0, "N");
  }
  csv.row({h, pull, expected});
}

// A servo plate coming down onto a sphere held by a plane below it: at
// its top speed until it touches, then to rest at the target load, where
// each contact's Hertz overlap (3 F / (2 E sqrt(R)))^(2/3) sets the gap.
void servo(const Context& /*ctx*/, CheckTable& table, CsvOut& csv) {
  const laws::Material mat;
  constexpr double kTarget = 1e-5, kSpeed = 1e-3, kLead = 0.5e-6;  // N, m/s, m
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  ListCase lc = one_sphere("walls_servo", kSide);
  lc.set("forces.tangential", false).set("forces.rolling", false);
  lc.section(plane("base", mid - Vec3{0.0, 0.0, kRadius}, {0.0, 0.0, 1.0}));
  lc.section(
      plane("piston", mid + Vec3{0.0, 0.0, kRadius + kLead}, {0.0, 0.0, -1.0},
            fmt::format("servo = {{ target_force = {}, max_speed = {} }}", kTarget, kSpeed)));
  lc.add({1, kRadius, mid, {}, {}});
  Simulation sim = make_simulation(lc);
  const double dt = sim.dt();
  const auto piston_z = [&sim] { return sim.wall_loads()[2].origin.z; };
  const auto half = static_cast<std::uint64_t>(std::llround(0.5 * kLead / kSpeed / dt));
  sim.advance(half);
  const double free_travel = mid.z + kRadius + kLead - piston_z();
  table.relative("servo piston before contact: travel at max_speed", free_travel,
                 kSpeed * sim.time(), 1e-9, "m");
  // Closed on the target within some 3 ms of touching: at 15 ms, at rest.
  sim.advance(60 * half);
  const double load = sim.wall_loads()[2].force.z;
  const double overlap =
      std::pow(1.5 * kTarget / (mat.contact_modulus() * std::sqrt(kRadius)), 2.0 / 3.0);
  const double squeeze = 2.0 * kRadius - (piston_z() - (mid.z - kRadius));
  table.relative("servo piston at rest: load", load, kTarget, 1e-9, "N");
  table.relative("servo piston at rest: the two Hertz overlaps", squeeze, 2.0 * overlap, 1e-9, "m");
  csv.row({kTarget, load, squeeze, 2.0 * overlap});
}

void run(const Context& ctx, CheckTable& table) {
  CsvOut impacts(ctx.data_dir() / "walls_impact.csv",
                 "cylinder,speed_m_per_s,dt_s,duration_s,duration_hertz_s,max_overlap_m,"
                 "max_overlap_hertz_m,restitution");
  for (const double v :
       ctx.quick ? std::vector<double>{0.1} : std::vector<double>{0.01, 0.1, 1.0}) {
    impact(ctx,
           {fmt::format("tilted plane v={:g}", v), fmt::format("walls_plane_{:g}", v), false, v},
           table, impacts);
    impact(ctx,
           {fmt::format("inside a cylinder v={:g}", v), fmt::format("walls_tube_{:g}", v), true, v},
           table, impacts);
  }
  CsvOut inclines(ctx.data_dir() / "walls_incline.csv",
                  "theta_deg,rolling_friction,acceleration_m_per_s2,expected_m_per_s2");
  std::vector<Incline> cases{{"incline 20 deg", "walls_incline_20", 20.0, false},
                             {"incline 60 deg", "walls_incline_60", 60.0, false},
                             {"incline 4 deg, mu_r = 0.1", "walls_incline_4_roll", 4.0, true},
                             {"incline 15 deg, mu_r = 0.1", "walls_incline_15_roll", 15.0, true}};
  if (ctx.quick) cases.erase(cases.begin() + 2);
  for (const Incline& inc : cases) incline(ctx, inc, table, inclines);
  CsvOut plates(ctx.data_dir() / "walls_plate.csv",
                "gamma,amplitude_m,liftoff_phase_rad,expected_phase_rad");
  for (const double gamma :
       ctx.quick ? std::vector<double>{2.0} : std::vector<double>{0.8, 2.0, 4.0})
    plate(ctx, gamma, table, plates);
  CsvOut pulls(ctx.data_dir() / "walls_vdw.csv", "gap_m,pull_N,expected_N");
  for (const double h : {1e-9, 10e-9, 50e-9, 150e-9}) attraction(ctx, h, table, pulls);
  CsvOut servos(ctx.data_dir() / "walls_servo.csv", "target_N,load_N,overlaps_m,overlaps_hertz_m");
  servo(ctx, table, servos);
}

constexpr const char* kDoc = R"md(
A wall is the partner of infinite radius and mass (docs/PHYSICS.md section
7, "Walls"): a sphere meets it with R* = R and m* = m, and the surface's own velocity
enters the relative velocity. Each case is one sphere in a box without the
floor, its wall given as `[[walls]]` in the case file.

**Impact.** A sphere hits a plane of normal (0, -0.6, -0.8) through the box
centre, or the inside of a cylinder about x (radius 200 um), head-on, elastic
(damping, friction and rolling friction off), at the automatic time step:
the contact duration and peak overlap against Hertz's (elastic_impact's
formulas with R* = R, m* = m), the restitution against 1. The tolerances are
elastic_impact's: the step is the same fraction of the collision, and the
errors are those of a sphere on the floor (1.6e-4 on the duration, 1.4e-4
on the peak overlap, 1.2e-5 on the restitution).

**Incline.** A sphere set at rest on a plane of slope theta (friction
mu = 0.3) accelerates down it at 5/7 g sin theta where it rolls without
slipping, tan theta <= 7/2 mu (20 deg), and at g (sin theta - mu cos theta)
where it slides (60 deg). With rolling friction mu_r (0.1, the absolute
mode) it stays at rest where tan theta < mu_r (4 deg) and rolls at
5/7 g (sin theta - mu_r cos theta) above (15 deg): the balance of forces
and of moments about the centre, with the rolling torque mu_r R N. The
acceleration is the slope of a line through the speed along the slope over
the second half of 5 ms; the first contact's normal oscillation, damped by
the paper's gamma within some 0.1 ms, and the tangential spring's
oscillation stay in the line's residuals and move its slope by up to
5e-5 relative (the 15 deg case; 1e-5 and 2e-10 for the others): tolerance
5e-4, ten times that. At rest the speed must stay below 1e-6 m/s (it is
2e-7: the spring's oscillation under the held sphere).

**Oscillating plate.** A plate moves as A sin(2 pi f t), f = 50 Hz, with
peak acceleration Gamma g; a sphere resting on it leaves it where the
plate's deceleration exceeds g, at the phase asin(1/Gamma) (30 deg at
Gamma = 2, 14.5 deg at 4), and never below Gamma = 1 (0.8: one period). The
contact's compliance delays the lift-off by a fraction of the sphere's
period on its contact spring, some 60 us for a 50 um sphere under its
weight, 0.005 rad of phase at 50 Hz: tolerance 0.02 rad.

**Attraction.** A sphere at rest at gap h from a plane of normal
(0, -0.28, 0.96): the pull along the normal is the sphere-plane Hamaker
force 2 H R^3 / (3 h^2 (h + 2R)^2) (docs/PHYSICS.md eq. 10b) at the gap the
positions give, clipped at h_min = 2 nm (the 1 nm case), and none beyond a
100 nm cut-off (150 nm). The two are the same arithmetic on the same
numbers but for the wall's geometry: tolerance 1e-12.

**Servo.** A plate 0.5 um above a sphere resting on a plane, its servo set
to a 10 uN load at 1 mm/s at most, without gravity or friction: it comes
down at its top speed (its travel at 0.25 ms against 1 mm/s times the time:
the offset is a sum of steps, 1e-12 relative), then each update closes half
the load's shortfall against its own contact's stiffness, a quarter against
the two contacts in series; at 15 ms the load against the target and the
two contacts' overlaps against Hertz's 2 (3 F / (2 E sqrt(R)))^(2/3), to
1e-9 (the approach leaves some 1e-13).
)md";

}  // namespace

Family walls_family() {
  return {"walls", "Walls: impact, incline, oscillating plate, attraction", run, kDoc, {}};
}

}  // namespace finepack::verify
