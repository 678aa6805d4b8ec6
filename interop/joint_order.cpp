#include "interop/joint_order.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "common/error.hpp"

namespace ogmp::interop {
namespace {

std::map<std::string, int> index_of(const std::vector<std::string>& names, const std::string& what,
                                    const char* side) {
  std::map<std::string, int> index;
  for (size_t i = 0; i < names.size(); ++i) {
    if (!index.emplace(names[i], static_cast<int>(i)).second) {
      throw Error(what + ": joint '" + names[i] + "' appears twice in the " + side + " order");
    }
  }
  return index;
}

}  // namespace

std::vector<int> joint_permutation(const std::vector<std::string>& from,
                                   const std::vector<std::string>& to, const std::string& what) {
  const auto from_index = index_of(from, what, "source");
  index_of(to, what, "target");
  for (const auto& name : from) {
    if (std::find(to.begin(), to.end(), name) == to.end())
      throw Error(what + ": joint '" + name + "' has no place in the target order");
  }
  std::vector<int> perm;
  for (const auto& name : to) {
    const auto it = from_index.find(name);
    if (it == from_index.end())
      throw Error(what + ": joint '" + name + "' is missing from the source order");
    perm.push_back(it->second);
  }
  return perm;
}

std::vector<std::string> breadth_first_order(const std::vector<std::string>& depth_first_names,
                                             const std::vector<int>& parent) {
  const size_t n = depth_first_names.size();
  if (parent.size() != n)
    throw Error("breadth_first_order: " + std::to_string(parent.size()) + " parents for " +
                std::to_string(n) + " joints");
  std::vector<int> depth(n, 0);
  for (size_t j = 0; j < n; ++j) {
    const int p = parent[j];
    if (p >= static_cast<int>(j))
      throw Error("breadth_first_order: joint '" + depth_first_names[j] +
                  "' comes before its parent");
    depth[j] = p < 0 ? 0 : depth[static_cast<size_t>(p)] + 1;
  }
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return depth[a] < depth[b]; });
  std::vector<std::string> out;
  for (size_t j : order) out.push_back(depth_first_names[j]);
  return out;
}

}  // namespace ogmp::interop
