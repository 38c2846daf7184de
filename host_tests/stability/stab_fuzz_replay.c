/* Fuzz regressions: every input in host_tests/stability/regress/ (crash
   files found by the fuzz targets, named TARGET-what.bin) and every seed
   of fuzz/corpus/{raster,clip2d} is run through the fuzz targets' own
   checking code, compiled here into the unit tests (same checks, abort()
   on a violation, under ASan+UBSan).  A fixed bug stays fixed. */
#include "stab.h"
#include <dirent.h>
#include <stdlib.h>
#include <string.h>

int stab_fuzz_raster_one(const uint8_t *data, size_t size);
int stab_fuzz_clip2d_one(const uint8_t *data, size_t size);

static long replay_dir(const char *dir, const char *prefix, int (*fn)(const uint8_t *, size_t))
{
    DIR *d = opendir(dir);
    long n = 0;
    if (!d) {
        fxr_check_fail(__FILE__, __LINE__, "cannot open %s", dir);
        return 0;
    }
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' || (prefix && strncmp(e->d_name, prefix, strlen(prefix))))
            continue;
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        FILE *f = fopen(path, "rb");
        if (!f)
            continue;
        uint8_t buf[4096];
        size_t len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        fn(buf, len);   /* aborts (fails the run) on a violated check */
        n++;
    }
    closedir(d);
    return n;
}

FXR_TEST(stab_fuzz_regressions)
{
    const char *G = "Fuzz regressions and seeds";
    stab_note(G, "Inputs replayed through the checking code of fuzz/fuzz_raster.c and fuzz/fuzz_clip2d.c\n"
                 "(compiled into build/fxr-tests).  A violated check aborts the test binary.\n\n"
                 "The fuzz targets themselves (libFuzzer, ASan + UBSan; 20 s each in `make test`,\n"
                 "`make fuzz-NAME FUZZ_SECONDS=N` for longer; one rule, host_tests/fuzz_rules.mk):\n"
                 "fuzz-ply (the core's PLY reader and triangulator), fuzz-raster (clip + project +\n"
                 "raster), fuzz-clip2d (the 2D clippers), fuzz-scene (the scene parser) and\n"
                 "fuzz-render, end to end: scene text + PLY bytes through the hosted loader\n"
                 "(scene.c, ply_file.c, mesh_host.c), the bridge (core_bridge.c) and fxr_render into\n"
                 "RGB888, RGB565 and 5-row RGB565 bands with a 3-vertex scratch; it checks the\n"
                 "loader's and the bridge's error contract, one depth buffer for both formats, RGB565\n"
                 "within its rounding bound (5, 3, 5 levels) of RGB888, and bands = full frame.");
    long r1 = replay_dir("host_tests/stability/regress", "raster-", stab_fuzz_raster_one);
    long c1 = replay_dir("host_tests/stability/regress", "clip2d-", stab_fuzz_clip2d_one);
    long r2 = replay_dir("fuzz/corpus/raster", NULL, stab_fuzz_raster_one);
    long c2 = replay_dir("fuzz/corpus/clip2d", NULL, stab_fuzz_clip2d_one);
    stab_row(G, "regression inputs (crashes the fuzzers found, after the fix)", "every check of the target holds",
             (r1 + c1) >= 1 ? 0 : 1, 0, "%ld raster + %ld clip2d inputs replayed", r1, c1);
    stab_row(G, "seed corpora", "every check of the target holds", (r2 >= 5 && c2 >= 9) ? 0 : 1, 0,
             "%ld raster + %ld clip2d seeds replayed", r2, c2);
}
