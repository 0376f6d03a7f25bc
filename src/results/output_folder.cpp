#include "modsynth/results/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "modsynth/task/input_error.hpp"
#include "modsynth/task/text_file.hpp"

namespace modsynth::results {
namespace fs = std::filesystem;

std::string designUrdfName(int k) { return "design_" + std::to_string(k) + ".urdf"; }
std::string designTrajectoryName(int k) { return "design_" + std::to_string(k) + "_trajectory.csv"; }
std::string designPictureName(int k) { return "design_" + std::to_string(k) + ".svg"; }
std::string designHrdfName(int k) { return "design_" + std::to_string(k) + ".hrdf"; }
std::string designCobraName(int k) { return "design_" + std::to_string(k) + ".cobra.json"; }
std::string designPartsName(int k) { return "design_" + std::to_string(k) + "_parts.txt"; }
std::string designMotionName(int k) { return "design_" + std::to_string(k) + "_motion.csv"; }
std::string designHtmlName(int k) { return "design_" + std::to_string(k) + ".html"; }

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

std::string contentHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

constexpr const char* kManifestHeader = "modsynth output folder 1";

std::string fileEntry(const std::string& text) { return std::to_string(text.size()) + " " + contentHash(text); }

// A regular file's text (not through a symbolic link), or nullopt.
std::optional<std::string> readOwnFile(const fs::path& path, std::size_t max_bytes) {
  try {
    return task::readFolderFile(path.parent_path().string(), path.filename().string(), "file", max_bytes);
  } catch (const task::InputError&) {
    return std::nullopt;
  }
}

// name -> "size hash", from a folder's manifest; nullopt when it has none that reads.
std::optional<std::map<std::string, std::string>> readManifest(const fs::path& folder) {
  const auto text = readOwnFile(folder / kManifest, std::size_t(1) << 20);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  std::string line;
  if (!std::getline(in, line) || line != kManifestHeader) return std::nullopt;
  std::map<std::string, std::string> out;
  while (std::getline(in, line)) {
    // "<size> <hash> <name>": the name last, so it may hold spaces.
    const auto a = line.find(' '), b = a == std::string::npos ? a : line.find(' ', a + 1);
    if (b == std::string::npos) return std::nullopt;
    out[line.substr(b + 1)] = line.substr(0, b);
  }
  return out;
}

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

// Removes a folder that held a run's files: the files its manifest lists, then the
// folder if nothing else is left. What is left is kept, under a name the message gives.
void removeReplaced(const fs::path& old_folder, const std::string& target) {
  std::error_code ec;
  if (const auto listed = readManifest(old_folder))
    for (const auto& [name, entry] : *listed)
      if (task::isPlainFileName(name)) fs::remove(old_folder / name, ec);
  fs::remove(old_folder / kManifest, ec);
  if (fs::remove(old_folder, ec)) return;
  const std::string kept = target + ".old-" + std::to_string(::getpid());
  if (std::rename(old_folder.c_str(), kept.c_str()) == 0)
    std::fprintf(stderr, "modsynth: %s: files added during the run are kept in %s\n", target.c_str(), kept.c_str());
}

// The path without a trailing separator; refused when the folder cannot be replaced whole.
std::string placeOf(const std::string& target) {
  if (target.empty()) throw task::InputError("the output folder is empty; name a folder");
  fs::path t = fs::path(target).lexically_normal();
  if (!t.has_filename() && t.has_parent_path() && t != t.root_path()) t = t.parent_path();  // "out/" is "out"
  const std::string last = t.filename().string();
  if (last.empty() || last == "." || last == "..")
    throw task::InputError(target + ": cannot be the output folder (it is replaced whole); name a folder inside it");
  std::error_code ec;
  const fs::path full = fs::weakly_canonical(fs::absolute(t, ec), ec);
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    auto c = cwd.begin();
    bool holds_cwd = true;
    for (auto f = full.begin(); f != full.end(); ++f, ++c)
      if (c == cwd.end() || *c != *f) {
        holds_cwd = false;
        break;
      }
    if (holds_cwd)
      throw task::InputError(target + ": cannot be the output folder: it is or holds the current folder, and is "
                                      "replaced whole; name a folder inside it");
  }
  return t.string();
}

}  // namespace

