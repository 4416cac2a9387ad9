#include "insertion/particle_csv.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <unordered_map>
#include <vector>

#include "insertion/overlap_check.hpp"
#include "io/atomic_file.hpp"
#include "io/whole_file.hpp"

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
  std::size_t line = 0;
};

class Parser {
 public:
  Parser(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw ParticleCsvError(source_, line, problem);
  }

  void header(std::string_view line, std::size_t number) const {
    const std::vector<std::string_view> fields = split_fields(line);
    bool ok = fields.size() == kColumns;
    for (std::size_t c = 0; ok && c < kColumns; ++c) ok = fields[c] == kNames[c];
    if (!ok) {
      fail(number,
           fmt::format("expected the header '{}', found '{}'", kParticleCsvHeader, trim(line)));
    }
  }

  Row row(std::string_view line, std::size_t number) const {
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.size() != kColumns) {
      fail(number, fmt::format("expected {} columns ({}), found {}", kColumns, kParticleCsvHeader,
                               fields.size()));
    }
    Row r;
    r.line = number;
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

Particles parse_particle_csv(std::string_view text, double density,
                             const ParticleCsvOptions& options, std::string_view source) {
  if (!std::isfinite(density) || density <= 0.0) {
    throw std::invalid_argument(
        fmt::format("particle list: density must be positive and finite (got {} kg/m^3)", density));
  }
  if (options.overlap_domain &&
      (!std::isfinite(options.overlap_tolerance) || options.overlap_tolerance < 0.0 ||
       options.overlap_tolerance >= 1.0)) {
    throw std::invalid_argument(fmt::format(
        "particle list: overlap_tolerance must lie in [0, 1) (got {})", options.overlap_tolerance));
  }
  const Parser parser(source);
  // Straight into the particles (no table of rows beside them: a list of a
  // million spheres is read with the text and the particles in memory).
  Particles p;
  std::vector<std::size_t> line_of;  // per particle, its line in the file
  std::unordered_map<std::int64_t, std::size_t> line_of_id;
  bool have_header = false;
  std::size_t number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;  // blank or comment
    if (!have_header) {
      parser.header(line, number);
      have_header = true;
      continue;
    }
    Row r = parser.row(line, number);
    const auto [it, inserted] = line_of_id.emplace(r.id, number);
    if (!inserted) {
      parser.fail(number, fmt::format("id {} was already used on line {}", r.id, it->second));
    }
    const auto& v = r.value;
    p.add(v[0], density, {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, {v[7], v[8], v[9]}, r.id);
    line_of.push_back(number);
  }
  if (!have_header) parser.fail(0, fmt::format("no header line '{}' found", kParticleCsvHeader));
  if (options.overlap_domain) check_overlaps(parser, p, line_of, options);
  return p;
}

Particles read_particle_csv(const std::filesystem::path& file, double density,
                            const ParticleCsvOptions& options) {
  std::string text;
  if (!read_whole_file(file, text)) {
    throw ParticleCsvError(file.string(), 0, "cannot open the particle list for reading");
  }
  return parse_particle_csv(text, density, options, file.string());
}

namespace {

// Emits the CSV (header, then one row per particle in tag order) in pieces
// of about kPiece bytes, so a writer can stream it.
template <class Sink>
void write_particle_rows(const Particles& p, Sink&& sink) {
  constexpr std::size_t kPiece = 1 << 16;
  const std::size_t n = p.size();
  std::vector<std::size_t> slot_of_tag(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.tag[i] >= n || slot_of_tag[p.tag[i]] != n) {
      throw std::logic_error("format_particle_csv: particle tags are not a permutation of 0..N-1");
    }
    slot_of_tag[p.tag[i]] = i;
  }
  // No comment line: the header comes first so that spreadsheets, pandas and
  // numpy's genfromtxt(names=True) read the columns (units: docs/OUTPUTS.md).
  fmt::memory_buffer out;
  out.append(kParticleCsvHeader);
  out.push_back('\n');
  auto it = std::back_inserter(out);
  for (const std::size_t i : slot_of_tag) {
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    const Vec3& w = p.omega[i];
    // "{}" is fmt's shortest round-trip representation of a double.
    fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{}\n", p.user_id[i], p.radius[i], x.x, x.y,
                   x.z, v.x, v.y, v.z, w.x, w.y, w.z);
    if (out.size() >= kPiece) {
      sink(std::string_view(out.data(), out.size()));
      out.clear();
    }
  }
  sink(std::string_view(out.data(), out.size()));
}

}  // namespace

std::string format_particle_csv(const Particles& p) {
  std::string text;
  write_particle_rows(p, [&](std::string_view piece) { text += piece; });
  return text;
}

void write_particle_csv(const std::filesystem::path& file, const Particles& p) {
  AtomicFileWriter out(file);
  write_particle_rows(p, [&](std::string_view piece) { out.write(piece); });
  out.commit();
}

}  // namespace finepack
