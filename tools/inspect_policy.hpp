#pragma once
// `ogmp inspect --run DIR | --checkpoint FILE`: what a training checkpoint holds — its task and
// robot, how far it trained, the network's shape, and the spread of its Gaussian actions per
// actuated joint (the std training samples with; with the recipe's zero entropy bonus only the
// policy gradient moves it, so a std that stays at its initial value marks an action the return
// barely depends on, e.g. a joint of low stiffness).
#include <filesystem>
#include <nlohmann/json.hpp>

namespace ogmp::tools {

nlohmann::json policy_summary(const std::filesystem::path& checkpoint);
void print_policy_summary(const nlohmann::json& j);

}  // namespace ogmp::tools
