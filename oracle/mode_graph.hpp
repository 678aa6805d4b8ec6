#pragma once
// The discrete part of a hybrid automaton: modes, their preference ranks and the permitted
// jumps S (paper §III). Ranks may repeat: equal ranks are not penalised by the preference term.
#include <string>
#include <vector>

#include "common/error.hpp"

namespace ogmp::oracle {

class ModeGraph {
 public:
  ModeGraph(std::vector<std::string> names, std::vector<int> ranks)
      : names_(std::move(names)),
        ranks_(std::move(ranks)),
        allowed_(names_.size() * names_.size(), 0) {
    if (names_.size() != ranks_.size() || names_.empty()) {
      throw Error("mode graph: need one rank per mode");
    }
  }

  void permit(int from, int to) { allowed_[index(from, to)] = 1; }
  bool permits(int from, int to) const { return from == to || allowed_[index(from, to)] != 0; }

  int size() const { return static_cast<int>(names_.size()); }
  int rank(int mode) const { return ranks_[static_cast<size_t>(mode)]; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<int>& ranks() const { return ranks_; }

 private:
  size_t index(int from, int to) const {
    return static_cast<size_t>(from) * names_.size() + static_cast<size_t>(to);
  }

  std::vector<std::string> names_;
  std::vector<int> ranks_;
  std::vector<char> allowed_;
};

}  // namespace ogmp::oracle
