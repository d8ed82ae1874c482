#pragma once
// Independent jobs on a few threads, with their errors carried to the caller.

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cpgwalk {

// Runs job(i) for every i in [0, n) on `threads` threads. An exception thrown by a job stops
// the workers from starting new jobs and is rethrown here once every thread has joined (the
// first one, if several threw), instead of ending the program through std::terminate.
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
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace cpgwalk
