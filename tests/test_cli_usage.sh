#!/bin/bash
# Command-line usage: help and version, and every kind of usage error gives exit
# status 2 with a message on stderr (never silently ignored) and writes nothing.
# Usage: bash test_cli_usage.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
IN=$D/uniform_1e3.node

expect() { # expect STATUS DESCRIPTION -- ARGS...
    local want=$1 what=$2
    shift 3
    "$Q" "$@" >"$T/stdout" 2>"$T/stderr"
    local rc=$?
    if [ $rc -ne "$want" ]; then
        echo "FAIL ($what): qtmesh $*: exit $rc, expected $want"; cat "$T/stderr"; fail=1
    elif [ "$want" -eq 2 ] && [ ! -s "$T/stderr" ]; then
        echo "FAIL ($what): qtmesh $*: no message on stderr"; fail=1
    fi
    if ls "$T"/out* >/dev/null 2>&1 && [ "$want" -ne 0 ]; then
        echo "FAIL ($what): output file left behind"; ls "$T"; fail=1
    fi
    rm -f "$T"/out*
}

expect 0 "help" -- --help
grep -q "Usage: qtmesh" "$T/stdout" || { echo "FAIL --help text"; fail=1; }
expect 0 "version" -- --version
grep -q "^qtmesh [0-9]" "$T/stdout" || { echo "FAIL --version text"; fail=1; }
expect 0 "mesh help" -- mesh --help
grep -q -- "--guarantee" "$T/stdout" || { echo "FAIL mesh --help text"; fail=1; }
expect 0 "check help" -- check --help
expect 2 "no command" --
expect 2 "unknown command" -- frobnicate
expect 2 "unknown flag" -- mesh "$IN" -o "$T/out.msh" --frobnicate
expect 2 "unknown flag with value" -- mesh "$IN" -o "$T/out.msh" --colour=red
expect 2 "unknown short flag" -- mesh "$IN" -o "$T/out.msh" -x
expect 2 "abbreviated flag" -- mesh "$IN" -o "$T/out.msh" --guar aspect
expect 2 "missing value" -- mesh "$IN" -o "$T/out.msh" --max-vertices
expect 2 "missing -o value" -- mesh "$IN" -o
expect 2 "missing output" -- mesh "$IN"
expect 2 "missing input" -- mesh -o "$T/out.msh"
expect 2 "two inputs" -- mesh "$IN" "$IN" -o "$T/out.msh"
expect 2 "flag with value" -- mesh "$IN" -o "$T/out.msh" --stats=yes
expect 2 "bad guarantee" -- mesh "$IN" -o "$T/out.msh" --guarantee=pretty
expect 2 "non-numeric" -- mesh "$IN" -o "$T/out.msh" --max-size abc
expect 2 "trailing junk in number" -- mesh "$IN" -o "$T/out.msh" --max-size 1e-5x
expect 2 "negative size" -- mesh "$IN" -o "$T/out.msh" --max-size=-1
expect 2 "nan size" -- mesh "$IN" -o "$T/out.msh" --max-size nan
expect 2 "fractional count" -- mesh "$IN" -o "$T/out.msh" --max-vertices 2.5
expect 2 "unknown output extension" -- mesh "$IN" -o "$T/out.xyz"
expect 2 "unknown input extension" -- mesh "$D/README.md" -o "$T/out.msh"
expect 2 "check: unknown flag" -- check "$T/x.msh" --frobnicate
expect 2 "check: bad require" -- check "$T/x.msh" --require=square
expect 2 "check: missing mesh" -- check
expect 2 "check: missing --input value" -- check "$T/x.msh" --input
expect 2 "convert: one argument" -- convert "$T/x.msh"
# an output that would replace the input (directly or as the .node half of a pair)
cp "$IN" "$T/pts.node"
expect 2 "output replaces input (pair)" -- mesh "$T/pts.node" -o "$T/pts.ele"
expect 2 "output replaces input" -- mesh "$T/pts.node" -o "$T/pts.node"
cmp -s "$IN" "$T/pts.node" || { echo "FAIL: input was modified"; fail=1; }
# accepted forms: --opt=value, --opt value, C float syntax for numbers
expect 0 "--opt=value" -- mesh "$IN" --output="$T/out.msh" --max-size=1e3 --quiet
expect 0 "--opt value" -- mesh "$IN" --output "$T/out.msh" --max-size 0x1p10 --quiet
expect 0 "-oFILE" -- mesh "$IN" -o"$T/out.msh" --max-vertices=1e7 --quiet
expect 0 "-- ends options" -- mesh -o "$T/out.msh" --quiet -- "$IN"
[ $fail -eq 0 ] && echo "test_cli_usage: all passed"
exit $fail
