#include "output/vtu_writer.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <span>
#include <stdexcept>
#include <string_view>

#include "files/atomic_file.hpp"

namespace finepack {
namespace {

// The slots written (all, or those `selected`) in increasing tag (a piece
// of a run over several processes holds some of the tags).
std::vector<std::size_t> tag_order(const Particles& p, std::span<const std::uint8_t> selected) {
  std::vector<std::size_t> slot;
  for (const std::uint32_t k : p.slots_by_tag()) {
    if (k != UINT32_MAX && (selected.empty() || selected[k])) slot.push_back(k);
  }
  return slot;
}

// One point or cell array: its name, VTK type and components, and how to
// get the value(s) of row k (a slot, in tag order) as doubles or integers.
struct Array {
  const char* name;
  const char* type;  // Float64, Int64, Int32, UInt8
  int components;
  std::function<void(std::size_t row, double* out)> real;  // Float64
  std::function<std::int64_t(std::size_t row)> whole;      // the integer types
  [[nodiscard]] std::size_t width() const {                // bytes per value
    return std::string_view(type) == "UInt8" ? 1 : std::string_view(type) == "Int32" ? 4 : 8;
  }
};

void ascii_values(AtomicFileWriter& out, const Array& a, std::size_t n) {
  double v[3];
  for (std::size_t k = 0; k < n; ++k) {
    if (a.real) {
      a.real(k, v);
      if (a.components == 3)
        out.print("{} {} {}\n", v[0], v[1], v[2]);
      else
        out.print("{}\n", v[0]);
    } else {
      out.print("{}\n", a.whole(k));
    }
  }
}

// Raw little-endian values (this engine runs on little-endian machines).
void binary_values(AtomicFileWriter& out, const Array& a, std::size_t n) {
  const std::size_t width = a.width();
  const std::uint64_t bytes = n * a.components * width;
  out.write(std::string_view(reinterpret_cast<const char*>(&bytes), sizeof bytes));
  double v[3];
  for (std::size_t k = 0; k < n; ++k) {
    if (a.real) {
      a.real(k, v);
      out.write(std::string_view(reinterpret_cast<const char*>(v), 8 * a.components));
      continue;
    }
    const std::int64_t w = a.whole(k);
    if (width == 8) {
      out.write(std::string_view(reinterpret_cast<const char*>(&w), 8));
    } else if (width == 4) {
      const auto w4 = static_cast<std::int32_t>(w);
      out.write(std::string_view(reinterpret_cast<const char*>(&w4), 4));
    } else {
      const auto w1 = static_cast<std::uint8_t>(w);
      out.write(std::string_view(reinterpret_cast<const char*>(&w1), 1));
    }
  }
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const Particles& p,
               const std::vector<int>& coordination, VtuFormat format,
               std::span<const std::uint8_t> selected) {
  if (!selected.empty() && selected.size() != p.size())
    throw std::invalid_argument("write_vtu: one selection flag per particle");
  const std::vector<std::size_t> order = tag_order(p, selected);
  const std::size_t n = order.size();
  auto vector = [&order](const HotArray<Vec3>& v) {
    return [&v, &order](std::size_t k, double* out) {
      const Vec3& x = v[order[k]];
      out[0] = x.x;
      out[1] = x.y;
      out[2] = x.z;
    };
  };
  std::vector<Array> point_data{
      {"radius", "Float64", 1, [&](std::size_t k, double* o) { o[0] = p.radius[order[k]]; }, {}},
      {"diameter",
       "Float64",
       1,
       [&](std::size_t k, double* o) { o[0] = 2.0 * p.radius[order[k]]; },
       {}},
      {"velocity", "Float64", 3, vector(p.velocity), {}},
      {"omega", "Float64", 3, vector(p.omega), {}}};
  if (coordination.size() == p.size()) {
    point_data.push_back(
        {"coordination", "Int32", 1, {}, [&](std::size_t k) { return coordination[order[k]]; }});
  }
  point_data.push_back({"id", "Int64", 1, {}, [&](std::size_t k) { return p.user_id[order[k]]; }});
  point_data.push_back({"material", "Int32", 1, {}, [&](std::size_t k) {
                          return static_cast<std::int64_t>(p.material[order[k]]);
                        }});
  const Array points{"position", "Float64", 3, vector(p.position), {}};
  const std::vector<Array> cells{
      {"connectivity", "Int64", 1, {}, [](std::size_t k) { return static_cast<std::int64_t>(k); }},
      {"offsets", "Int64", 1, {}, [](std::size_t k) { return static_cast<std::int64_t>(k + 1); }},
      {"types", "UInt8", 1, {}, [](std::size_t) { return std::int64_t{1}; }}};  // VTK_VERTEX

  const bool binary = format == VtuFormat::kBinary;
  std::uint64_t offset = 0;  // of the next array in the appended block
  auto header = [&](const Array& a) {
    const std::string components =
        a.components > 1 ? fmt::format(" NumberOfComponents=\"{}\"", a.components) : "";
    if (!binary) {
      return fmt::format("        <DataArray type=\"{}\" Name=\"{}\"{} format=\"ascii\">\n", a.type,
                         a.name, components);
    }
    const std::string h = fmt::format(
        "        <DataArray type=\"{}\" Name=\"{}\"{} format=\"appended\" "
        "offset=\"{}\"/>\n",
        a.type, a.name, components, offset);
    offset += sizeof(std::uint64_t) + n * a.components * a.width();
    return h;
  };
  // Streamed to the file: at a million spheres the text is about 200 MB.
  AtomicFileWriter out(file);
  out.write("<?xml version=\"1.0\"?>\n");
  out.print(
      "<VTKFile type=\"UnstructuredGrid\" version=\"{}\" byte_order=\"LittleEndian\"{}>\n"
      "  <UnstructuredGrid>\n",
      binary ? "1.0" : "0.1", binary ? " header_type=\"UInt64\"" : "");
  out.print("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  auto section = [&](const std::vector<Array>& arrays) {
    for (const Array& a : arrays) {
      out.write(header(a));
      if (!binary) {
        ascii_values(out, a, n);
        out.write("        </DataArray>\n");
      }
    }
  };
  out.write("      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  section(point_data);
  out.write("      </PointData>\n      <Points>\n");
  section({points});
  out.write("      </Points>\n      <Cells>\n");
  section(cells);
  out.write("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n");
  if (binary) {
    out.write("  <AppendedData encoding=\"raw\">\n   _");
    for (const Array& a : point_data) binary_values(out, a, n);
    binary_values(out, points, n);
    for (const Array& a : cells) binary_values(out, a, n);
    out.write("\n  </AppendedData>\n");
  }
  out.write("</VTKFile>\n");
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

void write_pvtu(const std::filesystem::path& file, const std::vector<std::string>& pieces,
                VtuFormat format) {
  const bool binary = format == VtuFormat::kBinary;
  std::string x = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PUnstructuredGrid\" version=\"{}\" byte_order=\"LittleEndian\"{}>\n"
      "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      "    <PPointData Scalars=\"radius\" Vectors=\"velocity\">\n"
      "      <PDataArray type=\"Float64\" Name=\"radius\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"diameter\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"omega\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"Int32\" Name=\"coordination\"/>\n"
      "      <PDataArray type=\"Int64\" Name=\"id\"/>\n"
      "      <PDataArray type=\"Int32\" Name=\"material\"/>\n"
      "    </PPointData>\n"
      "    <PPoints>\n"
      "      <PDataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\"/>\n"
      "    </PPoints>\n",
      binary ? "1.0" : "0.1", binary ? " header_type=\"UInt64\"" : "");
  for (const std::string& piece : pieces) x += fmt::format("    <Piece Source=\"{}\"/>\n", piece);
  x += "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(file, x);
}

std::string PvdSeries::snapshot_stem(std::size_t n, const std::string& stem) {
  return fmt::format("{}_{:04d}", stem, n);
}

void PvdSeries::write(double time, const Particles& particles,
                      const std::vector<int>& coordination) {
  const std::string name = snapshot_stem(entries_.size(), stem_) + ".vtu";
  write_vtu(dir_ / name, particles, coordination, format_);
  add(time, name);
}

void PvdSeries::add(double time, const std::string& name) {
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
