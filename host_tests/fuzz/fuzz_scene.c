/* libFuzzer target: the scene parser (ports/hosted/scene.c + shapes).
   Any input must give 0 (and a scene that frees cleanly) or 2 with a
   NUL-terminated "FILE:LINE: message"; never a crash, leak, hang or
   out-of-bounds access (ASan + UBSan). */
#include "scene.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fxr_host_scene s;     /* ~300 KB: not on the stack */
    char err[512];
    memset(err, 'x', sizeof err);
    int r = fxr_host_scene_parse(&s, (const char *)data, size, "fuzz.scene", err, sizeof err);
    if (r == 0) {
        fxr_host_scene_free(&s);
    } else if (r != 2 || !memchr(err, '\0', sizeof err) || strncmp(err, "fuzz.scene:", 11) != 0) {
        fprintf(stderr, "fuzz_scene: bad failure: rc %d, message '%.200s'\n", r, err);
        abort();
    }
    return 0;
}
