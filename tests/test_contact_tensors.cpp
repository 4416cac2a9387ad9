// The stress and fabric tensors of a bed (analysis/contact_tensors.hpp):
// at rest on the floor, sigma_zz V is the bed's potential energy sum m g z
// (each sphere's forces balance its weight; the floor acts at z = 0); a
// lattice's contacts give its fabric exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/contact_tensors.hpp"
#include "config/load_case.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

TEST(ContactTensors, AtRestTheVerticalStressTimesTheVolumeIsThePotentialEnergy) {
  const CaseConfig c = load_case("", {{"insertion.cells", "[5, 5, 4]"}});
  PreparedCase prep = prepare_case(c);
  Simulation sim(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
  sim.advance(200000);  // 20 ms: fallen and at rest
  const Energy e = sim.energy();
  ASSERT_LT(e.kinetic(), 1e-8 * e.potential_gravity);
  const double volume = 1e-9;  // any: sigma scales as 1/V
  const ContactTensors t = contact_tensors(
      sim.particles(), sim.domain(), [&](const PairVisitor& v) { sim.for_each_pair(v); }, volume);
  ASSERT_GT(t.sphere_contacts, 50u);
  // The residual accelerations of a bed at rest: 1e-6 of its weight's work.
  EXPECT_NEAR(t.stress[2][2] * volume, e.potential_gravity, 1e-6 * e.potential_gravity);
  // And sigma_zx, sigma_zy: sum of z_p times the horizontal forces on p,
  // which balance (the floor's act at z = 0). (sigma_xz need not vanish: x
  // is periodic, and a poured bed holds shear stresses locked in.)
  EXPECT_NEAR(t.stress[2][0] * volume, 0.0, 1e-6 * e.potential_gravity);
  EXPECT_NEAR(t.stress[2][1] * volume, 0.0, 1e-6 * e.potential_gravity);
  const double trace = t.fabric[0][0] + t.fabric[1][1] + t.fabric[2][2];
  EXPECT_NEAR(trace, 1.0, 1e-12);
}

// A simple cubic lattice of touching spheres, periodic in x and y, three
// layers: each sphere touches its four neighbours in its layer and one or
// two vertically, so the fabric's diagonal is the share of each direction.
TEST(ContactTensors, ALatticesFabricCountsItsContactsByDirection) {
  ForceSettings f = testing::paper_forces(1e-8);
  const double d = 50e-6, r = 0.5 * d * (1.0 + 1e-4);  // a hair's overlap: touching
  Particles p;
  const int n = 4, layers = 3;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.add(r, 2500.0, {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d + 1e-5});
  Domain dom;
  dom.lx = dom.ly = n * d;
  dom.floor = false;
  Simulation sim(std::move(p), dom, f, {});
  const ContactTensors t = contact_tensors(
      sim.particles(), sim.domain(), [&](const PairVisitor& v) { sim.for_each_pair(v); }, 1e-9);
  // Per layer 2 n^2 in-plane contacts (x and y), n^2 between layers.
  const double in_x = layers * n * n, in_z = (layers - 1) * n * n, all = 2 * in_x + in_z;
  ASSERT_EQ(t.sphere_contacts, static_cast<std::size_t>(all));
  EXPECT_NEAR(t.fabric[0][0], in_x / all, 1e-12);
  EXPECT_NEAR(t.fabric[1][1], in_x / all, 1e-12);
  EXPECT_NEAR(t.fabric[2][2], in_z / all, 1e-12);
  EXPECT_NEAR(t.fabric[0][1], 0.0, 1e-12);
}

}  // namespace
}  // namespace finepack
