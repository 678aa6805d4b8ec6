#include "rl/onednn_gemm.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <oneapi/dnnl/dnnl.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/error.hpp"
#include "rl/bf16_rounding.hpp"

namespace ogmp::rl {
namespace {

using Index = Eigen::Index;
using dt = dnnl::memory::data_type;

// Everything a primitive depends on. Leading dimensions are part of it: a product of a block
// of a larger matrix has another memory layout than the same product of a dense one.
struct Key {
  Index m, n, k, lda, ldb, ldc;
  bool ta, tb, accumulate;
  Precision precision;
  bool operator==(const Key&) const = default;
};

struct KeyHash {
  size_t operator()(const Key& k) const {
    size_t h = 1469598103934665603ull;
    for (Index v : {k.m, k.n, k.k, k.lda, k.ldb, k.ldc})
      h = (h ^ static_cast<size_t>(v)) * 1099511628211ull;
    const unsigned flags = (k.ta ? 1u : 0u) | (k.tb ? 2u : 0u) | (k.accumulate ? 4u : 0u) |
                           (k.precision == Precision::kBf16 ? 8u : 0u);
    return (h ^ flags) * 1099511628211ull;
  }
};

struct Entry {
  dnnl::matmul::primitive_desc pd;
  dnnl::matmul primitive;
  dnnl::memory src, weights, dst;
};

// The oneDNN matmul in its row-major terms: dst (n x m) = src (n x k) * weights (k x m), with
// dst = C^T, src = op(B)^T, weights = op(A)^T. A column-major matrix is the row-major view of
// its transpose, so every operand maps onto one by its strides alone (no copies).
dnnl::matmul::primitive_desc make_pd(const dnnl::engine& engine, const Key& key) {
  const dt type = key.precision == Precision::kBf16 ? dt::bf16 : dt::f32;
  const dnnl::memory::dims src_strides =
      key.tb ? dnnl::memory::dims{1, key.ldb} : dnnl::memory::dims{key.ldb, 1};
  const dnnl::memory::dims weight_strides =
      key.ta ? dnnl::memory::dims{1, key.lda} : dnnl::memory::dims{key.lda, 1};
  const dnnl::memory::desc src({key.n, key.k}, type, src_strides);
  const dnnl::memory::desc weights({key.k, key.m}, type, weight_strides);
  const dnnl::memory::desc dst({key.n, key.m}, dt::f32, dnnl::memory::dims{key.ldc, 1});
  dnnl::primitive_attr attr;
  if (key.accumulate) {
    dnnl::post_ops ops;
    ops.append_sum(1.0f);  // dst = dst + src * weights
    attr.set_post_ops(ops);
  }
  return dnnl::matmul::primitive_desc(dnnl::matmul::desc(src, weights, dst), attr, engine);
}

// Per thread: oneDNN's engine and stream, the primitives this thread created, and the bf16
// copies of the operands.
struct ThreadContext {
  dnnl::engine engine;
  dnnl::stream stream;
  std::unordered_map<Key, Entry, KeyHash> primitives;
  std::vector<uint16_t> a16, b16;

  ThreadContext() {
    // One OpenMP thread for every oneDNN call made from this thread (the setting is per
    // thread): TBB decides the parallelism, and a primitive created for one thread blocks and
    // reduces the same way wherever it runs.
    omp_set_num_threads(1);
    engine = dnnl::engine(dnnl::engine::kind::cpu, 0);
    stream = dnnl::stream(engine);
  }

