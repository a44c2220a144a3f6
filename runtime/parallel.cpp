#include "runtime/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hemuro::runtime {

unsigned default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

void for_each_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& job) {
  if (jobs == 0) jobs = default_jobs();
  const std::size_t threads = std::min<std::size_t>(jobs, count);
  std::atomic<std::size_t> next{0};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard lock{error_mutex};
        if (!first_error) first_error = std::current_exception();
      }
    }
  };
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (first_error) std::rethrow_exception(first_error);
}

} // namespace hemuro::runtime
