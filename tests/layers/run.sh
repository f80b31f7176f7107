#!/bin/sh
# Tests of tools/check_layers.sh: on a copy of the tree it must pass, and fail naming the file
# and line for each planted violation (one at a time, on a fresh copy each).
set -u
here=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
fresh() {
    rm -rf "$tmp/t"
    mkdir -p "$tmp/t/fixtures"
    cp -r "$here/core" "$here/cli" "$here/wasm" "$here/bench" "$here/tools" "$tmp/t/"
    cp -r "$here/fixtures/campha" "$tmp/t/fixtures/"
    mkdir -p "$tmp/t/tests" && cp -r "$here/tests/unit" "$tmp/t/tests/"
}
# plant FILE TEXT: insert TEXT as line 2 of FILE
plant() { sed -i "2i $2" "$tmp/t/$1"; }
# expect NAME STATUS PATTERN: run the check on the copy, want exit STATUS and a line matching PATTERN
expect() {
    out=$(sh "$tmp/t/tools/check_layers.sh" "$tmp/t" 2>&1)
    rc=$?
    if [ "$rc" = "$2" ] && printf '%s\n' "$out" | grep -q -- "$3"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL $1: exit $rc (want $2), output: $(printf '%s' "$out" | head -3 | tr '\n' ' ')"
    fi
}
fresh
expect clean_tree 0 'every include keeps the layer rule'
fresh; plant core/ship/squat.c '#include "fairway/policy.h"'
expect ship_includes_risk 1 '^core/ship/squat.c:2: wing ship may not include core/include/fairway/policy.h (wing risk)$'
fresh; plant core/include/fairway/waves.h '#include "fairway/transit.h"'
expect public_header_upward 1 '^core/include/fairway/waves.h:2: wing sea may not include core/include/fairway/transit.h (wing risk)$'
fresh; plant core/base/stats.c '#include <fairway/spectrum.h>'
expect angle_brackets 1 '^core/base/stats.c:2: wing base may not include core/include/fairway/spectrum.h (wing sea)$'
fresh; plant core/sea/waves.c '#include "risk/transit_k.h"'
expect private_header_upward 1 '^core/sea/waves.c:2: wing sea may not include core/risk/transit_k.h (wing risk)$'
fresh; plant core/base/rng.c '#include "fairway.h"'
expect umbrella_header 1 '^core/base/rng.c:2: wing base may not include core/include/fairway.h (wing api)$'
fresh; plant cli/case/csv.c '#include "cli.h"'
expect case_includes_cmd 1 '^cli/case/csv.c:2: wing cli-case may not include cli/cli.h (wing cli-cmd)$'
fresh; plant cli/chart/font.c '#include "cli.h"'
expect chart_includes_cmd 1 '^cli/chart/font.c:2: wing cli-chart may not include cli/cli.h (wing cli-cmd)$'
fresh; plant tools/compare_rao.c '#include "../tests/unit/fixture.h"'
expect tools_include_tests 1 '^tools/compare_rao.c:2: tests/unit/fixture.h is in no wing'
fresh; plant core/sea/psd.c '#include "no_such_header.h"'
expect unresolved 1 '^core/sea/psd.c:2: cannot find "no_such_header.h"'
fresh; : > "$tmp/t/core/include/fairway/orphan.h"; plant core/sea/psd.c '#include "fairway/orphan.h"'
expect header_without_wing 1 '^core/sea/psd.c:2: core/include/fairway/orphan.h is in no wing'
fresh; mkdir -p "$tmp/t/cli/newwing"; printf '#include "util.h"\n' > "$tmp/t/cli/newwing/x.c"
expect file_without_wing 1 '^cli/newwing/x.c:1: not in any wing'
echo "check-layers tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
