// lodkit/parallel.h — work on every core, with results that do not depend on how many there are: callers
// split work into items fixed by the input alone and write each item's result to its own slot;
// parallelFor only decides which thread runs which item. Builds without threads (WebAssembly without
// pthreads) run the items in order on the calling thread. Used by the core (region passes, the two
// directions of the measure), the pipeline (meshes of an asset, levels' measurements) and the C ABI.
#pragma once

#include <cstddef>
#include <functional>

namespace lodkit {

// The threads `requested` means: 0 = every hardware thread, else at most that many; always ≥ 1, and 1
// where the build has no threads.
unsigned threadCount(unsigned requested);

// Runs body(i) once for every i in [0, count), on up to threadCount(threads) threads (the caller's among
// them), and returns when all have run. body must not throw (the core has no exceptions).
void parallelFor(size_t count, unsigned threads, const std::function<void(size_t)>& body);

}  // namespace lodkit
