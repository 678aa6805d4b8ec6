#include "app/earlier_defaults.hpp"

#include <array>
#include <string>
#include <string_view>

namespace ogmp::app {
namespace {

struct EarlierDefault {
  std::string_view key, value, why;  // value: a TOML value, as written after `key =`
};

// Keys whose task default changed, with the value runs recorded before the change ran with.
constexpr std::array<EarlierDefault, 4> kEarlierDefaults{{
    {"env.contact_solver", "\"bullet\"",
     "the default became \"ogmp\" after the runs trained on Bullet's solver were recorded "
     "(docs/performance.md)"},
    {"env.single_mode_detach_base_speed", "[0.0, 0.0]",
     "detach's episodes started at rest before the key existed (docs/multi-policy.md)"},
    {"env.damping_below_bound", "false",
     "G1's and H1's damping was cut below the explicit-PD bound after those runs were "
     "recorded (docs/robots.md)"},
    {"env.link_damping", "false",
     "the robot files' body damping (G1's, the reference's) was modelled after those runs were "
     "recorded (docs/robots.md)"},
}};

}  // namespace

void apply_earlier_defaults(const Config& stored, Config& resolved) {
  for (const EarlierDefault& d : kEarlierDefaults) {
    if (stored.has(d.key) || !resolved.has(d.key)) continue;
    resolved.set(std::string(d.key) + "=" + std::string(d.value),
                 "the default before this key's change (" + std::string(d.why) + ")");
  }
}

}  // namespace ogmp::app
