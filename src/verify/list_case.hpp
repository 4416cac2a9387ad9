// A verification case as a user would write it: a TOML case file with an
// explicit particle list (insertion.method = "list"), run through the same
// config loading, case setup and run driver as `finepack run`, with the
// per-step trace (output.trace_every) as the measurement.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "engine/simulation.hpp"
#include "verify/trace.hpp"

namespace finepack::verify {

struct Sphere {
  std::int64_t id = 0;
  double radius = 0.0;  // m
  Vec3 x;               // m
  Vec3 v;               // m/s
  Vec3 w;               // rad/s
};

class ListCase {
 public:
  // A periodic box lx x ly (m), with or without the floor. Every case starts
  // from the paper's defaults (docs/PHYSICS.md section 6) with the run-control keys
  // a short deterministic run needs: no early stop, no snapshots, a trace
  // every step, one thread.
  ListCase(std::string name, double lx, double ly, bool floor);

  ListCase& add(const Sphere& s);
  // Any config key (`finepack params`), the value as TOML text.
  ListCase& set(const std::string& key, const std::string& toml_value);
  ListCase& set(const std::string& key, double value);
  ListCase& set(const std::string& key, bool value);
  ListCase& set(const std::string& key, int value);
  ListCase& set(const std::string& key, const char* value) = delete;  // quote strings yourself
  // A section of TOML text after the keys and the particle list (a
  // [[walls]] entry).
  ListCase& section(const std::string& toml_text);

  [[nodiscard]] const std::string& name() const { return name_; }
  // The case file: dotted keys, then the particle list as inline_csv.
  [[nodiscard]] std::string toml() const;

 private:
  std::string name_;
  std::vector<std::pair<std::string, std::string>> keys_;
  std::vector<Sphere> spheres_;
  std::string sections_;
};

struct TracedRun {
  Trace trace;
  nlohmann::json summary;  // summary.json of the run
  double dt = 0.0;         // the time step used (s)
  std::filesystem::path dir;
};

// Writes <cases_dir>/<name>/case.toml and runs it there with run_case (the
// `finepack run` driver), then reads its trace.csv.
TracedRun run_traced(const ListCase& c, const std::filesystem::path& cases_dir);

// The same case through the config path (load_case_text, prepare_case) into
// an engine Simulation, for tests that step it themselves (bisection with an
// early stop, energy sums over the neighbour list).
Simulation make_simulation(const ListCase& c);

// Slot of the particle with permanent tag k (slots are re-ordered at rebuilds).
std::size_t slot_of(const Particles& p, std::uint32_t tag);

}  // namespace finepack::verify
