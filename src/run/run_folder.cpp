#include "run/run_folder.hpp"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

#include "config/config_error.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

// The files that mark a folder as holding a run.
constexpr const char* kRunMarkers[] = {"summary.json", "energy.csv", "particles.pvd"};

}  // namespace

void prepare_out_dir(const fs::path& dir, bool overwrite) {
  for (const char* m : kRunMarkers) {
    if (fs::exists(dir / m) && !overwrite) {
      throw ConfigError(
          fmt::format("output folder '{}' already holds a run ({}); choose another "
                      "with --out or pass --overwrite",
                      dir.string(), m));
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw ConfigError(
        fmt::format("cannot create output folder '{}': {}", dir.string(), ec.message()));
  fs::remove(dir / "summary.json");  // a stale summary must not describe this run
}

std::optional<nlohmann::json> finished_summary(const fs::path& dir,
                                               std::uint64_t checkpoint_steps) {
  std::ifstream in(dir / "summary.json");
  if (!in) return std::nullopt;
  nlohmann::json s = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!s.is_object() || !s.contains("steps") || !s["steps"].is_number_unsigned())
    return std::nullopt;
  if (s["steps"].get<std::uint64_t>() != checkpoint_steps) return std::nullopt;
  return s;
}

}  // namespace finepack
