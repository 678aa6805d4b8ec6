// The table every `ogmp bench` verb prints: labels padded to the widest, values right-aligned,
// notes after them, lines of their own indented like the rows.
#include "bench/runs/bench_table.hpp"

#include <catch2/catch.hpp>

using ogmp::bench::BenchTable;
using ogmp::bench::fixed;

TEST_CASE("fixed() rounds to the digits asked for", "[bench][table]") {
  CHECK(fixed(2.345, 2) == "2.35");
  CHECK(fixed(1234.5, 0) == "1234");  // round half to even, as printf
  CHECK(fixed(-0.5, 1) == "-0.5");
}

TEST_CASE("a bench table aligns its labels and values", "[bench][table]") {
  BenchTable t("title line");
  t.row("a", "1.5", "target >= 1").line("a line of its own").row("longer label", "123.25");
  CHECK(t.str() ==
        "title line\n"
        "  a                1.5   target >= 1\n"
        "  a line of its own\n"
        "  longer label  123.25\n");
}
