#include "study/study_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "files/atomic_file.hpp"
#include "files/json_file.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A summary's number at `key` (a '/'-separated path into nested objects),
// or nothing for null or absent values (porosity_bulk is null when the bed
// is too thin for the bulk slab).
std::optional<double> value_at(const json& s, const std::string& key) {
  const json* at = &s;
  std::size_t from = 0;
  for (std::size_t slash = key.find('/');; slash = key.find('/', from)) {
    const std::string part = key.substr(from, slash - from);
    if (!at->is_object() || !at->contains(part)) return std::nullopt;
    at = &(*at)[part];
    if (slash == std::string::npos) break;
    from = slash + 1;
  }
  if (!at->is_number()) return std::nullopt;
  return at->get<double>();
}

std::string number(const std::optional<double>& v, int digits, const char* missing) {
  return v ? fmt::format("{:.{}f}", *v, digits) : missing;
}

std::string distribution(const json& s) {
  const auto c = s.find("config");
  if (c == s.end()) return "?";
  return c->value("particles.distribution", std::string("?"));
}

// The measures of the table, with their columns' names and decimals.
struct Measure {
  const char* key;     // in summary.json
  const char* column;  // in the CSV files
  const char* title;   // in the markdown tables
  int digits;
};
constexpr Measure kMeasures[] = {
    {"porosity", "porosity", "porosity", 4},
    {"porosity_bulk", "porosity_bulk", "bulk", 4},
    {"porosity_below_surface", "porosity_below_surface", "below surface", 4},
    {"coordination_number", "coordination_number", "Z", 3},
    {"coordination_volume_weighted", "coordination_volume_weighted", "Z by volume", 3},
    {"coordination_by_species/small/coordination", "coordination_small", "Z small", 3},
    {"coordination_by_species/large/coordination", "coordination_large", "Z large", 3},
    {"bed_depth_small_diameters", "bed_depth_small_diameters", "depth (d_small)", 2},
};

// The measures' markdown header cells; their CSV columns appended to `csv`
// (with `errors`, a mean and a standard error column each).
std::string measure_headers(std::string& csv, bool errors) {
  std::string md;
  for (const Measure& m : kMeasures) {
    md += fmt::format(" {} |", m.title);
    csv += errors ? fmt::format(",{0}_mean,{0}_stderr", m.column) : fmt::format(",{}", m.column);
  }
  return md;
}

// The measures' cells of a markdown separator row (right-aligned).
std::string measure_rule() {
  std::string md;
  for (std::size_t k = 0; k < std::size(kMeasures); ++k) md += "---:|";
  return md;
}

// Mean and standard error (sample standard deviation over sqrt(n)) of the
// values that exist; the error is absent below two values.
struct MeanError {
  std::size_t n = 0;
  double mean = 0.0;
  std::optional<double> error;
};

MeanError mean_error(const std::vector<double>& v) {
  MeanError m;
  m.n = v.size();
  if (v.empty()) return m;
  for (const double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (const double x : v) ss += (x - m.mean) * (x - m.mean);
    m.error = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  }
  return m;
}

// study_seeds.csv and seeds.csv, and the markdown of the means over seeds.
std::string seed_tables(const fs::path& dir, const Study& study,
                        const std::map<std::string, json>& summaries) {
  std::vector<std::string> groups;  // in study order
  std::map<std::string, std::vector<const json*>> members;
  for (const StudyCase& c : study.cases) {
    const std::string& g = group_of(c);
    if (!members.count(g)) groups.push_back(g);
    auto& m = members[g];
    if (const auto it = summaries.find(c.name); it != summaries.end()) m.push_back(&it->second);
  }
  std::string md = fmt::format(
      "\n## Over {} seeds\n\nMean +- standard error (sample standard deviation over sqrt(n)) of "
      "the finished seeds of each case; n: how many.\n\n| case | n |",
      study.seeds);
  std::string csv = "case,seeds";
  md += measure_headers(csv, true) + "\n|---|---:|" + measure_rule() + "\n";
  csv += "\n";
  std::string seeds_csv = "case,seed,porosity,porosity_bulk,coordination_number\n";
  for (const std::string& g : groups) {
    const std::vector<const json*>& runs = members[g];
    md += fmt::format("| {} | {} |", g, runs.size());
    csv += fmt::format("{},{}", g, runs.size());
    for (const Measure& m : kMeasures) {
      std::vector<double> v;
      for (const json* s : runs) {
        if (const std::optional<double> x = value_at(*s, m.key)) v.push_back(*x);
      }
      const MeanError e = mean_error(v);
      const std::string mean = e.n ? fmt::format("{:.{}f}", e.mean, m.digits) : "-";
      md += fmt::format(" {}{} |", mean, e.error ? " +- " + number(e.error, m.digits, "") : "");
      csv +=
          fmt::format(",{},{}", e.n ? fmt::format("{:.6f}", e.mean) : "", number(e.error, 6, ""));
    }
    md += "\n";
    csv += "\n";
    for (const json* s : runs) {
      const std::int64_t seed =
          s->contains("config") ? (*s)["config"].value("insertion.seed", 0L) : 0;
      seeds_csv += fmt::format("{},{},{},{},{}\n", g, seed, number(value_at(*s, "porosity"), 6, ""),
                               number(value_at(*s, "porosity_bulk"), 6, ""),
                               number(value_at(*s, "coordination_number"), 6, ""));
    }
  }
  write_file_atomically(dir / "study_seeds.csv", csv);
  write_file_atomically(dir / "seeds.csv", seeds_csv);
  return md;
}

}  // namespace

