#!/usr/bin/env python3
"""Markdown tables from the raw results of bench/size_tables.sh (OUT/raw/CASE/...).

    python3 bench/size_report.py OUT

Standard library only. Shows only what was measured: "-" for a missing figure, the exit
status or reason for a run that failed. MIT licence, see LICENSE.
"""
import json
import os
import sys

# the bound each mode promises for point sets (qtmesh check's "meets" keys)
MEETS = {"aspect": "aspect4", "nonobtuse": "nonobtuse", "acute": "acute"}
CGAL_MIN_ANGLE = 20.7048  # asin(sqrt(0.125)) in degrees, minus rounding


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return None


def read_json(path):
    s = read(path)
    if not s:
        return None
    i = s.find("{")
    try:
        return json.loads(s[i:]) if i >= 0 else None
    except ValueError:
        return None


def read_meta(path):
    meta = {}
    for line in (read(path) or "").splitlines():
        k, _, v = line.partition("=")
        meta[k] = v
    return meta


def num(x, digits=2):
    if x is None:
        return "-"
    if isinstance(x, int):
        return "{:,}".format(x).replace(",", " ")
    if abs(x) >= 1000:
        return "{:,.0f}".format(x).replace(",", " ")
    return "%.*f" % (digits, x)


def secs(x):
    if x is None:
        return "-"
    return "%.2f" % x if x >= 0.1 else "%.4f" % x


class Run:
    """One program run (qtmesh in one mode, or cgal_mesh2) and the checks of its output."""

    def __init__(self, d, tag):
        self.tag = tag
        self.rc = read(os.path.join(d, tag + ".rc"))
        self.rc = int(self.rc) if self.rc and self.rc.strip().lstrip("-").isdigit() else None
        self.out = read_json(os.path.join(d, tag + ".out"))
        self.err = (read(os.path.join(d, tag + ".err")) or "").strip()
        t = (read(os.path.join(d, tag + ".time")) or "").split("\n")
        t = [line for line in t if line.strip() and line.split()[0].replace(".", "").isdigit()]
        self.cpu = self.rss_mib = None
        if t and self.rc == 0:
            u, s, m = t[-1].split()[:3]
            self.cpu, self.rss_mib = float(u) + float(s), int(m) / 1024.0
        self.qc = read_json(os.path.join(d, tag + ".qcheck.out"))
        self.qc_rc = read(os.path.join(d, tag + ".qcheck.rc"))
        self.mc = read_json(os.path.join(d, tag + ".mc.out"))
        self.mc_rc = read(os.path.join(d, tag + ".mc.rc"))
        self.mc_skip = (read(os.path.join(d, tag + ".mc.skip")) or "").strip()

    @property
    def ran(self):
        return self.rc is not None

    @property
    def ok(self):
        return self.rc == 0 and self.out is not None

    @property
    def triangles(self):
        if self.qc and "triangles" in self.qc:
            return self.qc["triangles"]
        return self.out.get("triangles") if self.out else None

    def quality(self, key):
        """min_angle_deg / max_aspect from qtmesh check, else the program's own report."""
        for src in (self.qc, self.out):
            if src and isinstance(src.get(key), (int, float)):
                return float(src[key])
        return None

    def failure(self):
        if self.rc is None:
            return "not run"
        if self.rc == 124:
            return "timeout"
        first = self.err.splitlines()[0] if self.err else ""
        # "qtmesh mesh: /path/IN.node: message" -> "message"
        parts = first.split(": ")
        if len(parts) > 2 and "/" in parts[1]:
            first = ": ".join(parts[2:])
        if "out of memory" in self.err or "Cannot allocate" in self.err or self.rc in (134, 137, 139):
            return "rc %d (memory limit?) %s" % (self.rc, first[:80])
        return "rc %d: %s" % (self.rc, first[:160])

    def verdict(self):
        """'qtmesh check verdict / meshcheck verdict'."""
        if not self.ok:
            return "-"
        if self.qc is None:
            q = "check failed (rc %s)" % (self.qc_rc or "?").strip()
        else:
            q = "valid" if self.qc.get("valid") else "INVALID"
        if self.mc_skip:
            m = self.mc_skip.replace("skipped: ", "skipped, ")
        elif self.mc is None:
            m = "meshcheck error (rc %s)" % (self.mc_rc or "?").strip()
        elif self.mc.get("valid"):
            m = "valid"
        else:
            m = "INVALID: " + ", ".join(self.mc.get("failed_checks") or [])
        return "%s / %s" % (q, m)

    def meets(self, mode):
        key = MEETS.get(mode.split("_")[0])
        if not (self.qc and key and "meets" in self.qc):
            return "-"
        return "yes" if self.qc["meets"].get(key) else "NO"


