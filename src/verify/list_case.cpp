#include "verify/list_case.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <fstream>

#include "config/load_case.hpp"
#include "run/run_case.hpp"
#include "setup/case_setup.hpp"

namespace finepack::verify {
namespace {

// Round-trip formatting, so the case file holds exactly the doubles we chose.
std::string number(double v) { return fmt::format("{}", v); }

}  // namespace

ListCase::ListCase(std::string name, double lx, double ly, bool floor) : name_(std::move(name)) {
  set("name", "\"" + name_ + "\"");
  set("insertion.method", std::string("\"list\""));
  set("domain.box", fmt::format("[{}, {}]", number(lx), number(ly)));
  set("domain.floor", floor);
  set("run.settle", false);
  set("run.threads", 1);
  set("output.vtu_interval", 0.0);
  set("output.progress", false);
  set("output.trace_every", 1);
}

ListCase& ListCase::add(const Sphere& s) {
  spheres_.push_back(s);
  return *this;
}

ListCase& ListCase::set(const std::string& key, const std::string& toml_value) {
  for (auto& [k, v] : keys_) {
    if (k == key) {
      v = toml_value;
      return *this;
    }
  }
  keys_.emplace_back(key, toml_value);
  return *this;
}

ListCase& ListCase::set(const std::string& key, double value) { return set(key, number(value)); }
ListCase& ListCase::set(const std::string& key, bool value) {
  return set(key, std::string(value ? "true" : "false"));
}
ListCase& ListCase::set(const std::string& key, int value) {
  return set(key, fmt::format("{}", value));
}

std::string ListCase::toml() const {
  std::string out =
      fmt::format("# finepack verify case '{}' (written by the verification suite)\n", name_);
  for (const auto& [k, v] : keys_) out += fmt::format("{} = {}\n", k, v);
  out += "insertion.inline_csv = '''\nid,radius,x,y,z,vx,vy,vz,wx,wy,wz\n";
  for (const Sphere& s : spheres_) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", s.id, number(s.radius), number(s.x.x),
                       number(s.x.y), number(s.x.z), number(s.v.x), number(s.v.y), number(s.v.z),
                       number(s.w.x), number(s.w.y), number(s.w.z));
  }
  out += "'''\n";
  return out + sections_;
}

ListCase& ListCase::section(const std::string& toml_text) {
  sections_ += toml_text;
  return *this;
}

TracedRun run_traced(const ListCase& c, const std::filesystem::path& cases_dir) {
  TracedRun r;
  r.dir = cases_dir / c.name();
  std::filesystem::create_directories(r.dir);
  const std::string text = c.toml();
  {
    std::ofstream out(r.dir / "case.toml");
    out << text;
  }
  const CaseConfig config = load_case_text(text, (r.dir / "case.toml").string());
  RunOptions options;
  options.out_dir = r.dir;
  options.quiet = true;
  options.overwrite = true;
  options.threads = 1;
  const RunResult result = run_case(config, options);
  r.summary = result.summary;
  r.dt = result.summary.at("dt").get<double>();
  r.trace = read_trace(r.dir / "trace.csv");
  return r;
}

Simulation make_simulation(const ListCase& c) {
  const CaseConfig config = load_case_text(c.toml(), "<verify:" + c.name() + ">");
  if (config.run.threads > 0) omp_set_num_threads(config.run.threads);
  PreparedCase prep = prepare_case(config);
  return Simulation(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
}

std::size_t slot_of(const Particles& p, std::uint32_t tag) {
  for (std::size_t s = 0; s < p.size(); ++s)
    if (p.tag[s] == tag) return s;
  return p.size();
}

}  // namespace finepack::verify
