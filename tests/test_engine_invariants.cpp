// Invariants of the engine: Newton's third law, energy without dissipation,
// history across rebuilds, thread-count and output independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine_fixtures.hpp"
#include "laws/hamaker.hpp"
#include "laws/hertz.hpp"

namespace finepack {
namespace {

using testing::paper_forces;
using testing::random_gas;
using testing::total_momentum;

Domain periodic_box(double lx, double ly, bool floor) {
  Domain d;
  d.lx = lx;
  d.ly = ly;
  d.floor = floor;
  return d;
}

// A dense, hot gas: many collisions within a few thousand steps.
Simulation dense_gas(ForceSettings f, std::uint64_t seed = 7) {
  const double spacing = 52e-6;
  Particles p = random_gas(6, 6, 6, spacing, 24e-6, 25.9e-6, 0.3, seed);
  return Simulation(std::move(p), periodic_box(6 * spacing, 6 * spacing, false), f, {});
}

TEST(EngineInvariants, MomentumConservedWithAllLawsButGravity) {
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  // Absolute rolling friction (the paper's law) acts on w_i alone and does
  // not conserve angular momentum, but every force still comes in +- pairs.
  Simulation sim = dense_gas(f);
  const Vec3 p0 = total_momentum(sim.particles());
  double scale = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    scale += sim.particles().mass[i] * norm(sim.particles().velocity[i]);
  std::size_t contacts = 0;
  for (int s = 0; s < 3000; ++s) {
    sim.step();
    contacts = std::max(contacts, sim.last_stats().contacts);
  }
  ASSERT_GT(contacts, 5u) << "the test needs collisions";
  const Vec3 p1 = total_momentum(sim.particles());
  // Round-off only: each pair force is added to i and subtracted from j.
  EXPECT_LT(norm(p1 - p0), 1e-12 * scale);
}

// Total energy of a system with only conservative laws: kinetic + Hertz +
// (shifted, h_min-clamped) Hamaker potential.
double conservative_energy(const Simulation& sim) {
  const Particles& p = sim.particles();
  const laws::Material& m = sim.force_settings().material();
  const double cutoff = sim.force_settings().reaches.cutoff;
  const bool vdw = sim.force_settings().laws.vdw;
  const Energy e = sim.energy();
  double u = e.kinetic();
  auto vdw_potential = [&](double ri, double rj, double h) {
    // W(h) - W(h_cut) above h_min; continued linearly with the constant force below.
    const double w_cut = laws::hamaker_energy_sphere_sphere(m.hamaker, ri, rj, cutoff);
    if (h >= m.min_separation)
      return laws::hamaker_energy_sphere_sphere(m.hamaker, ri, rj, h) - w_cut;
    const double f = laws::hamaker_sphere_sphere(m.hamaker, ri, rj, m.min_separation);
    return laws::hamaker_energy_sphere_sphere(m.hamaker, ri, rj, m.min_separation) - w_cut -
           f * (m.min_separation - h);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 d = sim.domain().minimum_image(p.position[i] - p.position[j]);
      const double gap = norm(d) - p.radius[i] - p.radius[j];
      if (gap < 0.0) {
        u += laws::hertz_energy(m.contact_modulus(),
                                p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]), -gap);
      }
      if (vdw && gap < cutoff) u += vdw_potential(p.radius[i], p.radius[j], gap);
    }
  }
  return u;
}

TEST(EngineInvariants, EnergyConservedWhenEveryDissipativeLawIsOff) {
  ForceSettings f = paper_forces(2e-8);
  f.laws.gravity = false;
  f.laws.damping = false;
  f.laws.tangential = false;
  f.laws.rolling = false;
  f.laws.vdw = false;
  Simulation sim = dense_gas(f);
  const double e0 = conservative_energy(sim);
  std::size_t collisions = 0;
  for (int s = 0; s < 5000; ++s) {
    sim.step();
    collisions += sim.last_stats().contacts;
  }
  ASSERT_GT(collisions, 1000u);
  // Velocity Verlet keeps the energy error bounded at O(dt^2); at 2e-8 s
  // (about 1/400 of a collision) the error is far below 1e-4.
  EXPECT_NEAR(conservative_energy(sim) / e0, 1.0, 1e-4);
}

