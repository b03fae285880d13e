#include "lodkit/parallel.h"

#include <algorithm>
#include <atomic>
#include <vector>

#if !defined(__EMSCRIPTEN__) || defined(__EMSCRIPTEN_PTHREADS__)
#define LODKIT_HAS_THREADS 1
#include <thread>
#else
#define LODKIT_HAS_THREADS 0
#endif

namespace lodkit {

unsigned threadCount(unsigned requested) {
#if LODKIT_HAS_THREADS
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  return requested == 0 ? hardware : std::max(1u, requested);
#else
  (void)requested;
  return 1;
#endif
}

void parallelFor(size_t count, unsigned threads, const std::function<void(size_t)>& body) {
  const size_t workers = std::min<size_t>(threadCount(threads), count);
  if (workers <= 1) {
    for (size_t i = 0; i < count; ++i) body(i);
    return;
  }
#if LODKIT_HAS_THREADS
  // Items are handed out one at a time, so long items do not hold up short ones.
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < count; i = next++) body(i);
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
#endif
}

}  // namespace lodkit
