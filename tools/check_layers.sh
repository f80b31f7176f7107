#!/bin/sh
# The layer check (docs/architecture.md): reads every #include of the C files in core/, cli/,
# wasm/, bench/ and tools/, resolves it as the compiler would, and fails naming FILE:LINE when
# a wing includes a header of a wing it may not (the table in tools/layers.txt).
# usage: tools/check_layers.sh [ROOT [TABLE]]   (defaults: the repository, ROOT/tools/layers.txt)
set -u
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
table=${2:-$root/tools/layers.txt}
cd "$root" || exit 2
[ -r "$table" ] || { echo "check-layers: cannot read $table" >&2; exit 2; }
files=$(find core cli wasm bench tools -name '*.[ch]' 2>/dev/null | LC_ALL=C sort)
# one line per include: FILE LINE TARGET (the include as written, quotes or brackets kept)
for f in $files; do
    grep -n '^[[:space:]]*#[[:space:]]*include' "$f" | sed -e "s|^\([0-9]*\):[[:space:]]*#[[:space:]]*include[[:space:]]*\([<\"][^>\"]*[>\"]\).*|$f \1 \2|"
done | while read -r f line inc; do
    name=$(printf '%s' "$inc" | sed 's/^[<"]//; s/[>"]$//')
    case "$inc" in
    \<*) case "$name" in fairway.h | fairway/*) ;; *) continue ;; esac ;;
    esac
    dir=$(dirname "$f")
    resolved=""
    for cand in "$dir/$name" "core/include/$name" "core/$name" "cli/$name"; do
        case "$inc" in \<*) [ "$cand" = "$dir/$name" ] && continue ;; esac
        if [ -f "$cand" ]; then resolved=$cand; break; fi
    done
    if [ -z "$resolved" ]; then
        case "$inc" in \<*) continue ;; esac # <fairway/...> outside the tree: not ours to check
        printf '%s %s ?unresolved:%s\n' "$f" "$line" "$name"
        continue
    fi
    printf '%s %s %s\n' "$f" "$line" "$(realpath -m --relative-to=. "$resolved")"
done | awk -v table="$table" '
function wing_of(p,    best, bl, w, m, n, i, base) {
    if (p ~ /^core\/include\/fairway\/[^\/]*\.h$/) {
        base = p; sub(/^core\/include\/fairway\//, "", base); sub(/\.h$/, "", base)
        return (base in hdr) ? hdr[base] : "?header"
    }
    best = ""; bl = 0
    for (w in members) {
        n = split(members[w], m, " ")
        for (i = 1; i <= n; i++)
            if ((p == m[i] || index(p, m[i] "/") == 1) && length(m[i]) > bl) { best = w; bl = length(m[i]) }
    }
    return best
}
BEGIN {
    while ((getline l < table) > 0) {
        sub(/#.*/, "", l); n = split(l, a, " ")
        if (n == 0) continue
        if (a[1] == "wing") { for (i = 3; i <= n; i++) members[a[2]] = members[a[2]] " " a[i] }
        else if (a[1] == "may") { for (i = 3; i <= n; i++) may[a[2], a[i]] = 1 }
        else if (a[1] == "header") { for (i = 3; i <= n; i++) hdr[a[i]] = a[2] }
        else { print "check-layers: " table ": unknown line: " l > "/dev/stderr"; bad = 2 }
    }
}
{
    if ($3 ~ /^\?unresolved:/) {
        n = $3; sub(/^\?unresolved:/, "", n)
        printf "%s:%s: cannot find \"%s\" in the file'"'"'s folder, core/include, core or cli\n", $1, $2, n; bad = 1; next
    }
    from = wing_of($1); to = wing_of($3)
    if (from == "") { printf "%s:%s: not in any wing of %s\n", $1, $2, table; bad = 1; next }
    if (to == "?header") { printf "%s:%s: %s is in no wing (add it to a header line of %s)\n", $1, $2, $3, table; bad = 1; next }
    if (to == "") { printf "%s:%s: %s is in no wing of %s\n", $1, $2, $3, table; bad = 1; next }
    if (to == from) next
    if (may[from, to]) next
    if (may[from, "public"] && $3 ~ /^core\/include\//) next
    printf "%s:%s: wing %s may not include %s (wing %s)\n", $1, $2, from, $3, to; bad = 1
    nbad++
}
END {
    if (bad) { printf "check-layers: failed%s\n", nbad ? " (" nbad " include(s) break the rule of " table ")" : ""; exit bad }
    print "check-layers: every include keeps the layer rule"
}'
