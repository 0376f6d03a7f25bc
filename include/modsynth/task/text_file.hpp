#pragma once
#include <cstddef>
#include <string>

namespace modsynth::task {

/// How large a file of each kind may be before it is read (docs/TASK_FORMAT.md, "Size
/// limits"): a parser takes far more memory than its text, so the size is checked first.
struct FileLimits {
  static constexpr std::size_t task = std::size_t(2) << 20;      ///< task file, 2 MiB
  static constexpr std::size_t catalog = std::size_t(2) << 20;   ///< catalog file
  static constexpr std::size_t task_list = std::size_t(16) << 20;
  static constexpr std::size_t result = std::size_t(64) << 20;   ///< result.json
  static constexpr std::size_t urdf = std::size_t(16) << 20;
  static constexpr std::size_t motion = std::size_t(512) << 20;  ///< trajectory and motion CSVs
};

/// The whole of a text file the user named. Throws InputError "`path`: cannot open
/// `what`" when it is missing, unreadable, not a regular file (a FIFO or a device is
/// refused without blocking) or larger than `max_bytes`. Never quotes the file's text.
std::string readTextFile(const std::string& path, const std::string& what, std::size_t max_bytes);

/// Whether `name` is one file name inside a folder: not empty, not `.` or `..`, no `/`.
bool isPlainFileName(const std::string& name);

/// The same for a file a result folder names: `name` must be one plain file name (no
/// folder part, not a symbolic link), so nothing outside `folder` is read.
std::string readFolderFile(const std::string& folder, const std::string& name, const std::string& what,
                           std::size_t max_bytes);

}  // namespace modsynth::task
