#!/usr/bin/env python3
"""Error against run time of the core's precision/speed options (make report).

For every configuration (one option changed from the default at a time, plus
the shading mode forced on every object by scene variants) this
  1. builds libfxr, fxr-render and fxr-report-probe with the configuration's
     -D options into BUILD/CONFIG/ (make BUILD=... CORE_DEFS=...), and the
     shading error program of host_tests/shade.mk;
  2. renders every example scene with `fxr-render --ref osmesa --json`
     (PSNR, max abs error, coverage mismatch, depth delta vs OSMesa);
  3. times fxr_render alone with fxr-report-probe (median of --frames renders
     in one process, with quartiles);
  4. counts instructions of one frame with callgrind on fxr-report-probe
     (which has no OpenImageIO: valgrind dies with SIGILL on OIIO's libhwy);
  5. measures the light equation against its double-precision evaluation
     (100k seeded samples, host_tests/test_shade_ref.c) for the configuration;
and writes a Markdown table and a gnuplot PNG with the Pareto front.
A configuration the core cannot build (e.g. FXR_PERSPECTIVE values not
implemented) is listed as not available with the compiler's reason.
"""
import argparse, json, os, re, shutil, statistics, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULTS = {'FXR_SUBPIXEL_BITS': 8, 'FXR_PERSPECTIVE': 16, 'FXR_POW_TABLE_SIZE': 256,
            'FXR_POW_TABLE_LERP': 1, 'FXR_RSQRT_NEWTON': 2}
SHORT = {'FXR_SUBPIXEL_BITS': 'sub', 'FXR_PERSPECTIVE': 'persp', 'FXR_POW_TABLE_SIZE': 'pow',
         'FXR_POW_TABLE_LERP': 'lerp', 'FXR_RSQRT_NEWTON': 'newton'}


def configs():
    """(name, {option: value}, shading or None)."""
    out = [('default', {}, None)]
    for v in (2, 4):
        out.append(('sub%d' % v, {'FXR_SUBPIXEL_BITS': v}, None))
    for v in (0, 8, 1):
        out.append(('persp%d' % v, {'FXR_PERSPECTIVE': v}, None))
    for size in (64, 256, 1024):
        for lerp in (0, 1):
            if size == 256 and lerp == 1:
                continue
            out.append(('pow%d%s' % (size, 'lin' if lerp else 'near'),
                        {'FXR_POW_TABLE_SIZE': size, 'FXR_POW_TABLE_LERP': lerp}, None))
    for v in (0, 1):
        out.append(('newton%d' % v, {'FXR_RSQRT_NEWTON': v}, None))
    for sh in ('flat', 'gouraud', 'phong'):
        out.append(('shade-' + sh, {}, sh))
    return out


def defs_of(opts):
    return ' '.join('-D%s=%d' % (k, v) for k, v in sorted(opts.items()))


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def progress(msg):
    sys.stderr.write('\r\033[K' + msg if sys.stderr.isatty() else msg + '\n')
    sys.stderr.flush()


def build(build_root, name, opts, seed_obj=None, jobs=1):
    bdir = os.path.join(build_root, name)
    pow_size = opts.get('FXR_POW_TABLE_SIZE', DEFAULTS['FXR_POW_TABLE_SIZE'])
    pow_lerp = opts.get('FXR_POW_TABLE_LERP', DEFAULTS['FXR_POW_TABLE_LERP'])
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
        err = [l for l in (r.stderr + r.stdout).splitlines() if '#error' in l or 'error:' in l]
        return {'ok': False, 'why': (err[0] if err else 'build failed').strip()}
    r2 = run(['make', '--no-print-directory', '-s', 'BUILD=' + bdir, 'CORE_DEFS=' + defs_of(other), shade_bin])
    return {'ok': True, 'dir': bdir, 'shade_bin': shade_bin if r2.returncode == 0 else None}


