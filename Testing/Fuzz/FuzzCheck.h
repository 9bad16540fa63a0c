// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   FuzzCheck.h
 * @brief  The invariant check of SOLT's fuzz programs: a violated promise prints what was
 * promised and aborts, which libFuzzer reports as a crash and saves the input for.
 */
#ifndef FuzzCheck_h
#define FuzzCheck_h

#include <cstdio>
#include <cstdlib>

#define SOLT_FUZZ_CHECK(condition, ...)                                                           \
  do                                                                                              \
  {                                                                                               \
    if (!(condition))                                                                             \
    {                                                                                             \
      std::fprintf(stderr, "%s:%d: invariant violated: %s: ", __FILE__, __LINE__, #condition);    \
      std::fprintf(stderr, __VA_ARGS__);                                                          \
      std::fputc('\n', stderr);                                                                   \
      std::abort();                                                                               \
    }                                                                                             \
  } while (false)

#endif
