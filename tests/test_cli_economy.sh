#!/bin/bash
# The default mesh of a .poly is the reduced one: valid against its input (every input
# vertex bit-exact, every segment a chain of mesh edges, holes empty), within the bound
# its construction claims (--stats fails otherwise), and at most LIMIT triangles, where
# LIMIT is Triangle 1.6's -pq20 count on the same file (measured with triangle-wasm,
# bench/economy.sh) times the factor given; --raw (the paper's construction) is larger.
# Usage: bash test_cli_economy.sh QTMESH DATA_DIR
Q=$1 D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }
# file, Triangle -pq20 triangles, allowed factor (percent)
while read -r f tri pct; do
    "$Q" mesh "$D/$f" -o "$T/d.ele" --stats --quiet >"$T/rep" || { say "$f: default mesh"; continue; }
    grep -q "result: valid" "$T/rep" || say "$f: check"
    grep -q "reduced, bounds: .*: hold" "$T/rep" || say "$f: construction line"
    "$Q" mesh "$D/$f" -o "$T/r.ele" --raw --quiet || say "$f: --raw"
    nd=$(head -1 "$T/d.ele" | awk '{print $1}'); nr=$(head -1 "$T/r.ele" | awk '{print $1}')
    echo "$f: default $nd triangles, raw $nr, Triangle -pq20 $tri"
    [ "$nd" -lt "$nr" ] || say "$f: default $nd not below raw $nr"
    [ $((nd * 100)) -le $((tri * pct)) ] || say "$f: $nd triangles > $pct% of Triangle's $tri"
done <<'LIST'
naca0012_box.poly 648 100
poly/koch4.poly 1290 100
square_holes.poly 29 120
LIST
[ $fail -eq 0 ] && echo "test_cli_economy: all passed"
exit $fail
