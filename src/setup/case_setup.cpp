#include "setup/case_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "config/config_error.hpp"
#include "insertion/lattice.hpp"
#include "insertion/particle_csv.hpp"
#include "laws/hamaker.hpp"
#include "model/parts.hpp"

namespace finepack {
namespace {

LatticeSpec lattice_spec(const CaseConfig& c) {
  LatticeSpec s;
  s.nx = c.insertion.cells[0];
  s.ny = c.insertion.cells[1];
  s.nz = c.insertion.cells[2];
  s.cell_factor = c.insertion.cell_factor;
  s.velocity_jitter = c.insertion.velocity_jitter;
  s.position_jitter = c.insertion.position_jitter;
  s.seed = static_cast<std::uint64_t>(c.insertion.seed);
  return s;
}

Particles read_list(const CaseConfig& c, const Domain& domain) {
  ParticleCsvOptions options;
  options.overlap_domain = domain;
  options.overlap_tolerance = c.insertion.overlap_tolerance;
  if (!c.insertion.inline_csv.empty()) {
    return parse_particle_csv(c.insertion.inline_csv, c.material.density, options,
                              c.source + " (insertion.inline_csv)");
  }
  std::filesystem::path file = c.insertion.file;
  if (file.is_relative() && !c.source.empty() && c.source.front() != '<') {
    file = std::filesystem::path(c.source).parent_path() / file;
  }
  return read_particle_csv(file, c.material.density, options);
}

}  // namespace

SizeDistribution size_distribution(const CaseConfig& config) {
  const ParticleConfig& p = config.particles;
  SizeDistribution d;
  if (p.distribution == "monosized")
    d = Monosized{p.diameter};
  else if (p.distribution == "bimodal")
    d = Bimodal{p.d1, p.d2, p.ratio[0], p.ratio[1]};
  else if (p.distribution == "gaussian")
    d = Gaussian{p.mean, p.deviation, p.d_min, p.d_max};
  else if (p.distribution == "lognormal")
    d = Lognormal{p.median, p.geometric_std, p.d_min, p.d_max};
  else {
    d = Tabulated{p.table_diameters, p.table_cumulative,
                  p.table_basis == "volume" ? CumulativeBasis::Volume : CumulativeBasis::Number};
  }
  try {
    validate(d);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("{}: particles: {}", config.source, e.what()));
  }
  return d;
}

// The force settings of the case with its reaches resolved: the vdW
// cut-off (given, or where the attraction falls to a small fraction of the
// smallest weight) and the normal part's reach (JKR's: the break overlap of
// the largest pair, or of the largest sphere on the floor).
ForceSettings resolve_forces(const CaseConfig& c, double r_min, double r_max) {
  ForceSettings f;
  f.laws = c.laws;
  f.material() = c.material;
  f.gravity = c.domain.gravity;
  model::NormalParts::visit(c.laws.normal_law, [&]<class N>() {
    if (N::kAdhesive && c.laws.vdw) {
      throw ConfigError(
          fmt::format("{}: forces.normal_law = \"{}\" already holds the spheres' adhesion; "
                      "set forces.vdw = false (Hamaker's attraction would count it twice)",
                      c.source, N::kName));
    }
    if (N::kAdhesive && !c.laws.normal) {
      throw ConfigError(fmt::format("{}: forces.normal_law = \"{}\" needs forces.normal = true",
                                    c.source, N::kName));
    }
  });
  const double g = c.laws.gravity ? c.domain.gravity : 0.0;
  const laws::Material& m = c.material;
  if (c.laws.vdw) {
    const double m_min = 4.0 / 3.0 * std::numbers::pi * std::pow(r_min, 3) * m.density;
    // Reference force: the smallest weight, or without gravity the smallest
    // contact adhesion.
    const double reference =
        g > 0.0 ? m_min * g
                : laws::hamaker_force_near_contact(m.hamaker, 0.5 * r_min, m.min_separation);
    f.reaches.cutoff = c.vdw_cutoff
                           ? *c.vdw_cutoff
                           : auto_vdw_cutoff(m.hamaker, m.min_separation, r_max,
                                             c.domain.floor && c.laws.vdw_floor, reference);
  }
  // The largest R*, where a reach grows with it: a sphere on the floor, or
  // two of the largest.
  const double r_eff = c.domain.floor ? r_max : 0.5 * r_max;
  model::with_model(f.laws, [&]<class Model>() {
    const auto constants = Model::constants(f.materials.pair(0, 0), f.laws, f.reaches, 0.0);
    f.reaches.normal = Model::Normal::reach(constants.normal, r_eff);
  });
  return f;
}

