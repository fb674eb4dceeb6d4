// Counts every heap allocation of the test program: operator new in all its forms (what the
// standard library uses) and, on glibc, malloc/calloc/realloc (what Eigen's dynamic matrices
// and MuJoCo use). A test takes the difference of AllocationCount() around the code that must
// not allocate.
//
// This header replaces the global allocation functions, so include it in exactly one source
// file of a test program (each tests/<layer>/<file>_test.cc is its own program).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace mm::test {
inline std::atomic<long> g_allocation_count{0};
/// Allocations made by the program so far.
inline long AllocationCount() { return g_allocation_count.load(); }
}  // namespace mm::test

// Under AddressSanitizer (tools/test.sh --sanitize) the allocator belongs to the sanitizer:
// replacing malloc with glibc's would hand ASan memory it never allocated (its free reports
// "attempting free on address which was not malloc()-ed"), and replacing operator new would
// hide new/delete mismatches from it. There the count comes from the sanitizer's own hook,
// which sees every allocation of the process (operator new, malloc, calloc, realloc, in any
// library), so the same differences hold.
#if defined(__SANITIZE_ADDRESS__)
#define MM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MM_TEST_ASAN 1
#endif
#endif

#if defined(MM_TEST_ASAN)
// Declared here: GCC 12 ships no <sanitizer/allocator_interface.h>, though libasan exports it.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace mm::test {
inline void CountAllocationHook(const volatile void*, std::size_t) { ++g_allocation_count; }
inline void IgnoreFreeHook(const volatile void*) {}
/// Installed before main; a counter that silently counts nothing would pass every test.
inline const bool g_allocation_hook_installed = [] {
  if (__sanitizer_install_malloc_and_free_hooks(&CountAllocationHook, &IgnoreFreeHook) == 0)
    std::abort();
  return true;
}();
}  // namespace mm::test
#else  // !MM_TEST_ASAN

// The replacements pair malloc with free; g++ 12 sees the free through the inlined delete and
// calls it a mismatch with operator new.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  ++mm::test::g_allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++mm::test::g_allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++mm::test::g_allocation_count;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  ++mm::test::g_allocation_count;
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#if defined(__GLIBC__)
// glibc lets a program interpose malloc: forward to its implementation and count. (The
// operator new above goes through here too and is then counted twice: only differences of
// the count matter.)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  ++mm::test::g_allocation_count;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++mm::test::g_allocation_count;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++mm::test::g_allocation_count;
  return __libc_realloc(p, size);
}
}
#endif
#endif  // MM_TEST_ASAN
