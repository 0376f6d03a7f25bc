#pragma once
// Internal: a CoBRA task file (the JSON format of timor-python 1.1.1; docs/COBRA.md) read
// into a task. JSON is YAML, so the one YAML reader gives every error its line and key.
#include <string>

#include <Eigen/Geometry>

#include "modsynth/task/task_reader.hpp"
#include "yaml_value.hpp"

namespace modsynth::task::detail {

/// A 4x4 homogeneous transform of Timor's files: a rotation (orthonormal, det +1) and
/// a translation within Limits::coordinate.
Eigen::Isometry3d readPose(const YamlValue& v);

/// Whether the document is a CoBRA task: a map with a `header` and no `format`.
bool isCobraTask(const YamlValue& root);

/// The task a CoBRA file asks for, solved with `options.catalog`. What modsynth cannot do
/// as asked (a follow goal, a shell-shaped tolerance) is refused with one line; what it
/// does more strictly (a tolerance of intervals, met as the largest ball inside them) is
/// what `modsynth check` prints.
TaskSpec readCobraTask(const YamlValue& root, const std::string& file, const ReadOptions& options);

}  // namespace modsynth::task::detail
