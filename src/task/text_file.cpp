#include "modsynth/task/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "modsynth/task/input_error.hpp"

namespace modsynth::task {
namespace {

std::string sizeText(std::size_t bytes) {
  return bytes >= (std::size_t(1) << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

// O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked on the open
// descriptor, so what is read is what was checked.
std::string readOpened(int fd, const std::string& path, const std::string& what, std::size_t max_bytes) {
  const Descriptor file{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(path + ": cannot read " + what);
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": cannot open " + what + ": it is a folder");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": cannot open " + what + ": not a regular file");
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    throw InputError(path + ": " + what + " of " + sizeText(static_cast<std::size_t>(st.st_size)) +
                     " is larger than the limit of " + sizeText(max_bytes));
  // One byte beyond the limit is read too: a file that grows while it is read (or one
  // of /proc's, whose size says 0) is refused when it passes the limit.
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (text.size() > max_bytes) throw InputError(path + ": " + what + " is larger than the limit of " + sizeText(max_bytes));
      text.resize(std::min(max_bytes + 1, text.size() + 65536));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read " + what + ": " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

int openOrThrow(const std::string& path, const std::string& what, int extra_flags) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | extra_flags);
  if (fd >= 0) return fd;
  if (errno == ELOOP) throw InputError(path + ": cannot open " + what + ": it is a symbolic link");
  if (errno == EISDIR) throw InputError(path + ": cannot open " + what + ": it is a folder");
  throw InputError(path + ": cannot open " + what);
}

}  // namespace

bool isPlainFileName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

std::string readTextFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  return readOpened(openOrThrow(path, what, 0), path, what, max_bytes);
}

std::string readFolderFile(const std::string& folder, const std::string& name, const std::string& what,
                           std::size_t max_bytes) {
  const std::string path = (std::filesystem::path(folder) / name).string();
  if (!isPlainFileName(name))
    throw InputError(folder + ": the result names a " + what +
                     " outside its folder (a result's files are plain names inside it)");
  return readOpened(openOrThrow(path, what, O_NOFOLLOW), path, what, max_bytes);
}

}  // namespace modsynth::task