PreparedCase prepare_case(const CaseConfig& c) {
  PreparedCase out;
  try {
    if (c.insertion.method == "lattice") {
      const SizeDistribution dist = size_distribution(c);
      out.size_description = describe(dist);
      const LatticeSpec spec = lattice_spec(c);
      validate(spec);
      const auto diameters = sample_diameters(dist, site_count(spec), spec.seed);
      InsertionResult ins = insert_lattice(spec, diameters, c.material.density);
      out.particles = std::move(ins.particles);
      out.domain = ins.domain;
    } else {
      out.domain.lx = c.domain.box[0];
      out.domain.ly = c.domain.box[1];
      out.domain.floor = c.domain.floor;
      out.particles = read_list(c, out.domain);
      out.size_description = "explicit particle list";
    }
  } catch (const ParticleCsvError& e) {
    throw ConfigError(e.what());
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("{}: {}", c.source, e.what()));
  }
  out.domain.floor = c.domain.floor;
  if (out.particles.size() == 0)
    throw ConfigError(fmt::format("{}: the case has no particles", c.source));

  const auto [rmin, rmax] =
      std::minmax_element(out.particles.radius.begin(), out.particles.radius.end());
  out.r_min = *rmin;
  out.r_max = *rmax;
  // The neighbour grid has one layer of cells per two diameters of height:
  // a bed millions of diameters tall is a unit mistake, not a packing.
  double z_lo = out.particles.position[0].z, z_hi = z_lo;
  for (const Vec3& x : out.particles.position) {
    z_lo = std::min(z_lo, x.z);
    z_hi = std::max(z_hi, x.z);
  }
  constexpr double kMaxHeightInDiameters = 1e5;
  if (z_hi - z_lo > kMaxHeightInDiameters * 2.0 * out.r_max) {
    throw ConfigError(
        fmt::format("{}: the particles span {:.4g} m in height, more than {:.0e} diameters; "
                    "positions are in metres",
                    c.source, z_hi - z_lo, kMaxHeightInDiameters));
  }
  out.monosized = out.r_max - out.r_min <= 1e-12 * out.r_max;

  out.forces = resolve_forces(c, out.r_min, out.r_max);
  ForceSettings& f = out.forces;
  const double g = c.laws.gravity ? c.domain.gravity : 0.0;

  // Largest expected impact: the initial speeds plus a fall from the top.
  double z_top = 0.0, v_max = 0.0;
  for (std::size_t i = 0; i < out.particles.size(); ++i) {
    z_top = std::max(z_top, out.particles.position[i].z);
    v_max = std::max(v_max, norm(out.particles.velocity[i]));
  }
  TimeStepInputs ts{out.r_min, out.r_max, v_max + std::sqrt(2.0 * g * z_top), c.domain.floor};
  out.time_step = safe_time_step(f.materials, c.laws, f.reaches, ts);
  if (c.run.dt) {
    f.dt = *c.run.dt;
    if (f.dt > out.time_step.safe_dt && !c.run.force_dt) {
      throw ConfigError(fmt::format(
          "{}: 'run.dt' = {:.4g} s is above the safe time step {:.4g} s (set by the {}).\n{}\n"
          "Use a smaller dt, dt = \"auto\", or set run.force_dt = true to run anyway.",
          c.source, f.dt, out.time_step.safe_dt, out.time_step.limited_by,
          out.time_step.explanation));
    }
  } else {
    f.dt = out.time_step.safe_dt;
  }

  out.neighbor.skin.automatic = c.neighbor.auto_skin;
  out.neighbor.skin.max_skin = c.neighbor.skin * 2.0 * out.r_min;
  out.neighbor.skin.min_skin = c.neighbor.min_skin * 2.0 * out.r_min;
  out.neighbor.skin.diameter = 2.0 * out.r_min;
  out.neighbor.sort_particles = c.neighbor.sort;

  // The minimum image must be the only image within the interaction range.
  const double range = interaction_range(out.r_max, f.reaches.reach(), out.neighbor.skin.max_skin);
  if (out.domain.lx < 2.0 * range || out.domain.ly < 2.0 * range) {
    throw ConfigError(
        fmt::format("{}: the periodic box {:.4g} x {:.4g} m is too small for spheres of {:.4g} m: "
                    "it must be at least "
                    "twice the interaction range, {:.4g} m; use a wider box (more lattice cells in "
                    "x and y, or a "
                    "larger domain.box)",
                    c.source, out.domain.lx, out.domain.ly, 2.0 * out.r_max, 2.0 * range));
  }
  return out;
}

}  // namespace finepack
