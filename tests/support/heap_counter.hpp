// Counts every heap allocation made through operator new in the test binary
// that links tests/support/heap_counter.cpp (which replaces the global
// operator new/delete). Tests take the difference across the window they
// check; the count is process-wide and thread-safe.
#pragma once

#include <cstdint>

namespace nbvscout::test {

[[nodiscard]] std::uint64_t heap_allocations() noexcept;

}  // namespace nbvscout::test
