// Several materials (docs/CONFIG.md, "Several materials"; docs/PHYSICS.md
// section 6): the mixing rules against their closed forms, a pair's force
// from its two materials, the case file's [[materials]] and its mistakes,
// the lattice's shares, the particle list's material column, and that one
// material described as [[materials]] (or two that differ only in name) is
// the one-material case, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "config/param_table.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "insertion/particle_csv.hpp"
#include "laws/material.hpp"
#include "model/constants_table.hpp"
#include "run/run_case.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

laws::Material steel() { return testing::dense_material(); }

TEST(MaterialMixing, OneMaterialWithItselfIsItsOwnConstantsBitForBit) {
  const laws::Material m;
  const laws::MaterialPair p = laws::mix_materials(m, m);
  EXPECT_EQ(p.modulus, m.contact_modulus());
  EXPECT_EQ(p.slip_ratio, m.slip_ratio(m.friction));
  EXPECT_EQ(p.damping, m.damping);
  EXPECT_EQ(p.friction, m.friction);
  EXPECT_EQ(p.rolling_friction, m.rolling_friction);
  EXPECT_EQ(p.hamaker, m.hamaker);
  EXPECT_EQ(p.min_separation, m.min_separation);
  EXPECT_EQ(p.work_of_adhesion, m.work_of_adhesion);
}

TEST(MaterialMixing, TwoMaterialsByTheUsualRules) {
  const laws::Material a, b = steel();
  const laws::MaterialPair p = laws::mix_materials(a, b);
  const double e_star = 1.0 / ((1.0 - 0.09) / 1e7 + (1.0 - 0.27 * 0.27) / 3e7);
  EXPECT_NEAR(p.modulus, 2.0 * e_star, 1e-12 * p.modulus);  // E = 2 E* in eq. 5
  const double g_a = 1e7 / (2.0 * 1.3), g_b = 3e7 / (2.0 * 1.27);
  const double g_star = 1.0 / ((2.0 - 0.3) / g_a + (2.0 - 0.27) / g_b);
  const double mu = std::sqrt(0.3 * 0.2);
  EXPECT_NEAR(p.friction, mu, 1e-15);
  EXPECT_NEAR(p.slip_ratio, mu * e_star / (4.0 * g_star), 1e-12 * p.slip_ratio);
  EXPECT_NEAR(p.hamaker, std::sqrt(6.5e-20 * 1.5e-19), 1e-30);
  EXPECT_NEAR(p.work_of_adhesion, std::sqrt(0.06 * 0.1), 1e-15);
  EXPECT_NEAR(p.damping, std::sqrt(1e-6 * 2e-6), 1e-18);
  EXPECT_NEAR(p.rolling_friction, std::sqrt(0.01 * 0.004), 1e-15);
  EXPECT_NEAR(p.min_separation, 1.5e-9, 1e-20);
  // Symmetric, and the pair table wins over the rules.
  EXPECT_TRUE(laws::mix_materials(b, a) == p);
  const laws::MaterialPair set = laws::mix_materials(a, b, {0.45, 0.02, 3e-6});
  EXPECT_EQ(set.friction, 0.45);
  EXPECT_EQ(set.rolling_friction, 0.02);
  EXPECT_EQ(set.damping, 3e-6);
  EXPECT_NEAR(set.slip_ratio, 0.45 * e_star / (4.0 * g_star), 1e-12 * set.slip_ratio);
  // Mindlin's ratio reduces to eq. 9's for equal elastic constants.
  laws::Material c = a;
  c.density = 1.0;  // a different material of the same elastic constants
  c.hamaker = 1e-20;
  const double ratio = laws::mix_materials(a, c).slip_ratio / 0.3;
  EXPECT_NEAR(ratio, (2.0 - 0.3) / (2.0 * 0.7), 1e-12);
}

// Two spheres of two materials pressed together: Hertz's force with the
// pair's modulus, and each sphere's pair with itself its own.
TEST(MaterialMixing, APairOfTwoMaterialsPushesWithTheirEffectiveModulus) {
  ForceSettings f = testing::paper_forces(1e-8);
  f.laws.vdw = false;
  f.laws.gravity = false;
  Particles p;
  const double r = 25e-6, overlap = 2e-7;
  p.add(r, 2500.0, {1e-4, 1e-4, 1e-4});
  p.add(r, 7800.0, {1e-4 + 2.0 * r - overlap, 1e-4, 1e-4}, {}, {}, -1, 1);
  f.materials.names = {"paper", "steel"};
  f.materials.materials = {laws::Material{}, steel()};
  f.materials.sphere_materials = {0, 1};
  Domain d;
  d.lx = d.ly = 1e-3;
  d.floor = false;
  Simulation sim(std::move(p), d, f, {});
  const std::vector<PairRecord> records = sim.pair_records();
  ASSERT_EQ(records.size(), 1u);
  const double e_star = 1.0 / ((1.0 - 0.09) / 1e7 + (1.0 - 0.27 * 0.27) / 3e7);
  const double hertz = 4.0 / 3.0 * e_star * std::sqrt(0.5 * r) * std::pow(overlap, 1.5);
  EXPECT_NEAR(norm(records[0].normal_force), hertz, 1e-9 * hertz);
}

