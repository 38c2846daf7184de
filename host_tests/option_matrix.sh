#!/usr/bin/env bash
# make test-options: the option matrix of host_tests/option_matrix.txt.
# For each configuration (one line of that file): the core, the unit-test
# support code and the test sources the line names are compiled with its
# -D options under ASan + UBSan, linked into one runner and run.  A
# configuration fails when it does not compile (-Werror included), when a
# test fails, or when a sanitizer fires.  Tests that do not apply to a
# configuration skip themselves with FXR_SKIP (check.h): each skip is
# printed as "SKIP: matrix NAME/TEST: why" and counted by scripts/run-tests.
#
# Build once, share the rest: an object is keyed by its compiler flags and
# its preprocessed text (which holds the -D options' effect), so a source
# an option does not reach is compiled once for all configurations
# (OUTDIR/cache).  Configurations run JOBS at a time.
#
# Usage: host_tests/option_matrix.sh MATRIX_FILE OUTDIR JOBS [NAME...]
#   (NAME...: only those configurations).  From make (host_tests/option_matrix.mk):
#   MX_CC, MX_CORE_FLAGS, MX_TEST_FLAGS, MX_LDFLAGS, MX_LIBS, MX_CORE_SRC,
#   MX_SUPPORT_SRC (sources every runner links: runner.c, the reference
#   code the tests call, the hosted and LCD sources they test).
set -uo pipefail
file=$1 out=$2 jobs=$3; shift 3
mkdir -p "$out/cache"
: "${MX_CC:?} ${MX_CORE_FLAGS:?} ${MX_TEST_FLAGS:?} ${MX_CORE_SRC:?} ${MX_SUPPORT_SRC:?}"

