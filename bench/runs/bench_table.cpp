#include "bench/runs/bench_table.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace ogmp::bench {

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

BenchTable::BenchTable(std::string title) : title_(std::move(title)) {}

BenchTable& BenchTable::row(std::string label, std::string value, std::string note) {
  rows_.push_back({std::move(label), std::move(value), std::move(note), false});
  return *this;
}

BenchTable& BenchTable::line(std::string text) {
  rows_.push_back({std::move(text), "", "", true});
  return *this;
}

std::string BenchTable::str() const {
  size_t label_w = 0, value_w = 0;
  for (const Row& r : rows_) {
    if (r.is_line) continue;
    label_w = std::max(label_w, r.label.size());
    value_w = std::max(value_w, r.value.size());
  }
  std::string out = title_ + "\n";
  for (const Row& r : rows_) {
    if (r.is_line) {
      out += "  " + r.label + "\n";
      continue;
    }
    std::string s = "  " + r.label + std::string(label_w - r.label.size() + 2, ' ') +
                    std::string(value_w - r.value.size(), ' ') + r.value;
    if (!r.note.empty()) s += "   " + r.note;
    out += s + "\n";
  }
  return out;
}

void BenchTable::print() const {
  std::fputs(str().c_str(), stdout);
}

}  // namespace ogmp::bench
