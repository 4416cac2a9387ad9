#include "insertion/particle_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <numeric>
#include <vector>

#include "files/atomic_file.hpp"
#include "files/line_reader.hpp"
#include "insertion/overlap_check.hpp"

namespace finepack {
namespace {

constexpr std::size_t kColumns = 11;
constexpr std::array<std::string_view, kColumns> kNames = {"id", "radius", "x",  "y",  "z", "vx",
                                                           "vy", "vz",     "wx", "wy", "wz"};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// std::from_chars, which is locale-independent and reads back exactly what
// the writer wrote; it rejects a leading '+', which people do type.
template <class T>
bool parse_number(std::string_view s, T& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size();
}

struct Row {
  std::int64_t id = 0;
  std::array<double, kColumns - 1> value{};  // radius, x, y, z, vx, vy, vz, wx, wy, wz
  std::uint16_t material = 0;
  std::size_t line = 0;
};

class Parser {
 public:
  Parser(std::string_view source, const ParticleCsvOptions& options)
      : source_(source), names_(options.material_names) {}

  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw ParticleCsvError(source_, line, problem);
  }

  // The header: the eleven columns, and the material column if there is one.
  void header(std::string_view line, std::size_t number) {
    const std::vector<std::string_view> fields = split_fields(line);
    bool ok = fields.size() == kColumns || fields.size() == kColumns + 1;
    for (std::size_t c = 0; ok && c < kColumns; ++c) ok = fields[c] == kNames[c];
    if (ok && fields.size() == kColumns + 1) {
      ok = fields[kColumns] == kMaterialColumn;
      with_material_ = true;
    }
    if (!ok) {
      fail(number, fmt::format("expected the header '{}' (and ',{}' in a case of several "
                               "materials), found '{}'",
                               kParticleCsvHeader, kMaterialColumn, trim(line)));
    }
    if (with_material_ && names_.empty()) {
      fail(number,
           "the list has a material column but the case defines no materials "
           "([[materials]])");
    }
  }

  Row row(std::string_view line, std::size_t number) const {
    const std::vector<std::string_view> fields = split_fields(line);
    const std::size_t columns = kColumns + (with_material_ ? 1 : 0);
    if (fields.size() != columns) {
      fail(number, fmt::format("expected {} columns ({}{}), found {}", columns, kParticleCsvHeader,
                               with_material_ ? ",material" : "", fields.size()));
    }
    Row r;
    r.line = number;
    if (with_material_) {
      const auto at = std::find(names_.begin(), names_.end(), fields[kColumns]);
      if (at == names_.end()) {
        fail(number, fmt::format("column 'material': '{}' is not one of the case's materials ({})",
                                 fields[kColumns], fmt::join(names_, ", ")));
      }
      r.material = static_cast<std::uint16_t>(at - names_.begin());
    }
    if (!parse_number(fields[0], r.id) || r.id < 0) {
      fail(number, fmt::format("column 'id': '{}' is not a non-negative integer", fields[0]));
    }
    for (std::size_t c = 1; c < kColumns; ++c) {
      double& v = r.value[c - 1];
      if (!parse_number(fields[c], v)) {
        fail(number, fmt::format("column '{}': '{}' is not a number", kNames[c], fields[c]));
      }
      if (!std::isfinite(v)) {
        fail(number, fmt::format("column '{}': '{}' is not finite", kNames[c], fields[c]));
      }
    }
    if (r.value[0] <= 0.0) {
      fail(number, fmt::format("column 'radius': {} m is not a positive radius", r.value[0]));
    }
    return r;
  }

