#!/usr/bin/env bash
# make test-make: the build system's own promises.
#   deps-check   `make` on a machine missing a package stops at once with
#                one line naming the command to run (a fake dpkg-query hides
#                libosmesa6-dev), instead of a compiler error half way;
#   header-deps  a header is a build dependency: with core/src/fb_pack.h
#                "touched" (make -W, nothing is modified) exactly the
#                objects whose sources include it are rebuilt - host
#                library, sanitizer build, firmware - and no other;
#   suite-list   the suite list of `make test` does not depend on what is
#                installed: with QEMU and the cross compilers hidden from
#                PATH it is the same, and test-firmware then fails with one
#                line naming what is missing;
#   run-tests    scripts/run-tests gives every suite's make -jJOBS and counts
#                skips (SKIP: lines) apart from passes, with their reasons on
#                the line before the last, which stays "P passed, F failed".
# Usage: host_tests/make_checks.sh MAKE TMPDIR
set -u
mk=$1; d=$2
unset MAKEFLAGS MFLAGS MAKELEVEL
rm -rf "$d"; mkdir -p "$d"
fails=0; n=0
ok()   { n=$((n + 1)); echo "make-checks: ok   $1"; }
bad()  { n=$((n + 1)); fails=$((fails + 1)); echo "make-checks: FAIL $1"; }

# ---- deps-check -------------------------------------------------------
mkdir -p "$d/fakedpkg"
cat >"$d/fakedpkg/dpkg-query" <<'EOF'
#!/bin/sh
# every package installed except libosmesa6-dev
for a in "$@"; do
  case $a in -*|'${'*) continue ;; libosmesa6-dev) ;; *) echo "install ok installed $a" ;; esac
done
EOF
chmod +x "$d/fakedpkg/dpkg-query"
PATH="$d/fakedpkg:$PATH" "$mk" -n all BUILD="$d/b" >"$d/out" 2>"$d/err"; rc=$?
lines=$(wc -l <"$d/err"); cmds=$(grep -c -e ' -c ' "$d/out")
if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && grep -q 'libosmesa6-dev.*scripts/deps default' "$d/err" && [ "$cmds" -eq 0 ]; then
  ok "deps-check: make all without libosmesa6-dev: exit $rc, '$(cat "$d/err")'"
else
  bad "deps-check: make all without libosmesa6-dev: exit $rc (want != 0), $lines stderr lines (want 1 naming libosmesa6-dev and scripts/deps default), $cmds compile commands (want 0): $(head -c 300 "$d/err")"
fi

# ---- header-deps ------------------------------------------------------
# In a build directory of its own (objects built before the .d files
# existed carry no dependencies): the sources of the core that include the
# header, and one that does not, in the host library, the sanitizer build
# and the M0 firmware; then which of them a touched header rebuilds.
hdr=core/src/fb_pack.h
hb=$d/hdr-build
objs=""; want=""; ctrl=""
for c in core/src/*.c; do
  if cc -MM -Icore/include "$c" | tr ' \\' '\n\n' | grep -qx "$hdr"; then want="$want ${c%.c}.o"
  elif [ -z "$ctrl" ]; then ctrl=${c%.c}.o; fi
done
for p in host san fw/m0; do for o in $want $ctrl; do objs="$objs $hb/$p/$o"; done; done
"$mk" -s -j2 BUILD="$hb" $objs >"$d/out" 2>&1 || bad "header-deps: cannot build$objs: $(head -c 300 "$d/out")"
"$mk" -n -W "$hdr" BUILD="$hb" $objs >"$d/out" 2>&1
miss=""; extra=""
for p in host san fw/m0; do
  for o in $want; do grep -q -- "-o $hb/$p/$o\b" "$d/out" || miss="$miss $p/$o"; done
  grep -q -- "-o $hb/$p/$ctrl\b" "$d/out" && extra="$extra $p/$ctrl"
done
if [ -n "$want" ] && [ -n "$ctrl" ] && [ -z "$miss" ] && [ -z "$extra" ]; then
  ok "header-deps: $hdr: its includers ($(echo $want | tr -d '\n')) rebuild in host, san and fw/m0; $ctrl does not"
else
  bad "header-deps: $hdr (included by:${want:- none}): not rebuilt:${miss:- none}; rebuilt without including it:${extra:- none}"
fi

# ---- suite-list -------------------------------------------------------
mkdir -p "$d/path"
for f in /usr/local/bin/* /usr/bin/*; do
  b=${f##*/}
  case $b in qemu-system-*|arm-none-eabi-*|riscv64-unknown-elf-*) continue ;; esac
  [ -e "$d/path/$b" ] || ln -s "$f" "$d/path/$b"
