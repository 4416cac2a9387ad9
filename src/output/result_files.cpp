#include "output/result_files.hpp"

#include <fmt/format.h>

#include "files/atomic_file.hpp"

namespace finepack {

// Streamed: at a million spheres the text would be several hundred MB.
ContactsCsvWriter::ContactsCsvWriter(const std::filesystem::path& file, const Particles& particles)
    : particles_(particles), out_(file) {
  out_.write(
      "id_i,id_j,overlap_m,fn_x_N,fn_y_N,fn_z_N,ft_x_N,ft_y_N,ft_z_N,fv_x_N,fv_y_N,fv_z_N\n");
}

void ContactsCsvWriter::write(const PairRecord& r) {
  // A wall's id: -1 the floor, -2, -3 ... the [[walls]] in order.
  const long long j = r.with_wall() ? -1 - static_cast<long long>(r.wall_index())
                                    : static_cast<long long>(particles_.user_id[r.j]);
  out_.print("{},{},{},{},{},{},{},{},{},{},{},{}\n", particles_.user_id[r.i], j, r.overlap,
             r.normal_force.x, r.normal_force.y, r.normal_force.z, r.tangential_force.x,
             r.tangential_force.y, r.tangential_force.z, r.vdw_force.x, r.vdw_force.y,
             r.vdw_force.z);
}

void write_rdf_csv(const std::filesystem::path& file, const Rdf& rdf) {
  std::string out = fmt::format("r_m,r_over_unit,g,pairs\n");
  for (std::size_t k = 0; k < rdf.r.size(); ++k) {
    out += fmt::format("{},{},{},{}\n", rdf.r[k], rdf.r_over_unit[k], rdf.g[k], rdf.pairs[k]);
  }
  write_file_atomically(file, out);
}

void write_coordination_csv(const std::filesystem::path& file, const CoordinationHistogram& h) {
  std::string out = "coordination,particles,fraction\n";
  for (std::size_t k = 0; k < h.count.size(); ++k) {
    out += fmt::format("{},{},{}\n", k, h.count[k], h.fraction(k));
  }
  write_file_atomically(file, out);
}

void write_forces_csv(const std::filesystem::path& file, const ForceDistributions& f) {
  // Four series in long format: one row per bin, so each opens as a table.
  std::string out = "series,basis,z,density,samples\n";
  auto series = [&](const char* name, const char* basis, const DensityHistogram& h) {
    for (std::size_t k = 0; k < h.centre.size(); ++k) {
      out += fmt::format("{},{},{},{},{}\n", name, basis, h.centre[k], h.density[k], h.samples);
    }
  };
  series("z_c", "contact", f.contact_zc);
  series("z_v", "contact", f.contact_zv);
  series("z_c", "particle", f.particle_zc);
  series("z_v", "particle", f.particle_zv);
  write_file_atomically(file, out);
}

}  // namespace finepack
