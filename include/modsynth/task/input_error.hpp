#pragma once
#include <stdexcept>
#include <string>

namespace modsynth::task {

/// Bad input: the message is one line, `file:line:col: key.path: what was expected`
/// (line and column 1-based). The CLI prints it and exits 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace modsynth::task
