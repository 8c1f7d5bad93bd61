#!/usr/bin/env python3
"""Markdown tables from the raw results of bench/economy.sh (python3 stdlib only).

    python3 bench/economy_report.py OUT      # OUT as given to economy.sh --out

Per input: qtmesh's default and --raw triangle counts, Triangle's (triangle-wasm)
with q20 and q30, the ratio default / Triangle q20, qtmesh's wall time and peak RSS
(default run) and `qtmesh check` of the default output (validity, max aspect, min
angle). Point sets are compared on Triangle's domain, the convex hull
(qtmesh --domain hull); qtmesh's own default domain (the quadtree root box) is in a
second column. A run that failed, was rejected or timed out is shown as such (its
exit status and the last line of its stderr), never left out.
"""
import json
import os
import re
import statistics
import sys

SUMMARY = re.compile(r"-> (\d+) vertices, (\d+) triangles")
DOMAIN = re.compile(r"triangles; ([a-z ]+?)(?:, |\s*\()")


def read(path, default=None):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return default


def input_size(path):
    """(points, segments or None) from the file's headers."""
    try:
        lines = []
        with open(path) as f:
            for raw in f:
                s = raw.split("#", 1)[0].split()
                if s:
                    lines.append(s)
                    if not path.endswith(".poly") or len(lines) > 1 and len(lines) > int(lines[0][0]) + 1:
                        break
        n = int(lines[0][0])
        if path.endswith(".poly"):
            return n, int(lines[n + 1][0]) if len(lines) > n + 1 else None
        return n, None
    except (OSError, ValueError, IndexError):
        return None, None


def last_line(text):
    lines = [l.strip() for l in (text or "").splitlines() if l.strip()]
    return lines[-1] if lines else ""


class Run:
    """One qtmesh run: status, counts, time, memory, check."""

    def __init__(self, d, name):
        self.name = name
        self.present = os.path.exists(os.path.join(d, name + ".rc"))
        self.fallback = read(os.path.join(d, name + ".fallback"))
        self.ok = False
        self.tri = self.vert = None
        self.wall = self.rss_kib = None
        self.status = "not run"
        self.check = None
        self.check_status = "-"
        self.domain = None
        if not self.present:
            return
        rc = int((read(os.path.join(d, name + ".rc"), "-1").strip() or "-1"))
        err = read(os.path.join(d, name + ".stderr"), "")
        t = last_line(read(os.path.join(d, name + ".time"), "")).split()
        if len(t) == 2:
            try:
                self.wall, self.rss_kib = float(t[0]), int(t[1])
            except ValueError:
                pass
        dm = DOMAIN.findall(err)
        self.domain = dm[-1] if dm else None
        m = SUMMARY.findall(err)
        if m:
            self.vert, self.tri = int(m[-1][0]), int(m[-1][1])
        elif rc == 0:
            c = read(os.path.join(d, name + ".ele_count"))
            if c and c.strip().isdigit():
                self.tri = int(c)
        if rc == 0:
            self.ok = self.tri is not None
            self.status = "ok" if self.ok else "rc 0 but no triangle count"
        else:
            what = {124: "timeout", 137: "killed (SIGKILL)", 2: "rejected (usage)"}.get(rc, "failed")
            msg = re.sub(r"^qtmesh mesh: [^:]*: ", "", last_line(err)).replace("|", "/")
            if len(msg) > 160:
                msg = msg[:160].rsplit(" ", 1)[0] + " ..."
            self.status = "%s, rc %d%s" % (what, rc, (": " + msg) if msg else "")
        skipped = read(os.path.join(d, name + ".check.skipped"))
        if skipped:
            self.check_status = skipped.strip()
        elif os.path.exists(os.path.join(d, name + ".check.rc")):
            crc = read(os.path.join(d, name + ".check.rc"), "").strip()
            try:
                self.check = json.loads(read(os.path.join(d, name + ".check.json"), ""))
                self.check_status = "valid" if self.check.get("valid") else "INVALID"
            except ValueError:
                self.check_status = "check failed, rc %s: %s" % (
                    crc, last_line(read(os.path.join(d, name + ".check.stderr"), ""))[:120])


