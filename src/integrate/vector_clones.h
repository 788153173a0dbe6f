// SPDX-License-Identifier: MIT
// The hot kernels are compiled for AVX-512, AVX2 and baseline x86-64 and chosen at run time.
// Their results do not depend on the width (no reassociation, no FMA contraction), so a compiler
// that cannot clone (clang rejects target_clones with flatten, and on templates) builds the
// baseline alone and gives the same bits: scripts/sanitize builds with clang.
#pragma once

#if defined(__clang__)
#define BRDFBAKE_VECTOR_CLONES
#define BRDFBAKE_FLATTENED_VECTOR_CLONES __attribute__((flatten))
#else
#define BRDFBAKE_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#define BRDFBAKE_FLATTENED_VECTOR_CLONES __attribute__((flatten, target_clones("avx512f", "avx2", "default")))
#endif