# ---- the matrix file ----------------------------------------------------
# NAME -DFXR_X=V... : TEST...      ('#' starts a comment)
declare -a names=()
declare -A defs=() tests=()
lineno=0; bad=0
while IFS= read -r line || [ -n "$line" ]; do
  lineno=$((lineno + 1))
  line=${line%%#*}
  [ -z "${line//[[:space:]]/}" ] && continue
  if [[ $line != *:* ]]; then echo "option-matrix: $file:$lineno: no ':' between the options and the tests" >&2; bad=1; continue; fi
  read -r -a left <<<"${line%%:*}"; read -r -a right <<<"${line#*:}"
  n=${left[0]}
  [[ $n =~ ^[A-Za-z0-9_]+$ ]] || { echo "option-matrix: $file:$lineno: name '$n': letters, digits and _ only" >&2; bad=1; continue; }
  if [ -n "${defs[$n]+x}" ]; then echo "option-matrix: $file:$lineno: configuration '$n' given twice" >&2; bad=1; continue; fi
  for dd in "${left[@]:1}"; do
    [[ $dd =~ ^-DFXR_[A-Z0-9_]+=[-0-9A-Fa-fx]+$ ]] || { echo "option-matrix: $file:$lineno: '$dd' is not -DFXR_NAME=VALUE" >&2; bad=1; }
  done
  [ ${#left[@]} -ge 2 ] || { echo "option-matrix: $file:$lineno: '$n' sets no option" >&2; bad=1; }
  [ ${#right[@]} -ge 1 ] || { echo "option-matrix: $file:$lineno: '$n' runs no tests" >&2; bad=1; }
  for t in "${right[@]}"; do
    [ -f "host_tests/$t.c" ] || { echo "option-matrix: $file:$lineno: no test source host_tests/$t.c" >&2; bad=1; }
  done
  names+=("$n"); defs[$n]="${left[*]:1}"; tests[$n]="${right[*]}"
done <"$file"
[ $bad = 0 ] || exit 1
if [ $# -gt 0 ]; then
  for n in "$@"; do [ -n "${defs[$n]+x}" ] || { echo "option-matrix: no configuration '$n' in $file" >&2; exit 1; }; done
  names=("$@")
fi

# ---- one configuration ----------------------------------------------------
# object SRC FLAGS DEFS: prints the cached object for SRC compiled with
# FLAGS and the configuration's DEFS (compiling it first when no
# configuration has yet); errors to $log.  The key is FLAGS and the
# preprocessed text, not DEFS: where the options change nothing the
# object is shared.  Options whose names SRC and the headers it includes
# never mention cannot change it: then SRC is not even preprocessed with
# them (its default-configuration object serves).
object() {
  local src=$1 flags=$2 defs=$3 key o d any=""
  for d in $defs; do
    d=${d#-D}; d=${d%%=*}
    grep -qxF "$d" "$out/mentions/${src//\//_}" && any=1
  done
  local bk=$out/mentions/${src//\//_}.key
  if [ -z "$any" ] && [ -f "$bk" ]; then
    key=$(cat "$bk")
  else
    [ -n "$any" ] || defs=""
    key=$( { echo "$MX_CC $flags"; $MX_CC $flags $defs -E "$src" 2>>"$log" || echo "PREPROCESS FAILED $defs"; } | md5sum | cut -c1-32)
    [ -n "$any" ] || { echo "$key" >"$bk.$$" && mv -f "$bk.$$" "$bk"; }
  fi
  o=$out/cache/$key.o
  if [ ! -f "$o" ]; then
    $MX_CC $flags $defs -c "$src" -o "$o.$$" 2>>"$log" || { rm -f "$o.$$"; return 1; }
    mv -f "$o.$$" "$o"
    echo "$src" >>"$dir/compiled"
  fi
  echo "$o"
}

run_config() {
  local n=$1 d objs="" s t0 t1 compiled total
  dir=$out/$n; log=$dir/log
  rm -rf "$dir"; mkdir -p "$dir"; : >"$dir/compiled"
  d=${defs[$n]}
  t0=$(date +%s)
  for s in $MX_CORE_SRC; do
    o=$(object "$s" "$MX_CORE_FLAGS" "$d") || { echo "build" >"$dir/status"; return; }
    objs="$objs $o"
  done
  for s in $MX_SUPPORT_SRC $(printf 'host_tests/%s.c ' ${tests[$n]}); do
    o=$(object "$s" "$MX_TEST_FLAGS" "$d") || { echo "build" >"$dir/status"; return; }
    objs="$objs $o"
  done
  # shellcheck disable=SC2086
  $MX_CC $MX_LDFLAGS -o "$dir/fxr-tests" $objs $MX_LIBS 2>>"$log" || { echo "link" >"$dir/status"; return; }
  t1=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 "$dir/fxr-tests" >"$dir/run" 2>&1
  echo "run $? $((t1 - t0)) $(( $(date +%s) - t1 ))" >"$dir/status"
}

# The FXR_ names each source and the headers it includes mention (one -MM
# per source and run; a header added to a source is seen at the next run).
rm -rf "$out/mentions"; mkdir -p "$out/mentions"
all_tests=$(for n in "${names[@]}"; do printf 'host_tests/%s.c\n' ${tests[$n]}; done | sort -u)
for s in $MX_CORE_SRC $MX_SUPPORT_SRC $all_tests; do
  case $s in core/*) f=$MX_CORE_FLAGS ;; *) f=$MX_TEST_FLAGS ;; esac
  # shellcheck disable=SC2086
  $MX_CC $f -MM "$s" | tr ' \\' '\n\n' | grep -v -e ':$' -e '^$' | sort -u | xargs grep -ohw 'FXR_[A-Z0-9_]*' \
    | sort -u >"$out/mentions/${s//\//_}" || { echo "option-matrix: cannot list the headers of $s" >&2; exit 1; }
done

export -f object run_config
export out file MX_CC MX_CORE_FLAGS MX_TEST_FLAGS MX_LDFLAGS MX_LIBS MX_CORE_SRC MX_SUPPORT_SRC
# associative arrays do not cross into the xargs children: pass each
# configuration's options and tests through the environment
for n in "${names[@]}"; do
  export "MXD_$n=${defs[$n]}" "MXT_$n=${tests[$n]}"
done
# shellcheck disable=SC2016
printf '%s\n' "${names[@]}" | xargs -P "$jobs" -I{} bash -c '
  n={}; dv=MXD_$n; tv=MXT_$n
  declare -A defs=([$n]="${!dv}") tests=([$n]="${!tv}")
  run_config "$n"' || true

# ---- report, in the file's order ---------------------------------------------
ok=0 failed=0 tp=0 tf=0 ts=0 comp=0 fails=()
for n in "${names[@]}"; do
  dir=$out/$n
  read -r kind rc tb tr <"$dir/status" 2>/dev/null || kind=none
  c=$(wc -l <"$dir/compiled" 2>/dev/null || echo 0); comp=$((comp + c))
  if [ "$kind" != run ]; then
    failed=$((failed + 1)); fails+=("$n")
    echo "option-matrix: FAIL $n (${defs[$n]}): does not ${kind/none/start}: $(grep -m3 -E 'error|Error|undefined' "$dir/log" | tr '\n' ' ')"
    continue
  fi
  summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$dir/run" | tail -1)
  p=${summary%% *}; f=$(echo "$summary" | awk '{print $3}')
  sk=$(grep -c '^SKIP: ' "$dir/run")
  grep '^SKIP: ' "$dir/run" | sed "s|^SKIP: |SKIP: matrix $n/|"
  if [ -z "$summary" ] || [ "$rc" != 0 ] || [ "$f" != 0 ]; then
    failed=$((failed + 1)); fails+=("$n")
    echo "option-matrix: FAIL $n (${defs[$n]}): ${summary:-no summary line (crashed? exit $rc)}, $sk skipped"
    grep -E '^(FAIL|FAILED|==[0-9]+==|SUMMARY|.*runtime error)' "$dir/run" | head -12 | sed 's/^/  | /'
    tp=$((tp + ${p:-0})); tf=$((tf + ${f:-1}))
  else
    ok=$((ok + 1)); tp=$((tp + p)); ts=$((ts + sk))
    echo "option-matrix: ok   $n (${defs[$n]}): $p passed, $sk skipped (${tests[$n]}; $c objects compiled, build ${tb} s, run ${tr} s)"
  fi
done
total=${#names[@]}
echo "option-matrix: $total configurations: $ok ok, $failed failed${fails:+ (${fails[*]})}; tests: $tp passed, $tf failed, $ts skipped; $comp objects compiled, the rest shared"
[ "$failed" = 0 ]
