#pragma once
// VGYRO_WIDEST_SIMD before a hot function: it is compiled for AVX-512, AVX2 and baseline
// x86-64, and the loader picks the widest the processor has. The build has
// -ffp-contract=off and no -ffast-math, so no version fuses a multiply-add or reorders a
// sum, and all give the same bits. Sanitizer builds compile the baseline only: under
// ThreadSanitizer the loader runs the clones' resolver before the sanitizer's runtime is up
// (and the instrumented resolver crashes), and the checks need one version, not three.

// Clang says so with __has_feature, GCC with __SANITIZE_*__ (clang also refuses flatten on
// target clones, which the clang sanitizer build met).
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define VGYRO_SANITIZED_BUILD 1
#endif
#endif
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define VGYRO_SANITIZED_BUILD 1
#endif

#if defined(__GNUC__) && defined(__x86_64__) && !defined(VGYRO_SANITIZED_BUILD)
#define VGYRO_WIDEST_SIMD __attribute__((target_clones("avx512f", "avx2", "default")))
// With everything the function calls inlined into each version (else the callees would be
// baseline code).
#define VGYRO_WIDEST_SIMD_FLATTENED                                                                \
    __attribute__((target_clones("avx512f", "avx2", "default"), flatten))
#else
#define VGYRO_WIDEST_SIMD
#define VGYRO_WIDEST_SIMD_FLATTENED
#endif