void write_study_table(const fs::path& study_dir, const Study& study) {
  std::string md = fmt::format(
      "# Study {}\n\n"
      "Written by `finepack study` after every finished case. Porosity: the paper's (box up to the "
      "highest sphere top); bulk: in a slab away from floor and top (- when the bed is too thin); "
      "below surface: under the mean column top; Z: mean neighbours within 1.01 (d_i + d_j) / 2, "
      "by number, by volume and per species in beds of two sizes; depth: the surface height in "
      "smallest diameters (docs/OUTPUTS.md).\n\n"
      "| case | distribution | particles |",
      study.name);
  std::string csv = "case,group,seed,distribution,n_particles";
  md += measure_headers(csv, false) + " simulated (s) | settled | wall (s) |\n|---|---|---:|" +
        measure_rule() + "---:|---|---:|\n";
  csv += ",simulated_time_s,settled,wall_time_s,build\n";
  std::set<std::string> builds;  // the finepacks that wrote the cases
  std::map<std::string, json> summaries;
  for (const StudyCase& c : study.cases) {
    const std::optional<json> s = read_json_file(study_dir / c.name / "summary.json");
    if (!s) {
      md += fmt::format("| {} | | | not finished |{}\n", c.name,
                        std::string(std::size(kMeasures) + 2, '|'));
      continue;
    }
    summaries[c.name] = *s;
    const bool settled = s->value("settled", false);
    const auto n = s->value("n_particles", 0L);
    const std::int64_t seed =
        s->contains("config") ? (*s)["config"].value("insertion.seed", 0L) : 0;
    md += fmt::format("| {} | {} | {} |", c.name, distribution(*s), n);
    csv += fmt::format("{},{},{},{},{}", c.name, group_of(c), seed, distribution(*s), n);
    for (const Measure& m : kMeasures) {
      md += fmt::format(" {} |", number(value_at(*s, m.key), m.digits, "-"));
      csv += fmt::format(",{}", number(value_at(*s, m.key), 6, ""));
    }
    md += fmt::format(" {} | {} | {} |\n", number(value_at(*s, "simulated_time"), 4, "-"),
                      settled ? "yes" : "no", number(value_at(*s, "wall_time_s"), 1, "-"));
    // A summary from before builds were recorded: "unrecorded".
    const std::string build =
        s->contains("build") ? (*s)["build"].value("commit", "?") : std::string("unrecorded");
    builds.insert(build);
    csv +=
        fmt::format(",{},{},{},{}\n", number(value_at(*s, "simulated_time"), 6, ""),
                    settled ? "true" : "false", number(value_at(*s, "wall_time_s"), 2, ""), build);
  }
  md += fmt::format("\n{} of {} cases finished.\n", summaries.size(), study.cases.size());
  if (builds.size() > 1) {
    md += fmt::format(
        "\n**The cases were run by {} builds** (study.csv's `build` column): {}. Rerun the "
        "older ones before comparing them.\n",
        builds.size(), fmt::join(builds, ", "));
  } else if (!builds.empty()) {
    md += fmt::format("\nAll run by finepack commit {}.\n", *builds.begin());
  }
  if (study.seeds > 1) {
    md += seed_tables(study_dir, study, summaries);
  } else {  // those of an earlier invocation with more seeds would be stale
    std::error_code ec;
    fs::remove(study_dir / "study_seeds.csv", ec);
    fs::remove(study_dir / "seeds.csv", ec);
  }
  write_file_atomically(study_dir / "study_table.md", md);
  write_file_atomically(study_dir / "study.csv", csv);
}

}  // namespace finepack
