#pragma once
// A whole number as a task file or a flag writes it: digits only, no sign, within
// 0 .. 2^64 - 1 (a parser that wraps "-1" or saturates "2^64" is not used).
#include <cstdint>
#include <optional>
#include <string>

namespace modsynth::task {

/// `text` as an integer 0 .. 2^64 - 1; nullopt when it is empty, holds anything but
/// digits, or is larger.
std::optional<std::uint64_t> parseUnsigned64(const std::string& text);

}  // namespace modsynth::task
