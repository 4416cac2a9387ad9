#include "study/study_table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "files/atomic_file.hpp"
#include "files/json_file.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A number with `digits` decimals, or `missing` for null or absent values
// (porosity_bulk is null when the bed is too thin for the bulk slab).
std::string number(const json& s, const char* key, int digits, const char* missing) {
  const auto it = s.find(key);
  if (it == s.end() || !it->is_number()) return missing;
  return fmt::format("{:.{}f}", it->get<double>(), digits);
}

std::string distribution(const json& s) {
  const auto c = s.find("config");
  if (c == s.end()) return "?";
  return c->value("particles.distribution", std::string("?"));
}

}  // namespace

void write_study_table(const fs::path& study_dir, const std::string& study_name,
                       const std::vector<std::string>& case_names) {
  std::string md = fmt::format(
      "# Study {}\n\n"
      "Written by `finepack study` after every finished case. Porosity: the paper's (box up to the "
      "highest sphere top); bulk: in a slab away from floor and top (- when the bed is too thin); "
      "coordination: mean neighbours within 1.01 (d_i + d_j) / 2 (docs/OUTPUTS.md).\n\n"
      "| case | distribution | particles | porosity | porosity_bulk | coordination | simulated (s) "
      "| "
      "settled | wall (s) |\n"
      "|---|---|---:|---:|---:|---:|---:|---|---:|\n",
      study_name);
  std::string csv =
      "case,distribution,n_particles,porosity,porosity_bulk,coordination_number,simulated_time_s,"
      "settled,"
      "wall_time_s\n";
  std::size_t finished = 0;
  for (const std::string& name : case_names) {
    const std::optional<json> s = read_json_file(study_dir / name / "summary.json");
    if (!s) {
      md += fmt::format("| {} | | | not finished | | | | | |\n", name);
      continue;
    }
    ++finished;
    const std::string settled = s->value("settled", false) ? "yes" : "no";
    const auto n = s->value("n_particles", 0L);
    md +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", name, distribution(*s), n,
                    number(*s, "porosity", 4, "-"), number(*s, "porosity_bulk", 4, "-"),
                    number(*s, "coordination_number", 3, "-"), number(*s, "simulated_time", 4, "-"),
                    settled, number(*s, "wall_time_s", 1, "-"));
    csv +=
        fmt::format("{},{},{},{},{},{},{},{},{}\n", name, distribution(*s), n,
                    number(*s, "porosity", 6, ""), number(*s, "porosity_bulk", 6, ""),
                    number(*s, "coordination_number", 6, ""), number(*s, "simulated_time", 6, ""),
                    settled == "yes" ? "true" : "false", number(*s, "wall_time_s", 2, ""));
  }
  md += fmt::format("\n{} of {} cases finished.\n", finished, case_names.size());
  write_file_atomically(study_dir / "study_table.md", md);
  write_file_atomically(study_dir / "study.csv", csv);
}

}  // namespace finepack
