// The explicit particle list: a CSV file with one sphere per row,
//
//   # optional comment lines, e.g. the units
//   id,radius,x,y,z,vx,vy,vz,wx,wy,wz
//   0,2.5e-05,1e-04,1e-04,3e-05,0,0,-0.1,0,0,0
//
// in SI units: radius and position in m, velocity in m/s, angular velocity in
// rad/s; in a case of several materials ([[materials]]), a last column
// `material` names each sphere's (without it, every sphere is of the first). An alternative to the
// lattice of docs/PHYSICS.md section 7 for starting from any state, including the final state of an
// earlier run (the writer keeps every double exactly, so a state round-trips bit for bit).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {

// A malformed particle list. what() reads "source:line: problem"; line 0
// means the file as a whole (it cannot be opened, or has no header).
class ParticleCsvError : public std::runtime_error {
 public:
  ParticleCsvError(std::string source, std::size_t line, const std::string& problem);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::size_t line() const { return line_; }

 private:
  std::string source_;
  std::size_t line_;
};

struct ParticleCsvOptions {
  // When set, reject spheres that overlap each other (minimum image across
  // the periodic faces) or reach below the floor.
  std::optional<Domain> overlap_domain;
  // Overlap accepted as a fraction of R_i + R_j (of R_i at the floor); 0
  // rejects any overlap. A settled packing has small contact overlaps, so
  // restarting from one needs a small positive value (e.g. 0.01).
  double overlap_tolerance = 0.0;
  // The case's materials, by name, and each one's density (kg/m^3), for a
  // list with a `material` column; empty: one material, of the density
  // the reader is given.
  std::vector<std::string> material_names;
  std::vector<double> material_densities;
};

// The column names, in order; the material column's, when there is one.
inline constexpr std::string_view kParticleCsvHeader = "id,radius,x,y,z,vx,vy,vz,wx,wy,wz";
inline constexpr std::string_view kMaterialColumn = "material";

// Parses a particle list held in memory (inline lists in a config file,
// fuzzing); `source` names it in error messages. Particles are returned in
// row order, with the row's id as user_id. Throws ParticleCsvError for a
// missing or wrong header, a wrong column count, a field that is not a number
// (or, for id, not a non-negative integer), a non-finite value, a radius
// <= 0, a duplicate id, and (if asked) overlaps; std::invalid_argument for a
// non-positive density.
Particles parse_particle_csv(std::string_view text, double density,
                             const ParticleCsvOptions& options = {},
                             std::string_view source = "<inline>");

// Reads a particle list file; errors name the file.
Particles read_particle_csv(const std::filesystem::path& file, double density,
                            const ParticleCsvOptions& options = {});

// The particle list of `p`: the header, then one row per sphere. Rows are
// in tag order, so the file does not depend on how the engine has re-ordered
// its arrays; numbers are written in the shortest form that reads back to the
// same double (fmt's round-trip formatting), so the round trip is exact.
// With material_names (a case of several materials), the material column,
// each sphere's by name.
std::string format_particle_csv(const Particles& p,
                                const std::vector<std::string>& material_names = {});

// Writes format_particle_csv(p) to `file`; throws std::runtime_error if the
// file cannot be written.
void write_particle_csv(const std::filesystem::path& file, const Particles& p,
                        const std::vector<std::string>& material_names = {});

}  // namespace finepack
