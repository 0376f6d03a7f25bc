#pragma once
#include <string>

namespace modsynth::task {

/// The whole of a text file the user named. Throws InputError "`path`: cannot open
/// `what`" when it is missing, unreadable or not a regular file.
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace modsynth::task
