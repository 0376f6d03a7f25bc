#include "modsynth/results/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>

#include "modsynth/task/input_error.hpp"

namespace modsynth::results {
namespace fs = std::filesystem;

std::string designUrdfName(int k) { return "design_" + std::to_string(k) + ".urdf"; }
std::string designTrajectoryName(int k) { return "design_" + std::to_string(k) + "_trajectory.csv"; }
std::string designPictureName(int k) { return "design_" + std::to_string(k) + ".svg"; }
std::string designHrdfName(int k) { return "design_" + std::to_string(k) + ".hrdf"; }
std::string designPartsName(int k) { return "design_" + std::to_string(k) + "_parts.txt"; }
std::string designMotionName(int k) { return "design_" + std::to_string(k) + "_motion.csv"; }
std::string designHtmlName(int k) { return "design_" + std::to_string(k) + ".html"; }

bool isResultFileName(const std::string& name) {
  static const std::regex design(R"(design_[0-9]+(\.|_)[A-Za-z0-9_.]+)");
  return name == kResultJson || name == std::string(kResultJson) + ".tmp" || std::regex_match(name, design);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << text;
    f.flush();
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot rename into place");
}

namespace {

// Staging folders are named .<target name>.tmp-<pid>-XXXXXX beside the target.
std::string stagingPrefix(const fs::path& target) {
  return "." + target.filename().string() + ".tmp-";
}

void removeStaleStaging(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = stagingPrefix(target);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) continue;  // still running
    fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

OutputFolder::OutputFolder(std::string target) : target_(std::move(target)) {
  const fs::path t(target_);
  std::error_code ec;
  if (fs::exists(t, ec)) {
    if (!fs::is_directory(t, ec)) throw task::InputError(target_ + ": exists and is not a folder");
    for (const auto& entry : fs::directory_iterator(t, ec)) {
      const std::string name = entry.path().filename().string();
      if (!entry.is_regular_file(ec) || !isResultFileName(name))
        throw task::InputError(target_ + ": holds '" + name +
                               "', which modsynth did not write; choose a new or empty output folder");
    }
  }
  const fs::path parent = t.parent_path().empty() ? fs::path(".") : t.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw task::InputError(target_ + ": cannot create the output folder: " + ec.message());
  removeStaleStaging(t);
  std::string tmpl = (parent / (stagingPrefix(t) + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw task::InputError(target_ + ": cannot create a folder beside it: " + std::strerror(errno));
  staging_ = tmpl;
  const mode_t mask = ::umask(0);  // mkdtemp makes 0700; the result gets the usual mode
  ::umask(mask);
  fs::permissions(staging_, static_cast<fs::perms>(0777 & ~mask), ec);
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string OutputFolder::path(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void OutputFolder::write(const std::string& name, const std::string& text) {
  std::ofstream f(path(name), std::ios::binary);
  if (!f) throw std::runtime_error(path(name) + ": cannot write");
  f << text;
  f.flush();
  if (!f) throw std::runtime_error(path(name) + ": write failed");
}

void OutputFolder::commit() {
  std::error_code ec;
  if (!fs::exists(target_, ec)) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0)
      throw std::runtime_error(target_ + ": cannot move the result into place: " + std::strerror(errno));
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // now holds the old result
  } else {
    // A file system without RENAME_EXCHANGE: two renames, the old folder moved aside first.
    const std::string old = staging_ + ".old";
    if (std::rename(target_.c_str(), old.c_str()) != 0 || std::rename(staging_.c_str(), target_.c_str()) != 0)
      throw std::runtime_error(target_ + ": cannot move the result into place: " + std::strerror(errno));
    fs::remove_all(old, ec);
  }
  committed_ = true;
}

}  // namespace modsynth::results
