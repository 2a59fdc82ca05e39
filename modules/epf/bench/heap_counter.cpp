// Interposes malloc, free, calloc, realloc and the aligned allocators (glibc's __libc_* do the work)
// and keeps a running total of usable bytes, so peak heap use can be measured without valgrind.
#include "heap_counter.hpp"

#include <atomic>
#include <cerrno>
#include <malloc.h>

extern "C" {
void* __libc_malloc(size_t);
void __libc_free(void*);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
}

namespace {
std::atomic<long long> g_current{0}, g_peak{0};

void* counted(void* p) {
    if (p) {
        const long long now = g_current.fetch_add((long long)malloc_usable_size(p)) + (long long)malloc_usable_size(p);
        long long prev = g_peak.load();
        while (now > prev && !g_peak.compare_exchange_weak(prev, now)) {}
    }
    return p;
}
void uncount(void* p) {
    if (p) g_current.fetch_sub((long long)malloc_usable_size(p));
}
}  // namespace

extern "C" {
void* malloc(size_t n) { return counted(__libc_malloc(n)); }
void free(void* p) {
    uncount(p);
    __libc_free(p);
}
void* calloc(size_t n, size_t s) { return counted(__libc_calloc(n, s)); }
void* realloc(void* p, size_t n) {
    uncount(p);
    return counted(__libc_realloc(p, n));
}
void* memalign(size_t a, size_t n) { return counted(__libc_memalign(a, n)); }
void* aligned_alloc(size_t a, size_t n) { return counted(__libc_memalign(a, n)); }
int posix_memalign(void** out, size_t a, size_t n) {
    void* p = counted(__libc_memalign(a, n));
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}
}

namespace heap_counter {
size_t current() { return (size_t)g_current.load(); }
void resetPeak() { g_peak.store(g_current.load()); }
size_t peak() { return (size_t)g_peak.load(); }
}  // namespace heap_counter
