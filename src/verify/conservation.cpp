// Test 6: conservation. A dense periodic gas without gravity, floor or
// dissipation keeps its energy (kinetic + Hertz + vdW potential) to the
// integrator's accuracy over many collision times, and its momentum to
// round-off.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "config/load_case.hpp"
#include "setup/case_setup.hpp"
#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/theory.hpp"

namespace finepack::verify {
namespace {

constexpr double kEnergyTol = 1e-3;  // relative to the initial energy (see kDoc)
constexpr double kEnergyTolVdw = 2e-3;
constexpr double kMomentumTol = 1e-13;  // relative to sum m |v|

// The lattice case of the paper with everything dissipative switched off:
// normal Hertz contacts (and, optionally, the conservative vdW force) only.
std::string gas_case(int cells, bool vdw, double speed) {
  return fmt::format(R"(name = "conservation"
particles.diameter = 50e-6
insertion.cells = [{0}, {0}, {0}]
insertion.cell_factor = 1.02          # 1 um gaps between 50 um spheres
insertion.velocity_jitter = {2}       # m/s
domain.floor = false
forces.gravity = false
forces.damping = false
forces.tangential = false
forces.rolling = false
forces.vdw = {1}
forces.vdw_floor = false
run.dt = "auto"
run.threads = 1
)",
                     cells, vdw ? "true" : "false", speed);
}

struct Totals {
  double energy = 0.0;          // J
  Vec3 momentum;                // kg m/s
  double momentum_scale = 0.0;  // sum m |v|
  std::size_t contacts = 0;
};

// Kinetic energy plus the potential of every pair of the neighbour list
// (which holds every pair within reach): Hertz in contact, and the vdW
// potential shifted to zero at the cut-off and continued linearly below h_min
// where the force is held constant (docs/PHYSICS.md section 4).
Totals totals(const Simulation& sim) {
  const Particles& p = sim.particles();
  const laws::Material& m = sim.force_settings().material();
  const double cutoff = sim.force_settings().reaches.cutoff;
  const bool vdw = sim.force_settings().laws.vdw;
  const VerletList& list = sim.neighbors();
  Totals t;
  t.energy = sim.energy().kinetic();
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.momentum += p.mass[i] * p.velocity[i];
    t.momentum_scale += p.mass[i] * norm(p.velocity[i]);
    for (std::uint32_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const std::uint32_t j = list.partner(k);
      const double ri = p.radius[i], rj = p.radius[j];
      const double gap = norm(sim.domain().minimum_image(p.position[i] - p.position[j])) - ri - rj;
      if (gap < 0.0) {
        t.energy += theory::hertz_energy(m.contact_modulus(), ri * rj / (ri + rj), -gap);
        ++t.contacts;
      }
      if (vdw && gap < cutoff) {
        const double w_cut = theory::hamaker_energy_spheres(m.hamaker, ri, rj, cutoff);
        const double h = std::max(gap, m.min_separation);
        double u = theory::hamaker_energy_spheres(m.hamaker, ri, rj, h) - w_cut;
        if (gap < m.min_separation) {
          u -= theory::hamaker_force_spheres(m.hamaker, ri, rj, m.min_separation) *
               (m.min_separation - gap);
        }
        t.energy += u;
      }
    }
  }
  return t;
}

