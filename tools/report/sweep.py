#!/usr/bin/env python3
"""Error against run time of the core's precision/speed options (make report).

For every configuration of SWEEP (below) this
  1. builds libfxr, fxr-render and fxr-report-probe with the configuration's
     -D options into BUILD/CONFIG/ (make BUILD=... CORE_DEFS=...), and the
     shading error program of host_tests/shade.mk;
  2. renders every example scene with `fxr-render --ref osmesa --json`
     (PSNR, max abs error, coverage mismatch, depth delta vs OSMesa);
  3. times fxr_render alone with fxr-report-probe (median of --frames renders
     in one process, with quartiles);
  4. counts instructions of one frame with callgrind on fxr-report-probe
     (which has no OpenImageIO: valgrind dies with SIGILL on OIIO's libhwy),
     per scene, and of the reference scene (examples/spheres.scene) once more
     in RGB565, the firmware's format;
  5. builds the firmware reference image (ports/fw/reference.mk: the
     reference scene baked, one full-frame band, full vertex scratch) with the
     same options for FW_TARGETS (Cortex-M4F, Cortex-M0+) and counts its
     instructions under QEMU with the tools/qemu-plugin counter; its frame CRC
     must equal the x86 RGB565 frame's on every target;
  6. measures the light equation against its double-precision evaluation
     (100k seeded samples, host_tests/test_shade_ref.c) for the configuration;
and writes a Markdown table and a gnuplot PNG with the Pareto fronts.
A configuration the core cannot build (an option value it rejects with
#error) is listed as not available with the compiler's reason.
"""
import argparse, json, os, re, shutil, statistics, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


# ---- the sweep: add a row here to measure a new option ----------------------
#
# Each configuration is (name, {core option: value}, {object keyword: value}):
#   - the core options are -D flags on top of the core's defaults (the
#     defaults are read from core/include/fxr/*.h, see core_defaults());
#   - the object keywords, when given, are set on every `object` line of every
#     scene (e.g. {'shading': 'flat'}); those rows render other frames than the
#     default's, so they are plotted but kept out of the Pareto fronts.
# A row whose options all equal the defaults is dropped (the report says so);
# a value the core rejects (#error) is shown as "not available".  axis() sweeps
# one option with the others at their defaults.

def axis(option, values, fmt):
    return [(fmt % v, {option: v}, None) for v in values]


SWEEP = (
    [('default', {}, None)]
    + axis('FXR_SUBPIXEL_BITS', (2, 4), 'sub%d')
    + axis('FXR_PERSPECTIVE', (0, 8, 1), 'persp%d')
    + [('pow%d%s' % (n, 'lin' if lerp else 'near'), {'FXR_POW_TABLE_SIZE': n, 'FXR_POW_TABLE_LERP': lerp}, None)
       for n in (64, 256, 1024) for lerp in (0, 1)]
    + axis('FXR_RSQRT_NEWTON', (0, 1), 'newton%d')
    + axis('FXR_PERSPECTIVE_MAX_ERROR', (0, 16), 'pmaxerr%d')
    + axis('FXR_TEX_PERSPECTIVE_MAX_ERROR', (1, 32), 'texpersp%d')
    + [('shade-' + sh, {}, {'shading': sh}) for sh in ('flat', 'gouraud', 'phong')]
)

# Firmware targets counted per configuration (ports/cortex-m/build.mk names,
# QEMU machines in scripts/fw-run), and the scene they render.
FW_TARGETS = [('m4f', 'Cortex-M4F'), ('m0plus', 'Cortex-M0+')]
FW_SCENE = 'examples/spheres.scene'


def core_defaults(options):
    """{option: default} from the core's headers (`#ifndef OPT` / `#define
    OPT value`), for the options the sweep touches."""
    found = {}
    hdir = os.path.join(ROOT, 'core', 'include', 'fxr')
    for fn in sorted(os.listdir(hdir)):
        if not fn.endswith('.h'):
            continue
        text = open(os.path.join(hdir, fn)).read()
        for m in re.finditer(r'^#ifndef (FXR_\w+)\s*\n#define \1 ([^\s/]+)', text, re.M):
            found.setdefault(m.group(1), m.group(2))
    out = {}
    for o in options:
        if o not in found:
            sys.exit('report: %s is not an option of core/include/fxr/*.h (no #ifndef/#define pair)' % o)
        try:
            out[o] = int(found[o], 0)
        except ValueError:
            sys.exit('report: the default of %s is not a number: %s' % (o, found[o]))
    return out


def configs(defaults):
    """The SWEEP rows to measure, and the dropped ones (same as the defaults)."""
    keep, dropped, seen = [], [], set()
    for name, opts, scene in SWEEP:
        if name in seen:
            sys.exit('report: configuration %s is listed twice in SWEEP' % name)
        seen.add(name)
        real = {k: v for k, v in opts.items() if defaults.get(k) != v}
        if name != 'default' and not real and not scene:
            dropped.append(name)
            continue
        keep.append((name, real, scene))
    return keep, dropped


