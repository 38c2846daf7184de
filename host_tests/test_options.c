/* Guard against documentation naming build options that do not exist.
 *
 * Scanned at run time, relative to the repository root (FXR_ROOT, or the
 * first of ., .., ../.. holding core/include/fxr/config.h): README.md,
 * docs/<name>.md, the top-level Makefile and host_tests/<name>.{c,h,mk}.
 *
 * The rule for "used as a build option" (everything else named FXR_... is a
 * type, function, constant, header guard or environment variable and is
 * ignored):
 *   1. "-D" immediately followed by an FXR_ name, anywhere (a compiler
 *      flag, with or without =value);
 *   2. the first cell of a row of a Markdown table whose header row
 *      contains the word "option" (case-insensitive), when that cell is
 *      exactly FXR_NAME (backticks allowed).
 * An option exists when a header core/include/fxr/<name>.h tests it with
 * #ifndef / #ifdef / defined(...): that is what makes it settable (a name
 * that is only #define'd, such as FXR_Q16_ONE, cannot be set with -D).
 * Excluded: test-harness switches - a name used in a host_tests/ file that a
 * host_tests/ source itself tests (e.g. FXR_SHADE_ERRTAB_MAIN, which turns
 * a test file into a table generator).  README.md and docs/ must name core
 * options only.
 */
#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE
#endif
#include "check.h"
#include <ctype.h>
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_NAMES 256
#define NAME_LEN 64

typedef struct { char name[MAX_NAMES][NAME_LEN]; char where[MAX_NAMES][160]; int n; } names;

static void add_name(names *s, const char *p, size_t len, const char *where)
{
    if (len >= NAME_LEN)
        len = NAME_LEN - 1;
    /* one entry per name, but kept apart for host_tests/ files (where
       harness switches are allowed) and the documentation */
    int ht = strncmp(where, "host_tests/", 11) == 0;
    for (int i = 0; i < s->n; i++)
        if (strlen(s->name[i]) == len && memcmp(s->name[i], p, len) == 0
            && (strncmp(s->where[i], "host_tests/", 11) == 0) == ht)
            return;
    if (s->n >= MAX_NAMES)
        return;
    memcpy(s->name[s->n], p, len);
    s->name[s->n][len] = 0;
    snprintf(s->where[s->n], sizeof s->where[s->n], "%s", where);
    s->n++;
}

static int has_name(const names *s, const char *n)
{
    for (int i = 0; i < s->n; i++)
        if (strcmp(s->name[i], n) == 0)
            return 1;
    return 0;
}

/* Length of an FXR_[A-Z0-9_]+ name at p (0 if none). */
static size_t name_len(const char *p)
{
    if (strncmp(p, "FXR_", 4) != 0)
        return 0;
    size_t n = 4;
    while (isupper((unsigned char)p[n]) || isdigit((unsigned char)p[n]) || p[n] == '_')
        n++;
    return n > 4 ? n : 0;
}

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 4096, len = 0;
    char *buf = malloc(cap);
    size_t r;
    while (buf && (r = fread(buf + len, 1, cap - len - 1, f)) > 0) {
        len += r;
        if (cap - len - 1 == 0) {
            char *nb = realloc(buf, cap * 2);
            if (!nb) { free(buf); buf = NULL; break; }
            buf = nb;
            cap *= 2;
        }
    }
    fclose(f);
    if (buf)
        buf[len] = 0;
    return buf;
}

static int contains_ci(const char *s, size_t n, const char *word)
{
    size_t w = strlen(word);
    for (size_t i = 0; i + w <= n; i++) {
        size_t k = 0;
        while (k < w && tolower((unsigned char)s[i + k]) == word[k])
            k++;
        if (k == w)
            return 1;
    }
    return 0;
}

/* The option names a text uses, by the two rules above. */
static void scan_uses(names *out, const char *text, const char *file)
{
    int option_table = 0, in_table = 0, lineno = 1;
    for (const char *line = text; *line; lineno++) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        char where[160];
        snprintf(where, sizeof where, "%s:%d", file, lineno);
        /* rule 1: -D then an FXR_ name */
        for (size_t i = 0; i + 2 < len; i++)
            if (line[i] == '-' && line[i + 1] == 'D') {
                size_t n = name_len(line + i + 2);
                if (n)
                    add_name(out, line + i + 2, n, where);
            }
        /* rule 2: Markdown option tables */
        const char *p = line;
        while (p < line + len && (*p == ' ' || *p == '\t'))
            p++;
        if (p < line + len && *p == '|') {
            if (!in_table) {                 /* header row */
                in_table = 1;
                option_table = contains_ci(line, len, "option");
            } else if (option_table) {
                const char *c = p + 1, *ce = memchr(c, '|', (size_t)(line + len - c));
                if (!ce) ce = line + len;
                while (c < ce && (*c == ' ' || *c == '`')) c++;
                const char *e = ce;
                while (e > c && (e[-1] == ' ' || e[-1] == '`')) e--;
                size_t n = name_len(c);
                if (n && c + n == e)
                    add_name(out, c, n, where);
            }
        } else {
            in_table = option_table = 0;
        }
        line = end ? end + 1 : line + len;
    }
}

