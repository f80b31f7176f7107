#!/bin/sh
# Benchmark (docs/simulation.md): wall time of the full Cam Pha grid
# (fixtures/campha/case.json: 75 scenarios x 50 replications x 360 days) with
# `fairway optimize` on 1 and 2 threads, and the peak resident memory.
# Goal: < 10 s with 2 threads on a 2-core machine. Prints figures, asserts
# nothing except that both runs give the same output.
# usage: tools/bench_optimize.sh FAIRWAY [CASE.json]
set -u
FAIRWAY=${1:?usage: bench_optimize.sh FAIRWAY [CASE.json]}
here=$(cd "$(dirname "$0")" && pwd)
CASE=${2:-$here/../fixtures/campha/case.json}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
for t in 1 2; do
    if [ -x /usr/bin/time ] && /usr/bin/time -v true >/dev/null 2>&1; then
        s=$(now)
        /usr/bin/time -v "$FAIRWAY" optimize "$CASE" --threads $t --quiet -o "$tmp/o$t.json" 2>"$tmp/time$t" || {
            cat "$tmp/time$t" >&2; exit 1; }
        e=$(now)
        rss=$(sed -n 's/.*Maximum resident set size (kbytes): *//p' "$tmp/time$t")
    else
        s=$(now)
        "$FAIRWAY" optimize "$CASE" --threads $t --quiet -o "$tmp/o$t.json" 2>/dev/null || exit 1
        e=$(now)
        rss="?"
    fi
    awk -v s="$s" -v e="$e" -v t="$t" -v r="$rss" \
        'BEGIN { printf "optimize, full grid, %d thread%s: %7.2f s wall, peak RSS %s kB\n", t, (t > 1 ? "s" : " "), e - s, r }'
done
if cmp -s "$tmp/o1.json" "$tmp/o2.json"; then echo "outputs of 1 and 2 threads: identical"
else echo "outputs of 1 and 2 threads DIFFER" >&2; exit 1; fi
