/* SPDX-License-Identifier: MIT */
/* The C interface between brdfbake and its oneTBB module, libbrdfbake_tbb.so.
 *
 * Why a module: oneTBB is a C++ library with its own pool and allocator library; a bake that runs
 * on one thread, or whose work is done before a pool would have started (a small table), never
 * needs it, and without it the tool itself links no shared C++ library (its C++ runtime is
 * static: ~1.6M instructions of symbol binding fewer per run). integrate/parallel.cpp dlopen()s
 * the module the first time work is worth running on more than one thread. The body runs on the
 * module's workers but is brdfbake's own code, compiled against brdfbake's runtime: no exception
 * and no C++ object crosses this interface. */
#ifndef BRDFBAKE_PARALLEL_MODULE_ABI_H
#define BRDFBAKE_PARALLEL_MODULE_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped on any change to the struct below; the loader refuses a module of another version. */
#define BRDFBAKE_PARALLEL_MODULE_ABI 1
#define BRDFBAKE_PARALLEL_MODULE_SYMBOL "brdfbake_parallel_module_v1"

typedef struct brdfbake_parallel_module {
  int abi;             /* BRDFBAKE_PARALLEL_MODULE_ABI */
  const char* library; /* "oneTBB 2021.8" */
  /* Calls body(context, k) once for every k in [first, count), each k its own task, on at most
   * max_threads threads (0: oneTBB's own limit), the caller's among them; returns when every call
   * has returned. body must not throw. */
  void (*run)(int first, int count, int max_threads, void (*body)(void* context, int k), void* context);
} brdfbake_parallel_module;

typedef const brdfbake_parallel_module* (*brdfbake_parallel_module_entry)(void);

#ifdef __cplusplus
}
#endif

#endif
