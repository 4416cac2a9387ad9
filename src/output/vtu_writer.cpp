#include "output/vtu_writer.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <fstream>
#include <span>
#include <stdexcept>

#include "files/atomic_file.hpp"

namespace finepack {
namespace {

std::vector<std::size_t> tag_order(const Particles& p) {
  std::vector<std::size_t> slot(p.size());
  for (std::size_t s = 0; s < p.size(); ++s) slot[p.tag[s]] = s;
  return slot;
}

void vector_array(AtomicFileWriter& out, const char* name, std::span<const Vec3> v,
                  const std::vector<std::size_t>& order) {
  out.print(
      "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" "
      "format=\"ascii\">\n",
      name);
  for (std::size_t s : order) out.print("{} {} {}\n", v[s].x, v[s].y, v[s].z);
  out.write("        </DataArray>\n");
}

template <class T, class Allocator>
void scalar_array(AtomicFileWriter& out, const char* type, const char* name,
                  const std::vector<T, Allocator>& v, const std::vector<std::size_t>& order,
                  double scale = 1.0) {
  out.print("        <DataArray type=\"{}\" Name=\"{}\" format=\"ascii\">\n", type, name);
  for (std::size_t s : order) {
    if constexpr (std::is_floating_point_v<T>)
      out.print("{}\n", v[s] * scale);
    else
      out.print("{}\n", v[s]);
  }
  out.write("        </DataArray>\n");
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const Particles& p,
               const std::vector<int>& coordination) {
  const std::vector<std::size_t> order = tag_order(p);
  const std::size_t n = p.size();
  // Streamed to the file: at a million spheres the text is about 200 MB.
  AtomicFileWriter out(file);
  out.write(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <UnstructuredGrid>\n");
  out.print("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  out.write("      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  scalar_array(out, "Float64", "radius", p.radius, order);
  scalar_array(out, "Float64", "diameter", p.radius, order, 2.0);
  vector_array(out, "velocity", p.velocity, order);
  vector_array(out, "omega", p.omega, order);
  if (coordination.size() == n) scalar_array(out, "Int32", "coordination", coordination, order);
  scalar_array(out, "Int64", "id", p.user_id, order);
  out.write("      </PointData>\n      <Points>\n");
  vector_array(out, "position", p.position, order);
  out.write(
      "      </Points>\n      <Cells>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) out.print("{}\n", k);
  out.write(
      "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) out.print("{}\n", k + 1);
  out.write(
      "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) out.write("1\n");  // VTK_VERTEX
  out.write(
      "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  out.commit();
}

std::vector<double> PvdSeries::times() const {
  std::vector<double> t;
  for (const Entry& e : entries_) t.push_back(e.time);
  return t;
}

std::vector<std::string> PvdSeries::files() const {
  std::vector<std::string> f;
  for (const Entry& e : entries_) f.push_back(e.file);
  return f;
}

void PvdSeries::restore(const std::vector<double>& times, const std::vector<std::string>& files) {
  entries_.clear();
  for (std::size_t k = 0; k < times.size() && k < files.size(); ++k)
    entries_.push_back({times[k], files[k]});
}

void PvdSeries::write(double time, const Particles& particles,
                      const std::vector<int>& coordination) {
  const std::string name = fmt::format("{}_{:04d}.vtu", stem_, entries_.size());
  write_vtu(dir_ / name, particles, coordination);
  entries_.push_back({time, name});
  std::string pvd =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const Entry& e : entries_) {
    pvd += fmt::format("    <DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  }
  pvd += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(dir_ / (stem_ + ".pvd"), pvd);
}

}  // namespace finepack
