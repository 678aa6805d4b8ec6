#pragma once
// Several runs' training metrics at equal budgets, for `ogmp compare`: at each budget every run
// contributes the row of its metrics.csv nearest to it, averaged with the rows before it over
// `window` iterations, because single iterations are noisy (a few dozen finished episodes
// each). Errors start with "compare:".
#include <string>
#include <vector>

namespace ogmp::report {

struct ComparisonRequest {
  std::vector<std::string> runs;     // run directories, each with a metrics.csv
  std::vector<double> at;            // budgets in `x` units; empty: the last one every run reached
  std::string x;                     // env_steps or iteration
  int window = 0;                    // iterations averaged, ending at the budget's row (>= 1)
  std::vector<std::string> metrics;  // empty: mean_return, mean_length and every episode/* column
};

// One row per budget and run: the budget, the run, the x of its nearest row, the rows averaged
// and one mean per metric ("-" where the run has no such column, "not reached" where the run
// ends before the budget).
struct Comparison {
  std::string markdown;
  std::string csv;
};
Comparison compare_runs(const ComparisonRequest& request);

}  // namespace ogmp::report