def scene_variants(build_root, scenes, shading):
    """Copies of the scenes with every object's shading forced; mesh paths
    made absolute so the copies load from anywhere."""
    vdir = os.path.join(build_root, 'scenes-' + shading)
    os.makedirs(vdir, exist_ok=True)
    out = []
    for sc in scenes:
        src = os.path.join(ROOT, sc)
        text = open(src).read()
        base = os.path.dirname(src)
        lines = []
        for line in text.splitlines():
            if line.startswith('object '):
                parts = line.split()
                if parts[1].endswith('.ply') and not os.path.isabs(parts[1]):
                    parts[1] = os.path.join(base, parts[1])
                if 'shading' in parts:
                    parts[parts.index('shading') + 1] = shading
                else:
                    parts += ['shading', shading]
                line = ' '.join(parts)
            lines.append(line)
        dst = os.path.join(vdir, os.path.basename(sc))
        with open(dst, 'w') as f:
            f.write('\n'.join(lines) + '\n')
        out.append(dst)
    return out


def callgrind(probe, scene, outfile):
    r = run(['valgrind', '--tool=callgrind', '--toggle-collect=fxr_render', '--callgrind-out-file=' + outfile,
             probe, scene, '--frames', '1'])
    if r.returncode != 0:
        return None
    for line in open(outfile):
        if line.startswith('totals:') or line.startswith('summary:'):
            return int(line.split()[1])
    return None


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


def pareto(points):
    """Indices of the points not dominated in (x smaller, y smaller)."""
    front = []
    for i, (x, y) in enumerate(points):
        if not any((x2 <= x and y2 <= y) and (x2 < x or y2 < y) for j, (x2, y2) in enumerate(points) if j != i):
            front.append(i)
    return front


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--build', default='build/report')
    ap.add_argument('--frames', type=int, default=31)
    ap.add_argument('--md', default='docs/error-vs-runtime.md')
    ap.add_argument('--png', default='docs/img/error-vs-runtime.png')
    ap.add_argument('--from-json', help='rewrite the page and plot from a saved results.json (no measuring)')
    a = ap.parse_args()
    if a.from_json:
        d = json.load(open(a.from_json))
        write(a, d['results'], d['scenes'], d['seconds'], d['load'])
        return
    for tool in ('valgrind', 'gnuplot'):
        if not shutil.which(tool):
            sys.exit('report: %s is not installed (scripts/deps)' % tool)
    t_start = time.time()
    build_root = os.path.join(ROOT, a.build)
    os.makedirs(build_root, exist_ok=True)
    scenes = sorted('examples/' + f for f in os.listdir(os.path.join(ROOT, 'examples')) if f.endswith('.scene'))
    cfgs = configs()
    # 1. builds (each make is itself parallel; two at a time)
    builds = {}
    names = sorted({n if sh is None else 'default' for n, _, sh in cfgs})
    opts_of = {n: o for n, o, sh in cfgs if sh is None}
    jobs = os.cpu_count() or 2
    names.remove('default')
    names.insert(0, 'default')
    builds['default'] = build(build_root, 'default', opts_of['default'], None, os.cpu_count() or 2)
    seed = os.path.join(build_root, 'default', 'hostport', 'ports', 'host', 'image_oiio.o')
    done = 1
    progress('report: built 1/%d configurations (default) %.0f s' % (len(names), time.time() - t_start))
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        futs = {n: ex.submit(build, build_root, n, opts_of[n], seed) for n in names[1:]}
        for n in names[1:]:
            builds[n] = futs[n].result()
            done += 1
            progress('report: built %d/%d configurations (%s%s) %.0f s' % (
                done, len(names), n, '' if builds[n]['ok'] else ': not available', time.time() - t_start))
    variants = {sh: scene_variants(build_root, scenes, sh) for _, _, sh in cfgs if sh}
    results = []
    total = sum(len(scenes) for n, o, sh in cfgs if builds[n if sh is None else 'default']['ok'])
    step = 0
    for name, opts, sh in cfgs:
        b = builds[name if sh is None else 'default']
        row = {'name': name, 'opts': opts, 'shading': sh, 'ok': b['ok'], 'why': b.get('why', '')}
        results.append(row)
        if not b['ok']:
            continue
        scs = variants[sh] if sh else [os.path.join(ROOT, s) for s in scenes]
        per = []
        cg_jobs = []
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as ex:
            for sc in scs:
                out = os.path.join(b['dir'], 'callgrind.%s.%s.out' % (sh or 'asis', os.path.basename(sc)))
                cg_jobs.append(ex.submit(callgrind, os.path.join(b['dir'], 'fxr-report-probe'), sc, out))
            for k, sc in enumerate(scs):
                step += 1
                progress('report: [%d/%d] %s: %s  %.0f s' % (step, total, name, os.path.basename(sc), time.time() - t_start))
                r = run([os.path.join(b['dir'], 'fxr-render'), sc, '--ref', 'osmesa', '--json'])
                if r.returncode != 0:
                    per.append({'scene': sc, 'error': (r.stderr.strip().splitlines() or ['?'])[-1]})
                    continue
                e = json.loads(r.stdout)
                t = run([os.path.join(b['dir'], 'fxr-report-probe'), sc, '--frames', str(a.frames)])
                tm = json.loads(t.stdout) if t.returncode == 0 else {}
                per.append({'scene': sc, 'err': e, 'time': tm})
            for k, f in enumerate(cg_jobs):
                if 'err' in per[k]:
                    per[k]['ir'] = f.result()
        row['scenes'] = per
        row['shade'] = shade_error(b.get('shade_bin'))
    progress('report: measured in %.0f s\n' % (time.time() - t_start))
    load = os.getloadavg()[0]
    with open(os.path.join(build_root, 'results.json'), 'w') as f:
        json.dump({'results': results, 'scenes': scenes, 'seconds': time.time() - t_start, 'load': load}, f)
    write(a, results, scenes, time.time() - t_start, load)


