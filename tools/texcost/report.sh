#!/usr/bin/env bash
# tools/texcost/report.sh PROBE FW_OUT "TARGETS" PLUGIN "SCENES" RESULTS
#
# `make tex-cost`: the x86 table (tools/texcost/measure.sh, callgrind) and
# the firmware tables (tools/texcost/measure-fw.sh, QEMU) of instructions
# per textured fragment, printed, and written to RESULTS
# (tools/texcost/results.md, committed) with a data line naming the git
# revision and the core/ tree measured; `make bench` copies RESULTS into
# docs/performance.md ("Textured fragments") and says whether its core/ is
# the one measured.  RESULTS is replaced only when every measurement ran.
set -euo pipefail
[ $# = 6 ] || { echo "usage: tools/texcost/report.sh PROBE FW_OUT \"TARGETS\" PLUGIN \"SCENES\" RESULTS" >&2; exit 2; }
probe=$1 out=$2 targets=$3 plugin=$4 scenes=$5 results=$6
dir=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp "$results.XXXXXX")
trap 'rm -f "$tmp"' EXIT
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if ! git diff --quiet HEAD -- core 2>/dev/null; then core=dirty; rev="$rev+dirty-core"
else core=$(git rev-parse --short HEAD:core 2>/dev/null || echo unknown); fi
{
  echo "<!-- texcost-data git=$rev core=$core date=$(date -u +%Y-%m-%dT%H:%MZ) -->"
  echo "### x86-64 (callgrind, fxr-report-probe: the full core)"
  echo
  "$dir/measure.sh" "$probe"
  echo
  "$dir/measure-fw.sh" "$out" "$targets" "$plugin" "$probe" "$scenes"
} > "$tmp"
cat "$tmp"
mv "$tmp" "$results"
trap - EXIT
echo "tex-cost: wrote $results" >&2
