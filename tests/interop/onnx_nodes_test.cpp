// The ONNX reader on one hand-made graph per supported operator, against outputs computed by
// hand (or, for the gated layers, from ONNX's operator definitions written out in double).
#include <catch2/catch.hpp>
#include <cmath>

#include "interop/onnx_graph.hpp"
#include "tests/interop/onnx_builder.hpp"

using namespace ogmp::interop;
using ogmp::test::OnnxBuilder;

namespace {

Tensor tensor(std::vector<int64_t> shape, std::vector<float> v) {
  Tensor t;
  t.shape = std::move(shape);
  t.values = Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size()));
  return t;
}

std::vector<float> values(const Tensor& t) {
  return {t.values.data(), t.values.data() + t.values.size()};
}

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

}  // namespace

TEST_CASE("Gemm computes A B^T + C (transB 1) and A B + C (transB 0)", "[interop][onnx]") {
  for (int trans_b : {1, 0}) {
    OnnxBuilder b;
    b.input("a", {2, 3}).output("y", {2, 2});
    if (trans_b)
      b.init("B", {2, 3}, {1, 0, -1, 0.5f, 0.5f, 0.5f});
    else
      b.init("B", {3, 2}, {1, 0.5f, 0, 0.5f, -1, 0.5f});
    b.init("C", {2}, {10, 20});
    OnnxBuilder::attr(b.node("Gemm", {"a", "B", "C"}, {"y"}), "transB", int64_t{trans_b});
    const OnnxGraph g = OnnxGraph::parse(b.bytes(), "gemm.onnx");
    const auto out = g.run({{"a", tensor({2, 3}, {1, 2, 3, 4, 5, 6})}});
    CHECK(out.at("y").shape == std::vector<int64_t>{2, 2});
    // Row 0: (1 - 3) + 10, 0.5 (1 + 2 + 3) + 20; row 1: (4 - 6) + 10, 0.5 (4 + 5 + 6) + 20.
    CHECK(values(out.at("y")) == std::vector<float>{8, 23, 8, 27.5f});
  }
}

TEST_CASE("Elu is x for x > 0 and alpha (exp(x) - 1) otherwise", "[interop][onnx]") {
  for (float alpha : {1.0f, 2.0f}) {
    OnnxBuilder b;
    b.input("x", {1, 4}).output("y", {1, 4});
    auto& n = b.node("Elu", {"x"}, {"y"});
    auto* a = n.add_attribute();
    a->set_name("alpha");
    a->set_type(onnx::AttributeProto::FLOAT);
    a->set_f(alpha);
    const auto out =
        OnnxGraph::parse(b.bytes(), "elu.onnx").run({{"x", tensor({1, 4}, {-1, 0, 2, -0.5f})}});
    const auto y = values(out.at("y"));
    CHECK(y[0] == Approx(alpha * (std::exp(-1.0) - 1.0)).epsilon(1e-6));
    CHECK(y[1] == 0.0f);
    CHECK(y[2] == 2.0f);
    CHECK(y[3] == Approx(alpha * (std::exp(-0.5) - 1.0)).epsilon(1e-6));
  }
}

TEST_CASE("Sub and Div broadcast a [1, K] constant over the rows, and Div divides by a graph input",
          "[interop][onnx]") {
  OnnxBuilder b;
  b.input("x", {2, 3})
      .input("d", {2, 3})
      .output("s", {2, 3})
      .output("q", {2, 3})
      .output("r", {2, 3});
  b.init("m", {1, 3}, {1, 2, 3}).init("k", {3}, {2, 4, 0.5f});
  b.node("Sub", {"x", "m"}, {"s"});
  b.node("Div", {"x", "k"}, {"q"});
  b.node("Div", {"x", "d"}, {"r"});
  const auto out = OnnxGraph::parse(b.bytes(), "binary.onnx")
                       .run({{"x", tensor({2, 3}, {2, 4, 6, 8, 10, 12})},
                             {"d", tensor({2, 3}, {2, 2, 2, 4, 4, 3})}});
  CHECK(values(out.at("s")) == std::vector<float>{1, 2, 3, 7, 8, 9});
  CHECK(values(out.at("q")) == std::vector<float>{1, 1, 12, 4, 2.5f, 24});
  CHECK(values(out.at("r")) == std::vector<float>{1, 2, 3, 2, 2.5f, 4});
}

