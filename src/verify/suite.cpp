#include "verify/suite.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

namespace finepack::verify {

std::vector<Family> all_families() {
  return {elastic_impact_family(), restitution_family(),   oblique_impact_family(),
          rolling_family(),        van_der_waals_family(), conservation_family(),
          convergence_family(),    jkr_family(),           dmt_family(),
          walls_family(),          mesh_walls_family()};
}

SuiteResult run_suite(const SuiteOptions& options) {
  using Clock = std::chrono::steady_clock;
  SuiteResult result;
  Context ctx;
  ctx.quick = options.quick;
  ctx.out_dir = options.out_dir;
  std::filesystem::create_directories(ctx.cases_dir());
  std::filesystem::create_directories(ctx.data_dir());
  // Every case is a handful of spheres (the densest a few hundred): one
  // thread is fastest and leaves the other cores alone.
  omp_set_num_threads(1);

  const auto start = Clock::now();
  for (const Family& f : all_families()) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), f.id) == options.only.end())
      continue;
    const auto t0 = Clock::now();
    result.table.set_family(f.id);
    f.run(ctx, result.table);
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    result.families.push_back(f);
    result.family_wall.push_back(wall);
    if (options.echo) {
      fmt::print("\n== {} ({:.1f} s)\n{}", f.title, wall, result.table.text(f.id));
      std::fflush(stdout);
    }
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::ofstream(ctx.out_dir / "results.csv") << result.table.csv();
  return result;
}

}  // namespace finepack::verify