def defs_of(opts):
    return ' '.join('-D%s=%d' % (k, v) for k, v in sorted(opts.items()))


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def progress(msg):
    sys.stderr.write('\r\033[K' + msg if sys.stderr.isatty() else msg + '\n')
    sys.stderr.flush()


def first_error(r, fallback):
    err = [l for l in (r.stderr + r.stdout).splitlines() if '#error' in l or 'error:' in l]
    return (err[0] if err else fallback).strip()


def build(build_root, name, opts, defaults, seed_obj=None, jobs=1):
    bdir = os.path.join(build_root, name)
    pow_size = opts.get('FXR_POW_TABLE_SIZE', defaults['FXR_POW_TABLE_SIZE'])
    pow_lerp = opts.get('FXR_POW_TABLE_LERP', defaults['FXR_POW_TABLE_LERP'])
    core_defs = defs_of(opts)
    other = {k: v for k, v in opts.items() if k not in ('FXR_POW_TABLE_SIZE', 'FXR_POW_TABLE_LERP')}
    shade_bin = os.path.join(bdir, 'shade-err', '%d-%d-1' % (pow_size, pow_lerp), 'fxr-shade-err')
    # the OpenImageIO object does not depend on the core's options (it is
    # compiled without CORE_DEFS): reuse the first build's copy, newer than
    # its sources, so make does not spend a C++ compile per configuration
    if seed_obj and os.path.exists(seed_obj):
        dst = os.path.join(bdir, 'hostport', 'ports', 'host', 'image_oiio.o')
        if not os.path.exists(dst):
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            shutil.copy2(seed_obj, dst)
    r = run(['make', '--no-print-directory', '-s', '-j%d' % jobs, 'BUILD=' + bdir, 'CORE_DEFS=' + core_defs,
             os.path.join(bdir, 'fxr-render'), os.path.join(bdir, 'fxr-report-probe')])
    if r.returncode != 0:
        return {'ok': False, 'why': first_error(r, 'build failed')}
    r2 = run(['make', '--no-print-directory', '-s', 'BUILD=' + bdir, 'CORE_DEFS=' + defs_of(other), shade_bin])
    return {'ok': True, 'dir': bdir, 'shade_bin': shade_bin if r2.returncode == 0 else None, 'defs': core_defs}


def fw_build(b, tag, scene_file, jobs=1):
    """The firmware reference image (ports/fw/reference.mk's `reference`) of
    one configuration for FW_TARGETS, rendering scene_file: {'dir', 'elfs'}
    or {'error'}."""
    fwout = os.path.join(b['dir'], 'fw-' + tag)
    elfs = {t: os.path.join(fwout, t, 'reference.elf') for t, _ in FW_TARGETS}
    r = run(['make', '--no-print-directory', '-s', '-j%d' % jobs, 'BUILD=' + b['dir'], 'CORE_DEFS=' + b['defs'],
             'FW_OUT=' + fwout, 'FW_SCENES=reference', 'FW_EXAMPLES=reference', 'FW_SCENE_SCRATCH=full',
             'FW_SCENE_SRC_reference=' + scene_file] + sorted(elfs.values()))
    if r.returncode != 0:
        return {'error': first_error(r, 'firmware build failed')}
    return {'dir': fwout, 'elfs': elfs}


