#include "files/temp_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
#include <system_error>

#include "files/output.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// each slot holds a malloc'd copy of a registered path, or null; the handler reads them
std::array<std::atomic<char*>, kMaxTempFiles> g_slots{};
// the child processes that write temporaries (0: free)
constexpr size_t kMaxTempChildren = 16;
std::array<std::atomic<pid_t>, kMaxTempChildren> g_children{};
std::once_flag g_handler_once;

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void removeTempFilesAndReraise(int sig) {
  // no child writes a temporary after this
  for (auto& child : g_children)
    if (const pid_t pid = child.load(); pid > 0) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
  for (auto& slot : g_slots)
    if (char* p = slot.load()) ::unlink(p);
  // the default action, so that the caller sees the signal as the cause of the end
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void installHandler() {
  installTempFileCleanup();
}

}  // namespace

void installTempFileCleanup() {
  for (int sig : kSignals) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring it
    struct sigaction sa {};
    sa.sa_handler = removeTempFilesAndReraise;
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, nullptr);
  }
}

namespace {

int registerPath(const fs::path& path) {
  std::call_once(g_handler_once, installHandler);
  char* copy = ::strdup(path.c_str());
  if (!copy) throw std::bad_alloc();
  for (size_t i = 0; i < g_slots.size(); ++i) {
    char* expected = nullptr;
    if (g_slots[i].compare_exchange_strong(expected, copy)) return int(i);
  }
  std::free(copy);
  throw OutputError(
      fmt::format("{}: more than {} temporary files at once", path.string(), kMaxTempFiles));
}

void unregisterSlot(int slot) {
  if (slot < 0) return;
  std::free(g_slots[slot].exchange(nullptr));
}

}  // namespace

TempPath::TempPath(fs::path path) : path_(std::move(path)), slot_(registerPath(path_)) {}

TempPath::~TempPath() {
  remove();
}

TempPath::TempPath(TempPath&& other) noexcept : path_(std::move(other.path_)), slot_(other.slot_) {
  other.slot_ = -1;
}

TempPath& TempPath::operator=(TempPath&& other) noexcept {
  if (this != &other) {
    remove();
    path_ = std::move(other.path_);
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void TempPath::release() {
  unregisterSlot(slot_);
  slot_ = -1;
}

void TempPath::remove() {
  if (slot_ < 0) return;
  std::error_code ec;
  fs::remove(path_, ec);
  release();
}

int createTempFile(const fs::path& target, TempPath& temp, const std::string& suffix) {
  // a generator per thread, seeded from the system's entropy
  thread_local std::mt19937_64 draw(std::random_device{}() ^ (std::uint64_t(::getpid()) << 32));
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path name = target;
    name += fmt::format(".tmp.{}.{:012x}{}", ::getpid(), draw() & 0xffffffffffffull, suffix);
    TempPath guard(name);  // registered before the file exists: a signal removes it
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      temp = std::move(guard);
      return fd;
    }
    const int err = errno;
    guard.release();  // the name is someone else's file (or none was made): never remove it
    if (err != EEXIST)
      throw OutputError(fmt::format("{}: cannot write ({})", target.string(), std::strerror(err)));
  }
  throw OutputError(
      fmt::format("{}: cannot write (no free temporary name beside it)", target.string()));
}

TempChild::TempChild(pid_t pid) {
  std::call_once(g_handler_once, installHandler);
  for (size_t i = 0; i < g_children.size(); ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) {
      slot_ = int(i);
      return;
    }
  }
  throw OutputError(fmt::format("more than {} child processes at once", kMaxTempChildren));
}

TempChild::~TempChild() {
  if (slot_ >= 0) g_children[size_t(slot_)].store(0);
}

size_t countTempFiles() {
  size_t n = 0;
  for (const auto& slot : g_slots) n += slot.load() != nullptr;
  return n;
}

}  // namespace cpgwalk
