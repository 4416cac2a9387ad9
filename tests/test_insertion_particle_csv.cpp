// The explicit particle list: exact round trip and errors that name the file
// and line.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/random.hpp"
#include "file_fixtures.hpp"
#include "insertion/particle_csv.hpp"

namespace finepack {
namespace {

constexpr double kDensity = 2500.0;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Awkward doubles: random mantissas over many decades, both signs, -0,
// subnormals, the extremes.
double awkward(CounterRng& rng) {
  switch (rng.below(8)) {
    case 0:
      return -0.0;
    case 1:
      return 4.9406564584124654e-324;
    case 2:
      return -1.7976931348623157e308;
    default: {
      const double mag = std::ldexp(1.0 + rng.uniform01(), static_cast<int>(rng.below(80)) - 60);
      return rng.below(2) ? mag : -mag;
    }
  }
}

Particles random_particles(std::size_t n) {
  CounterRng rng(5, 5);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::ldexp(1.0 + rng.uniform01(), -15 - static_cast<int>(rng.below(5)));
    p.add(r, kDensity, {awkward(rng), awkward(rng), awkward(rng)},
          {awkward(rng), awkward(rng), awkward(rng)}, {awkward(rng), awkward(rng), awkward(rng)},
          static_cast<std::int64_t>(1000 + 7 * i));
  }
  return p;
}

void expect_bit_identical(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.user_id[i], b.user_id[i]);
    EXPECT_EQ(bits(a.radius[i]), bits(b.radius[i]));
    EXPECT_EQ(bits(a.mass[i]), bits(b.mass[i]));
    for (const auto member : {&Particles::position, &Particles::velocity, &Particles::omega}) {
      const Vec3& u = (a.*member)[i];
      const Vec3& v = (b.*member)[i];
      EXPECT_EQ(bits(u.x), bits(v.x));
      EXPECT_EQ(bits(u.y), bits(v.y));
      EXPECT_EQ(bits(u.z), bits(v.z));
    }
  }
}

TEST(InsertionParticleCsv, RoundTripIsBitExact) {
  const Particles p = random_particles(500);
  const std::string text = format_particle_csv(p);
  EXPECT_EQ(text.rfind("id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n", 0), 0u);  // the header comes first
  const Particles q = parse_particle_csv(text, kDensity);
  expect_bit_identical(p, q);
  EXPECT_EQ(format_particle_csv(q), text);
}

TEST(InsertionParticleCsv, FileRoundTripAndTagOrder) {
  Particles p = random_particles(50);
  const std::string before = format_particle_csv(p);
  // Re-ordering the arrays (as the engine does for locality) changes nothing.
  std::vector<std::uint32_t> order(p.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<std::uint32_t>(order.size() - 1 - k);
  p.permute(order);
  EXPECT_EQ(format_particle_csv(p), before);

  const auto file = testing::fresh_dir("insertion_round_trip.csv");
  write_particle_csv(file, p);
  const Particles q = read_particle_csv(file, kDensity);
  std::filesystem::remove(file);
  EXPECT_EQ(format_particle_csv(q), before);
}

TEST(InsertionParticleCsv, AcceptsCommentsBlankLinesCrlfSpacesAndPlusSigns) {
  const std::string text =
      "# units: m, m/s, rad/s\r\n"
      "\r\n"
      " id, radius ,x,y,z,vx,vy,vz,wx,wy,wz\r\n"
      "7, 2.5e-5, +1e-4, 1E-4, 3e-5, 0, 0, -0.1, 0, 0, 0\r\n"
      "# a comment between rows\n"
      "3,2.5e-5,2e-4,1e-4,3e-5,0,0,0,0,0,1";
  const Particles p = parse_particle_csv(text, kDensity);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.user_id[0], 7);
  EXPECT_EQ(p.user_id[1], 3);
  EXPECT_EQ(p.tag[1], 1u);
  EXPECT_EQ(p.position[0].x, 1e-4);
  EXPECT_EQ(p.velocity[0].z, -0.1);
  EXPECT_EQ(p.omega[1].z, 1.0);
}