done
hidden="$d/path:/usr/sbin"
"$mk" -s list-tests >"$d/list-full" 2>&1
PATH=$hidden "$mk" -s list-tests >"$d/list-hidden" 2>&1
if [ -s "$d/list-full" ] && cmp -s "$d/list-full" "$d/list-hidden" && grep -qx test-firmware "$d/list-full" \
   && grep -qx test-gpio-vm "$d/list-full"; then
  ok "suite-list: $(wc -l <"$d/list-full") suites, the same with QEMU and the cross compilers hidden"
else
  bad "suite-list: with QEMU and the cross compilers hidden the list differs: $(diff "$d/list-full" "$d/list-hidden" | tr '\n' ' ')"
fi
PATH=$hidden "$mk" --no-print-directory test-firmware >"$d/out" 2>&1; rc=$?
if [ $rc -ne 0 ] && grep -q 'test-firmware: cannot run: arm-none-eabi-gcc riscv64-unknown-elf-gcc qemu-system-arm qemu-system-riscv32 not installed' "$d/out" \
   && ! grep -q -e ' -c ' "$d/out"; then
  ok "suite-list: test-firmware without its tools: exit $rc, '$(head -1 "$d/out")'"
else
  bad "suite-list: test-firmware without its tools: exit $rc (want != 0 and one line naming the 4 tools, no build): $(head -c 300 "$d/out")"
fi

# ---- run-tests --------------------------------------------------------
cat >"$d/fakemake" <<EOF
#!/bin/sh
echo "\$*" >>"$d/fakemake.log"
for a in "\$@"; do t=\$a; done
case \$t in
  unit-test) echo "SKIP: unit_x: needs the default sub-pixel bits"; echo "3 passed, 0 failed"; exit 0 ;;
  suite-skip) echo "SKIP: suite-skip: tool missing"; exit 0 ;;
  suite-fail) echo "broken"; exit 2 ;;
  suite-ok) echo "SKIP: case a: no tmpfs"; exit 0 ;;
  *) exit 0 ;;
esac
EOF
chmod +x "$d/fakemake"
: >"$d/fakemake.log"
scripts/run-tests "$d/fakemake" 7 suite-ok suite-skip suite-fail >"$d/out" 2>&1; rc=$?
last=$(tail -1 "$d/out"); prev=$(tail -2 "$d/out" | head -1)
noj=$(grep -vc -e '-j7' "$d/fakemake.log")
wantprev="skipped 3: unit_x (needs the default sub-pixel bits); case a (no tmpfs); suite-skip (tool missing)"
if [ $rc -eq 1 ] && [ "$last" = "5 passed, 1 failed" ] && [ "$prev" = "$wantprev" ] && [ "$noj" -eq 0 ] \
   && [ "$(wc -l <"$d/fakemake.log")" -eq 5 ]; then
  ok "run-tests: -j7 to each of 5 suites, '$prev', '$last'"
else
  bad "run-tests: exit $rc (want 1); last lines '$prev' / '$last' (want '$wantprev' / '5 passed, 1 failed'); $noj of $(wc -l <"$d/fakemake.log") invocations without -j7 (want 0 of 5)"
fi

echo "make-checks: $((n - fails))/$n passed"
[ $fails -eq 0 ]
