#pragma once
// How every `ogmp bench` verb prints its figures: a title line, then one row per figure
// (label, value, note), the labels padded to the widest and the values right-aligned, so the
// benchmarks print alike and `ogmp bench all` reads as one report.
#include <string>
#include <vector>

namespace ogmp::bench {

// `value` with `decimals` digits after the point, e.g. fixed(2.345, 2) == "2.35".
std::string fixed(double value, int decimals);

// The parts one after the other (appended, which also keeps GCC 12's -Wrestrict false positive
// on "literal" + std::string&& away).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

class BenchTable {
 public:
  explicit BenchTable(std::string title);
  // One figure: `value` already formatted (fixed() and a unit), `note` after it (a second
  // figure, the target it is held to).
  BenchTable& row(std::string label, std::string value, std::string note = "");
  // A line of its own between the rows (versions, settings), indented like them.
  BenchTable& line(std::string text);
  std::string str() const;
  void print() const;  // str() to stdout

 private:
  struct Row {
    std::string label, value, note;
    bool is_line = false;
  };
  std::string title_;
  std::vector<Row> rows_;
};

}  // namespace ogmp::bench