std::string error_of(const std::string& toml) {
  try {
    const CaseConfig c = load_case_text(toml, "t.toml");
    prepare_case(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The constants every material must give under the default model.
std::string material(const std::string& name, double fraction, double diameter,
                     const std::string& extra = "", double density = 2500.0) {
  return "[[materials]]\nname = \"" + name + "\"\nfraction = " + std::to_string(fraction) +
         "\ndensity = " + std::to_string(density) +
         "\nyoungs_modulus = 1e7\npoisson_ratio = 0.3\ndamping = 1e-6\n"
         "friction = 0.3\nrolling_friction = 0.01\nhamaker = 6.5e-20\nmin_separation = 2e-9\n" +
         extra + "[materials.particles]\ndistribution = \"monosized\"\ndiameter = " +
         std::to_string(diameter) + "\n";
}

constexpr const char* kSmall = "[insertion]\ncells = [6, 6, 4]\n";

TEST(MaterialsConfig, TheLatticeTakesEachMaterialsShareAndSizes) {
  const CaseConfig c = load_case_text(
      material("fine", 0.75, 50e-6) + material("coarse", 0.25, 100e-6, "", 7800.0) + kSmall,
      "t.toml");
  ASSERT_EQ(c.materials.size(), 2u);
  const PreparedCase prep = prepare_case(c);
  std::size_t coarse = 0;
  for (std::size_t i = 0; i < prep.particles.size(); ++i) {
    const bool is_coarse = prep.particles.material[i] == 1;
    coarse += is_coarse;
    EXPECT_DOUBLE_EQ(prep.particles.radius[i], is_coarse ? 50e-6 : 25e-6);
    const double v = 4.0 / 3.0 * std::numbers::pi * std::pow(prep.particles.radius[i], 3);
    EXPECT_NEAR(prep.particles.mass[i], v * (is_coarse ? 7800.0 : 2500.0),
                1e-12 * prep.particles.mass[i]);
  }
  EXPECT_EQ(coarse, 36u);  // a quarter of 144
  EXPECT_EQ(prep.forces.materials.sphere_materials, (std::vector<std::uint16_t>{0, 1}));
  // A duplicate key is TOML's error; a repeat name is ours.
  EXPECT_NE(error_of(material("a", 0.5, 50e-6) + material("a", 0.5, 50e-6) + kSmall)
                .find("a second material named 'a'"),
            std::string::npos);
}

TEST(MaterialsConfig, MistakesAreNamed) {
  const std::string two = material("powder", 0.5, 50e-6) + material("steel", 0.5, 50e-6) + kSmall;
  EXPECT_NE(
      error_of(two + "[[material_pairs]]\nmaterials = [\"powder\", \"stel\"]\nfriction = 0.2\n")
          .find("names 'stel', which no [[materials]] entry is"),
      std::string::npos);
  const std::string floor = error_of(two + "[domain]\nfloor_material = \"glass\"\n");
  EXPECT_NE(floor.find("\"glass\" is no [[materials]] name"), std::string::npos) << floor;
  EXPECT_NE(error_of(material("powder", 0.5, 50e-6) + material("steel", 0.4, 50e-6) + kSmall)
                .find("add up to 0.9"),
            std::string::npos);
  EXPECT_NE(error_of(two + "[material]\nfriction = 0.4\n").find("cannot be used together"),
            std::string::npos);
  // A constant the chosen law reads and the material does not give.
  const std::string jkr = error_of(two + "[forces]\nnormal_law = \"jkr\"\nvdw = false\n");
  EXPECT_NE(jkr.find("material 'powder' does not give 'work_of_adhesion'"), std::string::npos)
      << jkr;
  EXPECT_NE(jkr.find("t.toml:1"), std::string::npos) << jkr;
  // An unknown key of an entry, with a suggestion.
  const std::string typo = error_of(material("powder", 1.0, 50e-6, "frction = 0.2\n") + kSmall);
  EXPECT_NE(typo.find("unknown key 'frction'; did you mean 'friction'"), std::string::npos) << typo;
  EXPECT_NE(error_of("[domain]\nfloor_material = \"steel\"\n").find("names no material"),
            std::string::npos);
}

TEST(MaterialsConfig, OverridesReachAMaterialByName) {
  const CaseConfig c = load_case_text(material("powder", 1.0, 50e-6) + kSmall, "t.toml",
                                      {parse_override("materials.powder.friction=0.45")});
  EXPECT_EQ(c.materials[0].constants.friction, 0.45);
  EXPECT_THROW(load_case_text(material("powder", 1.0, 50e-6) + kSmall, "t.toml",
                              {parse_override("materials.glass.friction=0.45")}),
               ConfigError);
}

TEST(MaterialsConfig, TheResolvedConfigReadsBack) {
  const CaseConfig c =
      load_case_text(material("fine", 0.75, 50e-6) + material("coarse", 0.25, 100e-6, "", 7800.0) +
                         "[[material_pairs]]\nmaterials = [\"fine\", \"coarse\"]\nfriction = 0.1\n"
                         "[domain]\nfloor_material = \"coarse\"\n" +
                         kSmall,
                     "t.toml");
  const CaseConfig back = config_from_json(config_to_json(c).dump(), "json");
  EXPECT_EQ(config_to_json(back), config_to_json(c));
  ASSERT_EQ(back.materials.size(), 2u);
  EXPECT_EQ(back.materials[1].constants.density, 7800.0);
  EXPECT_EQ(back.material_pairs[0].values.friction, 0.1);
  EXPECT_EQ(back.domain.floor_material, "coarse");
}

// The final state of a run: positions by tag.
std::vector<Vec3> settled_positions(const CaseConfig& c, int steps) {
  PreparedCase prep = prepare_case(c);
  Simulation sim(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
  sim.advance(static_cast<std::uint64_t>(steps));
  std::vector<Vec3> x(sim.particles().size());
  for (std::size_t k = 0; k < x.size(); ++k)
    x[sim.particles().tag[k]] = sim.particles().position[k];
  return x;
}

TEST(MaterialsConfig, OneMaterialAsMaterialsIsTheOneMaterialCaseBitForBit) {
  const std::string sizes =
      "[particles]\ndistribution = \"monosized\"\ndiameter = 5e-5\n[run]\ndt = 1e-7\n";
  const CaseConfig one = load_case_text(std::string(kSmall) + sizes, "one.toml");
  // The paper's constants under [[materials]], without [materials.particles].
  std::string entry = material("paper", 1.0, 50e-6);
  entry = entry.substr(0, entry.find("[materials.particles]"));
  const CaseConfig as_list = load_case_text(entry + kSmall + sizes, "list.toml");
  EXPECT_EQ(settled_positions(one, 3000), settled_positions(as_list, 3000));
  // Two materials of the same constants, half and half: the same spheres at
  // the same sites, the same pairs' constants, the same bits.
  const CaseConfig halves = load_case_text(
      material("a", 0.5, 50e-6) + material("b", 0.5, 50e-6) + kSmall + sizes, "halves.toml");
  const PreparedCase prep = prepare_case(halves);
  EXPECT_FALSE(model::several_constants(prep.forces.materials, prep.forces.laws));
  EXPECT_EQ(settled_positions(one, 3000), settled_positions(halves, 3000));
}

TEST(MaterialsParticleList, TheMaterialColumnRoundTrips) {
  Particles p;
  p.add(25e-6, 2500.0, {1e-4, 1e-4, 3e-5});
  p.add(50e-6, 7800.0, {3e-4, 1e-4, 6e-5}, {}, {}, 7, 1);
  const std::string text = format_particle_csv(p, {"powder", "steel"});
  EXPECT_NE(text.find("wz,material\n"), std::string::npos);
  EXPECT_NE(text.find(",steel\n"), std::string::npos);
  ParticleCsvOptions o;
  o.material_names = {"powder", "steel"};
  o.material_densities = {2500.0, 7800.0};
  const Particles back = parse_particle_csv(text, 1.0, o);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.material[1], 1);
  EXPECT_EQ(back.mass[1], p.mass[1]);
  EXPECT_EQ(format_particle_csv(back, {"powder", "steel"}), text);
  // A name the case does not have, and a column the case cannot read.
  o.material_names = {"powder", "glass"};
  EXPECT_THROW(parse_particle_csv(text, 1.0, o), ParticleCsvError);
  EXPECT_THROW(parse_particle_csv(text, 2500.0), ParticleCsvError);
  // One material: no column, the file as before.
  EXPECT_EQ(format_particle_csv(p).find("material"), std::string::npos);
}

}  // namespace
}  // namespace finepack