  Entry& entry(const Key& key) {
    auto it = primitives.find(key);
    if (it != primitives.end()) return it->second;
    Entry e;
    e.pd = make_pd(engine, key);
    e.primitive = dnnl::matmul(e.pd);
    e.src = dnnl::memory(e.pd.src_desc(), engine, nullptr);
    e.weights = dnnl::memory(e.pd.weights_desc(), engine, nullptr);
    e.dst = dnnl::memory(e.pd.dst_desc(), engine, nullptr);
    return primitives.emplace(key, std::move(e)).first->second;
  }
};

ThreadContext& context() {
  thread_local ThreadContext c;
  return c;
}

}  // namespace

bool onednn_built() {
  return true;
}

void onednn_gemm(Precision precision, const GemmOperand& a, const GemmOperand& b, float* c,
                 Index ldc, bool accumulate) {
  const Index m = a.op_rows(), k = a.op_cols(), n = b.op_cols();
  if (b.op_rows() != k) {
    throw Error("oneDNN product: inner sizes differ (" + std::to_string(m) + " x " +
                std::to_string(k) + ") * (" + std::to_string(b.op_rows()) + " x " +
                std::to_string(n) + ")");
  }
  if (m == 0 || n == 0) return;
  if (k == 0) {  // an empty sum
    if (!accumulate)
      for (Index j = 0; j < n; ++j) std::fill(c + j * ldc, c + j * ldc + m, 0.0f);
    return;
  }
  ThreadContext& ctx = context();
  const bool bf16 = precision == Precision::kBf16;
  const void* a_data = a.data;
  const void* b_data = b.data;
  Key key{m, n, k, a.stride, b.stride, ldc, a.transposed, b.transposed, accumulate, precision};
  if (bf16) {
    // An operand rounded already (a step product's weight) is read as it is.
    if (a.bf16 == nullptr) round_to_bf16(a, ctx.a16);
    if (b.bf16 == nullptr) round_to_bf16(b, ctx.b16);
    a_data = a.bf16 != nullptr ? a.bf16 : ctx.a16.data();
    b_data = b.bf16 != nullptr ? b.bf16 : ctx.b16.data();
    key.lda = a.rows;
    key.ldb = b.rows;
  }
  Entry& e = ctx.entry(key);
  e.src.set_data_handle(const_cast<void*>(b_data));
  e.weights.set_data_handle(const_cast<void*>(a_data));
  e.dst.set_data_handle(c);
  e.primitive.execute(
      ctx.stream, {{DNNL_ARG_SRC, e.src}, {DNNL_ARG_WEIGHTS, e.weights}, {DNNL_ARG_DST, e.dst}});
  ctx.stream.wait();
}

std::string onednn_version() {
  const dnnl_version_t* v = dnnl_version();
  return std::to_string(v->major) + "." + std::to_string(v->minor) + "." + std::to_string(v->patch);
}

std::string onednn_isa_name() {
  switch (dnnl::get_effective_cpu_isa()) {
    case dnnl::cpu_isa::sse41:
      return "sse41";
    case dnnl::cpu_isa::avx:
      return "avx";
    case dnnl::cpu_isa::avx2:
      return "avx2";
    case dnnl::cpu_isa::avx2_vnni:
      return "avx2_vnni";
    case dnnl::cpu_isa::avx512_mic:
      return "avx512_mic";
    case dnnl::cpu_isa::avx512_mic_4ops:
      return "avx512_mic_4ops";
    case dnnl::cpu_isa::avx512_core:
      return "avx512_core";
    case dnnl::cpu_isa::avx512_core_vnni:
      return "avx512_core_vnni";
    case dnnl::cpu_isa::avx512_core_bf16:
      return "avx512_core_bf16";
    case dnnl::cpu_isa::avx512_core_amx:
      return "avx512_core_amx";
    case dnnl::cpu_isa::all:
      break;
  }
  return "unknown";
}

bool onednn_native_bf16() {
  // The ISA values are nested bit sets: AMX includes AVX512-BF16.
  const auto isa = static_cast<unsigned>(dnnl::get_effective_cpu_isa());
  const auto bf16 = static_cast<unsigned>(dnnl::cpu_isa::avx512_core_bf16);
  return (isa & bf16) == bf16;
}

std::string onednn_impl_info(Precision precision, Index m, Index k, Index n) {
  ThreadContext& ctx = context();
  const Key key{m, n, k, m, k, m, false, false, false, precision};
  return ctx.entry(key).pd.impl_info_str();
}

}  // namespace ogmp::rl
