#include "round_farm.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>

#include "parallel.hpp"

namespace modsynth::synth {
namespace {

struct Frame {
  RoundKey key;
  std::int32_t ok = 0;
  std::uint64_t size = 0;
};

bool readAll(int fd, void* data, std::size_t n) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r, n -= static_cast<std::size_t>(r);
  }
  return true;
}

// To a socket: a peer that is gone is an error, not a SIGPIPE that would end the process.
bool writeAll(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= static_cast<std::size_t>(w);
  }
  return true;
}

// A worker: rounds in, encoded rounds out, until the parent's end of its socket closes.
// It leaves by _exit: the parent's buffers, files and destructors are the parent's.
[[noreturn]] void serve(int fd, const RoundFarm::Work& work) {
  for (;;) {
    Frame f;
    if (!readAll(fd, &f.key, sizeof f.key)) _exit(0);
    std::string bytes;
    try {
      bytes = work(f.key);
      f.ok = 1;
    } catch (...) {
      bytes.clear();  // the caller runs it again and sees the error itself
    }
    f.size = bytes.size();
    if (!writeAll(fd, &f, sizeof f) || !writeAll(fd, bytes.data(), bytes.size())) _exit(0);
  }
}

}  // namespace

RoundFarm::RoundFarm(int workers, Work work) : work_(std::move(work)) { start(workers); }

RoundFarm::~RoundFarm() {
  for (Worker& w : workers_) retire(w);
}

void RoundFarm::start(int workers) {
  const pid_t parent = getpid();
  for (int i = 0; i < workers; ++i) {
    int ends[2];  // the parent's, the worker's
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) return;
    const pid_t pid = fork();
    if (pid < 0) {
      close(ends[0]), close(ends[1]);
      return;
    }
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(0);
      for (const Worker& w : workers_) close(w.fd);  // the others see their own end close
      close(ends[0]);
      runSeriallyInThisProcess();  // the parent's pool threads are not in this process
      serve(ends[1], work_);
    }
    close(ends[1]);
    workers_.push_back({pid, ends[0], std::nullopt});
  }
}

bool RoundFarm::pending(const RoundKey& key) const {
  if (queued_.count(key)) return true;
  return std::any_of(workers_.begin(), workers_.end(), [&](const Worker& w) { return w.busy && *w.busy == key; });
}

void RoundFarm::expect(const std::vector<RoundKey>& keys, bool first) {
  if (!first) queue_.clear(), queued_.clear();
  std::vector<RoundKey> fresh;
  for (const RoundKey& key : keys)
    if (!done_.count(key) && !pending(key) && queued_.insert(key).second) fresh.push_back(key);
  queue_.insert(queue_.begin(), fresh.begin(), fresh.end());
  dispatch();
}

void RoundFarm::dispatch() {
  for (Worker& w : workers_) {
    while (w.pid > 0 && !w.busy && !queue_.empty()) {
      const RoundKey key = queue_.front();
      queue_.pop_front();
      queued_.erase(key);
      if (!send(w, key)) queue_.push_front(key), queued_.insert(key);
    }
  }
}

bool RoundFarm::send(Worker& w, const RoundKey& key) {
  if (!writeAll(w.fd, &key, sizeof key)) {
    retire(w);
    return false;
  }
  w.busy = key;
  return true;
}

void RoundFarm::receive(Worker& w) {
  Frame f;
  std::string bytes;
  if (!readAll(w.fd, &f, sizeof f) || !(bytes.resize(f.size), readAll(w.fd, bytes.data(), f.size))) {
    retire(w);
    return;
  }
  if (f.ok)
    done_[f.key] = std::move(bytes);
  else
    done_[f.key] = std::nullopt;
  w.busy.reset();
}

void RoundFarm::retire(Worker& w) {
  if (w.pid <= 0) return;
  if (w.busy) done_[*w.busy] = std::nullopt;
  w.busy.reset();
  kill(w.pid, SIGKILL);
  close(w.fd);
  while (waitpid(w.pid, nullptr, 0) < 0 && errno == EINTR) {
  }
  w.pid = -1;
}

std::optional<std::string> RoundFarm::take(const RoundKey& key, const run::Termination& termination,
                                           const std::function<void()>& waiting) {
  // Wanted now: first in line (it is near the front when the race takes its rounds in order).
  if (queued_.erase(key)) queue_.erase(std::find(queue_.begin(), queue_.end(), key));
  if (!done_.count(key) && !pending(key)) queue_.push_front(key), queued_.insert(key);
  for (;;) {
    dispatch();
    if (const auto it = done_.find(key); it != done_.end()) {
      std::optional<std::string> out = std::move(it->second);
      done_.erase(it);
      return out;
    }
    std::vector<pollfd> fds;
    std::vector<Worker*> busy;
    for (Worker& w : workers_)
      if (w.pid > 0 && w.busy) fds.push_back({w.fd, POLLIN, 0}), busy.push_back(&w);
    if (fds.empty()) return std::nullopt;  // every worker is gone
    if (termination.stop()) return std::nullopt;
    const int n = poll(fds.data(), fds.size(), 100);  // the stop is looked at every 0.1 s
    if (n < 0 && errno != EINTR) return std::nullopt;
    if (n == 0 && waiting) waiting();
    for (std::size_t i = 0; n > 0 && i < fds.size(); ++i)
      if (fds[i].revents) receive(*busy[i]);
  }
}

}  // namespace modsynth::synth