class Tri:
    def __init__(self, d, q):
        self.q = q
        self.tri = None
        self.status = "not run"
        text = read(os.path.join(d, "tri_q%d.json" % q))
        if text is None:
            return
        try:
            j = json.loads(last_line(text))
        except ValueError:
            self.status = "failed: %s" % last_line(read(os.path.join(d, "tri_q%d.stderr" % q), ""))[:120]
            return
        if "triangles" in j:
            self.tri = int(j["triangles"])
            self.status = "ok"
        else:
            self.status = "failed: %s" % str(j.get("error", "?")).replace("|", "/")[:160]


def fnum(n):
    if n is None:
        return "-"
    s = "{:,}".format(n).replace(",", " ")
    return s


def ftri(run):
    if not run.present:
        return "not run"
    if run.ok:
        return fnum(run.tri)
    return run.status


def fratio(a, b):
    if a is None or b is None or b == 0:
        return "-"
    r = a / b
    return "%.2f" % r if r < 100 else "%.0f" % r


def fwall(run):
    """Wall seconds, also of a failed run (until it failed)."""
    return "%.2f" % run.wall if run.present and run.wall is not None else "-"


def fmib(run):
    return "%.0f" % (run.rss_kib / 1024.0) if run.present and run.rss_kib is not None else "-"


