#include "support/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
// Only the thread that counts: the loop under test, not the DDS threads beside it.
thread_local bool t_counting = false;
std::atomic<long> g_allocations{0};

void* CountedAlloc(std::size_t size) {
  if (t_counting) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) {
  return CountedAlloc(size);
}
void* operator new[](std::size_t size) {
  return CountedAlloc(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (t_counting) g_allocations.fetch_add(1);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept {
  return operator new(size, t);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace hgv::test {

CountAllocations::CountAllocations() {
  g_allocations = 0;
  t_counting = true;
}
CountAllocations::~CountAllocations() {
  t_counting = false;
}
long CountAllocations::count() const {
  return g_allocations.load();
}

}  // namespace hgv::test
