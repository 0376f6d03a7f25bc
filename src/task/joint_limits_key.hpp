#pragma once
// The `{min, max}` of a joint's position limits, as a catalog module's `position_limits`
// and a task's `robot.joint_limits` give them (radians).

#include "modsynth/model/joint_range.hpp"
#include "yaml_value.hpp"

namespace modsynth::task::detail {

inline model::Range readJointLimits(const YamlValue& v) {
  const auto m = v.map({"min", "max"});
  const double span = model::kJointSpan;
  model::Range r{m.require("min").between(-span, span), m.require("max").between(-span, span)};
  if (!model::leavesRoom(r))
    v.fail("expected max - min > 0.0002 rad (twice the margin the search keeps inside the limits)");
  return r;
}

}  // namespace modsynth::task::detail
