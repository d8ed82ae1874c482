#pragma once
// Independent jobs on a few threads, with their errors carried to the caller.

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace cpgwalk {

// Runs job(i) for every i in [0, n) on `threads` threads. An exception thrown by a job stops
// the workers from starting new jobs and is rethrown here once every thread has joined (the
// first one, if several threw), instead of ending the program through std::terminate. When
// the system refuses a thread (a limit on processes, no memory), the jobs run on the threads
// that did start, or on the calling thread when none did: the results are the same.
template <class Job>
void runParallel(size_t n, int threads, Job&& job) {
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (size_t i; !failed && (i = next++) < n;) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(size_t(threads > 0 ? threads : 0));
  for (int t = 0; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // fewer threads
    }
  }
  if (pool.empty()) worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace cpgwalk
