// libFuzzer harness: ONNX bytes -> OnnxGraph::parse (the reader and each node's checks) and, for
// a graph that loads with small inputs, one run on zero inputs of the declared shapes. The
// contract: any input gives a graph or an ogmp::Error, never a crash or another exception type.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string_view>

#include "common/error.hpp"
#include "interop/onnx_graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const ogmp::interop::OnnxGraph g = ogmp::interop::OnnxGraph::parse(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.onnx");
    std::map<std::string, ogmp::interop::Tensor> feeds;
    for (const ogmp::interop::ValueInfo& v : g.inputs()) {
      std::vector<int64_t> shape = v.shape;
      int64_t n = 1;
      for (int64_t& d : shape) {
        if (d < 0) d = 1;        // a symbolic dimension: one
        if (d > 4096) return 0;  // large inputs cost time, not coverage
        n *= d;
        if (n > 4096) return 0;
      }
      feeds[v.name] = ogmp::interop::Tensor::zeros(shape);
    }
    (void)g.run(feeds);
  } catch (const ogmp::Error&) {
  }
  return 0;
}