TEST(EngineInvariants, EnergyConservedWithVanDerWaals) {
  ForceSettings f = paper_forces(2e-8);
  f.laws.gravity = false;
  f.laws.damping = false;
  f.laws.tangential = false;
  f.laws.rolling = false;
  f.reaches.cutoff = 2e-6;  // long range, so the jump of F at the cut-off is tiny
  Simulation sim = dense_gas(f);
  const double e0 = conservative_energy(sim);
  for (int s = 0; s < 5000; ++s) sim.step();
  // Extra error sources: the force jumps at the cut-off (F(h_cut)/F(h_min)
  // ~ 1e-6) and the kink at h_min; 1e-3 of the total is still strict.
  EXPECT_NEAR(conservative_energy(sim) / e0, 1.0, 1e-3);
}

TEST(EngineInvariants, DampingAndFrictionOnlyRemoveEnergy) {
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  f.laws.vdw = false;
  Simulation sim = dense_gas(f);
  double previous = sim.energy().kinetic();
  const double e0 = previous;
  for (int block = 0; block < 10; ++block) {
    for (int s = 0; s < 300; ++s) sim.step();
    const double e = conservative_energy(sim);
    EXPECT_LE(e, previous * (1.0 + 1e-6)) << block;
    previous = e;
  }
  EXPECT_LT(previous, 0.9 * e0);
}

// Runs an nx x ny x nz gas for `steps` steps on 1, 2 and 3 threads (3 on two
// cores: an uneven split of its blocks of 256 rows) and expects the same
// bits from each.
void expect_bit_identical_for_1_2_3_threads(const std::string& mode, int nx, int ny, int nz,
                                            int steps, bool materials = false) {
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  f.laws.rolling_mode = mode;
  const int saved = omp_get_max_threads();
  std::vector<std::vector<Vec3>> xs, ws;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const double spacing = 52e-6;
    Particles gas = random_gas(nx, ny, nz, spacing, 24e-6, 25.9e-6, 0.3, 7);
    ForceSettings forces = f;
    if (materials) testing::use_three_materials(forces, gas);
    Simulation sim(std::move(gas), periodic_box(nx * spacing, ny * spacing, false), forces, {});
    for (int s = 0; s < steps; ++s) sim.step();
    std::vector<Vec3> x(sim.particles().size()), w(sim.particles().size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[sim.particles().tag[k]] = sim.particles().position[k];
      w[sim.particles().tag[k]] = sim.particles().omega[k];
    }
    xs.push_back(x);
    ws.push_back(w);
  }
  omp_set_num_threads(saved);
  for (std::size_t t = 1; t < xs.size(); ++t) {
    EXPECT_TRUE(xs[0] == xs[t]) << t + 1 << " threads";
    EXPECT_TRUE(ws[0] == ws[t]) << t + 1 << " threads";
  }
}

TEST(EngineInvariants, BitIdenticalForOneAndTwoThreads) {
  // Both rolling modes: relative rolling has its own terms on the partner.
  for (const std::string mode : {"absolute", "relative"}) {
    SCOPED_TRACE(mode + " rolling");
    expect_bit_identical_for_1_2_3_threads(mode, 10, 10, 9, 2000);
  }
}

TEST(EngineInvariants, BitIdenticalForOneTwoAndThreeThreadsWithThreeMaterials) {
  // Each pair its constants: the pairs' table and the rolling loads
  // weighted by their mu_r.
  for (const std::string mode : {"absolute", "relative"}) {
    SCOPED_TRACE(mode + " rolling");
    expect_bit_identical_for_1_2_3_threads(mode, 10, 10, 9, 1000, true);
  }
}

