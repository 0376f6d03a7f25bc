#include "modsynth/batch/summary_log.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace modsynth::batch {

std::string summaryLine(const std::string& task_file, const std::string& folder, const results::Result& r) {
  nlohmann::ordered_json line;
  line["task"] = r.task;
  line["file"] = task_file;
  line["status"] = results::to_string(r.status);
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const auto& d : r.designs) joints.push_back(d.dof);
  line["joints"] = joints;
  line["time_s"] = std::round(r.time_s * 1000.0) / 1000.0;
  line["time_limited"] = r.time_limited;
  line["folder"] = folder;
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void appendSummaryLine(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  const std::string text = line + "\n";
  bool ok = ::flock(fd, LOCK_EX) == 0;
  ok = ok && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const int saved = errno;
  ::flock(fd, LOCK_UN);
  ::close(fd);
  if (!ok) throw std::runtime_error(path + ": cannot append: " + std::strerror(saved));
}

std::set<std::string> summarizedTasks(const std::string& path) {
  std::set<std::string> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    try {
      const auto j = nlohmann::json::parse(line);
      out.insert(j.at("task").get<std::string>());
    } catch (const nlohmann::json::exception&) {
      // a line cut short by a crash of the file system: not a finished task
    }
  }
  return out;
}

}  // namespace modsynth::batch
