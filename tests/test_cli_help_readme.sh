#!/bin/bash
# README.md documents the command line that --help describes, and nothing else:
# every command of `qtmesh --help` has a "### qtmesh CMD" section; every option of
# `qtmesh CMD --help` appears in that section, with the values the command accepts
# for it (from its "--opt must be a, b or c" message); every format extension of the
# help texts is in README; and every --option and command README's "Command line"
# section names exists. Fails listing what is missing or stale.
# Usage: bash test_cli_help_readme.sh QTMESH DATA_DIR
Q=$1
D=$2
README=$D/../../README.md
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
missing=()
[ -f "$README" ] || { echo "FAIL: no README at $README"; exit 1; }

# section START_REGEX FILE: the lines of FILE from the first heading matching the
# regex to the next heading of the same or a higher level
section() {
    awk -v re="$1" '
        /^#+ / { lvl = index($0, " ") - 1
                 if (on && lvl <= start) on = 0
                 if (!on && !done && $0 ~ re) { on = 1; done = 1; start = lvl; next } }
        on' "$2"
}
section '^## Command line' "$README" >"$T/cli.md"
[ -s "$T/cli.md" ] || { echo "FAIL: README has no '## Command line' section"; exit 1; }
# has FILE WORD: WORD appears in FILE as a whole word (not inside a longer option)
has() { grep -Eq -- "(^|[^A-Za-z0-9_-])$2([^A-Za-z0-9_-]|$)" "$1"; }

"$Q" --help >"$T/main.txt" || { echo "FAIL: qtmesh --help"; exit 1; }
cmds=$(sed -n '/^Commands:/,/^$/p' "$T/main.txt" | sed -n 's/^  \([a-z][a-z]*\) .*/\1/p')
[ -n "$cmds" ] || { echo "FAIL: no commands found in qtmesh --help"; exit 1; }
cp "$T/main.txt" "$T/all.txt"
# the top-level options (--help, --version) in the Command line section
for o in $(grep -oE -- '--[a-z][a-z0-9-]*' "$T/main.txt" | sort -u); do
    has "$T/cli.md" "$o" || missing+=("qtmesh $o")
done
for c in $cmds; do
    "$Q" "$c" --help >"$T/$c.txt" || { missing+=("qtmesh $c --help fails"); continue; }
    cat "$T/$c.txt" >>"$T/all.txt"
    section "^### .*qtmesh $c( |,|$)" "$T/cli.md" >"$T/$c.md"
    if [ ! -s "$T/$c.md" ]; then
        missing+=("a '### qtmesh $c' section")
        continue
    fi
    # options: the lines of the Options: list start with - after the indent
    opts=$(grep -E '^ +-' "$T/$c.txt" | grep -oE -- '(^|[ ,])--?[a-zA-Z][a-z0-9-]*' | tr -d ' ,' | sort -u)
    [ -n "$opts" ] || missing+=("(no options found in qtmesh $c --help)")
    for o in $opts; do
        has "$T/$c.md" "$o" || missing+=("qtmesh $c: $o")
        case "$o" in --*) ;; *) continue ;; esac
        # the values an option accepts, from the command's own error message
        "$Q" "$c" "$o=@probe@" >/dev/null 2>"$T/err"
        vals=$(sed -n "s/.*$o must be \(.*\), got '@probe@'.*/\1/p" "$T/err" | sed 's/,/ /g; s/ or / /g')
        for v in $vals; do
            has "$T/$c.md" "$v" || missing+=("qtmesh $c: $o $v")
        done
    done
done
# the file formats (extensions) the help texts name
for e in $(grep -oE '\.[a-z]{3,5}\b' "$T/all.txt" | sort -u); do
    grep -qF -- "$e" "$README" || missing+=("format $e")
done
# stale: every option README's Command line section names is in some help text
# (quoted messages, like a did-you-mean for a typo, are examples, not options)
sed 's/"[^"]*"//g' "$T/cli.md" >"$T/cli-unquoted.md"
for o in $(grep -oE -- '(^|[^A-Za-z0-9_-])--[a-z][a-z0-9-]*' "$T/cli-unquoted.md" | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u); do
    has "$T/all.txt" "$o" || missing+=("stale in README: $o (no --help lists it)")
done
for w in $(grep -oE 'qtmesh [a-z]+' "$T/cli.md" | awk '{ print $2 }' | sort -u); do
    "$Q" "$w" --help >/dev/null 2>&1 || missing+=("stale in README: qtmesh $w (not a command)")
done

if [ ${#missing[@]} -gt 0 ]; then
    echo "FAIL: README.md lacks (or has stale) what --help lists:"
    printf '  %s\n' "${missing[@]}"
    exit 1
fi
echo "test_cli_help_readme: all passed ($(echo $cmds | wc -w) commands)"
