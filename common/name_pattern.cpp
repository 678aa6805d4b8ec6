#include "common/name_pattern.hpp"

#include <cctype>

#include "common/error.hpp"

namespace ogmp {

bool NamePattern::Class::contains(unsigned char c) const {
  bool in = false;
  for (const auto& [lo, hi] : ranges) in = in || (c >= lo && c <= hi);
  return in != negated;
}

// Recursive descent over  alternation := sequence ('|' sequence)*,
// sequence := repeat*,  repeat := atom ('*' | '+' | '?')?,
// atom := '(' alternation ')' | '[' class ']' | '.' | '\' char | char.
// Nesting depth is bounded by the pattern's length (kMaxLength).
class NamePattern::Parser {
 public:
  Parser(NamePattern& out, const std::string& text) : out_(out), text_(text) {}

  Fragment parse() {
    Fragment f = alternation();
    if (pos_ < text_.size()) fail("unmatched ')'");  // alternation stops only at ')' or the end
    return f;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("joint pattern \"" + text_ + "\": " + what + " at character " +
                std::to_string(pos_ + 1));
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }

  Fragment epsilon() {
    State s;
    s.kind = Kind::kEpsilon;
    const int i = out_.add(s);
    return {i, {2 * i}};
  }

  Fragment alternation() {
    Fragment left = sequence();
    while (!at_end() && peek() == '|') {
      ++pos_;
      Fragment right = sequence();
      State split;
      split.kind = Kind::kSplit;
      split.out = left.start;
      split.out1 = right.start;
      const int i = out_.add(split);
      left.start = i;
      left.exits.insert(left.exits.end(), right.exits.begin(), right.exits.end());
    }
    return left;
  }

  Fragment sequence() {
    Fragment whole = epsilon();
    while (!at_end() && peek() != '|' && peek() != ')') {
      Fragment next = repeat();
      out_.connect(whole.exits, next.start);
      whole.exits = std::move(next.exits);
    }
    return whole;
  }

  Fragment repeat() {
    Fragment atom_fragment = atom();
    if (at_end()) return atom_fragment;
    const char q = peek();
    if (q != '*' && q != '+' && q != '?') return atom_fragment;
    ++pos_;
    if (!at_end() && (peek() == '*' || peek() == '+' || peek() == '?' || peek() == '{')) {
      fail(std::string("a quantifier after '") + q + "' (nothing to repeat)");
    }
    State split;
    split.kind = Kind::kSplit;
    split.out = atom_fragment.start;
    const int i = out_.add(split);
    switch (q) {
      case '*':  // split -> atom -> split; leave by split's second branch
        out_.connect(atom_fragment.exits, i);
        return {i, {2 * i + 1}};
      case '+':  // atom -> split -> atom | leave
        out_.connect(atom_fragment.exits, i);
        return {atom_fragment.start, {2 * i + 1}};
      default: {  // '?': split -> atom | leave
        std::vector<int> exits = std::move(atom_fragment.exits);
        exits.push_back(2 * i + 1);
        return {i, std::move(exits)};
      }
    }
  }

  Fragment single(State s) {
    const int i = out_.add(s);
    return {i, {2 * i}};
  }

  Fragment atom() {
    const char c = peek();
    switch (c) {
      case '(': {
        ++pos_;
        Fragment inner = alternation();
        if (at_end()) fail("'(' without its ')'");
        ++pos_;  // ')'
        return inner;
      }
      case '[':
        return single(klass());
      case '.': {
        ++pos_;
        State s;
        s.kind = Kind::kAny;
        return single(s);
      }
      case '\\': {
        State s;
        s.kind = Kind::kChar;
        s.c = static_cast<char>(escaped());
        return single(s);
      }
      case '^':
      case '$':
        fail(std::string("'") + c + "' (the whole name must match: no anchors needed)");
      case '*':
      case '+':
      case '?':
        fail(std::string("'") + c + "' with nothing to repeat");
      case '{':
      case '}':
        fail("a repeat count '{n,m}' (not supported: write the repetitions out)");
      case ']':
        fail("']' without its '['");
      default: {
        ++pos_;
        State s;
        s.kind = Kind::kChar;
        s.c = c;
        return single(s);
      }
    }
  }