def agg(row):
    ok = [s for s in row['scenes'] if 'err' in s]
    if len(ok) != len(row['scenes']) or not ok:
        return None
    e = [s['err'] for s in ok]
    irs = [s.get('ir') for s in ok]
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
    }


def write(a, results, scenes, seconds, load):
    rows = [r for r in results if r['ok']]
    for r in rows:
        r['agg'] = agg(r)
    meas = [r for r in rows if r['agg'] and r['agg']['ir']]
    # the Pareto front compares builds on the same frames: the compile-option
    # rows; the shading rows render other frames (every object re-shaded) and
    # are plotted beside them
    opt_rows = [r for r in meas if not r['shading']]
    pts = [(r['agg']['ir'], r['agg']['rmse_mean']) for r in opt_rows]
    front = set(opt_rows[i]['name'] for i in pareto(pts))
    os.makedirs(os.path.dirname(os.path.join(ROOT, a.png)), exist_ok=True)
    dat = os.path.join(ROOT, a.build, 'points.dat')
    with open(dat, 'w') as f:
        for r in meas:
            f.write('%s %.6g %.6g %.6g %d %d\n' % (r['name'], r['agg']['ir'] / 1e6, r['agg']['rmse_mean'],
                                                    r['agg']['ms'], 1 if r['name'] in front else 0, 1 if r['shading'] else 0))
    fr = sorted((r for r in meas if r['name'] in front), key=lambda r: r['agg']['ir'])
    fdat = os.path.join(ROOT, a.build, 'front.dat')
    with open(fdat, 'w') as f:
        for r in fr:
            f.write('%.6g %.6g\n' % (r['agg']['ir'] / 1e6, r['agg']['rmse_mean']))
    gp = os.path.join(ROOT, a.build, 'plot.gp')
    with open(gp, 'w') as f:
        f.write('''set terminal pngcairo size 900,600 noenhanced font ",10"
set output "%s"
set title "fxr: error vs OSMesa against cost per frame (sum over %d example scenes)"
set xlabel "host instructions per frame set (millions, callgrind)"
set ylabel "RMSE vs OSMesa (8-bit levels, mean over scenes, log scale)"
set grid
set logscale y
set yrange [0.45:5]
set offsets graph 0.05, graph 0.12, 0, 0
set ytics ("0.5" 0.5, "0.6" 0.6, "0.7" 0.7, "0.8" 0.8, "1" 1, "1.5" 1.5, "2" 2, "3" 3, "4" 4, "5" 5)
set key top right
plot "%s" using 2:($6 == 0 ? $3 : NaN) with points pt 7 ps 1.2 lc rgb "#4060a0" title "compile options", \\
     "%s" using 2:($6 == 1 ? $3 : NaN) with points pt 9 ps 1.5 lc rgb "#a040a0" title "shading mode forced (other frames)", \\
     "%s" using 1:2 with linespoints lw 2 pt 6 ps 2 lc rgb "#d04020" title "Pareto front", \\
     "%s" using 2:3:1 with labels offset 0.8,0.6 left font ",8" notitle, \\
     "%s" using (strcol(1) eq "default" ? $2 : NaN):3 with points pt 5 ps 2 lc rgb "#20a040" title "default"
''' % (os.path.join(ROOT, a.png), len(scenes), dat, dat, fdat, dat, dat))
    r = subprocess.run(['gnuplot', gp], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit('report: gnuplot failed: ' + r.stderr.strip())
    with open(os.path.join(ROOT, a.md), 'w') as f:
        f.write(report_md(a, results, rows, front, scenes, seconds, load))


def fmt_opts(r):
    if r['shading']:
        return 'defaults, every object `shading %s`' % r['shading']
    if not r['opts']:
        return 'defaults (%s)' % ', '.join('%s=%d' % (k, v) for k, v in DEFAULTS.items())
    return ', '.join('%s=%d' % (k, v) for k, v in sorted(r['opts'].items()))


def report_md(a, results, rows, front, scenes, seconds, load):
    L = []
    w = L.append
    w('# Error against run time')
    w('')
    w('Generated by `make report` (tools/report/sweep.py, %.0f s on this machine); do not edit.' % seconds)
    w('Each configuration changes one option from the default (or forces one shading mode on every')
    w('object); it is built separately (core, fxr-render, fxr-report-probe in build/report/CONFIG/) and')
    w('renders the %d example scenes (%s).' % (len(scenes), ', '.join(os.path.basename(s) for s in scenes)))
    w('')
    w('- **Error vs OSMesa**: `fxr-render --ref osmesa --json` (llvmpipe): PSNR (mean and worst scene),')
    w('  RMSE (mean, 8-bit levels), largest channel difference, pixels covered by only one of the two')
    w('  (sum), largest and mean depth difference in 16-bit LSB over pixels both cover.')
    w('- **Own error vs double**: the light equation of the configuration against its double-precision')
    w('  evaluation on the same fixed-point inputs (100000 seeded samples, host_tests/test_shade_ref.c;')
    w('  full scale 1, samples with gain <= 1), and the power table alone.  This isolates the shading')
    w('  arithmetic (power tables, rsqrt) from the rasterization differences against GL.')
    w('- **Time**: fxr_render alone, median of %d renders in one process per scene (fxr-report-probe),' % a.frames)
    w('  summed over the scenes, with the summed quartiles as the spread.  Wall-clock on a shared machine:')
    w('  the instruction counts are the repeatable cost (load average %.1f on %d cores during this run).' % (
        load, os.cpu_count() or 0))
    w('- **Instructions**: callgrind `--toggle-collect=fxr_render`, one frame per scene, summed')
    w('  (fxr-report-probe has no OpenImageIO, which valgrind cannot load).')
    w('- **Cortex-M4 / M0**: not measured: the firmware port\'s QEMU instruction counter (ports/fw,')
    w('  tools/qemu-plugin, scripts/fw-run) is not on main when this report was generated.')
    w('')
    w('| configuration | options | PSNR mean / min (dB) | RMSE | max abs | coverage mismatch (px) | depth max / mean (LSB) | light eq. vs double (max) | table vs pow (max) | time (ms) median [q1, q3] | instructions / frame set | Pareto |')
    w('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|:-:|')
    for r in results:
        if not r['ok']:
            w('| %s | %s | not available: `%s` | | | | | | | | | |' % (r['name'], fmt_opts(r), r['why'].replace('|', '/')))
            continue
        g = r['agg']
        if not g:
            errs = '; '.join('%s: %s' % (os.path.basename(s['scene']), s['error']) for s in r['scenes'] if 'error' in s)
            w('| %s | %s | failed: %s | | | | | | | | | |' % (r['name'], fmt_opts(r), errs.replace('|', '/')))
            continue
        sh = r.get('shade')
        w('| %s | %s | %.2f / %.2f | %.3f | %.0f | %d | %.0f / %.2f | %s | %s | %.2f [%.2f, %.2f] | %s | %s |' % (
            r['name'], fmt_opts(r), g['psnr_mean'], g['psnr_min'], g['rmse_mean'], g['max_abs'], g['cov_px'],
            g['depth_max'], g['depth_mean'], '%.2e' % sh['light_max'] if sh else 'n/a',
            '%.2e' % sh['table_max'] if sh else 'n/a', g['ms'], g['q1'], g['q3'],
            '{:,}'.format(g['ir']) if g['ir'] else 'n/a', 'yes' if r['name'] in front else ''))
    w('')
    w('![error vs instructions](img/%s)' % os.path.basename(a.png))
    w('')
    w('The plot puts every measured configuration at (instructions per frame set, mean RMSE vs OSMesa);')
    w('the red line joins the Pareto front of the compile-option builds (no other build is both cheaper')
    w('and closer to GL on the same frames).  The shade-* rows re-shade every object, so they render')
    w('different frames: they show what each shading mode costs and are not part of the front.')
    w('')
    d = next((r for r in rows if r['name'] == 'default' and r.get('agg')), None)
    if d:
        g = d['agg']
        w('## The default configuration')
        w('')
        w('The default (%s) renders the example scenes at a mean PSNR of %.2f dB against OSMesa (worst' % (
            ', '.join('%s=%d' % kv for kv in DEFAULTS.items()), g['psnr_mean']))
        w('scene %.2f dB, mean RMSE %.3f levels) for %s instructions per frame set (%.2f ms on the host);' % (
            g['psnr_min'], g['rmse_mean'], '{:,}'.format(g['ir']) if g['ir'] else 'n/a', g['ms']))
        dom = [r for r in rows if r.get('agg') and r['agg']['ir'] and not r['shading'] and r['name'] != 'default'
               and r['agg']['ir'] <= g['ir'] and r['agg']['rmse_mean'] <= g['rmse_mean']]
        if 'default' in front:
            w('it is on the Pareto front.')
        else:
            w('it is not on the Pareto front: %s reach%s the same or lower mean RMSE with fewer instructions.' % (
                ', '.join('%s (%s, RMSE %.4f vs %.4f)' % (r['name'], '{:,}'.format(r['agg']['ir']), r['agg']['rmse_mean'],
                                                         g['rmse_mean']) for r in dom), 'es' if len(dom) == 1 else ''))
            ds = d.get('shade')
            for r in dom:
                if ds and r.get('shade'):
                    w('The image metric does not see what %s gives up: its light equation is %.2e from the double' % (
                        r['name'], r['shade']['light_max']))
                    w('evaluation against %.2e for the default (%.2f vs %.2f of an 8-bit level); the default keeps' % (
                        ds['light_max'], r['shade']['light_max'] * 255, ds['light_max'] * 255))
                    w('its own error well inside one level at %.1f %% more instructions.' % (100 * (g['ir'] / r['agg']['ir'] - 1)) if r['shade']['light_max'] > ds['light_max']
                      else 'the default is dominated here.')
        cheaper = [r for r in rows if r.get('agg') and r['agg']['ir'] and g['ir'] and r['agg']['ir'] < g['ir']]
        if cheaper:
            w('Cheaper configurations and what they cost in error:')
            w('')
            for r in sorted(cheaper, key=lambda r: r['agg']['ir']):
                w('- %s: %.1f %% fewer instructions, RMSE %.3f (%+.3f), PSNR %.2f dB (%+.2f).' % (
                    r['name'], 100 * (1 - r['agg']['ir'] / g['ir']), r['agg']['rmse_mean'],
                    r['agg']['rmse_mean'] - g['rmse_mean'], r['agg']['psnr_mean'], r['agg']['psnr_mean'] - g['psnr_mean']))
        w('')
        w('Why these defaults: 8 subpixel bits snap vertices as finely as llvmpipe does (fewer bits move')
        w('edges and coverage away from GL; the price is a smaller FXR_MAX_FB_DIM), perspective')
        w('correction every 16 pixels removes the affine texture/colour skew at a fraction of the')
        w('per-pixel divide;')
        w('a 256-entry interpolated power table keeps the specular error near one Q1.14 LSB at 1 KiB per')
        w('exponent; 2 Newton steps make rsqrt exact to the last Q16.16 bit (fixed.h), and the rows above')
        w('show what dropping each of them buys.  Compare the rows, not single numbers: every row differs')
        w('from the default in one option only.')
    return '\n'.join(L) + '\n'


if __name__ == '__main__':
    main()
