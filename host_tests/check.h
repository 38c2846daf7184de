/* fxr host test harness: one runner, one summary line ("N passed, N failed").
 *
 *   FXR_TEST(name) { ... }      defines and registers a test case
 *   FXR_CHECK(case, cond)       fails the test, printing the case
 *   FXR_CHECK_LE(case, v, max)  measured value v must be <= bound max
 *   FXR_CHECK_GE(case, v, min)
 *   FXR_CHECK_EQ_INT(case, v, want)
 *   FXR_SKIP(why)               the test does not apply to this build's
 *                               configuration (an option the option matrix
 *                               sets): counted, printed "SKIP: test: why"
 *
 * Each failing check prints file:line, the test, the case, the measured value
 * and the bound.  A test passes when none of its checks failed.  Checks that
 * run in loops print at most FXR_MAX_REPORTS lines per test.
 */
#ifndef FXR_CHECK_H
#define FXR_CHECK_H

#include <stdio.h>
#include <stdint.h>

typedef void (*fxr_test_fn)(void);
void fxr_test_register(const char *name, fxr_test_fn fn, const char *file);
void fxr_check_fail(const char *file, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void fxr_test_skip(const char *why);
void fxr_test_skip_bound(const char *why, const char *casename, double v, double max);
/* The data directory of the tests (host_tests/data), for loading files. */
const char *fxr_test_data_dir(void);
/* Deterministic PRNG shared by the tests (xorshift64*): same sequence on every run. */
uint64_t fxr_rand_u64(uint64_t *state);
double fxr_rand_unit(uint64_t *state);                 /* [0, 1) */
double fxr_rand_range(uint64_t *state, double lo, double hi);

#define FXR_TEST(name)                                                      \
    static void name(void);                                                 \
    __attribute__((constructor)) static void name##_register(void)          \
    { fxr_test_register(#name, name, __FILE__); }                           \
    static void name(void)

/* Returns from the test, which then counts as skipped (unless a check
   failed before): say which option makes it not apply, and why. */
#define FXR_SKIP(why) do { fxr_test_skip(why); return; } while (0)

/* A bound that holds for some configurations only: checked where
   `applies`; elsewhere the computation still runs (under the sanitizers)
   and the test counts as skipped, its SKIP line giving `why`, the case,
   the measured value and the bound not applied. */
#define FXR_CHECK_LE_WHEN(applies, why, casename, v, max)                            \
    do { if (applies) FXR_CHECK_LE(casename, v, max);                                \
         else fxr_test_skip_bound((why), (casename), (double)(v), (double)(max)); } while (0)

#define FXR_CHECK(casename, cond)                                           \
    do { if (!(cond)) fxr_check_fail(__FILE__, __LINE__, "%s: condition failed: %s", (casename), #cond); } while (0)

#define FXR_CHECK_LE(casename, v, max)                                      \
    do { double fxr_v_ = (double)(v), fxr_m_ = (double)(max);               \
         if (!(fxr_v_ <= fxr_m_)) fxr_check_fail(__FILE__, __LINE__, "%s: %s = %.9g, bound <= %.9g", (casename), #v, fxr_v_, fxr_m_); } while (0)

#define FXR_CHECK_GE(casename, v, min)                                      \
    do { double fxr_v_ = (double)(v), fxr_m_ = (double)(min);               \
         if (!(fxr_v_ >= fxr_m_)) fxr_check_fail(__FILE__, __LINE__, "%s: %s = %.9g, bound >= %.9g", (casename), #v, fxr_v_, fxr_m_); } while (0)

#define FXR_CHECK_EQ_INT(casename, v, want)                                 \
    do { long long fxr_v_ = (long long)(v), fxr_w_ = (long long)(want);     \
         if (fxr_v_ != fxr_w_) fxr_check_fail(__FILE__, __LINE__, "%s: %s = %lld, expected %lld", (casename), #v, fxr_v_, fxr_w_); } while (0)

#endif
