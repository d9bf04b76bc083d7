#include "tests/support/heap_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
// The replaced operator new has no object to hang the counter on.
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace nbvscout::test {

std::uint64_t heap_allocations() noexcept { return g_allocations.load(std::memory_order_relaxed); }

}  // namespace nbvscout::test