def fw_count(fb, plugin):
    """Instructions per frame of each FW_TARGETS image under QEMU (the
    tools/qemu-plugin counter, fxr_fw_mark_begin .. end: fxr_render without
    the band sink), with the frame's `crc=` of its result line."""
    if 'error' in fb:
        return {'error': fb['error']}
    out = {}
    for t, _ in FW_TARGETS:
        cnt = fb['elfs'][t][:-4] + '.count'
        r = run(['scripts/fw-run', t, fb['elfs'][t], plugin, cnt])
        m = re.search(r'^fxr example=reference frames=(\d+) crc=(0x[0-9a-f]+) ', r.stdout, re.M)
        if r.returncode != 0 or not m or not os.path.exists(cnt):
            last = ((r.stdout + r.stderr).strip().splitlines() or ['no output'])[-1]
            return {'error': '%s: exit status %d (%s)' % (t, r.returncode, last)}
        c = dict(kv.split('=', 1) for kv in open(cnt).read().split() if '=' in kv)
        if c.get('unbalanced') != '0':
            return {'error': '%s: unbalanced region markers' % t}
        out[t] = {'ir': int(c['insns-region']) // int(m.group(1)), 'crc': int(m.group(2), 16)}
    return out


def scene_variants(build_root, scenes, vname, edits):
    """Copies of the scenes with the object keywords of `edits` set on every
    object (appended where missing); mesh and texture image paths made
    absolute so the copies load from anywhere."""
    vdir = os.path.join(build_root, 'scenes-' + vname)
    os.makedirs(vdir, exist_ok=True)
    out = []
    for sc in scenes:
        src = os.path.join(ROOT, sc)
        text = open(src).read()
        base = os.path.dirname(src)
        def absolute(parts, i):
            if len(parts) > i and not os.path.isabs(parts[i]):
                parts[i] = os.path.join(base, parts[i])
        lines = []
        for line in text.splitlines():
            if line.startswith('texture '):
                parts = line.split()
                absolute(parts, 2)
                line = ' '.join(parts)
            if line.startswith('object '):
                parts = line.split()
                if parts[1].endswith('.ply'):
                    absolute(parts, 1)
                for k, v in sorted(edits.items()):
                    if k in parts:
                        parts[parts.index(k) + 1] = v
                    else:
                        parts += [k, v]
                line = ' '.join(parts)
            lines.append(line)
        dst = os.path.join(vdir, os.path.basename(sc))
        with open(dst, 'w') as f:
            f.write('\n'.join(lines) + '\n')
        out.append(dst)
    return out


def callgrind(probe, scene, outfile, extra=()):
    """(instructions of one frame of fxr_render, the probe's JSON) or (None, None)."""
    r = run(['valgrind', '--tool=callgrind', '--toggle-collect=fxr_render', '--callgrind-out-file=' + outfile,
             probe, scene, '--frames', '1'] + list(extra))
    if r.returncode != 0:
        return None, None
    js = None
    for line in r.stdout.splitlines():
        if line.startswith('{'):
            js = json.loads(line)
    for line in open(outfile):
        if line.startswith('totals:') or line.startswith('summary:'):
            return int(line.split()[1]), js
    return None, js


def shade_error(shade_bin):
    if not shade_bin:
        return None
    r = run([shade_bin])
    if r.returncode != 0:
        return None
    # one Markdown row: | size | lookup | range | table max | table mean | light max | ...
    for line in r.stdout.splitlines():
        cols = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cols) >= 6:
            try:
                return {'table_max': float(cols[3].split()[0]), 'light_max': float(cols[5].split()[0])}
            except ValueError:
                continue
    return None


def dominates(p, q):
    """p is at least as good as q in both (cost, error) and better in one."""
    return p[0] <= q[0] and p[1] <= q[1] and (p[0] < q[0] or p[1] < q[1])