void run_gas(const Context& ctx, bool vdw, CheckTable& table) {
  const int cells = ctx.quick ? 6 : 8;
  // With vdW the gas is slow, so that the adhesion energy is a good part of
  // the kinetic energy (the well depth W is 1.4e-16 J, a sphere at 3 mm/s
  // carries 7e-16 J).
  const double speed = vdw ? 3e-3 : 0.5;
  const CaseConfig config = load_case_text(gas_case(cells, vdw, speed), "<verify:conservation>");
  PreparedCase prep = prepare_case(config);
  Simulation sim(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
  const laws::Material& mat = sim.force_settings().material();
  // Collision time at the rms speed of the jitter (a pair of 50 um spheres).
  const theory::Collision pair = theory::sphere_sphere(25e-6, 25e-6, mat.density);
  const double t_c = theory::hertz_duration(mat.contact_modulus(), pair, speed);
  const int collision_times = ctx.quick ? 200 : 500;
  const auto steps = static_cast<long>(collision_times * t_c / sim.dt());

  const Totals start = totals(sim);
  double worst_energy = 0.0, worst_momentum = 0.0;
  std::size_t contacts = 0;  // summed over the samples
  CsvOut csv(ctx.data_dir() / fmt::format("conservation_{}.csv", vdw ? "vdw" : "hertz"),
             "t_s,energy_error,momentum_error,contacts");
  for (long s = 1; s <= steps; ++s) {
    sim.step();
    if (s % 10 != 0 && s != steps) continue;
    const Totals now = totals(sim);
    const double de = (now.energy - start.energy) / start.energy;
    const double dp = norm(now.momentum - start.momentum) / start.momentum_scale;
    worst_energy = std::max(worst_energy, std::fabs(de));
    worst_momentum = std::max(worst_momentum, dp);
    contacts += now.contacts;
    if (s % 100 == 0) csv.row({sim.time(), de, dp, static_cast<double>(now.contacts)});
  }
  const std::string what = fmt::format("{} spheres, {}{} collision times", sim.particles().size(),
                                       vdw ? "Hertz + vdW, " : "Hertz, ", collision_times);
  table.absolute(what + ": largest |E - E0| / E0", worst_energy, 0.0,
                 vdw ? kEnergyTolVdw : kEnergyTol);
  table.absolute(what + ": largest |P - P0| / sum m|v|", worst_momentum, 0.0, kMomentumTol);
  // A gas that never collided would conserve trivially: the collisions per
  // sphere, estimated as its time in contact over the collision time.
  const double contact_time = 2.0 * static_cast<double>(contacts) * 10.0 * sim.dt() /
                              static_cast<double>(sim.particles().size());
  table.at_least(what + ": collisions per sphere", contact_time / t_c, 10.0);
}

void run(const Context& ctx, CheckTable& table) {
  run_gas(ctx, false, table);
  run_gas(ctx, true, table);
}

constexpr const char* kDoc = R"md(
The paper's lattice insertion with 8 x 8 x 8 = 512 spheres of 50 um (6^3 in
the quick suite), 1 um apart (solid fraction 0.49), random velocities up to
0.5 m/s per component, and everything dissipative switched off: no damping,
no tangential friction (eq. 6 dissipates when sliding, and even while
sticking its force depends on the path, because its stiffness follows xi_n),
no rolling friction, no gravity, no floor. The box is periodic in x and y and
open in z (the engine has no z period), so the gas also spreads upwards and
downwards. It runs 500 collision times (200 quick) at the engine's own time
step, built through the config path and stepped as a `Simulation` so that the
suite can sum the pair energies over the neighbour list, which holds every
pair within reach.

Energy: kinetic (translation and rotation) + the Hertz energy
(4/15) E sqrt(R) xi^(5/2) of every contact + in the second run the vdW
potential of every pair inside the cut-off, W(max(h, h_min)) - W(h_cut),
continued linearly below h_min where the force is constant (docs/PHYSICS.md
section 4). The second run is slow (3 mm/s) so that the adhesion is a good
part of the energy (the potential reaches 8% of it). Momentum: the sum of
m v, against the scale sum m |v|.

Tolerances: velocity Verlet is symplectic, so the energy error stays bounded
(no drift); during a collision it is O((dt/t_c)^2), and the largest
deviation, 1.7e-4, comes when the whole lattice collides at once in the first
steps: 1e-3. With vdW the error (4.6e-4) comes from the steep well near
h_min, crossed in about 4 steps at these speeds (it falls to 9e-5 at
dt = 1e-7 s and does not depend on the cut-off): 2e-3. Momentum 1e-13:
every pair force is added to one sphere and subtracted from the other, so
only round-off remains (about 1e-15). A lower bound on the collisions per
sphere (time in contact over the collision time) makes sure the gas collided.
)md";

}  // namespace

Family conservation_family() {
  return {"conservation", "Conservation of energy and momentum", run, kDoc, {"conservation.png"}};
}

}  // namespace finepack::verify
