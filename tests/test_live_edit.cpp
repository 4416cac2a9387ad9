// Live edits: keys of a running case changed mid-run ([[events]] in a case
// file, Simulation.set from Python) keep time, step and every contact's
// history; a key that cannot change mid-run is refused with the reason; a
// run interrupted before or at an event and resumed ends bit-identical to
// an uninterrupted one, on another thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "config/config_error.hpp"
#include "config/live_edit.hpp"
#include "config/load_case.hpp"
#include "config/param_table.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "file_fixtures.hpp"
#include "run/run_case.hpp"
#include "run_fixtures.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

using testing::quiet;
using testing::slurp;

std::string error_of(const std::string& text) {
  try {
    load_case_text(text, "case.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LiveEdit, EventsAreReadInOrderOfTimeAndWrittenBack) {
  const CaseConfig c = load_case_text(R"(
[[events]]
time = 0.002
set = { material = { friction = 0.5 } }
[[events]]
time = 0.001
set = { "forces.gravity" = false, "material.rolling_friction" = 0.02 }
)",
                                      "case.toml");
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_EQ(c.events[0].time, 0.001);
  ASSERT_EQ(c.events[0].set.size(), 2u);
  EXPECT_EQ(c.events[0].set[0].first, "forces.gravity");
  EXPECT_EQ(c.events[0].set[0].second, "false");
  EXPECT_EQ(c.events[1].set[0].first, "material.friction");
  // Through the JSON of summaries and checkpoints and back: the same case.
  const CaseConfig back = config_from_json(config_to_json(c).dump(), "summary.json");
  EXPECT_EQ(config_to_json(back), config_to_json(c));
  // An event's edit, made: the keys it sets, the others kept.
  const CaseConfig edited = edited_config(c, event_overrides(c.events[0]));
  EXPECT_FALSE(edited.laws.gravity);
  EXPECT_EQ(edited.material.rolling_friction, 0.02);
  EXPECT_EQ(edited.material.friction, c.material.friction);
  EXPECT_EQ(edited.events.size(), 2u);
}

TEST(LiveEdit, BadEventsAreRefusedWhenTheCaseIsRead) {
  EXPECT_NE(error_of("[[events]]\ntime = 0.001\nset = { \"material.frition\" = 0.5 }\n")
                .find("did you mean 'material.friction'"),
            std::string::npos);
  const std::string fixed =
      error_of("[[events]]\ntime = 0.001\nset = { \"particles.diameter\" = 4e-5 }\n");
  EXPECT_NE(fixed.find("case.toml:1"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("'particles.diameter' cannot change while the case runs"), std::string::npos)
      << fixed;
  EXPECT_NE(
      error_of("[[events]]\ntime = 0.001\nset = { \"material.density\" = 3000.0 }\n").find("mass"),
      std::string::npos);
  EXPECT_NE(error_of("[[events]]\ntime = 0.001\nset = { \"run.dt\" = 2e-7 }\n").find("time step"),
            std::string::npos);
  EXPECT_NE(
      error_of("[[events]]\ntime = -1.0\nset = { \"forces.gravity\" = false }\n").find("'time'"),
      std::string::npos);
  EXPECT_NE(error_of("[[events]]\ntime = 0.001\n").find("'set'"), std::string::npos);
  EXPECT_NE(error_of("[[events]]\ntime = 0.001\nset = { \"material.friction\" = -1.0 }\n")
                .find("material.friction"),
            std::string::npos);
  EXPECT_NE(error_of("[[events]]\ntime = 0.001\nwhen = 2\nset = { \"forces.vdw\" = false }\n")
                .find("unknown key 'when'"),
            std::string::npos);
}

// One sphere falling far from the floor; gravity switched off at 0.5 ms:
// from the event's step on it moves at the speed it had there, g n dt.
TEST(LiveEdit, GravitySwitchedOffAtItsStepLeavesTheSpeedOfThatStep) {
  const CaseConfig c = load_case_text(R"(
[insertion]
method = "list"
inline_csv = """id,radius,x,y,z,vx,vy,vz,wx,wy,wz
1,25e-6,2e-4,2e-4,5e-3,0,0,0,0,0,0"""
[domain]
box = [4e-4, 4e-4]
[run]
end_time = 0.001
dt = 1e-7
settle = false
[[events]]
time = 0.0005
set = { "forces.gravity" = false }
)",
                                      "fall.toml");
  const fs::path dir = testing::fresh_dir("live_fall");
  run_case(c, quiet(dir, 1));
  std::istringstream rows(slurp(dir / "particles.csv"));
  std::string header, row;
  std::getline(rows, header);
  std::getline(rows, row);
  std::vector<double> v;
  std::stringstream cells(row);
  for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_GE(v.size(), 8u);
  const double vz = v[7], expected = -9.81 * 5000 * 1e-7;
  // The kicks add g dt / 2 twice a step: 5000 steps of rounding; one step
  // more or less would be 2e-4 off.
  EXPECT_NEAR(vz, expected, 1e-9 * std::fabs(expected)) << row;
}

// Two spheres 1 um apart, beyond the list's range of a 0.1 um cut-off;
// the cut-off widened to 2 um mid-run: the list is rebuilt and the pair
// attracts as in a run begun with that cut-off, bit for bit.
TEST(LiveEdit, AWiderCutOffRebuildsTheListAsAFreshRunWouldHaveIt) {
  ForceSettings narrow = testing::paper_forces(1e-8);
  narrow.laws.gravity = false;
  narrow.reaches.cutoff = 1e-7;
  ForceSettings wide = narrow;
  wide.reaches.cutoff = 2e-6;
  Particles p;
  const double r = 25e-6;
  p.add(r, 2500.0, {1e-4, 1e-4, 1e-4});
  p.add(r, 2500.0, {1e-4 + 2.0 * r + 1e-6, 1e-4, 1e-4});
  Domain d;
  d.lx = d.ly = 1e-3;
  d.floor = false;
  NeighborSettings n;
  n.skin.max_skin = 2.5e-7;
  Simulation live(p, d, narrow, n), fresh(p, d, wide, n);
  EXPECT_EQ(live.last_stats().vdw_pairs, 0u);
  EXPECT_EQ(live.particles().force[0].x, 0.0);
  live.change_forces(wide);
  EXPECT_EQ(live.last_stats().vdw_pairs, 1u);
  EXPECT_EQ(live.time(), 0.0);
  const auto at_live = live.particles().slots_by_tag(), at_fresh = fresh.particles().slots_by_tag();
  for (std::uint32_t tag = 0; tag < 2; ++tag) {
    EXPECT_EQ(live.particles().force[at_live[tag]].x, fresh.particles().force[at_fresh[tag]].x);
    EXPECT_NE(live.particles().force[at_live[tag]].x, 0.0);
  }
  live.advance(100);
  fresh.advance(100);
  for (std::uint32_t tag = 0; tag < 2; ++tag)
    EXPECT_EQ(live.particles().position[at_live[tag]].x,
              fresh.particles().position[at_fresh[tag]].x);
}

CaseConfig settling_with_events() {
  // 75 spheres, 3 ms; at 1 ms gravity off and more friction, at 2 ms
  // gravity back and a wider cut-off (a new reach: the list rebuilt).
  std::vector<Override> o{{"insertion.cells", "[5, 5, 3]"},
                          {"run.end_time", "0.003"},
                          {"run.checkpoint_interval", "0.0005"},
                          {"output.vtu_interval", "0.001"}};
  CaseConfig c = load_case("", o);
  c.events.push_back({0.001, {{"forces.gravity", "false"}, {"material.friction", "0.5"}}, "t1"});
  c.events.push_back({0.002, {{"forces.gravity", "true"}, {"material.vdw_cutoff", "5e-7"}}, "t2"});
  check_events(c);
  return c;
}

TEST(LiveEdit, ARunResumedBeforeOrAtAnEventEndsAsTheWholeRun) {
  const CaseConfig c = settling_with_events();
  const fs::path whole = testing::fresh_dir("live_whole");
  const RunResult w = run_case(c, quiet(whole, 1));
  // The events took: the summary's case is the edited one.
  EXPECT_EQ(w.summary["config"]["material.friction"], 0.5);
  // And changed the run.
  const fs::path plain = testing::fresh_dir("live_plain");
  CaseConfig no_events = c;
  no_events.events.clear();
  run_case(no_events, quiet(plain, 1));
  EXPECT_NE(slurp(whole / "particles.csv"), slurp(plain / "particles.csv"));

  // Stopped between the events, and at the first one's step (whose
  // checkpoint is written before the event is made).
  for (const std::uint64_t stop : {15001u, 10000u}) {
    const fs::path cut = testing::fresh_dir("live_cut_" + std::to_string(stop));
    RunOptions o = quiet(cut, 2);
    o.stop_after_steps = stop;
    EXPECT_THROW(run_case(c, o), RunInterrupted);
    resume_run(cut, quiet(cut, 1));
    omp_set_num_threads(2);
    EXPECT_EQ(slurp(whole / "particles.csv"), slurp(cut / "particles.csv")) << stop;
    EXPECT_EQ(slurp(whole / "energy.csv"), slurp(cut / "energy.csv")) << stop;
  }
}

// A free sphere under a constant external force and torque: v = F t / m
// and w = T t / I, x = F t^2 / (2 m); the loads ride with the sphere through
// the list's re-orders, and off again, it keeps its speed.
TEST(ExternalLoad, AFreeSphereAcceleratesAsNewtonSays) {
  ForceSettings f = testing::paper_forces(1e-8);
  f.laws.gravity = false;
  Particles p;
  const double r = 25e-6;
  for (int k = 0; k < 4; ++k) p.add(r, 2500.0, {1e-4 + 2e-4 * k, 3e-4, 3e-4});
  Domain d;
  d.lx = d.ly = 8e-4;
  d.floor = false;
  Simulation sim(std::move(p), d, f, {});
  const Vec3 force{1e-6, -2e-6, 3e-6}, torque{0.0, 0.0, 1e-10};
  std::vector<Vec3> fs(4), ts(4);
  const std::size_t pushed = sim.particles().slots_by_tag()[2];
  fs[pushed] = force, ts[pushed] = torque;
  sim.set_external(fs, ts);
  const std::uint64_t steps = 20000;
  sim.advance(steps);
  ASSERT_GT(sim.rebuilds(), 1u);  // the rows re-ordered on the way
  const Particles& q = sim.particles();
  const std::size_t at = q.slots_by_tag()[2];
  const double t = static_cast<double>(steps) * f.dt, m = q.mass[at], inertia = q.inertia[at];
  EXPECT_NEAR(q.velocity[at].x, force.x * t / m, 1e-12 * std::fabs(force.x * t / m));
  EXPECT_NEAR(q.velocity[at].z, force.z * t / m, 1e-12 * std::fabs(force.z * t / m));
  EXPECT_NEAR(q.omega[at].z, torque.z * t / inertia, 1e-12 * std::fabs(torque.z * t / inertia));
  EXPECT_NEAR(q.position[at].z - 3e-4, 0.5 * force.z * t * t / m, 1e-9 * 0.5 * force.z * t * t / m);
  for (std::uint32_t tag : {0u, 1u, 3u}) EXPECT_EQ(norm(q.velocity[q.slots_by_tag()[tag]]), 0.0);
  const Vec3 v = q.velocity[at];
  sim.set_external({}, {});
  sim.advance(1000);
  EXPECT_EQ(sim.particles().velocity[sim.particles().slots_by_tag()[2]].x, v.x);
  EXPECT_THROW(sim.set_external(std::vector<Vec3>(3), std::vector<Vec3>(3)), std::invalid_argument);
}

}  // namespace
}  // namespace finepack
