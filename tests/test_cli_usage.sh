#!/bin/bash
# Command-line usage: help and version, and every kind of usage error gives exit
# status 2 with a message on stderr (never silently ignored) and writes nothing;
# unknown options get a did-you-mean, Triangle's switches an explanation, an option
# given twice is refused, and with --json every error is also JSON on stdout.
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
grep -Eqx "qtmesh [0-9]+\.[0-9]+\.[0-9]+.*" "$T/stdout" && [ "$(wc -l <"$T/stdout")" -eq 1 ] || { echo "FAIL --version text"; cat "$T/stdout"; fail=1; }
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
says() { # says REGEX: the stderr of the last expect matches it
    grep -Eq -- "$1" "$T/stderr" || { echo "FAIL: stderr lacks /$1/:"; cat "$T/stderr"; fail=1; }
}
# did you mean: typos, abbreviations, one dash for two, commands
expect 2 "typo" -- mesh "$IN" -o "$T/out.msh" --coarse
says "unknown option '--coarse'; did you mean --coarsen\?"
expect 2 "typo with value" -- mesh "$IN" -o "$T/out.msh" --gurantee=acute
says "did you mean --guarantee\?"
expect 2 "ambiguous abbreviation" -- mesh "$IN" -o "$T/out.msh" --max 5
says "did you mean --max-vertices or --max-size\?"
expect 2 "one dash" -- mesh "$IN" -o "$T/out.msh" -quiet
says "did you mean --quiet\?"
expect 2 "check: typo" -- check "$T/x.msh" --reqire acute
says "did you mean --require\?"
expect 2 "no suggestion for nonsense" -- mesh "$IN" -o "$T/out.msh" --frobnicate
grep -q "did you mean" "$T/stderr" && { echo "FAIL: a suggestion for --frobnicate"; fail=1; }
expect 2 "command typo" -- mehs "$IN"
says "unknown command 'mehs'; did you mean mesh\?"
# Triangle's switches: what each one is in qtmesh
expect 2 "Triangle -q" -- mesh "$IN" -o "$T/out.msh" -q
says "looks like Triangle's switches"
says "-q: quality is always guaranteed.*--guarantee"
expect 2 "Triangle -pq30a0.1" -- mesh "$IN" -o "$T/out.msh" -pq30a0.1
says "^  -p: a .poly INPUT is always meshed"
says "^  -q30: quality is always guaranteed"
says "^  -a0.1: .*--max-size H.*maximum area for a region"
expect 2 "Triangle -Y" -- mesh "$IN" -o "$T/out.msh" -Y
says "^  -Y: "
expect 2 "Triangle -Q" -- mesh "$IN" -o "$T/out.msh" -Q
says "^  -Q: --quiet"
# the same option twice: refused, whichever spelling
expect 2 "-o twice" -- mesh "$IN" -o "$T/out.msh" -o "$T/out2.msh"
says "option -o given twice"
expect 2 "-o and --output" -- mesh "$IN" -o "$T/out.msh" --output="$T/out2.msh"
says "option --output given twice \(first as -o\)"
expect 2 "flag twice" -- mesh "$IN" -o "$T/out.msh" --stats --stats
says "option --stats given twice"
expect 2 "check: --require twice" -- check "$T/x.msh" --require acute --require aspect4
says "option --require given twice"
# --json: errors as {"ok": false, "error": ..., "exit": N} on stdout, message on stderr
PY=/usr/bin/python3
[ -x $PY ] || PY=$(command -v python3)
json_error() { # json_error EXIT: stdout is one JSON error object with that exit code
    if [ -n "$PY" ]; then
        $PY -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["ok"] is False and r["exit"]==int(sys.argv[2]) and r["error"], r' "$T/stdout" "$1" \
            || { echo "FAIL: stdout is not the JSON error:"; cat "$T/stdout"; fail=1; }
    else
        grep -q "\"ok\": false.*\"exit\": $1}" "$T/stdout" || { echo "FAIL: no JSON error"; fail=1; }
    fi
    [ -s "$T/stderr" ] || { echo "FAIL: --json error without a message on stderr"; fail=1; }
}
expect 2 "json: unknown option" -- mesh "$IN" -o "$T/out.msh" --json --coarse
json_error 2
grep -q 'did you mean --coarsen' "$T/stdout" || { echo "FAIL: JSON error lacks the suggestion"; fail=1; }
expect 2 "json: error before --json" -- mesh "$IN" -o "$T/out.msh" -o "$T/out2.msh" --json
json_error 2
expect 2 "json: Triangle switches" -- mesh "$IN" -o "$T/out.msh" -pq30 --json
json_error 2
expect 2 "json: bad value" -- mesh "$IN" -o "$T/out.msh" --json --guarantee=pretty
json_error 2
expect 1 "json: missing input file" -- mesh "$T/none.node" -o "$T/out.msh" --json
json_error 1
expect 2 "json: check usage" -- check "$T/x.msh" --json --require=square
json_error 2
expect 1 "json: check unreadable mesh" -- check "$T/none.msh" --json
json_error 1
expect 2 "a value --json is not --json" -- mesh "$IN" -o --json
[ -s "$T/stdout" ] && { echo "FAIL: -o --json printed JSON"; fail=1; }
expect 0 "json: success unchanged" -- mesh "$IN" -o "$T/out.msh" --json
grep -q '"ok": false' "$T/stdout" && { echo "FAIL: error JSON on success"; fail=1; }
grep -q '^{"input": ' "$T/stdout" || { echo "FAIL: JSON summary changed"; cat "$T/stdout"; fail=1; }
rm -f "$T"/out*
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
