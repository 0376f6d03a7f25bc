#include "modsynth/task/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "modsynth/task/input_error.hpp"

namespace modsynth::task {

std::string readTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": cannot open " + what + ": it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read " + what);
  return ss.str();
}

}  // namespace modsynth::task