// Each malformed input must fail with "source:line: ..." naming the problem.
TEST(InsertionParticleCsv, ErrorsNameFileAndLine) {
  const std::string header = "# units\nid,radius,x,y,z,vx,vy,vz,wx,wy,wz\n";
  const std::string good = "0,1e-5,1e-4,1e-4,1e-4,0,0,0,0,0,0\n";
  struct Case {
    std::string text;
    std::size_t line;
    std::string problem;
  };
  const Case cases[] = {
      {header + good + "1,1e-5,1e-4,1e-4,0,0,0,0,0,0\n", 4, "expected 11 columns"},
      {header + good + "1,1e-5,1e-4,1e-4,1e-4,0,0,0,0,0,0,0\n", 4, "found 12"},
      {header + "0,1e-5,abc,1e-4,1e-4,0,0,0,0,0,0\n", 3, "column 'x': 'abc' is not a number"},
      {header + "0,1e-5,1e-4,1e-4,1e-4,0,0,0,0,0,\n", 3, "column 'wz': '' is not a number"},
      {header + "0,1e-5,1e-4,1e-4,1e-4,nan,0,0,0,0,0\n", 3, "column 'vx': 'nan' is not finite"},
      {header + "0,1e-5,1e-4,1e-4,inf,0,0,0,0,0,0\n", 3, "column 'z': 'inf' is not finite"},
      {header + "0,0,1e-4,1e-4,1e-4,0,0,0,0,0,0\n", 3,
       "column 'radius': 0 m is not a positive radius"},
      {header + "0,-1e-5,1e-4,1e-4,1e-4,0,0,0,0,0,0\n", 3, "not a positive radius"},
      {header + "1.5,1e-5,1e-4,1e-4,1e-4,0,0,0,0,0,0\n", 3,
       "column 'id': '1.5' is not a non-negative integer"},
      {header + "-2,1e-5,1e-4,1e-4,1e-4,0,0,0,0,0,0\n", 3, "is not a non-negative integer"},
      {header + good + "\n" + good, 5, "id 0 was already used on line 3"},
      // The first repeat in file order (id 1, line 5), not the smallest id.
      {header + good + "1,1e-5,3e-4,1e-4,1e-4,0,0,0,0,0,0\n1,1e-5,5e-4,1e-4,1e-4,0,0,0,0,0,0\n" +
           good,
       5, "id 1 was already used on line 4"},
      {"id,radius,x,y,z,vx,vy,vz\n" + good, 1,
       "expected the header 'id,radius,x,y,z,vx,vy,vz,wx,wy,wz'"},
  };
  for (const Case& c : cases) {
    try {
      parse_particle_csv(c.text, kDensity, {}, "bad.csv");
      ADD_FAILURE() << "no error for: " << c.text;
    } catch (const ParticleCsvError& e) {
      EXPECT_EQ(e.source(), "bad.csv");
      EXPECT_EQ(e.line(), c.line) << e.what();
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.csv:" + std::to_string(c.line) + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(c.problem), std::string::npos) << what;
    }
  }
}

TEST(InsertionParticleCsv, MissingHeaderAndMissingFile) {
  try {
    parse_particle_csv("# only a comment\n", kDensity, {}, "empty.csv");
    ADD_FAILURE();
  } catch (const ParticleCsvError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_NE(std::string(e.what()).find("empty.csv: no header line"), std::string::npos)
        << e.what();
  }
  const auto missing = std::filesystem::temp_directory_path() / "finepack_no_such_dir" / "p.csv";
  try {
    read_particle_csv(missing, kDensity);
    ADD_FAILURE();
  } catch (const ParticleCsvError& e) {
    EXPECT_EQ(e.source(), missing.string());
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  EXPECT_THROW(parse_particle_csv("", -1.0), std::invalid_argument);
}

TEST(InsertionParticleCsv, OverlapCheckNamesBothParticles) {
  const std::string text =
      "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n"
      "10,1e-5,1e-5,5e-5,5e-5,0,0,0,0,0,0\n"
      "11,1e-5,5e-5,5e-5,5e-5,0,0,0,0,0,0\n"
      "12,1e-5,9.1e-5,5e-5,5e-5,0,0,0,0,0,0\n";  // overlaps 10 by 1e-6 m across the x face
  ParticleCsvOptions opt;
  opt.overlap_domain = Domain{1e-4, 1e-4, true};
  try {
    parse_particle_csv(text, kDensity, opt, "pack.csv");
    ADD_FAILURE();
  } catch (const ParticleCsvError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_NE(std::string(e.what()).find("particle 12 overlaps particle 10 (line 2)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(parse_particle_csv(text, kDensity));  // no domain: no check
  opt.overlap_tolerance = 0.1;                          // 1e-6 m overlap is 5% of the radii sum
  EXPECT_NO_THROW(parse_particle_csv(text, kDensity, opt));

  const std::string sunk =
      "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n0,1e-5,5e-5,5e-5,0.5e-5,0,0,0,0,0,0\n";
  opt.overlap_tolerance = 0.0;
  try {
    parse_particle_csv(sunk, kDensity, opt, "sunk.csv");
    ADD_FAILURE();
  } catch (const ParticleCsvError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find("reaches below the floor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace finepack

namespace finepack {
namespace {

// Found by fuzz_particle_csv: a height of 2e45 m overflowed the overlap
// check's integer layer index (undefined behaviour; UBSan in CI watches).
TEST(InsertionParticleCsv, AbsurdHeightIsHandledWithoutOverflow) {
  ParticleCsvOptions options;
  Domain box;
  box.lx = box.ly = 1e-3;
  options.overlap_domain = box;
  const std::string text =
      "id,radius,x,y,z,vx,vy,vz,wx,wy,wz\n0,1e-5,1e-4,1e-4,2e-5,0,0,0,0,0,0\n"
      "1,1e-5,1.3e-4,1e-4,2e45,0,0,0,0,0,0\n";
  EXPECT_EQ(parse_particle_csv(text, 2500.0, options).size(), 2u);
}

}  // namespace
}  // namespace finepack
