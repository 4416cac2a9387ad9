#include "verify/adhesive_cases.hpp"

#include <fmt/format.h>

#include "verify/list_case.hpp"
#include "verify/measure.hpp"

namespace finepack::verify {

double resting_overlap(const Context& ctx, const std::string& law, double w, double radius) {
  const double side = 20 * radius;
  ListCase lc(law + "_resting_on_floor", side, side, true);
  lc.set("forces.normal_law", fmt::format("\"{}\"", law))
      .set("forces.vdw", false)
      .set("material.work_of_adhesion", w)
      .set("run.end_time", 2e-3)
      .set("output.trace_every", 1000);
  lc.add({1, radius, {0.5 * side, 0.5 * side, radius - 1e-9}, {}, {}});
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  return radius - run.trace.particle(1).x.back().z;
}

ImpactResult adhesive_head_on(const Context& ctx, const std::string& law, double w, double v) {
  Impact imp;
  imp.speed = v;
  ListCase lc = impact_case(fmt::format("{}_head_on_{:g}", law, v), imp, 1e-9);
  lc.set("forces.normal_law", fmt::format("\"{}\"", law))
      .set("material.work_of_adhesion", w)
      .set("run.end_time", 30e-6)
      .set("output.trace_every", 10);
  return measure_impact(run_traced(lc, ctx.cases_dir()), imp);
}

}  // namespace finepack::verify
