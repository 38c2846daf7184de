/* fxr-insn-count: a QEMU TCG plugin counting guest instructions executed
 * inside marked regions.
 *
 *   -plugin fxr-insn-count.so,begin=0xADDR,end=0xADDR[,out=FILE][,regions=FILE]
 *
 * begin/end are the addresses of two marker functions (from nm; the Thumb
 * bit is ignored).  Every executed instruction adds 1 to a running total
 * (an inline add, exact whatever the translation-block boundaries); when
 * the instruction at `begin` executes the total is noted, and when the one
 * at `end` executes the difference is added to the region count.  A begin
 * while a region is open or an end without one is counted as unbalanced.
 *
 * fn=0xADDR:SIZE (repeatable, up to FN_MAX) also counts, for the function
 * at [ADDR, ADDR+SIZE) (from nm -S), the instructions executed inside it
 * and its calls (executions of its first instruction), inside the regions
 * only: the per-call cost of libgcc helpers such as __aeabi_lmul.
 *
 * regions=FILE also writes every region's own count, one per line in
 * execution order (the firmware closes a region at each band: per-band
 * render costs, docs/firmware.md's two-buffer model).
 *
 * At exit it writes to FILE (default: QEMU's log, stderr):
 *   insns-region=N regions=R insns-total=T unbalanced=U
 *   fn=0xADDR insns=N calls=C          (one line per fn= argument)  Instructions are counted, not
 * cycles; a conditional instruction that does not execute its effect still
 * counts.  The counts are exact and identical run to run: single vCPU, no
 * interrupts, and TCG executes the same guest instruction stream each time.
 * The marker instructions themselves fall on a fixed side of each boundary
 * (QEMU runs a callback before its instruction), so each region also counts
 * its marker function's first instruction: a constant few per region.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <inttypes.h>
#include "qemu_plugin_api.h"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = FXR_QEMU_PLUGIN_VERSION;

static uint64_t total;        /* every executed instruction (inline add) */
static uint64_t region_start, region_sum, regions, unbalanced;
static int open_region;
static uint64_t addr_begin, addr_end;
static const char *out_path, *regions_path;
static uint64_t *region_log;          /* regions=FILE: each region's count */
static size_t region_log_n, region_log_cap;
static int region_log_failed;

#define FN_MAX 32
static struct { uint64_t lo, hi, insns, calls; } fns[FN_MAX];
static int nfns;

static void on_begin(unsigned int vcpu, void *ud)
{
    (void)vcpu; (void)ud;
    if (open_region) { unbalanced++; return; }
    open_region = 1;
    region_start = total;
}

static void on_end(unsigned int vcpu, void *ud)
{
    (void)vcpu; (void)ud;
    if (!open_region) { unbalanced++; return; }
    open_region = 0;
    region_sum += total - region_start;
    regions++;
    if (regions_path && !region_log_failed) {
        if (region_log_n == region_log_cap) {
            size_t cap = region_log_cap ? 2 * region_log_cap : 4096;
            uint64_t *p = realloc(region_log, cap * sizeof *p);
            if (!p) { region_log_failed = 1; return; }
            region_log = p;
            region_log_cap = cap;
        }
        region_log[region_log_n++] = total - region_start;
    }
}

/* Helper instructions count only inside a region, like the region total. */
static void on_fn_insn(unsigned int vcpu, void *ud)
{
    (void)vcpu;
    if (!open_region) return;
    uintptr_t v = (uintptr_t)ud;
    fns[v >> 1].insns++;
    fns[v >> 1].calls += v & 1u;
}

static void on_tb(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t pc = qemu_plugin_insn_vaddr(insn);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &total, 1);
        if (pc == addr_begin)
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_begin, QEMU_PLUGIN_CB_NO_REGS, NULL);
        if (pc == addr_end)
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_end, QEMU_PLUGIN_CB_NO_REGS, NULL);
        for (int k = 0; k < nfns; k++) {
            if (pc < fns[k].lo || pc >= fns[k].hi) continue;
            /* udata: function index * 2 + (1 at its entry instruction). */
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_fn_insn, QEMU_PLUGIN_CB_NO_REGS,
                                                   (void *)(uintptr_t)(k * 2 + (pc == fns[k].lo)));
        }
    }
}