  // After a backslash: the next character, taken literally. Only punctuation may follow, since
  // in ECMAScript a letter or digit there means something else (a class, a back-reference).
  unsigned char escaped() {
    ++pos_;  // the backslash
    if (at_end()) fail("'\\' with nothing after it");
    const auto c = static_cast<unsigned char>(text_[pos_]);
    if (std::isalnum(c)) fail(std::string("'\\") + char(c) + "' (only punctuation may be escaped)");
    ++pos_;
    return c;
  }
  unsigned char class_member() {
    if (peek() == '\\') return escaped();
    return static_cast<unsigned char>(text_[pos_++]);
  }

  State klass() {
    ++pos_;  // '['
    Class k;
    if (!at_end() && peek() == '^') {
      k.negated = true;
      ++pos_;
    }
    if (!at_end() && peek() == ']') fail("an empty class '[]'");
    while (!at_end() && peek() != ']') {
      const unsigned char lo = class_member();
      unsigned char hi = lo;
      if (pos_ + 1 < text_.size() && peek() == '-' && text_[pos_ + 1] != ']') {
        ++pos_;
        hi = class_member();
        if (hi < lo) fail("a range whose end comes before its start");
      }
      k.ranges.emplace_back(lo, hi);
    }
    if (at_end()) fail("'[' without its ']'");
    ++pos_;  // ']'
    out_.classes_.push_back(std::move(k));
    State s;
    s.kind = Kind::kClass;
    s.klass = static_cast<int>(out_.classes_.size()) - 1;
    return s;
  }

  NamePattern& out_;
  const std::string& text_;
  size_t pos_ = 0;
};

NamePattern::NamePattern(const std::string& pattern) {
  if (pattern.size() > kMaxLength) {
    throw Error("joint pattern of " + std::to_string(pattern.size()) + " characters: at most " +
                std::to_string(kMaxLength));
  }
  Parser parser(*this, pattern);
  Fragment whole = parser.parse();
  State match;
  match.kind = Kind::kMatch;
  connect(whole.exits, add(match));
  start_ = whole.start;
}

int NamePattern::add(State s) {
  states_.push_back(s);
  return static_cast<int>(states_.size()) - 1;
}

void NamePattern::connect(const std::vector<int>& exits, int to) {
  for (int e : exits) (e % 2 == 0 ? states_[size_t(e / 2)].out : states_[size_t(e / 2)].out1) = to;
}

// Adds `s` and every state reachable from it without reading a character; `mark` holds the
// generation that last added each state, so a loop of empty moves ((a*)*) ends.
void NamePattern::add_closure(int s, std::vector<int>& set, std::vector<int>& mark,
                              int generation) const {
  std::vector<int> stack{s};
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (i < 0 || mark[size_t(i)] == generation) continue;
    mark[size_t(i)] = generation;
    const State& st = states_[size_t(i)];
    if (st.kind == Kind::kSplit) {
      stack.push_back(st.out1);
      stack.push_back(st.out);
    } else if (st.kind == Kind::kEpsilon) {
      stack.push_back(st.out);
    } else {
      set.push_back(i);
    }
  }
}

bool NamePattern::matches(const std::string& name) const {
  std::vector<int> mark(states_.size(), -1);
  std::vector<int> current, next;
  int generation = 0;
  add_closure(start_, current, mark, generation);
  for (const char ch : name) {
    ++generation;
    next.clear();
    const auto c = static_cast<unsigned char>(ch);
    for (int i : current) {
      const State& st = states_[size_t(i)];
      const bool step = (st.kind == Kind::kChar && static_cast<unsigned char>(st.c) == c) ||
                        st.kind == Kind::kAny ||
                        (st.kind == Kind::kClass && classes_[size_t(st.klass)].contains(c));
      if (step) add_closure(st.out, next, mark, generation);
    }
    current.swap(next);
    if (current.empty()) return false;
  }
  for (int i : current)
    if (states_[size_t(i)].kind == Kind::kMatch) return true;
  return false;
}

}  // namespace ogmp
