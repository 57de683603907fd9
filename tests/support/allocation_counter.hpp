// Counts heap allocations while a CountAllocations guard is alive: every
// global operator new and, with glibc outside the sanitizers, every malloc
// (Eigen's dynamic matrices allocate through malloc, not operator new).
// Include in exactly one translation unit of a test program (it replaces the
// global operator new/delete and wraps malloc).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

// malloc is wrapped only where glibc's own entry point can be called and no
// sanitizer owns malloc.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#if defined(__has_feature)
#if !__has_feature(address_sanitizer) && !__has_feature(thread_sanitizer) && !__has_feature(memory_sanitizer)
#define INHAND_TEST_COUNTS_MALLOC 1
#endif
#else
#define INHAND_TEST_COUNTS_MALLOC 1
#endif
#endif
#ifndef INHAND_TEST_COUNTS_MALLOC
#define INHAND_TEST_COUNTS_MALLOC 0
#endif

// The replacements below pair malloc/free by design; g++ cannot see that
// through the replaced operators and warns at every new/delete of this program.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace inhand_test {

inline int g_counting = 0;
inline long g_allocations = 0;

/// While alive, every global operator new (and, with INHAND_TEST_COUNTS_MALLOC,
/// every malloc) increments allocations().
struct CountAllocations {
  CountAllocations() {
    g_allocations = 0;
    ++g_counting;
  }
  ~CountAllocations() { --g_counting; }
  long allocations() const { return g_allocations; }
};

}  // namespace inhand_test

#if INHAND_TEST_COUNTS_MALLOC
extern "C" void* __libc_malloc(std::size_t n) noexcept;
// The program's malloc takes the place of glibc's for every caller; it counts
// and hands the request on, so free() stays glibc's.
extern "C" void* malloc(std::size_t n) noexcept {
  if (inhand_test::g_counting > 0) ++inhand_test::g_allocations;
  return __libc_malloc(n);
}
#endif

void* operator new(std::size_t n) {
  if (!INHAND_TEST_COUNTS_MALLOC && inhand_test::g_counting > 0) ++inhand_test::g_allocations;  // else malloc counts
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
