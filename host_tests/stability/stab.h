/* Stability suite (the files of host_tests/stability, part of build/fxr-tests, run
 * under ASan+UBSan by `make test`): stiff and extreme inputs, each with the
 * behaviour expected, the value measured against a double-precision
 * reference, and a bound.  Every row is also an FXR_CHECK_LE, so a row out
 * of its bound fails the test.  `make docs-stability` runs the suite with
 * FXR_STABILITY_MD=docs/stability.md and the rows become that page.
 */
#ifndef FXR_STAB_H
#define FXR_STAB_H

#include "check.h"

/* One table row: group (section of the page), case, expected behaviour,
   measured text, the measured number and its bound (pass: value <= bound). */
void stab_row_at(const char *file, int line, const char *group, const char *name, const char *expect,
                 double value, double bound, const char *fmt, ...) __attribute__((format(printf, 8, 9)));
#define stab_row(group, name, expect, value, bound, ...) \
    stab_row_at(__FILE__, __LINE__, (group), (name), (expect), (value), (bound), __VA_ARGS__)

/* Free text placed under a group's heading (formulas, derivations). */
void stab_note(const char *group, const char *text);

#endif
