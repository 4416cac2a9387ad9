// The box's open sides (domain.x, domain.y = "open"): no sphere meets
// another's image across an open side, a sphere whose centre crosses one
// leaves the run at the next rebuild, recorded as an outlet's are, and a
// periodic side is as before; a case that starts a sphere outside an open
// side, or names a side's kind that does not exist, is refused.
#include <gtest/gtest.h>

#include <string>

#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

constexpr double kR = 25e-6;  // m
constexpr double kL = 1e-3;   // m, the box's sides

Domain box(bool open_x, bool open_y) {
  Domain d;
  d.lx = d.ly = kL;
  d.floor = false;
  d.periodic_x = !open_x;
  d.periodic_y = !open_y;
  return d;
}

// Two spheres overlapping by 0.5 um through the box's side at x = 0 (one
// at x = 0.5 R, the other at lx - 1.5 R + 0.5 um), at rest without gravity.
Simulation across_the_side(bool open_x) {
  ForceSettings f = testing::paper_forces(1e-8);
  f.laws.gravity = false;
  Particles p;
  p.add(kR, 2500.0, {0.5 * kR, 5e-4, 1e-4}, {});
  p.add(kR, 2500.0, {kL - 1.5 * kR + 0.5e-6, 5e-4, 1e-4}, {});
  return Simulation(std::move(p), box(open_x, false), f, {});
}

TEST(OpenSides, APairAcrossAPeriodicSideTouchesAndAcrossAnOpenOneDoesNot) {
  Simulation periodic = across_the_side(false), open = across_the_side(true);
  EXPECT_EQ(periodic.pair_records().size(), 1u);
  EXPECT_GT(periodic.particles().force[0].x, 0.0);  // pushed away from its image at -1.5 R
  EXPECT_TRUE(open.pair_records().empty());
  EXPECT_EQ(open.particles().force[0].x, 0.0);
  EXPECT_EQ(open.particles().force[1].x, 0.0);
}

// A sphere near each side moving out through it at 1 m/s, and one at rest
// in the middle.
Simulation leaving(bool open_x, bool open_y) {
  ForceSettings f = testing::paper_forces(1e-8);
  f.laws.gravity = false;
  Particles p;
  p.add(kR, 2500.0, {5e-6, 5e-4, 1e-4}, {-1.0, 0.0, 0.0});
  p.add(kR, 2500.0, {kL - 5e-6, 3e-4, 1e-4}, {1.0, 0.0, 0.0});
  p.add(kR, 2500.0, {3e-4, kL - 5e-6, 1e-4}, {0.0, 1.0, 0.0});
  p.add(kR, 2500.0, {5e-4, 5e-4, 1e-4}, {});
  return Simulation(std::move(p), box(open_x, open_y), f, {});
}

TEST(OpenSides, ASphereThatCrossesAnOpenSideLeavesRecorded) {
  Simulation sim = leaving(true, false);
  sim.advance(2000);  // 20 us: 15 um past the sides
  std::vector<Outflow> left = sim.take_outflow();
  ASSERT_EQ(sim.particles().size(), 2u);
  ASSERT_EQ(left.size(), 2u);
  std::sort(left.begin(), left.end(),
            [](const Outflow& a, const Outflow& b) { return a.tag < b.tag; });
  EXPECT_EQ(left[0].tag, 0u);
  EXPECT_LT(left[0].position.x, 0.0);
  EXPECT_EQ(left[0].velocity.x, -1.0);
  EXPECT_EQ(left[1].tag, 1u);
  EXPECT_GE(left[1].position.x, kL);
  EXPECT_EQ(sim.outflow_count(), 2u);
  // The sphere crossing y = ly, a periodic side, wrapped to y near 0.
  const std::vector<std::uint32_t> slot = sim.particles().slots_by_tag();
  const Vec3& wrapped = sim.particles().position[slot[2]];
  EXPECT_GE(wrapped.y, 0.0);
  EXPECT_LT(wrapped.y, 1e-4);
}

TEST(OpenSides, BothSidesOpenLetEverySphereOut) {
  Simulation sim = leaving(true, true);
  sim.advance(2000);
  ASSERT_EQ(sim.particles().size(), 1u);
  EXPECT_EQ(sim.particles().tag[0], 3u);
  EXPECT_EQ(sim.take_outflow().size(), 3u);
  EXPECT_EQ(sim.outflow_count(), 3u);
}

TEST(OpenSides, APeriodicBoxLosesNothing) {
  Simulation sim = leaving(false, false);
  sim.advance(2000);
  EXPECT_EQ(sim.particles().size(), 4u);
  EXPECT_TRUE(sim.take_outflow().empty());
  for (const Vec3& x : sim.particles().position) {
    EXPECT_GE(x.x, 0.0);
    EXPECT_LT(x.x, kL);
  }
}

std::string one_sphere_case(const std::string& sides, double x) {
  return "domain.box = [1e-3, 1e-3]\ndomain.floor = false\n" + sides +
         "insertion.method = \"list\"\ninsertion.inline_csv = '''\n"
         "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n7,25e-6," +
         std::to_string(x) + ",5e-4,5e-5,0,0,0,0,0,0\n'''\n";
}

TEST(OpenSides, TheKeysTakePeriodicOrOpen) {
  const CaseConfig c = load_case_text(one_sphere_case("domain.x = \"open\"\n", 5e-4), "case.toml");
  EXPECT_EQ(c.domain.x, "open");
  EXPECT_EQ(c.domain.y, "periodic");
  const PreparedCase prep = prepare_case(c);
  EXPECT_FALSE(prep.domain.periodic_x);
  EXPECT_TRUE(prep.domain.periodic_y);
  EXPECT_TRUE(prep.domain.has_exits());
  try {
    (void)load_case_text("domain.y = \"closed\"\n", "case.toml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("must be one of periodic, open, got \"closed\""),
              std::string::npos)
        << e.what();
  }
}

TEST(OpenSides, ASphereThatStartsOutsideAnOpenSideIsRefused) {
  try {
    (void)prepare_case(
        load_case_text(one_sphere_case("domain.x = \"open\"\n", -1e-5), "case.toml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 7 starts outside the box's open sides"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace finepack