def per(a, n):
    return a / n if a is not None and n else None


def ratio(a, b):
    return a / b if a is not None and b else None


def mode_name(tag):
    return "aspect, `--domain box`" if tag == "box" else tag.replace("_coarsen", "+coarsen")


DOMAIN = {"bbox": "bounding box", "square": "bounding square", "pslg": "PSLG"}


def mesh_cells(r, n):
    """Triangles, per input vertex, min angle, max aspect and CPU of run r (or why not)."""
    if r and r.ok:
        return [num(r.triangles), num(per(r.triangles, n)), num(r.quality("min_angle_deg")),
                num(r.quality("max_aspect"), 3), secs(r.cpu)]
    return [r.failure() if r else "not run", "-", "-", "-", "-"]

def main():
    if len(sys.argv) != 2:
        sys.exit("usage: size_report.py OUT")
    out = sys.argv[1]
    env = read_meta(os.path.join(out, "env"))
    raw = os.path.join(out, "raw")
    cases = []
    for name in os.listdir(raw) if os.path.isdir(raw) else []:
        d = os.path.join(raw, name)
        meta = read_meta(os.path.join(d, "meta"))
        if not meta.get("kind"):
            continue
        tags = [m.replace("+", "_") for m in meta.get("modes", "").split()]
        runs = {t: Run(d, t) for t in tags}
        cases.append((meta, name, runs, Run(d, "cgal")))
    order = [l.split("|")[0] for l in (read(os.path.join(out, "order")) or "").split()]
    cases.sort(key=lambda c: (c[1] not in order, order.index(c[1]) if c[1] in order else 0,
                              int(c[0].get("n") or 0), c[1]))

    P = print
    P("- date: %s; commit %s; %s; CPU %s" % (env.get("date"), env.get("commit"),
                                             env.get("host"), env.get("cpu")))
    P("- load average at start %s, at end %s" % (env.get("load_start"), env.get("load_end")))
    P("- qtmesh: `%s`; CGAL peer: `%s`; qtmesh `--domain`: %s" %
      (env.get("qtmesh"), env.get("cgal"), "yes" if env.get("have_domain") == "1" else "not in this build"))
    if env.get("mc_note"):
        P("- meshcheck.py: %s" % env.get("mc_note"))
    P("")

    pslg = [c for c in cases if c[0]["kind"] == "pslg"]
    if pslg:
        P("#### PSLGs (issue 3): qtmesh default mode vs CGAL Delaunay_mesher_2 (20.7 degrees)")
        P("")
        P("| case | input vertices | qtmesh triangles | tri/vertex | min angle | max aspect | "
          "CPU s | `--coarsen` triangles | CGAL triangles | CGAL tri/vertex | CGAL min angle | "
          "CGAL max aspect | CGAL CPU s | qtmesh / CGAL | check qtmesh (qtmesh check / meshcheck) | "
          "check CGAL |")
        P("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|")
        for meta, name, runs, cg in pslg:
            n = int(meta["n"])
            q, qc = runs.get("aspect"), runs.get("aspect_coarsen")
            row = [name, num(n)]
            row += mesh_cells(q, n)
            row.append(num(qc.triangles) if qc and qc.ok else (qc.failure() if qc else "-"))
            row += mesh_cells(cg, n)
            row.append(num(ratio(q.triangles if q and q.ok else None,
                                 cg.triangles if cg.ok else None), 1))
            row += [q.verdict() if q else "-", cg.verdict()]
            P("| " + " | ".join(row) + " |")
        P("")

    pts = [c for c in cases if c[0]["kind"] == "points"]
    if pts:
        P("#### Point sets (issue 4): every mode vs the Theorem 1 mode and CGAL (20.7 degrees)")
        P("")
        P("qtmesh meshes its root box unless the mode says `--domain box`; CGAL meshes the "
          "domain named in the next table (the bounding box; for the graded pairs the bounding square).")
        P("")
        P("| case | points | mode | triangles | tri/point | min angle | max aspect | bound met | "
          "CPU s | / Theorem 1 | CGAL tri/point | / CGAL | check (qtmesh check / meshcheck) |")
        P("|---|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---|")
        for meta, name, runs, cg in pts:
            n = int(meta["n"])
            base = runs.get("aspect")
            base_t = base.triangles if base and base.ok else None
            cg_t = cg.triangles if cg.ok else None
            for tag, r in runs.items():
                row = [name, num(n), mode_name(tag)]
                if r.ok:
                    t = r.triangles
                    row += [num(t), num(per(t, n)), num(r.quality("min_angle_deg")),
                            num(r.quality("max_aspect"), 3), r.meets(tag), secs(r.cpu),
                            num(ratio(t, base_t), 3), num(per(cg_t, n)), num(ratio(t, cg_t), 1),
                            r.verdict()]
                else:
                    row += [r.failure()] + ["-"] * 9
                P("| " + " | ".join(row) + " |")
        P("")
        P("#### Summary per mode (ranges over the cases above)")
        P("")
        P("| mode | cases | tri/point | / Theorem 1 | / CGAL | min angle | max aspect | failed runs | "
          "qtmesh check valid | meshcheck valid / checked |")
        P("|---|---:|---|---|---|---|---|---:|---:|---:|")
        tags = []
        for _, _, runs, _ in pts:
            tags += [t for t in runs if t not in tags]
        for tag in tags:
            rows = []
            fails = 0
            for meta, name, runs, cg in pts:
                r = runs.get(tag)
                if r is None:
                    continue
                if not r.ok:
                    fails += 1
                    continue
                n = int(meta["n"])
                base = runs.get("aspect")
                rows.append((name, per(r.triangles, n),
                             ratio(r.triangles, base.triangles if base and base.ok else None),
                             ratio(r.triangles, cg.triangles if cg.ok else None),
                             r.quality("min_angle_deg"), r.quality("max_aspect"), r))

            def rng(i, d=2):
                v = [(x[i], x[0]) for x in rows if x[i] is not None]
                if not v:
                    return "-"
                lo, hi = min(v), max(v)
                return "%s (%s) .. %s (%s)" % (num(lo[0], d), lo[1], num(hi[0], d), hi[1])
            qv = sum(1 for x in rows if x[6].qc and x[6].qc.get("valid"))
            mcn = sum(1 for x in rows if x[6].mc is not None)
            mcv = sum(1 for x in rows if x[6].mc and x[6].mc.get("valid"))
            P("| %s | %d | %s | %s | %s | %s | %s | %d | %d | %d / %d |" %
              (mode_name(tag), len(rows) + fails, rng(1), "1" if tag == "aspect" else rng(2, 3), rng(3), rng(4), rng(5, 3),
               fails, qv, mcv, mcn))
        P("")
        P("#### CGAL on the point sets (`cgal_mesh2 --bbox`, or `--square 1` for the bounding square)")
        P("")
        P("| case | points | CGAL domain | CGAL triangles | tri/point | min angle | max aspect | CPU s (process) | "
          "CPU s (CDT + refine) | domain area | qtmesh (aspect, root box) meshed area / CGAL's | check (qtmesh check / meshcheck) |")
        P("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        for meta, name, runs, cg in pts:
            n = int(meta["n"])
            base = runs.get("aspect")
            if not cg.ok:
                P("| %s | %s | %s | %s |%s" % (name, num(n), DOMAIN.get(meta.get("cgal_domain"), "-"),
                                              cg.failure(), " - |" * 8))
                continue
            qa = base.qc.get("area") if base and base.qc else None
            ca = cg.qc.get("area") if cg.qc else cg.out.get("area")
            P("| " + " | ".join([name, num(n), DOMAIN.get(meta.get("cgal_domain"), "-"), num(cg.triangles), num(per(cg.triangles, n)),
                                 num(cg.quality("min_angle_deg")), num(cg.quality("max_aspect"), 3),
                                 secs(cg.cpu), secs(cg.out.get("cpu_s")), "%.4g" % ca if ca else "-",
                                 num(ratio(qa, ca), 1), cg.verdict()]) + " |")
        P("")


if __name__ == "__main__":
    main()