/* The names a header tests with #ifndef / #ifdef / defined(...). */
static void scan_options(names *out, const char *text, const char *file)
{
    for (const char *line = text; *line;) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        const char *p = line;
        while (p < line + len && (*p == ' ' || *p == '\t')) p++;
        if (p < line + len && *p == '#') {
            p++;
            while (p < line + len && (*p == ' ' || *p == '\t')) p++;
            int test = !strncmp(p, "ifndef", 6) || !strncmp(p, "ifdef", 5);
            int cond = !strncmp(p, "if", 2) || !strncmp(p, "elif", 4);
            /* "#ifdef OLD_NAME" whose next line is an #error: a removed or
               renamed option (the build stops), not one that exists */
            if (!strncmp(p, "ifdef", 5) && end) {
                const char *q = end + 1;
                while (*q == ' ' || *q == '\t') q++;
                if (!strncmp(q, "#error", 6) || !strncmp(q, "# error", 7))
                    test = 0;
            }
            for (const char *q = p; q < line + len; q++) {
                size_t n = name_len(q);
                if (!n || (q > line && (isalnum((unsigned char)q[-1]) || q[-1] == '_')))
                    continue;
                /* #ifndef NAME, #ifdef NAME, or defined(NAME) / defined NAME in #if */
                const char *b = q;
                while (b > p && (b[-1] == ' ' || b[-1] == '(')) b--;
                int after_defined = cond && b - p >= 7 && !strncmp(b - 7, "defined", 7);
                if (test || after_defined)
                    add_name(out, q, n, file);
                q += n - 1;
            }
        }
        line = end ? end + 1 : line + len;
    }
}

static const char *repo_root(void)
{
    static char root[512];
    const char *env = getenv("FXR_ROOT");
    const char *cands[] = { env, ".", "..", "../..", "../../.." };
    for (size_t i = 0; i < sizeof cands / sizeof *cands; i++) {
        if (!cands[i])
            continue;
        char p[600];
        snprintf(p, sizeof p, "%s/core/include/fxr/config.h", cands[i]);
        struct stat sb;
        if (stat(p, &sb) == 0) {
            snprintf(root, sizeof root, "%s", cands[i]);
            return root;
        }
    }
    return NULL;
}

static int ends_with(const char *s, const char *suf)
{
    size_t a = strlen(s), b = strlen(suf);
    return a >= b && strcmp(s + a - b, suf) == 0;
}

/* Apply fn to every file of dir whose name ends with one of sufs. */
static int scan_dir(const char *root, const char *dir, const char *const *sufs, int nsuf,
                    void (*fn)(names *, const char *, const char *), names *out)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", root, dir);
    DIR *d = opendir(path);
    if (!d)
        return 0;
    int files = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        int ok = 0;
        for (int i = 0; i < nsuf; i++)
            if (ends_with(e->d_name, sufs[i])) ok = 1;
        if (!ok)
            continue;
        char fp[1400], rel[600];
        snprintf(fp, sizeof fp, "%s/%s", path, e->d_name);
        snprintf(rel, sizeof rel, "%s/%s", dir, e->d_name);
        char *t = read_all(fp);
        if (!t)
            continue;
        fn(out, t, rel);
        free(t);
        files++;
    }
    closedir(d);
    return files;
}

static int scan_file(const char *root, const char *rel, names *out)
{
    char fp[1024];
    snprintf(fp, sizeof fp, "%s/%s", root, rel);
    char *t = read_all(fp);
    if (!t)
        return 0;
    scan_uses(out, t, rel);
    free(t);
    return 1;
}

FXR_TEST(options_scanner_self_test)
{
    /* The rules themselves, on text built at run time (so this file does
       not name a bogus option in a form the real scan would pick up). */
    static names u, o;
    u.n = o.n = 0;
    char doc[512];
    snprintf(doc, sizeof doc,
             "build with make CORE_DEFS=-D%s=8 and -D%s\n"
             "FXR_Q16_ONE is a constant, fxr_mul a function, FXR_MEASURE=1 an env var\n\n"
             "| Option | default |\n|---|---|\n| `%s` | 4 |\n| FXR_TABLE_NOT_FIRST_CELL x | 1 |\n\n"
             "| Macro | meaning |\n|---|---|\n| `%s` | constant |\n",
             "FXR_" "SUBPIXEL_BITS", "FXR_" "BOGUS_FLAG", "FXR_" "TABLE_OPTION", "FXR_" "NOT_AN_OPTION_TABLE");
    scan_uses(&u, doc, "self-test");
    FXR_CHECK_EQ_INT("options found in the sample", u.n, 3);
    FXR_CHECK("-D flag with value", has_name(&u, "FXR_SUBPIXEL_BITS"));
    FXR_CHECK("-D flag without value", has_name(&u, "FXR_BOGUS_FLAG"));
    FXR_CHECK("option table first cell", has_name(&u, "FXR_TABLE_OPTION"));
    FXR_CHECK("non-option table ignored", !has_name(&u, "FXR_NOT_AN_OPTION_TABLE"));
    FXR_CHECK("prose constant ignored", !has_name(&u, "FXR_Q16_ONE"));
    const char *hdr = "#ifndef FXR_A_OPT\n#define FXR_A_OPT 1\n#endif\n#ifdef FXR_B_OPT\n#endif\n"
                      "#if defined(FXR_C_OPT) && FXR_A_OPT > 0\n#endif\n#define FXR_CONST 3\n"
                      "#ifdef FXR_OLD_OPT\n#error \"FXR_OLD_OPT was replaced by FXR_A_OPT\"\n#endif\n";
    scan_options(&o, hdr, "self-test.h");
    FXR_CHECK("#ifndef", has_name(&o, "FXR_A_OPT"));
    FXR_CHECK("#ifdef", has_name(&o, "FXR_B_OPT"));
    FXR_CHECK("defined()", has_name(&o, "FXR_C_OPT"));
    FXR_CHECK("plain #define is not an option", !has_name(&o, "FXR_CONST"));
    FXR_CHECK("#ifdef + #error: a removed option", !has_name(&o, "FXR_OLD_OPT"));
    FXR_CHECK_EQ_INT("options found in the sample header", o.n, 3);
}

