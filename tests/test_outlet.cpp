// The outlet (domain.outlet_z): a sphere whose centre falls below it leaves
// the run at the next neighbour rebuild, recorded, and the others go on as
// if it had never been there; a case that starts a sphere below it is
// refused.
#include <gtest/gtest.h>

#include <string>

#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

// Two spheres held together by their van der Waals attraction and sliding
// past each other (a pair with a tangential history), and, when `faller`,
// a third far from them moving down through the outlet at z = 0 at 1 m/s.
Simulation pair_and_faller(bool faller) {
  ForceSettings f = testing::paper_forces(1e-8);
  f.laws.gravity = false;
  Particles p;
  const double r = 25e-6;
  p.add(r, 2500.0, {1e-4, 1e-4, 1e-4}, {0.0, 1e-3, 0.0});
  p.add(r, 2500.0, {1e-4 + 2.0 * r - 1e-9, 1e-4, 1e-4}, {0.0, -1e-3, 0.0});
  if (faller) p.add(r, 2500.0, {6e-4, 6e-4, 5e-6}, {0.0, 0.0, -1.0});
  Domain d;
  d.lx = d.ly = 1e-3;
  d.floor = false;
  d.outlet_z = 0.0;
  return Simulation(std::move(p), d, f, {});
}

TEST(Outlet, ASphereBelowItLeavesAndTheOthersGoOnAsWithoutIt) {
  Simulation with = pair_and_faller(true), without = pair_and_faller(false);
  with.advance(2000);
  without.advance(2000);
  // 5 um at 1 m/s: below the outlet after 5 us, gone at a rebuild since.
  ASSERT_EQ(with.particles().size(), 2u);
  const std::vector<Outflow> left = with.take_outflow();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].tag, 2u);
  EXPECT_LT(left[0].position.z, 0.0);
  EXPECT_GT(left[0].time, 5e-6);
  EXPECT_LE(left[0].time, with.time());
  EXPECT_EQ(with.outflow_count(), 1u);
  EXPECT_EQ(with.outflow_mass(), left[0].mass);
  EXPECT_TRUE(with.take_outflow().empty());  // taken once
  EXPECT_EQ(with.history_lost(), 0u);        // a pair with it is not a history lost
  // The pair's history and motion, bit for bit.
  const std::vector<std::uint32_t> in_with = with.particles().slots_by_tag(),
                                   in_without = without.particles().slots_by_tag();
  for (std::uint32_t tag = 0; tag < 2; ++tag) {
    const std::size_t a = in_with[tag], b = in_without[tag];
    EXPECT_EQ(with.particles().position[a].x, without.particles().position[b].x);
    EXPECT_EQ(with.particles().position[a].y, without.particles().position[b].y);
    EXPECT_EQ(with.particles().velocity[a].y, without.particles().velocity[b].y);
    EXPECT_EQ(with.particles().omega[a].z, without.particles().omega[b].z);
  }
  const std::vector<PairRecord> pw = with.pair_records(), po = without.pair_records();
  ASSERT_EQ(pw.size(), 1u);
  ASSERT_EQ(po.size(), 1u);
  EXPECT_GT(norm(pw[0].tangential_force), 0.0);
  EXPECT_EQ(pw[0].tangential_force.y, po[0].tangential_force.y);
}

TEST(Outlet, ItsKeyTakesAHeightOrNone) {
  EXPECT_FALSE(load_case_text("domain.outlet_z = \"none\"\n", "case.toml").domain.outlet_z);
  EXPECT_EQ(load_case_text("domain.outlet_z = -2e-4\n", "case.toml").domain.outlet_z, -2e-4);
  try {
    (void)load_case_text("domain.outlet_z = \"off\"\n", "case.toml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a number or \"none\", got \"off\""),
              std::string::npos)
        << e.what();
  }
}

TEST(Outlet, ASphereThatStartsBelowItIsRefused) {
  const std::string list =
      "domain.box = [1e-3, 1e-3]\ndomain.floor = false\ndomain.outlet_z = 1e-4\n"
      "insertion.method = \"list\"\ninsertion.inline_csv = '''\n"
      "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n7,25e-6,5e-4,5e-4,5e-5,0,0,0,0,0,0\n'''\n";
  try {
    (void)prepare_case(load_case_text(list, "case.toml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 7 starts below domain.outlet_z"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace finepack
