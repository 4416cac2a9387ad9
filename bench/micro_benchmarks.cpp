// Micro-benchmarks of the parts of a step on a contact-rich bed: the
// stepping force path (ForceField::compute_and_kick) and, for comparison, the
// per-pair reference (ForceField::compute); the packed contact kernel alone;
// the neighbour build (VerletList::rebuild); the integrator passes.
#include <benchmark/benchmark.h>

#include "engine/contact_kernel.hpp"
#include "engine/force_field.hpp"
#include "integrate/velocity_verlet.hpp"
#include "model/contact_model.hpp"
#include "neighbor/verlet_list.hpp"

namespace finepack {
namespace {

// n^3 spheres of 50 um on a simple cubic lattice squeezed to 0.999 d: six
// touching neighbours each, like the interior of a dense bed.
struct Bed {
  Particles p;
  Domain d;
  ForceSettings f;
  explicit Bed(int n, bool vdw) {
    const double r = 25e-6, a = 0.999 * 2 * r;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          p.add(r, 2500.0, {(i + 0.5) * a, (j + 0.5) * a, r + k * a}, {1e-4 * (i % 3), 0, 0},
                {0, 1.0 * (j % 2), 0});
    d.lx = d.ly = n * a;
    f.dt = 1e-7;
    f.laws.vdw = vdw;
    f.laws.vdw_floor = vdw;
    f.reaches.cutoff = vdw ? 4e-7 : 0.0;
  }
};

// The stepping path: every force, the gather and the closing half kick.
void BM_ForcePipeline(benchmark::State& state) {
  Bed bed(static_cast<int>(state.range(0)), state.range(1) != 0);
  ForceField field(bed.f);
  VerletList list(field.reach(), 10e-6);
  list.rebuild(bed.p, bed.d, true);
  for (auto _ : state) benchmark::DoNotOptimize(field.compute_and_kick(bed.p, bed.d, list));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(bed.p.size()));
}
BENCHMARK(BM_ForcePipeline)
    ->Args({16, 0})
    ->Args({16, 1})
    ->Args({32, 0})
    ->Unit(benchmark::kMicrosecond);

// The per-pair reference evaluation, which output and analysis use.
void BM_ForceReference(benchmark::State& state) {
  Bed bed(static_cast<int>(state.range(0)), state.range(1) != 0);
  ForceField field(bed.f);
  VerletList list(field.reach(), 10e-6);
  list.rebuild(bed.p, bed.d, true);
  for (auto _ : state) benchmark::DoNotOptimize(field.compute(bed.p, bed.d, list, 1e-7));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(bed.p.size()));
}
BENCHMARK(BM_ForceReference)->Args({16, 0})->Args({16, 1})->Unit(benchmark::kMicrosecond);

// The packed contact kernel alone, on 512 touching pairs (items: pairs).
using Model = model::ContactModel<laws::Hertz, laws::NoCohesion, laws::AbsoluteRolling>;
void BM_ContactKernel(benchmark::State& state) {
  const std::size_t n = 512;
  PackedPairs b;
  b.reserve_for(n);
  for (std::size_t q = 0; q < n; ++q) {
    b.dx[q] = 49.9e-6, b.dy[q] = 1e-7 * (q % 7), b.dz[q] = 1e-7 * (q % 5);
    b.ri[q] = b.rj[q] = 25e-6;
    b.dvx[q] = -1e-3, b.dvy[q] = 1e-4 * (q % 3), b.dvz[q] = 0.0;
    b.cwx[q] = 0.0, b.cwy[q] = 2.5e-6 * (q % 2), b.cwz[q] = 0.0;
    b.shear_x[q] = 0.0, b.shear_y[q] = 1e-9 * (q % 4), b.shear_z[q] = 1e-9;
  }
  // The paper's one material, Hertz with Mindlin, without Hamaker.
  ForceSettings f;
  f.laws.vdw = false;
  const UniformConstants<Model> c{
      Model::constants(f.materials.pair(0, 0), f.laws, f.reaches, f.dt)};
  KernelCounts counts;
  for (auto _ : state) {
    benchmark::DoNotOptimize(contact_kernel<Model, false>(b, n, c, counts));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}
BENCHMARK(BM_ContactKernel);

void BM_NeighbourBuild(benchmark::State& state) {
  Bed bed(static_cast<int>(state.range(0)), false);
  VerletList list(0.0, 10e-6);
  list.rebuild(bed.p, bed.d, true);
  for (auto _ : state) benchmark::DoNotOptimize(list.rebuild(bed.p, bed.d, true));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(bed.p.size()));
}
BENCHMARK(BM_NeighbourBuild)->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

void BM_Integrator(benchmark::State& state) {
  Bed bed(static_cast<int>(state.range(0)), false);
  for (auto _ : state) {
    half_kick(bed.p, 1e-7);
    drift(bed.p, bed.d, 1e-7);
    half_kick(bed.p, 1e-7);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(bed.p.size()));
}
BENCHMARK(BM_Integrator)->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

// The fused opening half kick, drift and displacement check of a step.
void BM_KickDrift(benchmark::State& state) {
  Bed bed(static_cast<int>(state.range(0)), false);
  const HotArray<Vec3> reference = bed.p.position;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kick_drift(bed.p, bed.d, 1e-7, reference, 1.0));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(bed.p.size()));
}
BENCHMARK(BM_KickDrift)->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace finepack

BENCHMARK_MAIN();
