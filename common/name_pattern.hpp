#pragma once
// A regular expression over names (joint names in a robot file's actuator groups), matched in
// time linear in the name: a Thompson NFA simulated state set by state set, never backtracking.
// std::regex backtracks: `.**_(shoulder_.*|elbow)_joint`, a fuzzer's mutation of a robot file,
// kept it matching H1's 19 joint names for more than the fuzzer's 10 s limit.
//
// The syntax is the subset of ECMAScript regular expressions the robot files use, with the same
// meaning: literal characters, `.`, classes `[abc]`, `[a-z]`, `[^...]`, groups `( )`,
// alternation `|`, and one postfix `*`, `+` or `?` per atom; `\` before a punctuation character
// takes it literally. The whole name must match (as std::regex_match). Anything else — `{n,m}`,
// anchors, `\` before a letter or digit, a quantifier with nothing to repeat or after another, an
// unbalanced group or class, an empty class, a pattern longer than kMaxLength — is refused with an
// ogmp::Error that says what and where.
#include <string>
#include <vector>

namespace ogmp {

class NamePattern {
 public:
  static constexpr size_t kMaxLength = 1024;

  // Throws ogmp::Error("... at character N ...") on a pattern outside the syntax above.
  explicit NamePattern(const std::string& pattern);

  // Whether `name` matches the whole pattern.
  bool matches(const std::string& name) const;

 private:
  enum class Kind { kChar, kAny, kClass, kSplit, kEpsilon, kMatch };
  struct State {
    Kind kind = Kind::kEpsilon;
    char c = 0;      // kChar
    int klass = -1;  // kClass: index into classes_
    int out = -1;    // next state (kSplit: first branch)
    int out1 = -1;   // kSplit: second branch
  };
  struct Class {
    bool negated = false;
    std::vector<std::pair<unsigned char, unsigned char>> ranges;  // inclusive
    bool contains(unsigned char c) const;
  };
  // A piece of the automaton under construction: its entry state and the exits still to be
  // connected (state index * 2 + 0 for `out`, + 1 for `out1`).
  struct Fragment {
    int start = -1;
    std::vector<int> exits;
  };
  class Parser;

  int add(State s);
  void connect(const std::vector<int>& exits, int to);
  void add_closure(int s, std::vector<int>& set, std::vector<int>& mark, int generation) const;

  std::vector<State> states_;
  std::vector<Class> classes_;
  int start_ = -1;
};

}  // namespace ogmp
