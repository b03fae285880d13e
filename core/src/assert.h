// LODKIT_ASSERT: invariants of the collapse engine, checked in Debug builds and in the library the tests
// link (lodkit_core_checked, LODKIT_ASSERTS=1); compiled out of Release, where they cost nothing. A failed
// assertion prints the condition and where, then aborts: an invariant broken mid-collapse leaves no state
// worth returning (the core has no exceptions).
#pragma once

#ifndef LODKIT_ASSERTS
#define LODKIT_ASSERTS 0
#endif

namespace lodkit::detail {
[[noreturn]] void assertionFailed(const char* condition, const char* file, int line);
}  // namespace lodkit::detail

#if LODKIT_ASSERTS
#define LODKIT_ASSERT(condition) \
  ((condition) ? static_cast<void>(0) : ::lodkit::detail::assertionFailed(#condition, __FILE__, __LINE__))
#else
#define LODKIT_ASSERT(condition) static_cast<void>(0)
#endif