TEST_CASE("an empty axis broadcast against a 1 stays empty (a case fuzz/onnx_fuzz found)",
          "[interop][onnx]") {
  OnnxBuilder b;
  b.input("x", {2, 1}).output("s", {2, 0});
  b.init("m", {1, 0}, {});
  b.node("Sub", {"x", "m"}, {"s"});
  const auto out = OnnxGraph::parse(b.bytes(), "empty.onnx").run({{"x", tensor({2, 1}, {1, 2})}});
  CHECK(out.at("s").shape == std::vector<int64_t>{2, 0});
  CHECK(out.at("s").values.size() == 0);
}

TEST_CASE("Squeeze and Unsqueeze change the shape and keep the values", "[interop][onnx]") {
  OnnxBuilder b;
  b.input("x", {3}).output("u", {1, 3, 1}).output("s", {1, 3});
  OnnxBuilder::attr(b.node("Unsqueeze", {"x"}, {"u"}), "axes", std::vector<int64_t>{0, 2});
  OnnxBuilder::attr(b.node("Squeeze", {"u"}, {"s"}), "axes", std::vector<int64_t>{-1});
  const auto out = OnnxGraph::parse(b.bytes(), "reshape.onnx").run({{"x", tensor({3}, {1, 2, 3})}});
  CHECK(out.at("u").shape == std::vector<int64_t>{1, 3, 1});
  CHECK(out.at("s").shape == std::vector<int64_t>{1, 3});
  CHECK(values(out.at("s")) == std::vector<float>{1, 2, 3});
}

TEST_CASE("LSTM follows ONNX's gate order i, o, f, c over two steps and two sequences",
          "[interop][onnx]") {
  // hidden 1, input 1: each gate has its own weights, so a mix-up of the order shows.
  const double wi = 0.5, wo = -0.3, wf = 0.2, wc = 0.8, ri = 0.1, ro = 0.4, rf = -0.6, rc = 0.25;
  const double bw[4] = {0.1, 0.2, 0.3, 0.4}, br[4] = {0.05, -0.05, 0.1, 0.0};  // i, o, f, c
  OnnxBuilder b;
  b.input("x", {2, 2, 1}).input("h0", {1, 2, 1}).input("c0", {1, 2, 1});
  b.output("y", {2, 1, 2, 1}).output("h", {1, 2, 1}).output("c", {1, 2, 1});
  b.init("W", {1, 4, 1}, {float(wi), float(wo), float(wf), float(wc)});
  b.init("R", {1, 4, 1}, {float(ri), float(ro), float(rf), float(rc)});
  b.init("B", {1, 8}, {0.1f, 0.2f, 0.3f, 0.4f, 0.05f, -0.05f, 0.1f, 0.0f});
  OnnxBuilder::attr(b.node("LSTM", {"x", "W", "R", "B", "", "h0", "c0"}, {"y", "h", "c"}),
                    "hidden_size", int64_t{1});
  const std::vector<float> x{1, 0.5f, -1, 2}, h0{0.2f, -0.4f}, c0{-0.1f, 0.3f};
  const auto out = OnnxGraph::parse(b.bytes(), "lstm.onnx")
                       .run({{"x", tensor({2, 2, 1}, x)},
                             {"h0", tensor({1, 2, 1}, h0)},
                             {"c0", tensor({1, 2, 1}, c0)}});
  REQUIRE(out.at("y").shape == std::vector<int64_t>{2, 1, 2, 1});
  for (int seq = 0; seq < 2; ++seq) {
    double h = h0[seq], c = c0[seq];
    for (int t = 0; t < 2; ++t) {
      const double xt = x[2 * t + seq];
      const double i = sigmoid(wi * xt + ri * h + bw[0] + br[0]);
      const double o = sigmoid(wo * xt + ro * h + bw[1] + br[1]);
      const double f = sigmoid(wf * xt + rf * h + bw[2] + br[2]);
      const double g = std::tanh(wc * xt + rc * h + bw[3] + br[3]);
      c = f * c + i * g;
      h = o * std::tanh(c);
      CHECK(out.at("y").values[2 * t + seq] == Approx(h).epsilon(1e-5));
    }
    CHECK(out.at("h").values[seq] == Approx(h).epsilon(1e-5));
    CHECK(out.at("c").values[seq] == Approx(c).epsilon(1e-5));
  }
}

