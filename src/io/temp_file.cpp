#include "io/temp_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>

#include "io/output.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// each slot holds a malloc'd copy of a registered path, or null; the handler reads them
std::array<std::atomic<char*>, kMaxTempFiles> g_slots{};
std::once_flag g_handler_once;

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void removeTempFilesAndReraise(int sig) {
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

size_t countTempFiles() {
  size_t n = 0;
  for (const auto& slot : g_slots) n += slot.load() != nullptr;
  return n;
}

}  // namespace cpgwalk