std::string foreignContent(const std::string& folder) {
  const fs::path f(folder);
  std::error_code ec;
  const auto listed = readManifest(f);
  for (const auto& entry : fs::directory_iterator(f, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == kManifest) continue;
    if (!listed) return "'" + name + "' and no " + kManifest + " (a result of an older modsynth is not replaced either)";
    const auto it = listed->find(name);
    if (it == listed->end() || !entry.is_regular_file(ec) || entry.is_symlink(ec))
      return "'" + name + "', which modsynth did not write";
    const auto text = readOwnFile(entry.path(), task::FileLimits::motion);
    if (!text) {
      if (!fs::exists(fs::symlink_status(entry.path(), ec))) continue;  // removed meanwhile: nothing to keep
      return "'" + name + "', which modsynth did not write";
    }
    if (fileEntry(*text) != it->second) return "'" + name + "', changed since modsynth wrote it";
  }
  if (ec) return "a folder it cannot list (" + ec.message() + ")";
  return "";
}

OutputFolder::OutputFolder(std::string target) : target_(std::move(target)), place_(placeOf(target_)) {
  const fs::path t(place_);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(t, ec);
  if (fs::is_symlink(st)) throw task::InputError(target_ + ": is a symbolic link; give the folder itself");
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw task::InputError(target_ + ": exists and is not a folder");
    if (const std::string why = foreignContent(place_); !why.empty())
      throw task::InputError(target_ + ": holds " + why + "; choose a new or empty output folder");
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

void OutputFolder::writeStaged(const std::string& name, const std::string& text) const {
  std::ofstream f(path(name), std::ios::binary);
  if (!f) throw std::runtime_error(path(name) + ": cannot write");
  f << text;
  f.flush();
  if (!f) throw std::runtime_error(path(name) + ": write failed");
}

void OutputFolder::write(const std::string& name, const std::string& text) {
  writeStaged(name, text);
  manifest_.emplace_back(name, fileEntry(text));
}

void OutputFolder::commit() {
  std::string list = std::string(kManifestHeader) + "\n";
  for (const auto& [name, entry] : manifest_) list += entry + " " + name + "\n";
  writeStaged(kManifest, list);
  // A few attempts: a target that appears between the two steps (another run into the
  // same new folder) is then replaced like any earlier result.
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, place_.c_str(), RENAME_NOREPLACE) == 0) {
      committed_ = true;
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY && errno != EINVAL)
      throw std::runtime_error(target_ + ": cannot move the result into place: " + std::strerror(errno));
    if (const std::string why = foreignContent(place_); !why.empty()) {
      // Something the user put there during the run: theirs stays, the result goes beside it.
      const std::string kept = place_ + ".result-" + std::to_string(::getpid());
      if (std::rename(staging_.c_str(), kept.c_str()) != 0)
        throw std::runtime_error(target_ + ": cannot keep the result beside it: " + std::strerror(errno));
      committed_ = true;
      throw task::InputError(target_ + ": now holds " + why + "; the result is in " + kept + " instead");
    }
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, place_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      removeReplaced(staging_, place_);  // the staging path now holds the old result
      return;
    }
    if (errno == ENOENT) continue;  // the target went away meanwhile: try again
    if (errno != EINVAL)
      throw std::runtime_error(target_ + ": cannot move the result into place: " + std::strerror(errno));
    // A file system without RENAME_EXCHANGE: two renames, the old folder moved aside first.
    const std::string old = staging_ + ".old";
    if (std::rename(place_.c_str(), old.c_str()) != 0 || std::rename(staging_.c_str(), place_.c_str()) != 0)
      throw std::runtime_error(target_ + ": cannot move the result into place: " + std::strerror(errno));
    committed_ = true;
    removeReplaced(old, place_);
    return;
  }
  throw std::runtime_error(target_ + ": cannot move the result into place: it keeps changing");
}

}  // namespace modsynth::results
