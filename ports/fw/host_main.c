/* Host port of the firmware main: the same main.c and examples, console on
 * stdout, so `build/fw/host/NAME` prints the line every target must match. */
#include <stdio.h>
#include <stdlib.h>
#include "fw.h"

void fxr_fw_write(const char *s, uint32_t n) { fwrite(s, 1, n, stdout); }

void fxr_fw_exit(int code)
{
    fflush(stdout);
    exit(code);
}

int fxr_fw_report(void) { return 0; }

int main(void)
{
    fxr_fw_exit(fxr_fw_main());
}