def fcheck(run, key, digits):
    if run.check and key in run.check and run.check[key] is not None:
        return ("%%.%df" % digits) % run.check[key]
    return "-"


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: economy_report.py OUT\n")
        return 2
    out = sys.argv[1]
    meta = {}
    for line in (read(os.path.join(out, "meta.txt"), "") or "").splitlines():
        k, _, v = line.partition(" ")
        meta[k] = v
    cases = []
    for line in (read(os.path.join(out, "cases.txt"), "") or "").splitlines():
        if line.strip():
            name, path = line.split(None, 1)
            cases.append((name, path))

    print("Command `%s`, %s, qtmesh commit %s%s, triangle-wasm %s (node %s)." % (
        meta.get("command", "bench/economy.sh"), meta.get("date", "?"), meta.get("commit", "?"),
        " (working tree with %s modified files under src/ include/ tools/)" % meta["dirty"]
        if meta.get("dirty", "0") not in ("0", "") else "",
        meta.get("triangle_wasm", "?"), meta.get("node", "?")))
    if meta.get("vmem_kib"):
        print("\nEvery run had an address-space limit of %.0f GiB (`ulimit -v`, so \"out of memory\" "
              "can mean that limit) and a %s s timeout; Triangle (WebAssembly) has at most a 1000 MB heap." % (
                  int(meta["vmem_kib"]) / 1048576.0, meta.get("timeout", "?")))
    if meta.get("have_raw") == "0":
        print("\nThe qtmesh CLI had no `--raw` at this commit: the raw columns repeat the "
              "default run (the old default, no flags), marked (=).")
    print()

    point_rows, poly_rows = [], []
    ratios, raw_ratios, poly_fail = [], [], []
    for name, path in cases:
        d = os.path.join(out, "raw", name)
        if not os.path.isdir(d):
            continue
        npts, nseg = input_size(path)
        t20, t30 = Tri(d, 20), Tri(d, 30)
        is_poly = path.endswith(".poly")
        new_cli = meta.get("have_raw") != "0"
        if is_poly:
            dflt, raw, root = Run(d, "default"), Run(d, "raw"), None
        elif new_cli:
            dflt, raw, root = Run(d, "default"), Run(d, "raw"), Run(d, "root_raw")
        else:
            dflt, raw, root = Run(d, "hull"), Run(d, "raw_hull"), Run(d, "default")
        if raw.fallback:
            raw_txt = ("%s (=)" % ftri(dflt)) if dflt.ok else "(= default)"
            raw_tri = dflt.tri if dflt.ok else None
            raw_ok = dflt.ok
        else:
            raw_txt = ftri(raw)
            raw_tri = raw.tri if raw.ok else None
            raw_ok = raw.ok
        t20s = fnum(t20.tri) if t20.tri is not None else t20.status
        t30s = fnum(t30.tri) if t30.tri is not None else t30.status
        r = dflt.tri / t20.tri if dflt.ok and t20.tri else None
        rr = raw_tri / t20.tri if raw_ok and raw_tri is not None and t20.tri else None
        valid = dflt.check_status if dflt.ok else "-"
        if not raw.fallback and raw.ok:
            valid += " / " + raw.check_status
        row = [name, fnum(npts) if nseg is None else "%s / %s" % (fnum(npts), fnum(nseg))]
        dtxt = ftri(dflt)
        if not is_poly and dflt.ok and dflt.domain and dflt.domain != "convex hull":
            dtxt += " (%s)" % dflt.domain
        if raw.ok and not raw.fallback and raw.domain and raw.domain != "convex hull" and not is_poly:
            raw_txt += " (%s)" % raw.domain
        row += [dtxt, raw_txt, t20s, t30s, fratio(dflt.tri if dflt.ok else None, t20.tri),
                fratio(raw_tri, t20.tri), fwall(dflt), fmib(dflt),
                fcheck(dflt, "max_aspect", 3), fcheck(dflt, "min_angle_deg", 2), valid]
        if not is_poly and dflt.ok and dflt.domain and dflt.domain != "convex hull":
            row[-7] += " (other domain)"
        if not is_poly and raw_ok and not raw.fallback and raw.domain and raw.domain != "convex hull":
            row[-6] += " (other domain)"
        if root is not None:
            row.insert(4, ftri(root))
        if is_poly:
            poly_rows.append(row)
            if r is not None:
                ratios.append(r)
            else:
                poly_fail.append(name)
            if rr is not None:
                raw_ratios.append(rr)
        else:
            point_rows.append(row)

    tail = ["default / q20", "raw / q20", "qtmesh wall s", "peak RSS MiB", "max aspect",
            "min angle", "qtmesh check (default / raw)"]
    if point_rows:
        if meta.get("have_raw") != "0":
            print("#### Point sets (.node): qtmesh against Triangle `-zq` (convex hull)\n")
            hdr = ["input", "points", "qtmesh default", "qtmesh `--raw`",
                   "qtmesh `--raw --domain root`", "Triangle q20", "Triangle q30"] + tail
        else:
            print("#### Point sets (.node): qtmesh `--domain hull` against Triangle `-zq` (both mesh the convex hull)\n")
            hdr = ["input", "points", "qtmesh `--domain hull`", "qtmesh `--raw --domain hull`",
                   "qtmesh default, root box", "Triangle q20", "Triangle q30"] + tail
        print("| " + " | ".join(hdr) + " |")
        print("|" + "|".join(["---"] + ["---:"] * (len(hdr) - 2) + ["---"]) + "|")
        for row in point_rows:
            print("| " + " | ".join(row) + " |")
        if meta.get("have_raw") != "0":
            print("\nqtmesh's default and `--raw` mesh the convex hull, Triangle's domain, unless marked "
                  "(the default falls back to the root box, with a warning, when the hull mesher "
                  "refuses the input); `--raw --domain root` is the paper's construction in the whole "
                  "quadtree root box, a larger domain, for reference. The ratios, time, memory and "
                  "check columns are of the default run (time and memory also when it failed: until "
                  "it failed).\n")
        else:
            print("\nThe ratios, time, memory and check columns are of the `--domain hull` run (time and "
                  "memory also when it failed: until it failed); the "
                  "root-box column is qtmesh with no flags at all (it meshes the whole quadtree root "
                  "box, a larger domain than Triangle's).\n")
    if poly_rows:
        print("#### PSLGs (.poly, bench/gen_poly.py): qtmesh against Triangle `-pzq`\n")
        hdr = ["input", "points / segments", "qtmesh default", "qtmesh `--raw`",
               "Triangle q20", "Triangle q30"] + tail
        print("| " + " | ".join(hdr) + " |")
        print("|" + "|".join(["---"] + ["---:"] * (len(hdr) - 2) + ["---"]) + "|")
        for row in poly_rows:
            print("| " + " | ".join(row) + " |")
        print()
        if ratios:
            line = "Median default / Triangle q20 over the %d .poly inputs where both ran: **%.2f** (range %.2f .. %.2f)" % (
                len(ratios), statistics.median(ratios), min(ratios), max(ratios))
            if raw_ratios and meta.get("have_raw") != "0":
                line += "; median raw / q20: %.2f" % statistics.median(raw_ratios)
            print(line + "." + (" No ratio (a run failed) for: %s." % ", ".join(poly_fail) if poly_fail else ""))
        else:
            print("No .poly input has both a qtmesh default and a Triangle q20 count.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