def pareto(points):
    """Indices of the points no other point dominates.  Equal points are
    both kept."""
    return [i for i, p in enumerate(points) if not any(dominates(q, p) for j, q in enumerate(points) if j != i)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--build', default='build/report')
    ap.add_argument('--frames', type=int, default=31)
    ap.add_argument('--md', default='docs/error-vs-runtime.md')
    ap.add_argument('--png', default='docs/img/error-vs-runtime.png')
    ap.add_argument('--only', help='comma-separated configuration names: a partial run (to try a new row); '
                                   'the page is not rewritten')
    ap.add_argument('--from-json', help='rewrite the page and plot from a saved results.json (no measuring)')
    a = ap.parse_args()
    if a.from_json:
        d = json.load(open(a.from_json))
        write(a, d['results'], d['scenes'], d['seconds'], d['load'], d['defaults'], d['dropped'])
        return
    for tool, pkg in (('valgrind', 'test'), ('gnuplot', 'test'), ('arm-none-eabi-gcc', 'firmware'),
                      ('qemu-system-arm', 'firmware')):
        if not shutil.which(tool):
            sys.exit('report: %s is not installed (scripts/deps %s)' % (tool, pkg))
    t_start = time.time()
    build_root = os.path.join(ROOT, a.build)
    os.makedirs(build_root, exist_ok=True)
    scenes = sorted('examples/' + f for f in os.listdir(os.path.join(ROOT, 'examples')) if f.endswith('.scene'))
    if FW_SCENE not in scenes:
        sys.exit('report: the firmware reference scene %s is not among the example scenes' % FW_SCENE)
    defaults = core_defaults(sorted({k for _, o, _ in SWEEP for k in o} | {'FXR_POW_TABLE_SIZE', 'FXR_POW_TABLE_LERP'}))
    cfgs, dropped = configs(defaults)
    if a.only:
        want = a.only.split(',')
        unknown = [n for n in want if n not in [c[0] for c in cfgs]]
        if unknown:
            sys.exit('report: --only: no configuration %s (%s)' % (', '.join(unknown), ', '.join(c[0] for c in cfgs)))
        cfgs = [c for c in cfgs if c[0] in want or c[0] == 'default']
    # one build per distinct set of options (scene-edit rows share one)
    build_of = {}
    for n, o, sc in cfgs:
        build_of.setdefault(defs_of(o), n)
    bname = {n: build_of[defs_of(o)] for n, o, sc in cfgs}
    opts_of = {n: o for n, o, sc in cfgs}
    names = list(build_of.values())
    jobs = os.cpu_count() or 2
    # 1. host builds (the first alone and parallel, then two at a time)
    builds = {'default': build(build_root, 'default', {}, defaults, None, jobs)}
    if not builds['default']['ok']:
        sys.exit('report: the default configuration does not build: ' + builds['default']['why'])
    seed = os.path.join(build_root, 'default', 'hostport', 'ports', 'host', 'image_oiio.o')
    progress('report: built 1/%d configurations (default) %.0f s' % (len(names), time.time() - t_start))
    rest = [n for n in names if n != 'default']
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        futs = {n: ex.submit(build, build_root, n, opts_of[n], defaults, seed) for n in rest}
        for k, n in enumerate(rest):
            builds[n] = futs[n].result()
            progress('report: built %d/%d configurations (%s%s) %.0f s' % (
                k + 2, len(names), n, '' if builds[n]['ok'] else ': not available', time.time() - t_start))
    variants = {n: scene_variants(build_root, scenes, n, sc) for n, o, sc in cfgs if sc}
    # 2. firmware images (after the host builds: same build trees), two at a time
    plugin = os.path.join(build_root, 'default', 'fw-asis', 'fxr-insn-count.so')
    r = run(['make', '--no-print-directory', '-s', 'BUILD=' + builds['default']['dir'],
             'FW_OUT=' + os.path.dirname(plugin), plugin])
    if r.returncode != 0:
        sys.exit('report: the QEMU plugin does not build: ' + first_error(r, r.stderr.strip()))
    fw_scene_of = {n: (os.path.join(build_root, 'scenes-' + n, os.path.basename(FW_SCENE)) if sc else FW_SCENE)
                   for n, o, sc in cfgs}
    fwb = {}
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        futs = {n: ex.submit(fw_build, builds[bname[n]], n if sc else 'asis', fw_scene_of[n])
                for n, o, sc in cfgs if builds[bname[n]]['ok']}
        for k, n in enumerate(futs):
            fwb[n] = futs[n].result()
            progress('report: firmware %d/%d (%s%s) %.0f s' % (
                k + 1, len(futs), n, ': ' + fwb[n]['error'] if 'error' in fwb[n] else '', time.time() - t_start))
    # 3. measurements
    results = []
    total = sum(len(scenes) for n, o, sc in cfgs if builds[bname[n]]['ok'])
    step = 0
    for name, opts, sc in cfgs:
        b = builds[bname[name]]
        row = {'name': name, 'opts': opts, 'scene_edits': sc, 'ok': b['ok'], 'why': b.get('why', '')}
        results.append(row)
        if not b['ok']:
            continue
        scs = variants[name] if sc else [os.path.join(ROOT, s) for s in scenes]
        probe = os.path.join(b['dir'], 'fxr-report-probe')
        per = []
        cg_jobs = []
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as ex:
            for sc_path in scs:
                out = os.path.join(b['dir'], 'callgrind.%s.%s.out' % (name, os.path.basename(sc_path)))
                cg_jobs.append(ex.submit(callgrind, probe, sc_path, out))
            ref_sc = fw_scene_of[name] if sc else os.path.join(ROOT, FW_SCENE)
            ref_job = ex.submit(callgrind, probe, ref_sc, os.path.join(b['dir'], 'callgrind.%s.ref565.out' % name),
                                ['--rgb565'])
            for k, sc_path in enumerate(scs):
                step += 1
                progress('report: [%d/%d] %s: %s  %.0f s' % (step, total, name, os.path.basename(sc_path),
                                                           time.time() - t_start))
                r = run([os.path.join(b['dir'], 'fxr-render'), sc_path, '--ref', 'osmesa', '--json'])
                if r.returncode != 0:
                    per.append({'scene': sc_path, 'error': (r.stderr.strip().splitlines() or ['?'])[-1]})
                    continue
                e = json.loads(r.stdout)
                t = run([probe, sc_path, '--frames', str(a.frames)])
                tm = json.loads(t.stdout) if t.returncode == 0 else {}
                per.append({'scene': sc_path, 'err': e, 'time': tm})
            for k, f in enumerate(cg_jobs):
                if 'err' in per[k]:
                    per[k]['ir'] = f.result()[0]
            ir565, js565 = ref_job.result()
        row['scenes'] = per
        row['shade'] = shade_error(b.get('shade_bin'))
        # the reference scene on x86 (RGB565, one full-frame band, full
        # scratch) and on the MCUs: the frame CRC must be the same everywhere
        fw = fw_count(fwb.get(name, {'error': 'not built'}), plugin)
        if 'error' not in fw:
            crcs = {t: fw[t]['crc'] for t, _ in FW_TARGETS}
            crcs['x86'] = int(js565['crc'], 16) if js565 else None
            if len(set(crcs.values())) != 1:
                fw = {'error': 'frame CRCs differ: ' + ', '.join(
                    '%s %s' % (k, '%08x' % v if v is not None else 'none') for k, v in sorted(crcs.items()))}
        row['fw'] = fw
        row['ref565'] = ir565
    progress('report: measured in %.0f s\n' % (time.time() - t_start))
    load = os.getloadavg()[0]
    seconds = time.time() - t_start
    with open(os.path.join(build_root, 'results.json'), 'w') as f:
        json.dump({'results': results, 'scenes': scenes, 'seconds': seconds, 'load': load, 'defaults': defaults,
                   'dropped': dropped}, f)
    if a.only:
        sys.stderr.write('report: --only run: %s not rewritten (results in %s)\n' % (
            a.md, os.path.join(build_root, 'results.json')))
        for r in results:
            sys.stderr.write('  %s\n' % json.dumps({k: r.get(k) for k in ('name', 'ok', 'why', 'fw', 'ref565')}))
        return
    write(a, results, scenes, seconds, load, defaults, dropped)


def agg(row):
    ok = [s for s in row['scenes'] if 'err' in s]
    if len(ok) != len(row['scenes']) or not ok:
        return None
    e = [s['err'] for s in ok]
    irs = [s.get('ir') for s in ok]
    ref = [s['err'] for s in ok if os.path.basename(s['scene']) == os.path.basename(FW_SCENE)]
    fw = row.get('fw') or {}
    return {
        'psnr_mean': statistics.mean(x['psnr_db'] for x in e),
        'psnr_min': min(x['psnr_db'] for x in e),
        'rmse_mean': statistics.mean(x['rmse'] for x in e),
        'max_abs': max(x['max_abs'] for x in e),
        'cov_px': sum(x['coverage_mismatch_px'] for x in e),
        'cov_pct': statistics.mean(x['coverage_mismatch_pct'] for x in e),
        'depth_max': max(x['depth_max_lsb'] for x in e if x['depth_compared']),
        'depth_mean': statistics.mean(x['depth_mean_lsb'] for x in e if x['depth_compared']),
        'ms': sum(s['time']['median_ms'] for s in ok),
        'q1': sum(s['time']['q1_ms'] for s in ok),
        'q3': sum(s['time']['q3_ms'] for s in ok),
        'ir': sum(irs) if all(i is not None for i in irs) else None,
        'ref_rmse': ref[0]['rmse'] if ref else None,
        'ref565': row.get('ref565'),
        'fw': {t: fw[t]['ir'] for t, _ in FW_TARGETS} if fw and 'error' not in fw else None,
    }


def fronts(rows):
    """One Pareto front per cost: x86 over all scenes against the mean RMSE,
    and each firmware target on the reference scene against that scene's
    RMSE.  Only compile-option rows take part (scene-edit rows render other
    frames); rows without the measurement are left out and named."""
    opt = [r for r in rows if r['agg'] and not r['scene_edits']]
    spec = [('x86', 'x86-64, all example scenes (RGB888)', lambda g: g['ir'], lambda g: g['rmse_mean'])]
    for t, label in FW_TARGETS:
        spec.append((t, '%s, %s (RGB565)' % (label, os.path.basename(FW_SCENE)),
                     (lambda t: lambda g: g['fw'][t] if g['fw'] else None)(t), lambda g: g['ref_rmse']))
    out = []
    for key, label, cost, err in spec:
        have = [r for r in opt if cost(r['agg']) is not None and err(r['agg']) is not None]
        pts = [(cost(r['agg']), err(r['agg'])) for r in have]
        out.append({'key': key, 'label': label, 'rows': have, 'missing': [r['name'] for r in opt if r not in have],
                    'front': set(have[i]['name'] for i in pareto(pts)), 'cost': cost, 'err': err})
    return out


NICE = [v * 10 ** e for e in range(-3, 3) for v in (1, 1.5, 2, 3, 4, 5, 6, 7, 8)]

PLOT = '''set title "%(label)s"
set yrange [%(ylo)g:%(yhi)g]
set ytics (%(ytics)s)
set xlabel "instructions per frame%(set)s (millions)"
set ylabel "RMSE vs OSMesa (8-bit levels, %(what)s; log scale)"
plot "%(dat)s" using 2:($5 == 0 ? $3 : NaN) with points pt 7 ps 1.2 lc rgb "#4060a0" title "compile options", \\
     "%(dat)s" using 2:($5 == 1 ? $3 : NaN) with points pt 9 ps 1.5 lc rgb "#a040a0" title "scene edits (other frames)", \\
     "%(fdat)s" using 1:2 with linespoints lw 2 pt 6 ps 2 lc rgb "#d04020" title "Pareto front", \\
     "%(dat)s" using 2:3:1 with labels offset 0.8,0.6 left font ",7" notitle, \\
     "%(dat)s" using (strcol(1) eq "default" ? $2 : NaN):3 with points pt 5 ps 2 lc rgb "#20a040" title "default"
'''


def write(a, results, scenes, seconds, load, defaults, dropped):
    rows = [r for r in results if r['ok']]
    for r in rows:
        r['agg'] = agg(r)
    F = fronts(rows)
    os.makedirs(os.path.dirname(os.path.join(ROOT, a.png)), exist_ok=True)
    plots = []
    for f in F:
        dat = os.path.join(ROOT, a.build, 'points-%s.dat' % f['key'])
        fdat = os.path.join(ROOT, a.build, 'front-%s.dat' % f['key'])
        pts = [r for r in rows if r['agg'] and f['cost'](r['agg']) is not None and f['err'](r['agg']) is not None]
        with open(dat, 'w') as fp:
            for r in pts:
                fp.write('%s %.6g %.6g %d %d\n' % (r['name'], f['cost'](r['agg']) / 1e6, f['err'](r['agg']),
                                                 1 if r['name'] in f['front'] else 0, 1 if r['scene_edits'] else 0))
        with open(fdat, 'w') as fp:
            for r in sorted((r for r in f['rows'] if r['name'] in f['front']), key=lambda r: f['cost'](r['agg'])):
                fp.write('%.6g %.6g\n' % (f['cost'](r['agg']) / 1e6, f['err'](r['agg'])))
        ys = [f['err'](r['agg']) for r in pts if f['err'](r['agg']) > 0] or [1]
        ylo, yhi = min(ys) / 1.25, max(ys) * 1.25
        tics = [v for v in NICE if ylo <= v <= yhi] or [round(min(ys), 3)]
        plots.append(PLOT % {'ylo': ylo, 'yhi': yhi, 'ytics': ', '.join('"%g" %g' % (v, v) for v in tics),
                             'label': f['label'], 'set': ' set' if f['key'] == 'x86' else '',
                             'what': 'mean over scenes' if f['key'] == 'x86' else os.path.basename(FW_SCENE),
                             'dat': dat, 'fdat': fdat})
    gp = os.path.join(ROOT, a.build, 'plot.gp')
    with open(gp, 'w') as fp:
        fp.write('set terminal pngcairo size %d,560 noenhanced font ",9"\n' % (560 * len(F)) +
                 'set output "%s"\n' % os.path.join(ROOT, a.png) +
                 'set multiplot layout 1,%d title "fxr: error vs OSMesa against instructions per frame (make report)"\n' % len(F) +
                 'set grid\nset logscale y\nset offsets graph 0.05, graph 0.15, graph 0.1, graph 0.1\nset key top right\n' +
                 '\n'.join(plots) + 'unset multiplot\n')
    r = subprocess.run(['gnuplot', gp], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit('report: gnuplot failed: ' + r.stderr.strip())
    with open(os.path.join(ROOT, a.md), 'w') as fp:
        fp.write(report_md(a, results, rows, F, scenes, seconds, load, defaults, dropped))


def fmt_opts(r, defaults):
    if r['scene_edits']:
        return 'defaults, every object %s' % ', '.join('`%s %s`' % kv for kv in sorted(r['scene_edits'].items()))
    if not r['opts']:
        return 'defaults (%s)' % ', '.join('%s=%d' % kv for kv in sorted(defaults.items()))
    return ', '.join('%s=%d' % (k, v) for k, v in sorted(r['opts'].items()))


def num(v):
    return '{:,}'.format(v) if v is not None else 'n/a'


def report_md(a, results, rows, F, scenes, seconds, load, defaults, dropped):
    L = []
    w = L.append
    front_of = {r['name']: [f['key'] for f in F if r['name'] in f['front']] for r in rows}
    fw_names = ', '.join(label for _, label in FW_TARGETS)
    ref = os.path.basename(FW_SCENE)
    w('# Error against run time')
    w('')
    w('Generated by `make report` (tools/report/sweep.py, %.0f s on this machine); do not edit.' % seconds)
    w('Each configuration (the SWEEP table of tools/report/sweep.py) changes core options from the defaults')
    w('(read from core/include/fxr/*.h) or edits every object of every scene; it is built separately (core,')
    w('fxr-render, fxr-report-probe and the firmware reference image in build/report/CONFIG/) and renders the')
    w('%d example scenes (%s).' % (len(scenes), ', '.join(os.path.basename(s) for s in scenes)))
    if dropped:
        w('Rows of SWEEP equal to the defaults, not measured twice: %s.' % ', '.join(dropped))
    w('')
    w('- **Error vs OSMesa**: `fxr-render --ref osmesa --json` (llvmpipe): PSNR (mean and worst scene),')
    w('  RMSE (mean over the scenes, and of %s alone; 8-bit levels), largest channel difference, pixels' % ref)
    w('  covered by only one of the two (sum), largest and mean depth difference in 16-bit LSB over pixels')
    w('  both cover.')
    w('- **Own error vs double**: the light equation of the configuration against its double-precision')
    w('  evaluation on the same fixed-point inputs (100000 seeded samples, host_tests/test_shade_ref.c;')
    w('  full scale 1, samples with gain <= 1), and the power table alone.  This isolates the shading')
    w('  arithmetic (power tables, rsqrt) from the rasterization differences against GL.')
    w('- **Time**: fxr_render alone, median of %d renders in one process per scene (fxr-report-probe),' % a.frames)
    w('  summed over the scenes, with the summed quartiles as the spread.  Wall-clock on a shared machine:')
    w('  the instruction counts are the repeatable cost (load average %.1f on %d cores during this run).' % (
        load, os.cpu_count() or 0))
    w('- **Instructions, x86-64**: callgrind `--toggle-collect=fxr_render`, one frame per scene, summed')
    w('  (fxr-report-probe, RGB888 full frame; it has no OpenImageIO, which valgrind cannot load); and the')
    w('  reference scene `%s` alone in RGB565 (`--rgb565`: the firmware\'s format).' % FW_SCENE)
    w('- **Instructions, %s**: the firmware reference image (ports/fw/reference.mk) built with the' % fw_names)
    w('  configuration\'s options: `%s` baked, one full-frame band (RGB565 + 16-bit depth), vertex scratch' % FW_SCENE)
    w('  for every vertex, under QEMU (mps2-an386; the Cortex-M0+ binary on mps2-an385) with the')
    w('  tools/qemu-plugin counter (fxr_render, band sink excluded).  Its frame CRC equals the x86 RGB565')
    w('  frame\'s for every row shown (checked; a mismatch is shown as a failure).')
    w('- **Pareto fronts**: among the compile-option rows (scene-edit rows render other frames), the rows')
    w('  that no other row beats on both cost and error.  Each front pairs a cost with the error of the same')
    w('  frames:')
    for f in F:
        w('  *%s*: %s, against %s%s.' % (f['key'], f['label'], 'the mean RMSE over the scenes' if f['key'] == 'x86'
                                        else 'the RMSE of %s' % ref,
                                        '; not measured: ' + ', '.join(f['missing']) if f['missing'] else ''))
    w('')
    hdr_fw = ' | '.join('%s / frame' % label for _, label in FW_TARGETS)
    w('| configuration | options | PSNR mean / min (dB) | RMSE mean | RMSE %s | max abs | coverage mismatch (px) | '
      'depth max / mean (LSB) | light eq. vs double (max) | table vs pow (max) | time (ms) median [q1, q3] | '
      'x86 instructions / frame set | x86 %s RGB565 / frame | %s | Pareto |' % (ref, ref, hdr_fw))
    w('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|' + '---:|' * len(FW_TARGETS) + ':-:|')
    blank = ' |' * (11 + len(FW_TARGETS))
    for r in results:
        if not r['ok']:
            w('| %s | %s | not available: `%s` |%s' % (r['name'], fmt_opts(r, defaults), r['why'].replace('|', '/'), blank))
            continue
        g = r['agg']
        if not g:
            errs = '; '.join('%s: %s' % (os.path.basename(s['scene']), s['error']) for s in r['scenes'] if 'error' in s)
            w('| %s | %s | failed: %s |%s' % (r['name'], fmt_opts(r, defaults), errs.replace('|', '/'), blank))
            continue
        sh = r.get('shade')
        fw = r.get('fw') or {'error': 'not measured'}
        if 'error' in fw:
            fwc = ' | '.join(['failed: %s' % fw['error'].replace('|', '/')] + [''] * (len(FW_TARGETS) - 1))
        else:
            fwc = ' | '.join(num(fw[t]['ir']) for t, _ in FW_TARGETS)
        w('| %s | %s | %.2f / %.2f | %.3f | %s | %.0f | %d | %.0f / %.2f | %s | %s | %.2f [%.2f, %.2f] | %s | %s | %s | %s |' % (
            r['name'], fmt_opts(r, defaults), g['psnr_mean'], g['psnr_min'], g['rmse_mean'],
            '%.3f' % g['ref_rmse'] if g['ref_rmse'] is not None else 'n/a', g['max_abs'], g['cov_px'],
            g['depth_max'], g['depth_mean'], '%.2e' % sh['light_max'] if sh else 'n/a',
            '%.2e' % sh['table_max'] if sh else 'n/a', g['ms'], g['q1'], g['q3'], num(g['ir']), num(g['ref565']), fwc,
            ', '.join(front_of.get(r['name'], []))))
    w('')
    w('![error vs instructions](img/%s)' % os.path.basename(a.png))
    w('')
    w('The plot puts every measured configuration at (instructions per frame, RMSE vs OSMesa), one panel per')
    w('front; the red line joins its Pareto front.  Scene-edit rows (shade-*: every object re-shaded) render')
    w('different frames: they show what that choice costs and are not part of any front.')
    w('')
    d = next((r for r in rows if r['name'] == 'default' and r.get('agg')), None)
    if d:
        g = d['agg']
        w('## The default configuration')
        w('')
        w('The default (%s) renders the example scenes at a mean PSNR of %.2f dB against OSMesa (worst' % (
            ', '.join('%s=%d' % kv for kv in sorted(defaults.items())), g['psnr_mean']))
        w('scene %.2f dB, mean RMSE %.3f levels) for %s x86 instructions per frame set (%.2f ms on the host)%s' % (
            g['psnr_min'], g['rmse_mean'], num(g['ir']), g['ms'], ';' if g['fw'] else '.'))
        if g['fw']:
            w('the reference scene costs %s instructions per frame (x86 RGB565: %s).' % (
                ', '.join('%s %s' % (label, num(g['fw'][t])) for t, label in FW_TARGETS), num(g['ref565'])))
        for f in F:
            if 'default' in f['front']:
                w('It is on the %s front.' % f['key'])
            elif d in f['rows']:
                dom = [r for r in f['rows'] if r['name'] != 'default' and dominates(
                    (f['cost'](r['agg']), f['err'](r['agg'])), (f['cost'](g), f['err'](g)))]
                w('It is not on the %s front: %s reach%s the same or lower error at a lower cost, or a lower error '
                  'at the same cost.' % (
                    f['key'], ', '.join('%s (%s, RMSE %.4f vs %.4f)' % (r['name'], num(f['cost'](r['agg'])),
                                                                       f['err'](r['agg']), f['err'](g)) for r in dom),
                    'es' if len(dom) == 1 else ''))
        ds = d.get('shade')
        dom = [r for r in F[0]['rows'] if r['name'] != 'default' and
               dominates((r['agg']['ir'], r['agg']['rmse_mean']), (g['ir'], g['rmse_mean']))]
        for r in dom:
            if ds and r.get('shade') and r['shade']['light_max'] > ds['light_max']:
                w('The image metric does not see what %s gives up: its light equation is %.2e from the double' % (
                    r['name'], r['shade']['light_max']))
                w('evaluation against %.2e for the default (%.2f vs %.2f of an 8-bit level); the default keeps' % (
                    ds['light_max'], r['shade']['light_max'] * 255, ds['light_max'] * 255))
                w('its own error well inside one level at %.1f %% more instructions.' % (100 * (g['ir'] / r['agg']['ir'] - 1)))
        cheaper = [r for r in rows if r.get('agg') and r['agg']['ir'] and g['ir'] and r['agg']['ir'] < g['ir']]
        if cheaper:
            w('')
            w('Cheaper configurations (x86, all scenes) and what they cost in error:')
            w('')
            for r in sorted(cheaper, key=lambda r: r['agg']['ir']):
                fwd = ''
                if r['agg']['fw'] and g['fw']:
                    fwd = ' (' + ', '.join('%s %+.1f %%' % (label, 100 * (r['agg']['fw'][t] / g['fw'][t] - 1))
                                           for t, label in FW_TARGETS) + ')'
                w('- %s: %.1f %% fewer instructions%s, RMSE %.3f (%+.3f), PSNR %.2f dB (%+.2f).' % (
                    r['name'], 100 * (1 - r['agg']['ir'] / g['ir']), fwd, r['agg']['rmse_mean'],
                    r['agg']['rmse_mean'] - g['rmse_mean'], r['agg']['psnr_mean'], r['agg']['psnr_mean'] - g['psnr_mean']))
        w('')
        w('Why these defaults: 8 subpixel bits snap vertices as finely as llvmpipe does (fewer bits move')
        w('edges and coverage away from GL; the price is a smaller FXR_MAX_FB_DIM), perspective')
        w('correction every 16 pixels removes the affine texture/colour skew at a fraction of the')
        w('per-pixel divide;')
        w('a 256-entry interpolated power table keeps the specular error near one Q1.14 LSB at 1 KiB per')
        w('exponent; 2 Newton steps make rsqrt exact to the last Q16.16 bit (fixed.h), and the rows above')
        w('show what dropping each of them buys.  Compare the rows, not single numbers: every row differs')
        w('from the default in the options it names only.')
    return '\n'.join(L) + '\n'


if __name__ == '__main__':
    main()
