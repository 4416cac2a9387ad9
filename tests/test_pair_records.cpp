// The records of the outputs' force evaluation (Simulation::for_each_pair)
// against the laws' closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "laws/jkr.hpp"

namespace finepack {
namespace {

// Two spheres of radius r at rest, one above the other, overlapping by
// `overlap`, without gravity or a floor.
Simulation two_spheres(const ForceSettings& forces, double r, double overlap) {
  Particles p;
  p.add(r, 2500.0, {100e-6, 100e-6, 100e-6});
  p.add(r, 2500.0, {100e-6, 100e-6, 100e-6 + 2.0 * r - overlap});
  Domain domain;
  domain.lx = domain.ly = 400e-6;
  domain.floor = false;
  return Simulation(p, domain, forces, {});
}

// Two spheres at rest pressed together under JKR: the record's adhesion is
// JKR's adhesive term at the contact radius of the overlap, pulling each
// toward the other, and the normal force less it is the elastic repulsion.
TEST(PairRecords, JkrAdhesiveTermAtTheContactRadius) {
  ForceSettings f = testing::paper_forces(5e-8);
  f.laws.vdw = false;
  f.laws.gravity = false;
  f.laws.normal_law = "jkr";
  const double r = 25e-6, overlap = 40e-9;
  const double e_star = laws::jkr_modulus(f.material().contact_modulus());
  const double w = f.material().work_of_adhesion;
  f.reaches.normal = -laws::jkr_break_overlap(e_star, r / 2.0, w);
  Simulation sim = two_spheres(f, r, overlap);
  const std::vector<PairRecord> records = sim.pair_records();
  ASSERT_EQ(records.size(), 1u);
  const PairRecord& rec = records[0];
  ASSERT_TRUE(rec.contact);
  const double a = laws::jkr_contact_radius(e_star, r / 2.0, w, rec.overlap);
  const double adhesion = laws::jkr_adhesive_force(e_star, w, a);
  const double repulsion = 4.0 * e_star * a * a * a / (3.0 * r / 2.0);
  // Slot 0 holds one sphere; its partner lies along +z or -z.
  const double toward =
      (sim.particles().position[rec.j].z > sim.particles().position[rec.i].z) ? 1.0 : -1.0;
  EXPECT_NEAR(rec.adhesion_force.z, toward * adhesion, 1e-12 * adhesion);
  EXPECT_DOUBLE_EQ(rec.adhesion_force.x, 0.0);
  const Vec3 elastic = rec.normal_force - rec.adhesion_force;
  EXPECT_NEAR(elastic.z, -toward * repulsion, 1e-9 * repulsion);
  EXPECT_GT(adhesion, 0.0);
}

// Under Hertz there is no adhesive term.
TEST(PairRecords, HertzHasNoAdhesiveTerm) {
  ForceSettings f = testing::paper_forces(5e-8);
  f.laws.gravity = false;
  Simulation sim = two_spheres(f, 25e-6, 100e-9);
  const std::vector<PairRecord> records = sim.pair_records();
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(norm(records[0].adhesion_force), 0.0);
}

}  // namespace
}  // namespace finepack
