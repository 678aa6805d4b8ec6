#pragma once
// Joint orders across simulators. Isaac Lab (PhysX articulations) orders a robot's joints
// breadth-first over its kinematic tree; our robot models, like URDF and MJCF, depth-first in
// file order. A policy trained in one order runs in the other through an explicit permutation.
#include <string>
#include <vector>

namespace ogmp::interop {

// perm[k] = the index in `from` of the joint named to[k], so that value_to[k] =
// value_from[perm[k]]. Throws ogmp::Error naming `what` if a name is repeated in either list or
// missing from one.
std::vector<int> joint_permutation(const std::vector<std::string>& from,
                                   const std::vector<std::string>& to, const std::string& what);

// The joints of a tree given as parent indices (parent[j] = the joint whose child body carries
// joint j, -1 at the root) in depth-first order, re-ordered breadth-first: level by level, and
// within a level in depth-first order (which for a tree is the order a FIFO traversal visits).
std::vector<std::string> breadth_first_order(const std::vector<std::string>& depth_first_names,
                                             const std::vector<int>& parent);

}  // namespace ogmp::interop