TEST_CASE("GRU follows ONNX's gate order z, r, h with linear_before_reset", "[interop][onnx]") {
  const double wz = 0.5, wr = -0.3, wh = 0.8, rz = 0.1, rr = 0.4, rh = -0.6;
  const double bw[3] = {0.1, 0.2, 0.3}, br[3] = {0.05, -0.05, 0.1};  // z, r, h
  OnnxBuilder b;
  b.input("x", {2, 1, 1}).input("h0", {1, 1, 1}).output("y", {2, 1, 1, 1}).output("h", {1, 1, 1});
  b.init("W", {1, 3, 1}, {float(wz), float(wr), float(wh)});
  b.init("R", {1, 3, 1}, {float(rz), float(rr), float(rh)});
  b.init("B", {1, 6}, {0.1f, 0.2f, 0.3f, 0.05f, -0.05f, 0.1f});
  auto& n = b.node("GRU", {"x", "W", "R", "B", "", "h0"}, {"y", "h"});
  OnnxBuilder::attr(n, "hidden_size", int64_t{1});
  OnnxBuilder::attr(n, "linear_before_reset", int64_t{1});
  const std::vector<float> x{1, -2};
  const auto out = OnnxGraph::parse(b.bytes(), "gru.onnx")
                       .run({{"x", tensor({2, 1, 1}, x)}, {"h0", tensor({1, 1, 1}, {0.3f})}});
  double h = 0.3;
  for (int t = 0; t < 2; ++t) {
    const double z = sigmoid(wz * x[t] + bw[0] + rz * h + br[0]);
    const double r = sigmoid(wr * x[t] + bw[1] + rr * h + br[1]);
    const double nn = std::tanh(wh * x[t] + bw[2] + r * (rh * h + br[2]));
    h = (1 - z) * nn + z * h;
    CHECK(out.at("y").values[t] == Approx(h).epsilon(1e-5));
  }
  CHECK(out.at("h").values[0] == Approx(h).epsilon(1e-5));
}

TEST_CASE("LSTM without initial state or bias starts from zero", "[interop][onnx]") {
  OnnxBuilder b;
  b.input("x", {1, 1, 1}).output("y", {1, 1, 1, 1});
  b.init("W", {1, 4, 1}, {1, 1, 1, 1}).init("R", {1, 4, 1}, {5, 5, 5, 5});
  OnnxBuilder::attr(b.node("LSTM", {"x", "W", "R"}, {"y"}), "hidden_size", int64_t{1});
  const auto out =
      OnnxGraph::parse(b.bytes(), "lstm0.onnx").run({{"x", tensor({1, 1, 1}, {0.5f})}});
  const double s = sigmoid(0.5),
               c = s * std::tanh(0.5);  // i = o = f = sigmoid(x), g = tanh(x), c0 = h0 = 0
  CHECK(out.at("y").values[0] == Approx(s * std::tanh(c)).epsilon(1e-5));
}
