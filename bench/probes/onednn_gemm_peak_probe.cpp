// ogmp_probe_onednn_peak [rounds]: what one core's oneDNN matmul reaches on this CPU, f32 and
// bf16 (f32 accumulation), on the PPO update's large product shapes and one square product:
// the ceiling against which the learner's "update GFLOP/s" (ogmp bench ppo) is read. One OpenMP
// thread, as the learner runs each product; each shape timed over repeated calls, best round.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <oneapi/dnnl/dnnl.hpp>

namespace {

struct Shape {
  int m, k, n;
  const char* what;
};

// The products of one update chunk (64 envs x 32 steps = 2048 columns) and a large square one.
constexpr Shape kShapes[] = {
    {512, 41, 2048, "LSTM input projection (4H x obs)"},
    {512, 128, 2048, "LSTM weight-gradient shape (4H x H)"},
    {200, 128, 2048, "first MLP layer"},
    {512, 128, 64, "one recurrent step (64 envs)"},
    {2048, 2048, 2048, "square"},
};

double best_seconds(dnnl::matmul& mm, dnnl::stream& s, dnnl::memory& a, dnnl::memory& b,
                    dnnl::memory& c, int calls, int rounds) {
  auto run = [&] {
    mm.execute(s, {{DNNL_ARG_SRC, a}, {DNNL_ARG_WEIGHTS, b}, {DNNL_ARG_DST, c}});
    s.wait();
  };
  for (int i = 0; i < 3; ++i) run();
  double best = 1e30;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) run();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, dt / calls);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  omp_set_num_threads(1);
  dnnl::engine eng(dnnl::engine::kind::cpu, 0);
  dnnl::stream stream(eng);
  using dt = dnnl::memory::data_type;
  using tag = dnnl::memory::format_tag;
  std::printf("oneDNN matmul, one thread, best of %d rounds (GFLOP/s = 2 m k n / time)\n", rounds);
  std::printf("  %-6s %-18s %10s  %-36s %s\n", "type", "m x k x n", "GFLOP/s", "shape",
              "implementation");
  for (const dt type : {dt::f32, dt::bf16}) {
    for (const Shape& sh : kShapes) {
      const dnnl::memory::desc a({sh.m, sh.k}, type, tag::ab), b({sh.k, sh.n}, type, tag::ab),
          c({sh.m, sh.n}, dt::f32, tag::ab);
      dnnl::matmul::primitive_desc pd;
      try {
        pd = dnnl::matmul::primitive_desc(dnnl::matmul::desc(a, b, c), eng);
      } catch (const dnnl::error&) {
        std::printf("  %-6s this CPU has no matmul for it\n", type == dt::bf16 ? "bf16" : "f32");
        break;
      }
      dnnl::matmul mm(pd);
      dnnl::memory ma(a, eng), mb(b, eng), mc(c, eng);
      const double flops = 2.0 * sh.m * sh.k * sh.n;
      // About 5 GFLOP of work per round whatever the shape (10-25 ms on the CPU measured).
      const int calls = std::max(1, static_cast<int>(5e9 / flops));
      const double t = best_seconds(mm, stream, ma, mb, mc, calls, rounds);
      char dims[32];
      std::snprintf(dims, sizeof dims, "%dx%dx%d", sh.m, sh.k, sh.n);
      std::printf("  %-6s %-18s %10.1f  %-36s %s\n", type == dt::bf16 ? "bf16" : "f32", dims,
                  flops / t / 1e9, sh.what, pd.impl_info_str());
    }
  }
  std::printf("effective ISA (dnnl::cpu_isa value): %d\n",
              static_cast<int>(dnnl::get_effective_cpu_isa()));
  return 0;
}
