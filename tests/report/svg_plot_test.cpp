// The SVG writer: one panel per entry, every series named in its legend, text escaped.
#include "report/svg_plot.hpp"

#include <catch2/catch.hpp>

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("a line plot is an SVG with every panel's label and series name, escaped",
          "[report][svg]") {
  const std::string svg = report::line_plot_svg(
      "return <a&b>", "iteration",
      {{"mean return", {{"run one", {1, 2, 3}, {0, 1, 4}}, {"run two", {1, 2}, {1, 1}}}},
       {"length", {{"", {1}, {5}}}}});
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK_THAT(svg, Contains("</svg>"));
  CHECK_THAT(svg, Contains("return &lt;a&amp;b&gt;"));
  CHECK_THAT(svg, Contains("mean return") && Contains("length") && Contains("run one") &&
                      Contains("run two"));
  CHECK(count(svg, "<polyline") == 3);
}

TEST_CASE("a heatmap labels every cell with its value", "[report][svg]") {
  Eigen::MatrixXd m(2, 2);
  m << 0.5, 0.25, 0.0, 0.25;
  const std::string svg = report::heatmap_svg("transitions", {"reach", "kick"}, m);
  CHECK_THAT(svg, Contains("reach") && Contains("kick") && Contains(">0.5000<") &&
                      Contains(">0.2500<") && Contains(">0.0000<"));
}