static void on_exit_cb(qemu_plugin_id_t id, void *ud)
{
    (void)id; (void)ud;
    char text[160 * (FN_MAX + 1)];
    int len = snprintf(text, sizeof text, "insns-region=%" PRIu64 " regions=%" PRIu64 " insns-total=%" PRIu64 " unbalanced=%" PRIu64 "\n",
                       region_sum, regions, total, unbalanced + (uint64_t)open_region);
    for (int k = 0; k < nfns && len > 0 && (size_t)len < sizeof text; k++)
        len += snprintf(text + len, sizeof text - (size_t)len, "fn=0x%" PRIx64 " insns=%" PRIu64 " calls=%" PRIu64 "\n",
                        fns[k].lo, fns[k].insns, fns[k].calls);
    if (regions_path) {
        FILE *f = fopen(regions_path, "w");
        if (!f || region_log_failed) {
            fprintf(stderr, "fxr-insn-count: cannot write %s%s\n", regions_path, region_log_failed ? " (out of memory)" : "");
            if (f) { fclose(f); remove(regions_path); }
        } else {
            for (size_t i = 0; i < region_log_n; i++)
                fprintf(f, "%" PRIu64 "\n", region_log[i]);
            fclose(f);
        }
    }
    if (out_path) {
        FILE *f = fopen(out_path, "w");
        if (f) { fputs(text, f); fclose(f); return; }
        fprintf(stderr, "fxr-insn-count: cannot write %s\n", out_path);
    }
    qemu_plugin_outs(text);
}

static int parse_addr_raw(const char *s, uint64_t *out)
{
    char *end;
    unsigned long long v = strtoull(s, &end, 0);
    if (end == s || *end) return 0;
    *out = (uint64_t)v;
    return 1;
}

static int parse_addr(const char *s, uint64_t *out)
{
    char *end;
    unsigned long long v = strtoull(s, &end, 0);
    if (end == s || *end) return 0;
    *out = (uint64_t)v & ~(uint64_t)1;   /* Thumb function addresses have bit 0 set */
    return 1;
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    (void)info;
    int have_b = 0, have_e = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strncmp(a, "begin=", 6)) have_b = parse_addr(a + 6, &addr_begin);
        else if (!strncmp(a, "end=", 4)) have_e = parse_addr(a + 4, &addr_end);
        else if (!strncmp(a, "out=", 4)) out_path = a + 4;
        else if (!strncmp(a, "regions=", 8)) regions_path = a + 8;
        else if (!strncmp(a, "fn=", 3)) {
            char buf[64];
            char *colon;
            uint64_t lo, size;
            if (nfns == FN_MAX) { fprintf(stderr, "fxr-insn-count: more than %d fn= arguments\n", FN_MAX); return -1; }
            snprintf(buf, sizeof buf, "%s", a + 3);
            colon = strchr(buf, ':');
            if (!colon) { fprintf(stderr, "fxr-insn-count: fn= needs ADDR:SIZE, got '%s'\n", a + 3); return -1; }
            *colon = 0;
            if (!parse_addr(buf, &lo) || !parse_addr_raw(colon + 1, &size) || size == 0) {
                fprintf(stderr, "fxr-insn-count: bad fn= value '%s'\n", a + 3);
                return -1;
            }
            fns[nfns].lo = lo;
            fns[nfns].hi = lo + size;
            nfns++;
        }
        else { fprintf(stderr, "fxr-insn-count: unknown argument '%s' (begin=ADDR,end=ADDR[,out=FILE][,regions=FILE][,fn=ADDR:SIZE...])\n", a); return -1; }
    }
    if (!have_b || !have_e || addr_begin == addr_end) {
        fprintf(stderr, "fxr-insn-count: need distinct begin=ADDR and end=ADDR\n");
        return -1;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb);
    qemu_plugin_register_atexit_cb(id, on_exit_cb, NULL);
    return 0;
}
