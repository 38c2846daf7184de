/* The one runner of all host tests.  Usage: fxr-tests [substring...]
   runs the tests whose name or file contains any substring (all if none). */
#include "check.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FXR_MAX_TESTS 1024
#define FXR_MAX_REPORTS 10

static struct { const char *name, *file; fxr_test_fn fn; } tests[FXR_MAX_TESTS];
static int ntests;
static int cur_failures;
static const char *cur_name, *cur_skip;

void fxr_test_register(const char *name, fxr_test_fn fn, const char *file)
{
    if (ntests >= FXR_MAX_TESTS) {
        fprintf(stderr, "fxr-tests: more than %d tests; raise FXR_MAX_TESTS\n", FXR_MAX_TESTS);
        exit(1);
    }
    tests[ntests].name = name;
    tests[ntests].file = file;
    tests[ntests].fn = fn;
    ntests++;
}

void fxr_check_fail(const char *file, int line, const char *fmt, ...)
{
    cur_failures++;
    if (cur_failures > FXR_MAX_REPORTS) {
        if (cur_failures == FXR_MAX_REPORTS + 1)
            printf("  ... (further failures of %s not shown)\n", cur_name);
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    printf("FAIL %s:%d [%s] ", file, line, cur_name);
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
    fflush(stdout);
}

void fxr_test_skip(const char *why)
{
    if (!cur_skip)
        cur_skip = why;
}

void fxr_test_skip_bound(const char *why, const char *casename, double v, double max)
{
    static char msg[512];
    if (cur_skip)
        return;
    snprintf(msg, sizeof msg, "%s; %s = %.6g (the bound <= %.6g not applied)", why, casename, v, max);
    cur_skip = msg;
}

const char *fxr_test_data_dir(void)
{
    const char *d = getenv("FXR_TEST_DATA");
    return d ? d : "host_tests/data";
}

uint64_t fxr_rand_u64(uint64_t *s)
{
    uint64_t x = *s ? *s : 0x9E3779B97F4A7C15ull;
    x ^= x >> 12; x ^= x << 25; x ^= x >> 27;
    *s = x;
    return x * 0x2545F4914F6CDD1Dull;
}

double fxr_rand_unit(uint64_t *s) { return (double)(fxr_rand_u64(s) >> 11) * (1.0 / 9007199254740992.0); }
double fxr_rand_range(uint64_t *s, double lo, double hi) { return lo + (hi - lo) * fxr_rand_unit(s); }

static int selected(int i, int argc, char **argv)
{
    if (argc <= 1)
        return 1;
    for (int a = 1; a < argc; a++)
        if (strstr(tests[i].name, argv[a]) || strstr(tests[i].file, argv[a]))
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    int passed = 0, failed = 0, skipped = 0;
    setvbuf(stdout, NULL, _IOLBF, 0);
    for (int i = 0; i < ntests; i++) {
        if (!selected(i, argc, argv))
            continue;
        cur_name = tests[i].name;
        cur_failures = 0;
        cur_skip = NULL;
        tests[i].fn();
        if (cur_failures) {
            failed++;
            printf("FAILED %s (%s, %d failed checks)\n", tests[i].name, tests[i].file, cur_failures);
        } else if (cur_skip) {
            skipped++;
            printf("SKIP: %s: %s\n", tests[i].name, cur_skip);
        } else {
            passed++;
            if (getenv("FXR_TEST_VERBOSE"))
                printf("ok %s\n", tests[i].name);
        }
    }
    /* skips are counted by scripts/run-tests from the SKIP lines; the last
       line stays "P passed, F failed" */
    if (skipped)
        printf("%d skipped (the SKIP lines above)\n", skipped);
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
