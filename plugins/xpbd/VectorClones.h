#pragma once
// WEFT_VECTOR_CLONES before a function: compiled for AVX-512, for AVX2 and for the baseline
// processor, the dynamic loader choosing by the processor it runs on (GCC's and Clang's
// target_clones). The same operations on wider vectors, and the same bits: the plugin is
// compiled with -ffp-contract=off (CMakeLists.txt), without which the AVX-512 clone fuses
// multiplies and adds (AVX-512F has the instructions) and rounds differently.
//
// Not under ThreadSanitizer: a clone's resolver runs while the loader relocates the plugin,
// before the sanitizer's calls in it are bound, and jumps to an unrelocated address. There the
// baseline code alone is built, and tested.

#if defined(__SANITIZE_THREAD__)
#define WEFT_VECTOR_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define WEFT_VECTOR_CLONES
#endif
#endif

#ifndef WEFT_VECTOR_CLONES
#define WEFT_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