 private:
  std::string source_;
  std::vector<std::string> names_;
  bool with_material_ = false;
};

// line[i]: the file line particle i came from.
void check_overlaps(const Parser& parser, const Particles& p, const std::vector<std::size_t>& line,
                    const ParticleCsvOptions& options) {
  const Domain& domain = *options.overlap_domain;
  const double tol = options.overlap_tolerance;
  if (const auto i = find_floor_penetration(p.position, p.radius, domain, tol)) {
    parser.fail(line[*i],
                fmt::format("particle {} reaches below the floor at z = 0 (z = {} m, radius {} m)",
                            p.user_id[*i], p.position[*i].z, p.radius[*i]));
  }
  if (const auto pair = find_overlap(p.position, p.radius, domain, tol)) {
    parser.fail(line[pair->j],
                fmt::format("particle {} overlaps particle {} (line {}) by {} m, {:.3g}% of "
                            "the sum of their radii",
                            p.user_id[pair->j], p.user_id[pair->i], line[pair->i], pair->overlap,
                            100.0 * pair->overlap / (p.radius[pair->i] + p.radius[pair->j])));
  }
}

}  // namespace

ParticleCsvError::ParticleCsvError(std::string source, std::size_t line, const std::string& problem)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}: {}", source, line, problem)
                                  : fmt::format("{}: {}", source, problem)),
      source_(std::move(source)),
      line_(line) {}

namespace {

void check_arguments(double density, const ParticleCsvOptions& options) {
  for (const double d : options.material_densities.empty() ? std::vector<double>{density}
                                                           : options.material_densities) {
    if (!std::isfinite(d) || d <= 0.0) {
      throw std::invalid_argument(
          fmt::format("particle list: density must be positive and finite (got {} kg/m^3)", d));
    }
  }
  if (options.material_densities.size() != options.material_names.size()) {
    throw std::invalid_argument("particle list: one density per material");
  }
  if (options.overlap_domain &&
      (!std::isfinite(options.overlap_tolerance) || options.overlap_tolerance < 0.0 ||
       options.overlap_tolerance >= 1.0)) {
    throw std::invalid_argument(fmt::format(
        "particle list: overlap_tolerance must lie in [0, 1) (got {})", options.overlap_tolerance));
  }
}

// The particles of a list, built from its lines in order: straight into the
// particles, with no table of rows beside them, and with room made once for
// as many spheres as the list has lines.
class ListBuilder {
 public:
  ListBuilder(Parser& parser, double density, const ParticleCsvOptions& options, std::size_t lines)
      : parser_(parser),
        densities_(options.material_densities.empty() ? std::vector<double>{density}
                                                      : options.material_densities) {
    p_.reserve(lines);
    line_of_.reserve(lines);
  }

  void line(std::string_view line) {
    ++number_;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') return;  // blank or comment
    if (!have_header_) {
      parser_.header(line, number_);
      have_header_ = true;
      return;
    }
    const Row r = parser_.row(line, number_);
    const auto& v = r.value;
    p_.add(v[0], densities_[r.material], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, {v[7], v[8], v[9]},
           r.id, r.material);
    line_of_.push_back(number_);
  }

  Particles finish(const ParticleCsvOptions& options) {
    if (!have_header_)
      parser_.fail(0, fmt::format("no header line '{}' found", kParticleCsvHeader));
    check_unique_ids();
    if (options.overlap_domain) check_overlaps(parser_, p_, line_of_, options);
    return std::move(p_);
  }

 private:
  // Sorting the spheres by id finds repeats with 4 bytes per sphere, where a
  // hash map from id to line, filled while reading, took about 50. It names
  // the repeat that reading in file order would meet first: the smallest
  // line that repeats an earlier id, and that id's first line.
  void check_unique_ids() const {
    std::vector<std::uint32_t> by_id(p_.size());
    std::iota(by_id.begin(), by_id.end(), 0u);
    // Stable: equal ids stay in file order.
    std::stable_sort(by_id.begin(), by_id.end(), [&](std::uint32_t a, std::uint32_t b) {
      return p_.user_id[a] < p_.user_id[b];
    });
    std::size_t repeat = by_id.size(), first = 0;
    for (std::size_t k = 1, group = 0; k < by_id.size(); ++k) {
      if (p_.user_id[by_id[k]] != p_.user_id[by_id[group]]) {
        group = k;
      } else if (repeat == by_id.size() || line_of_[by_id[k]] < line_of_[by_id[repeat]]) {
        repeat = k;
        first = group;
      }
    }
    if (repeat == by_id.size()) return;
    parser_.fail(line_of_[by_id[repeat]],
                 fmt::format("id {} was already used on line {}", p_.user_id[by_id[repeat]],
                             line_of_[by_id[first]]));
  }

