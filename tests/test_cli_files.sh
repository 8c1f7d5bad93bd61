#!/bin/bash
# Output files (issue 11 class 5): an output never replaces the input it is made from,
# a set (.node + .ele) is all or nothing and keeps the existing files when one of them
# cannot be written, a symlinked output is written through the link (the link stays),
# a name of 249 characters works, and a full disk or a file-size limit is an error
# that leaves no temporary file.
# Usage: bash test_cli_files.sh QTMESH DATA_DIR
Q=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
D=$(cd "$2" && pwd)
T=$(mktemp -d)
trap 'umount "$T/mnt" 2>/dev/null; rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }
no_temp() { ls -A "$1" | grep -q '\.tmp' && say "$2: temporary file left: $(ls -A "$1" | grep '\.tmp')"; }
cd "$T" || exit 1
cp "$D/uniform_1e3.node" pts.node

# 1. the input is never overwritten
cp "$D/poly/good/separate_node.poly" box.poly
cp "$D/poly/good/separate_node.node" box.node
sum=$(md5sum <box.node)
"$Q" mesh box.poly -o box.node --quiet 2>err
[ $? = 2 ] && grep -q "would replace the input" err || say "mesh box.poly -o box.node: $(cat err)"
"$Q" mesh box.poly -o box.ele --quiet 2>err
[ $? = 2 ] || say "mesh box.poly -o box.ele (writes box.node) was not refused"
[ "$(md5sum <box.node)" = "$sum" ] || say "box.node changed"
"$Q" mesh pts.node -o pts.edge --quiet 2>err
[ $? = 2 ] || say "mesh pts.node -o pts.edge (writes pts.node) was not refused"
"$Q" mesh pts.node -o m.node --quiet || say "mesh pts.node -o m.node failed"
"$Q" mesh pts.node -o m.msh --quiet || say "mesh pts.node -o m.msh failed"
for pair in "m.node m.node" "m.ele m.node" "m.node m.ele" "m.msh m.msh" "m.node m.neigh"; do
    set -- $pair
    before=$(cat m.node m.ele m.msh | md5sum)
    "$Q" convert "$1" "$2" 2>err
    rc=$?
    [ $rc = 2 ] && grep -q "would replace the input" err || say "convert $1 $2: exit $rc: $(cat err)"
    [ "$(cat m.node m.ele m.msh | md5sum)" = "$before" ] || say "convert $1 $2 changed its input"
done
ln -s m.msh alias.msh
"$Q" convert alias.msh m.msh 2>/dev/null && say "convert through a link to the input was not refused"
"$Q" convert m.msh c.node || say "convert m.msh c.node failed"

# 2. a set is all or nothing: a directory where one file goes keeps the other
cp m.node s.node
cp m.ele keep.ele
mkdir s.ele
"$Q" mesh "$D/circle_1000.node" -o s.node --quiet 2>err
[ $? = 1 ] && grep -q "s.ele" err || say "a directory as s.ele: $(cat err)"
cmp -s s.node m.node || say "s.node was replaced or deleted though s.ele could not be written"
rmdir s.ele
cp m.ele s.ele
rm s.node
mkdir s.node
"$Q" mesh "$D/circle_1000.node" -o s.ele --quiet 2>/dev/null && say "a directory as s.node accepted"
cmp -s s.ele keep.ele || say "s.ele was replaced or deleted though s.node could not be written"
no_temp . "directory in the set"

# 3. symlinks are written through, never replaced
ln -s target.vtu link.vtu                 # dangling: the target is created
"$Q" mesh pts.node -o link.vtu --quiet || say "dangling link: exit $?"
[ -L link.vtu ] && [ -f target.vtu ] && [ ! -L target.vtu ] || say "dangling link: $(ls -l link.vtu target.vtu 2>&1)"
mkdir sub
ln -s ../target.vtu sub/rel.vtu           # relative to the link's directory
echo old >target.vtu
"$Q" mesh pts.node -o sub/rel.vtu --quiet || say "relative link: exit $?"
[ -L sub/rel.vtu ] && grep -q VTKFile target.vtu || say "relative link: target not written"
no_temp sub "relative link"
ln -s /dev/null null.vtu
"$Q" mesh pts.node -o null.vtu --quiet || say "link to /dev/null: exit $?"
[ -L null.vtu ] && [ -c /dev/null ] || say "link to /dev/null replaced"
if [ -w /dev/full ]; then
    ln -s /dev/full full.vtu
    "$Q" mesh pts.node -o full.vtu --quiet 2>err
    [ $? = 1 ] && grep -q "No space left" err || say "link to /dev/full: $(cat err)"
    [ -L full.vtu ] || say "link to /dev/full replaced"
fi
no_temp . "symlinks"

# 4. a 249-character name (the temporary must still fit NAME_MAX)
long=$(printf 'n%.0s' $(seq 245)).vtu
"$Q" mesh pts.node -o "$long" --quiet 2>err || say "249-character name: $(cat err)"
[ -f "$long" ] || say "249-character name not written"
no_temp . "long name"

# 5. a file-size limit (SIGXFSZ ignored: EFBIG) and a full disk leave no temporary
(ulimit -f 16; "$Q" mesh "$D/circle_1000.node" -o big.vtu --quiet 2>err; echo $? >rc)
[ "$(cat rc)" = 1 ] && grep -q "File too large" err || say "ulimit -f: exit $(cat rc): $(cat err)"
[ -e big.vtu ] && say "ulimit -f: big.vtu written"
no_temp . "ulimit -f"
mkdir mnt
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=64k tmpfs mnt 2>/dev/null; then
    "$Q" mesh "$D/circle_1000.node" -o mnt/o.node --quiet 2>err
    [ $? = 1 ] && grep -q "No space left" err || say "full tmpfs: $(cat err)"
    [ -z "$(ls -A mnt)" ] || say "full tmpfs: left $(ls -A mnt)"
    umount mnt
else
    echo "test_cli_files: full-disk case skipped (needs root and tmpfs)"
fi
[ $fail = 0 ] && echo "test_cli_files: ok"
exit $fail
