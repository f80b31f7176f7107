#!/bin/sh
# Run every CLI golden case (tests/cli/cases/*.cmd) with two fairway binaries and compare
# everything each run leaves, byte for byte: exit status, stdout, stderr and every file the
# case wrote into its scratch folder. For refactors that must not change behaviour.
# usage: tools/same_output.sh OLD_FAIRWAY NEW_FAIRWAY [GLOB]
set -u
OLD=$(realpath "$1")
NEW=$(realpath "$2")
GLOB=${3:-*}
here=$(cd "$(dirname "$0")/.." && pwd)
FIX="$here/fixtures"
export FIX
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
same=0
diff=0
for cmdf in "$here"/tests/cli/cases/$GLOB.cmd; do
    name=$(basename "$cmdf" .cmd)
    case "$name" in
    output_dev_*) # a binary from before cli/outfile.c would replace /dev/stdout with a regular file
        echo "skipped $name (writes to /dev/)"
        continue ;;
    esac
    for side in old new; do
        if [ $side = old ]; then FAIRWAY=$OLD; else FAIRWAY=$NEW; fi
        OUT="$tmp/$side/$name"
        mkdir -p "$OUT"
        export FAIRWAY OUT
        (cd "$OUT" && sh -c "$(cat "$cmdf")") >"$tmp/$side/$name.stdout" 2>"$tmp/$side/$name.stderr" </dev/null
        echo $? >"$tmp/$side/$name.rc"
        sed -i "s|$OUT|\$OUT|g; s|$FAIRWAY|\$FAIRWAY|g" "$tmp/$side/$name.stdout" "$tmp/$side/$name.stderr"
    done
    if diff -r "$tmp/old/$name" "$tmp/new/$name" >/dev/null && cmp -s "$tmp/old/$name.stdout" "$tmp/new/$name.stdout" &&
        cmp -s "$tmp/old/$name.stderr" "$tmp/new/$name.stderr" && cmp -s "$tmp/old/$name.rc" "$tmp/new/$name.rc"; then
        same=$((same + 1))
    else
        diff=$((diff + 1))
        echo "DIFFERS $name"
        for s in rc stdout stderr; do cmp -s "$tmp/old/$name.$s" "$tmp/new/$name.$s" || { echo "  $s:"; diff "$tmp/old/$name.$s" "$tmp/new/$name.$s" | head -5; }; done
        diff -rq "$tmp/old/$name" "$tmp/new/$name" | head -5
    fi
done
echo "same_output: $same identical, $diff differ"
[ "$diff" -eq 0 ]
