// Counts heap allocations made through the global operator new while a
// CountAllocations guard is alive. Include in exactly one translation unit of a
// test program (it replaces the global operator new/delete).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

// The replacements below pair malloc/free by design; g++ cannot see that
// through the replaced operators and warns at every new/delete of this program.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace inhand_test {

inline int g_counting = 0;
inline long g_allocations = 0;

/// While alive, every global operator new increments allocations().
struct CountAllocations {
  CountAllocations() {
    g_allocations = 0;
    ++g_counting;
  }
  ~CountAllocations() { --g_counting; }
  long allocations() const { return g_allocations; }
};

}  // namespace inhand_test

void* operator new(std::size_t n) {
  if (inhand_test::g_counting > 0) ++inhand_test::g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (inhand_test::g_counting > 0) ++inhand_test::g_allocations;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