TEST(EngineInvariants, BitIdenticalForOneAndTwoThreadsInABoxOfSeveralCellTiles) {
  // 26 x 52 um = 1.35 mm across: with cells of under 84 um (a diameter of
  // 52 um, the skin and the vdW range) more than 16 cells, so the cells are
  // numbered in tiles and a sphere's partners lie in other tiles too.
  expect_bit_identical_for_1_2_3_threads("absolute", 26, 26, 2, 1000);
}

TEST(EngineInvariants, TheStorageOrderOfAStateDoesNotChangeItsTrajectory) {
  // The same spheres handed over in another order (as a process of a
  // decomposed run, or a checkpoint of another run, would hold them) step
  // to the same bits: the list orders them by cell and tag.
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  const double spacing = 52e-6;
  const Particles a = random_gas(10, 10, 9, spacing, 24e-6, 25.9e-6, 0.3, 11);
  Particles b = a;
  std::vector<std::uint32_t> order(a.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<std::uint32_t>((k * 7919) % order.size());  // 7919 is prime
  b.permute(order);
  ASSERT_NE(a.tag, b.tag);
  std::vector<std::vector<Vec3>> xs;
  for (const Particles* p : {&a, static_cast<const Particles*>(&b)}) {
    Simulation sim(*p, periodic_box(10 * spacing, 10 * spacing, false), f, {});
    for (int s = 0; s < 2000; ++s) sim.step();
    std::vector<Vec3> x(sim.particles().size());
    for (std::size_t k = 0; k < x.size(); ++k)
      x[sim.particles().tag[k]] = sim.particles().position[k];
    xs.push_back(x);
  }
  EXPECT_TRUE(xs[0] == xs[1]);
}

TEST(EngineInvariants, FusedStepsAreBitIdenticalWithSingleSteps) {
  // advance(n) fuses each closing half kick with the next opening kick and
  // drift; it must give the bits of n calls of step(). With gravity and the
  // floor, which the fused gather also evaluates, and list rebuilds inside
  // the stretches.
  ForceSettings f = paper_forces(5e-8);
  const double spacing = 52e-6;
  auto make = [&] {
    Particles p = random_gas(6, 6, 6, spacing, 24e-6, 25.9e-6, 0.3, 11);
    return Simulation(std::move(p), periodic_box(6 * spacing, 6 * spacing, true), f, {});
  };
  Simulation single = make(), fused = make();
  for (int s = 0; s < 3000; ++s) single.step();
  for (std::uint64_t stretch : {1, 2, 997, 2000}) EXPECT_EQ(fused.advance(stretch), stretch);
  ASSERT_GT(single.last_stats().floor_contacts, 0u) << "the test needs the floor";
  ASSERT_GT(single.rebuilds(), 2u) << "the test needs rebuilds inside the stretches";
  EXPECT_EQ(fused.steps(), single.steps());
  EXPECT_TRUE(fused.particles().position == single.particles().position);
  EXPECT_TRUE(fused.particles().velocity == single.particles().velocity);
  EXPECT_TRUE(fused.particles().omega == single.particles().omega);
  EXPECT_TRUE(fused.neighbors().shear == single.neighbors().shear);
}

TEST(EngineInvariants, FusedStepsStopAtAnOverlapAboveTheLimit) {
  // A stretch ends at the first step whose overlap exceeds the limit, with
  // the state at that full step, so the health check reports that step.
  ForceSettings f = paper_forces(5e-8);
  Simulation a = dense_gas(f), b = dense_gas(f);
  const std::uint64_t done = a.advance(3000, 1e-4);
  ASSERT_LT(done, 3000u) << "the test needs an overlap above the limit";
  EXPECT_GT(a.last_stats().max_overlap_ratio, 1e-4);
  for (std::uint64_t s = 0; s < done; ++s) b.step();
  EXPECT_TRUE(a.particles().position == b.particles().position);
  EXPECT_TRUE(a.particles().velocity == b.particles().velocity);
}

TEST(EngineInvariants, AnOverlapWithTheFloorAboveTheLimitStopsTheStretch) {
  // The floor's overlaps count in the health check too. One sphere of the
  // bottom layer is pressed 20% of its radius into the floor; the others
  // (two blocks of rows) are clear of it and of each other.
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  const double spacing = 52e-6;
  Particles p = random_gas(8, 8, 8, spacing, 24e-6, 25.9e-6, 0.0, 3);
  const std::size_t pressed = 5;  // in the bottom layer
  p.position[pressed].z = 0.8 * p.radius[pressed];
  Simulation sim(std::move(p), periodic_box(8 * spacing, 8 * spacing, true), f, {});
  const std::uint64_t done = sim.advance(100, 0.1);
  EXPECT_LT(done, 100u);
  // 0.2 less what the sphere rose in the steps done: a few nm at most.
  EXPECT_NEAR(sim.last_stats().max_overlap_ratio, 0.2, 1e-3);
}

TEST(EngineInvariants, WritingOutputDoesNotChangeTheTrajectory) {
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  Simulation a = dense_gas(f);
  Simulation b = dense_gas(f);
  std::size_t recorded = 0;
  for (int s = 0; s < 1500; ++s) {
    a.step();
    b.step();
    if (s % 100 == 0) recorded += b.pair_records().size();
  }
  ASSERT_GT(recorded, 0u);
  EXPECT_TRUE(a.particles().position == b.particles().position);
  EXPECT_TRUE(a.particles().omega == b.particles().omega);
}

TEST(EngineInvariants, HistorySurvivesRebuildAndReordering) {
  ForceSettings f = paper_forces(5e-8);
  f.laws.gravity = false;
  f.laws.vdw = false;
  Simulation sim = dense_gas(f, 11);
  for (int s = 0; s < 800; ++s) sim.step();
  // Collect the history of every touching pair by tags.
  auto history = [](const Simulation& s) {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, Vec3>> h;
    const VerletList& l = s.neighbors();
    const Particles& p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = l.row_begin(i); k < l.row_end(i); ++k) {
        if (!l.contact[k]) continue;
        std::uint32_t a = p.tag[i], b = p.tag[l.partner(k)];
        Vec3 xi = l.shear[k];
        if (a > b) {
          std::swap(a, b);
          xi = -xi;
        }
        h.emplace_back(a, b, xi);
      }
    std::sort(h.begin(), h.end(), [](auto& x, auto& y) {
      return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
    });
    return h;
  };
  const auto before = history(sim);
  ASSERT_GT(before.size(), 3u);
  // A rebuild re-orders the particles by cell: the storage order changes and
  // the history must follow the tags.
  const std::vector<std::uint32_t> tags_before = sim.particles().tag;
  sim.rebuild_neighbors();
  ASSERT_FALSE(tags_before == sim.particles().tag) << "the rebuild should have re-ordered";
  const auto after_rebuild = history(sim);
  EXPECT_EQ(before.size(), after_rebuild.size());
  for (std::size_t k = 0; k < std::min(before.size(), after_rebuild.size()); ++k) {
    EXPECT_EQ(std::get<0>(before[k]), std::get<0>(after_rebuild[k]));
    EXPECT_EQ(std::get<1>(before[k]), std::get<1>(after_rebuild[k]));
    EXPECT_TRUE(std::get<2>(before[k]) == std::get<2>(after_rebuild[k]));
  }
  EXPECT_EQ(sim.history_lost(), 0u);
  // And the run goes on from it exactly as forces demand: still no loss.
  for (int s = 0; s < 800; ++s) sim.step();
  EXPECT_EQ(sim.history_lost(), 0u);
  EXPECT_GT(sim.rebuilds(), 2u);
}

}  // namespace
}  // namespace finepack