  Parser& parser_;
  std::vector<double> densities_;  // per material
  Particles p_;
  std::vector<std::size_t> line_of_;  // per particle, its line in the file
  bool have_header_ = false;
  std::size_t number_ = 0;
};

}  // namespace

Particles parse_particle_csv(std::string_view text, double density,
                             const ParticleCsvOptions& options, std::string_view source) {
  check_arguments(density, options);
  Parser parser(source, options);
  ListBuilder list(parser, density, options,
                   static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  for_each_line(text, [&](std::string_view line) { list.line(line); });
  return list.finish(options);
}

Particles read_particle_csv(const std::filesystem::path& file, double density,
                            const ParticleCsvOptions& options) {
  // Read twice, a piece at a time: once to count the lines, once to parse.
  // The text is never held whole (it is larger than the particles it holds).
  check_arguments(density, options);
  Parser parser(file.string(), options);
  auto unreadable = [&] {
    return ParticleCsvError(file.string(), 0, "cannot open the particle list for reading");
  };
  std::size_t lines = 0;
  if (!for_each_file_line(file, [&](std::string_view) { ++lines; })) throw unreadable();
  ListBuilder list(parser, density, options, lines);
  if (!for_each_file_line(file, [&](std::string_view line) { list.line(line); }))
    throw unreadable();
  return list.finish(options);
}

namespace {

// Emits the CSV (header, then one row per particle in tag order) in pieces
// of about kPiece bytes, so a writer can stream it.
template <class Sink>
void write_particle_rows(const Particles& p, const std::vector<std::string>& names, Sink&& sink) {
  constexpr std::size_t kPiece = 1 << 16;
  // In the order of the tags (those of spheres that left the run are
  // missing).
  std::vector<std::size_t> slot_of_tag;
  slot_of_tag.reserve(p.size());
  for (const std::uint32_t k : p.slots_by_tag())
    if (k != UINT32_MAX) slot_of_tag.push_back(k);
  if (slot_of_tag.size() != p.size())
    throw std::logic_error("format_particle_csv: two particles with one tag");
  // No comment line: the header comes first so that spreadsheets, pandas and
  // numpy's genfromtxt(names=True) read the columns (units: docs/OUTPUTS.md).
  fmt::memory_buffer out;
  out.append(kParticleCsvHeader);
  if (!names.empty()) {
    out.push_back(',');
    out.append(kMaterialColumn);
  }
  out.push_back('\n');
  auto it = std::back_inserter(out);
  for (const std::size_t i : slot_of_tag) {
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    const Vec3& w = p.omega[i];
    // "{}" is fmt's shortest round-trip representation of a double.
    fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{}", p.user_id[i], p.radius[i], x.x, x.y, x.z,
                   v.x, v.y, v.z, w.x, w.y, w.z);
    if (!names.empty()) fmt::format_to(it, ",{}", names[p.material[i]]);
    out.push_back('\n');
    if (out.size() >= kPiece) {
      sink(std::string_view(out.data(), out.size()));
      out.clear();
    }
  }
  sink(std::string_view(out.data(), out.size()));
}

}  // namespace

std::string format_particle_csv(const Particles& p, const std::vector<std::string>& names) {
  std::string text;
  write_particle_rows(p, names, [&](std::string_view piece) { text += piece; });
  return text;
}

void write_particle_csv(const std::filesystem::path& file, const Particles& p,
                        const std::vector<std::string>& names) {
  AtomicFileWriter out(file);
  write_particle_rows(p, names, [&](std::string_view piece) { out.write(piece); });
  out.commit();
}

}  // namespace finepack