FXR_TEST(options_documented_exist)
{
    const char *root = repo_root();
    if (!root) {
        FXR_CHECK("repository root found (set FXR_ROOT)", 0);
        return;
    }
    static names opts, uses;
    opts.n = uses.n = 0;
    const char *hsuf[] = { ".h" };
    int nh = scan_dir(root, "core/include/fxr", hsuf, 1, scan_options, &opts);
    FXR_CHECK_GE("core headers read", nh, 1);
    FXR_CHECK("config.h options seen (FXR_GUARD_BAND)", has_name(&opts, "FXR_GUARD_BAND"));
    int nfiles = scan_file(root, "README.md", &uses) + scan_file(root, "Makefile", &uses);
    const char *dsuf[] = { ".md" };
    nfiles += scan_dir(root, "docs", dsuf, 1, scan_uses, &uses);
    const char *tsuf[] = { ".c", ".h", ".mk", ".txt" };   /* .txt: the option matrix */
    nfiles += scan_dir(root, "host_tests", tsuf, 4, scan_uses, &uses);
    FXR_CHECK_GE("files scanned", nfiles, 2);
    static names harness;
    harness.n = 0;
    const char *csuf[] = { ".c", ".h" };
    scan_dir(root, "host_tests", csuf, 2, scan_options, &harness);
    for (int i = 0; i < uses.n; i++)
        if (!has_name(&opts, uses.name[i])
            && !(strncmp(uses.where[i], "host_tests/", 11) == 0 && has_name(&harness, uses.name[i]))) {
            char c[300];
            snprintf(c, sizeof c, "%s names option %s, which no core/include/fxr header tests", uses.where[i], uses.name[i]);
            FXR_CHECK(c, 0);
        }
    if (getenv("FXR_TEST_VERBOSE"))
        for (int i = 0; i < uses.n; i++)
            printf("  option %s used at %s\n", uses.name[i], uses.where[i]);
}

/* The option matrix (host_tests/option_matrix.txt, make test-options) must
   build every option a core header lets you set, at some value, or name it
   on an "# exempt: FXR_NAME why" line: an option added to the core without
   a matrix line fails here.  (That every name the matrix uses exists is
   options_documented_exist's rule 1: "-D" + name.) */
FXR_TEST(options_all_in_matrix)
{
    const char *root = repo_root();
    if (!root) {
        FXR_CHECK("repository root found (set FXR_ROOT)", 0);
        return;
    }
    static names opts;
    opts.n = 0;
    const char *hsuf[] = { ".h" };
    scan_dir(root, "core/include/fxr", hsuf, 1, scan_options, &opts);
    char path[600];
    snprintf(path, sizeof path, "%s/host_tests/option_matrix.txt", root);
    char *t = read_all(path);
    FXR_CHECK("host_tests/option_matrix.txt read", t != NULL);
    if (!t)
        return;
    int listed = 0;
    for (int i = 0; i < opts.n; i++) {
        char d[NAME_LEN + 4], ex[NAME_LEN + 16];
        size_t nl = strlen(opts.name[i]);
        if (nl > 2 && strcmp(opts.name[i] + nl - 2, "_H") == 0)
            continue;   /* a header guard, not an option */
        snprintf(d, sizeof d, "-D%s=", opts.name[i]);
        snprintf(ex, sizeof ex, "# exempt: %s ", opts.name[i]);
        if (strstr(t, d) || strstr(t, ex)) {
            listed++;
            continue;
        }
        char c[300];
        snprintf(c, sizeof c, "option %s (tested in %s) has no configuration in host_tests/option_matrix.txt "
                 "(add one, or an \"# exempt: %s why\" line)", opts.name[i], opts.where[i], opts.name[i]);
        FXR_CHECK(c, 0);
    }
    FXR_CHECK_GE("options in the matrix", listed, 20);
    free(t);
}
