// The hot control-loop functions get a second copy built for x86-64-v3 (AVX2, FMA), which the
// dynamic loader picks once on CPUs that have it (GCC function multi-versioning); a Debian build
// otherwise targets the baseline x86-64. Only code inlined into a marked function changes: every
// call it makes goes to the callee's own copy, so no inline function exists in two instruction sets.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(PHRI_NO_MULTIVERSION)
#define PHRI_MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define PHRI_MULTIVERSION
#endif
