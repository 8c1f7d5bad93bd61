#!/usr/bin/env python3
"""Turns the raw results of bench/run.sh (OUT/raw/CASE/...) into markdown tables.

    python3 bench/report.py OUT

Standard library only. Prints only numbers that were measured; a missing measurement is
shown as "-", a failed one as FAIL/rejected with the reason. MIT licence, see LICENSE.
"""
import json
import os
import re
import statistics
import sys

TARGET_1E6_WHOLE_S = 2.5      # half of Triangle 1.6 -q20 (about 5 s on this machine)
TARGET_TRI_PER_S = 20e6       # in-memory generation, one core
TARGET_BYTES_PER_TRI = 48.0   # peak memory per output triangle
TARGET_SCALING = 1.5          # time per triangle 1e4 -> 1e6


def read(path, default=None):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return default


def read_json(path):
    s = read(path)
    if not s:
        return None
    try:
        return json.loads(s)
    except ValueError:
        # tolerate a trailing line of text after the object
        m = re.search(r"\{.*\}", s, re.S)
        if m:
            try:
                return json.loads(m.group(0))
            except ValueError:
                return None
        return None


def floats(path):
    s = read(path)
    if not s:
        return []
    out = []
    for line in s.split():
        try:
            out.append(float(line))
        except ValueError:
            pass
    return out


def find_key(obj, names):
    """First value of any key in names, searching the JSON tree depth-first."""
    if isinstance(obj, dict):
        for k in names:
            if k in obj and not isinstance(obj[k], (dict, list)):
                return obj[k]
        for v in obj.values():
            r = find_key(v, names)
            if r is not None:
                return r
    elif isinstance(obj, list):
        for v in obj:
            r = find_key(v, names)
            if r is not None:
                return r
    return None


def fmt(x, spec="{:.3g}"):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    return spec.format(x)


def fsec(x):
    if x is None:
        return "-"
    if x < 0.01:
        return "{:.4f}".format(x)
    if x < 10:
        return "{:.3f}".format(x)
    return "{:.1f}".format(x)


def cgal_time(j):
    if not j:
        return "-"
    w = fsec(j["cdt_s"] + j["refine_s"])
    return w + (" / " + fsec(j["cpu_s"]) if "cpu_s" in j else "")


def fint(x):
    return "-" if x is None else "{:,}".format(int(x)).replace(",", " ")


REJECT_RE = re.compile(r"unknown|unsupported|not (yet )?(supported|implemented)|invalid option|"
                       r"unrecognized|usage", re.I)


class Case:
    def __init__(self, d):
        self.dir = d
        meta = {}
        for line in (read(os.path.join(d, "meta"), "") or "").splitlines():
            if "=" in line:
                k, v = line.split("=", 1)
                meta[k] = v
        self.name = meta.get("name", os.path.basename(d))
        self.guar = meta.get("guarantee", "aspect")
        self.kind = meta.get("kind", "node")
        self.n = int(meta.get("n", "0") or 0)
        self.row = os.path.basename(d)
        p = lambda f: os.path.join(d, f)
        # whole process
        self.cli_rc = read(p("cli_rc"))
        self.cli_rc = int(self.cli_rc) if self.cli_rc else None
        self.cli_times = floats(p("cli_times"))
        self.cli_rss = floats(p("cli_rss"))
        self.cli_cpu = floats(p("cli_cpu"))
        self.cli_err = (read(p("cli_stderr"), "") or "").strip()
        t = floats(p("cli_triangles"))
        self.cli_tri = int(t[0]) if t else None
        self.cli_status = None
        if self.cli_rc not in (None, 0):
            first = self.cli_err.splitlines()[0] if self.cli_err else ""
            first = re.sub(r"^qtmesh \w+: [^:]*: ", "", first)
            if self.cli_rc in (1, 2) and REJECT_RE.search(self.cli_err):
                self.cli_status = "rejected: " + first[:80]
            elif self.cli_rc == 124:
                self.cli_status = "TIMEOUT"
            elif self.cli_rc > 128:
                self.cli_status = "CRASH (signal %d)" % (self.cli_rc - 128)
            else:
                self.cli_status = "FAIL rc=%d: %s" % (self.cli_rc, first[:80])
        # in memory
        self.lib = read_json(p("lib.json"))
        rc = read(p("lib_rc"))
        self.lib_rc = int(rc) if rc else None
        self.lib_err = (read(p("lib_stderr"), "") or "").strip()
        # peers
        self.qd_times = floats(p("qd_times"))
        self.qd_cpu_times = floats(p("qd_cpu"))
        f = floats(p("qd_facets"))
        self.qd_facets = int(f[0]) if f else None
        self.cgal_hull = read_json(p("cgal_hull.json"))
        self.cgal_hull_skip = read(p("cgal_hull.skip"))
        self.cgal_square = read_json(p("cgal_square.json"))
        self.cgal_pslg = read_json(p("cgal_pslg.json"))
        # checks
        self.mc = read_json(p("meshcheck.json"))
        rc = read(p("meshcheck_rc"))
        self.mc_rc = int(rc) if rc else None
        self.check_skip = (read(p("check.skip")) or "").strip() or None
        self.qc = read_json(p("qcheck.json"))
        rc = read(p("qcheck_rc"))
        self.qc_rc = int(rc) if rc else None

    @property
    def whole(self):
        return statistics.median(self.cli_times) if self.cli_times and not self.cli_status else None

    @property
    def whole_cpu(self):
        return statistics.median(self.cli_cpu) if self.cli_cpu and not self.cli_status else None

    @property
    def qd_cpu(self):
        return statistics.median(self.qd_cpu_times) if self.qd_cpu_times else None

    @property
    def rss_kib(self):
        return max(self.cli_rss) if self.cli_rss and not self.cli_status else None

    @property
    def tri(self):
        if self.lib and self.lib.get("triangles"):
            return self.lib["triangles"]
        return self.cli_tri

    @property
    def gen(self):
        return self.lib.get("gen_wall_s_median") if self.lib else None

    @property
    def qd(self):
        return statistics.median(self.qd_times) if self.qd_times else None


def load(out):
    raw = os.path.join(out, "raw")
    cases = []
    if os.path.isdir(raw):
        for e in os.listdir(raw):
            d = os.path.join(raw, e)
            if os.path.isdir(d) and os.path.exists(os.path.join(d, "meta")):
                cases.append(Case(d))
    order = {"aspect": 0, "aspect+coarsen": 1, "nonobtuse": 2, "nonobtuse+coarsen": 3,
             "acute": 4, "acute+coarsen": 5}

    def key(c):
        return (c.kind != "node", order.get(c.guar, 9), re.sub(r"_.*", "", c.name), c.n, c.name)
    cases.sort(key=key)
    return cases


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out = sys.argv[1]
    env = {}
    for line in (read(os.path.join(out, "env"), "") or "").splitlines():
        if "=" in line:
            k, v = line.split("=", 1)
            env[k] = v
    cases = load(out)
    P = print
    P("## qtmesh benchmark (%s)" % ("quick subset" if env.get("quick") == "1" else "full"))
    P()
    P("- date: %s; commit %s; %s; CPU %s, %s cores" % (env.get("date", "?"), env.get("commit", "?"),
      env.get("host", "?"), env.get("cpu", "?"), env.get("cores", "?")))
    P("- every time is the median of %s runs; load average at start %s, at end %s" %
      (env.get("repeat", "?"), env.get("load_start", "?"), env.get("load_end", "?")))
    P()

    ours = [c for c in cases]
    P("### qtmesh: whole process and in-memory generation")
    P()
    P("| case | guarantee | points | triangles | tri/point | whole process s | whole process cpu s | "
      "generate s | generate cpu s | ns/tri (generate) | M tri/s (generate) | peak RSS MiB (process) | "
      "B/tri (process) | B/tri (generate peak) | max aspect | min angle |")
    P("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for c in ours:
        tri = c.tri
        status = c.cli_status
        lib = c.lib if (c.lib and c.lib_rc == 0) else None
        if status and not lib:
            P("| %s | %s | %s | %s | | | | | | | | | | | | |" % (c.name, c.guar, fint(c.n), status))
            continue
        if c.cli_rc is None and not lib:
            continue
        gen = lib["gen_wall_s_median"] if lib else None
        cpu = lib["gen_cpu_s_median"] if lib else None
        rss = c.rss_kib
        P("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            c.name, c.guar, fint(c.n), fint(tri), fmt(tri / c.n if tri and c.n else None, "{:.2f}"),
            status or fsec(c.whole), fsec(c.whole_cpu) if c.cli_cpu else "-", fsec(gen), fsec(cpu),
            fmt(1e9 * gen / tri if gen and tri else None, "{:.1f}"),
            fmt(tri / gen / 1e6 if gen and tri else None, "{:.2f}"),
            fmt(rss / 1024 if rss else None, "{:.1f}"),
            fmt(rss * 1024 / tri if rss and tri else None, "{:.1f}"),
            fmt(lib["bytes_per_triangle_peak"] if lib else None, "{:.1f}"),
            fmt(lib.get("max_aspect") if lib else None, "{:.4f}"),
            fmt(lib.get("min_angle_deg") if lib else None, "{:.2f}")))
        if lib is None and c.lib_rc not in (None, 0):
            pass
    fails = [c for c in cases if c.lib_rc not in (None, 0) and
             not (c.cli_status or "").startswith("rejected")]
    if fails:
        P()
        P("In-memory generation failures:")
        for c in fails:
            P("- `%s` (%s): bench_lib rc=%d: %s" % (c.row, c.guar, c.lib_rc,
              (c.lib_err.splitlines() or [""])[0][:200]))
    P()

    # scaling
    uni = {c.n: c for c in cases if c.name.startswith("uniform_") and c.guar == "aspect"}
    for variant in ("aspect", "aspect+coarsen", "nonobtuse"):
        series = {c.n: c for c in cases if c.name.startswith("uniform_") and c.guar == variant
                  and c.tri}
        if len(series) < 2:
            continue
        P("### Time per output triangle, uniform series (%s)" % variant)
        P()
        P("| points | triangles | ns/tri (generate, wall) | vs 1e4 | ns/tri (generate, cpu) | vs 1e4 | "
          "ns/tri (whole process) | vs 1e4 |")
        P("|---:|---:|---:|---:|---:|---:|---:|---:|")
        base_g = base_w = base_c = None
        for n in sorted(series):
            c = series[n]
            tri = c.tri
            g = 1e9 * c.gen / tri if c.gen and tri else None
            w = 1e9 * c.whole / tri if c.whole and tri else None
            cpu = 1e9 * c.lib["gen_cpu_s_median"] / tri if c.lib and c.lib_rc == 0 and tri else None
            if n == 10000:
                base_g, base_w, base_c = g, w, cpu
            P("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                fint(n), fint(tri), fmt(g, "{:.1f}"),
                fmt(g / base_g if g and base_g else None, "{:.2f}x"), fmt(cpu, "{:.1f}"),
                fmt(cpu / base_c if cpu and base_c else None, "{:.2f}x"), fmt(w, "{:.1f}"),
                fmt(w / base_w if w and base_w else None, "{:.2f}x")))
        P()

    # peers
    P("### Peers: qdelaunay (Delaunay triangulation only) and CGAL (refine_Delaunay_mesh_2, B = 0.125)")
    P()
    byvar = {(c.name, c.guar): c for c in cases}
    P("| case | points | qdelaunay s | qdelaunay cpu s | qdelaunay triangles | "
      "ours/qdelaunay (whole process) | ours/qdelaunay (whole process, cpu) | "
      "ours/qdelaunay (generate) | ours tri/point | ours tri/point (coarsened) | "
      "CGAL tri/point (hull) | CGAL tri/point (2x square) | "
      "CGAL s wall / cpu (2x square, CDT+refine) | CGAL min angle / max aspect (2x square) |")
    P("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for c in cases:
        if c.guar != "aspect" or c.kind != "node":
            continue
        qd = c.qd
        tri = c.tri
        h, s = c.cgal_hull, c.cgal_square
        cc = byvar.get((c.name, "aspect+coarsen"))
        ctri = cc.tri if cc and not (cc.lib_rc not in (None, 0) and cc.cli_status) else None
        qc = c.qd_cpu
        P("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            c.name, fint(c.n), fsec(qd), fsec(qc) if c.qd_cpu_times else "-", fint(c.qd_facets),
            fmt(c.whole / qd if c.whole and qd else None, "{:.2f}"),
            fmt(c.whole_cpu / qc if c.whole_cpu and qc else None, "{:.2f}"),
            fmt(c.gen / qd if c.gen and qd else None, "{:.2f}"),
            fmt(tri / c.n if tri and c.n else None, "{:.2f}"),
            fmt(ctri / c.n if ctri and c.n else None, "{:.2f}"),
            fmt(h["triangles_per_point"], "{:.2f}") if h else ("skipped" if c.cgal_hull_skip else "-"),
            fmt(s["triangles_per_point"], "{:.2f}") if s else "-",
            cgal_time(s),
            ("%.2f / %.3f" % (s["min_angle_deg"], s["max_aspect"])) if s else "-"))
    poly = [c for c in cases if c.kind == "poly"]
    if poly:
        P()
        P("PSLG inputs (CGAL: segments as constraints, holes as seeds):")
        P()
        P("| case | input vertices | ours | ours triangles | ours tri/vertex | ours whole process s | "
          "CGAL triangles | CGAL tri/vertex | CGAL s | CGAL min angle / max aspect |")
        P("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
        for c in poly:
            g = c.cgal_pslg
            P("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                c.name, fint(c.n), c.cli_status or ("ok" if c.cli_tri else "-"), fint(c.cli_tri),
                fmt(c.cli_tri / c.n if c.cli_tri and c.n else None, "{:.2f}"), fsec(c.whole),
                fint(g["triangles"]) if g else "-",
                fmt(g["triangles_per_point"], "{:.2f}") if g else "-",
                cgal_time(g),
                ("%.2f / %.3f" % (g["min_angle_deg"], g["max_aspect"])) if g else "-"))
    P()

    # checks
    checked = [c for c in cases if c.mc is not None or c.qc is not None or c.mc_rc is not None
               or c.check_skip]
    if checked:
        P("### Independent check (meshcheck.py) vs `qtmesh check`")
        P()
        P("| case | guarantee | meshcheck | failed checks | min angle | max angle | max aspect | "
          "obtuse angles | qtmesh check | its max aspect | its min angle | agree |")
        P("|---|---|---|---|---:|---:|---:|---:|---|---:|---:|---|")
        for c in checked:
            mc, qc = c.mc, c.qc
            if c.check_skip and qc is None:
                P("| %s | %s | %s | | | | | | | | | |" % (c.name, c.guar, c.check_skip))
                continue
            mvalid = mc.get("valid") if mc else None
            mstat = ("valid" if mvalid else "INVALID") if mc else (
                c.check_skip if c.check_skip else
                "killed (memory limit)" if c.mc_rc == 137 else "rc=%s" % c.mc_rc)
            failed = ", ".join(mc.get("failed_checks", [])) if mc else ""
            q = mc.get("quality", {}) if mc else {}
            qvalid = find_key(qc, ["valid", "ok", "pass"]) if qc else None
            if qc is None and c.qc_rc is not None:
                qstat = "rc=%d (no JSON)" % c.qc_rc
            elif qc is None:
                qstat = "-"
            else:
                qstat = "valid" if qvalid else "INVALID"
            qasp = find_key(qc, ["max_aspect", "max_aspect_ratio"]) if qc else None
            qmin = find_key(qc, ["min_angle_deg", "min_angle"]) if qc else None
            agree = "-"
            if mc and qc:
                ok = bool(mvalid) == bool(qvalid)
                masp = q.get("max_aspect_ratio")
                if ok and isinstance(qasp, (int, float)) and isinstance(masp, (int, float)):
                    ok = abs(qasp - masp) <= 1e-6 * max(1.0, abs(masp))
                if ok and isinstance(qmin, (int, float)) and isinstance(q.get("min_angle_deg"), (int, float)):
                    ok = abs(qmin - q["min_angle_deg"]) <= 1e-6
                agree = "yes" if ok else "**NO**"
            P("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                c.name, c.guar, mstat, failed, fmt(q.get("min_angle_deg"), "{:.3f}"),
                fmt(q.get("max_angle_deg"), "{:.3f}"), fmt(q.get("max_aspect_ratio"), "{:.4f}"),
                fint(q.get("obtuse_angles")), qstat, fmt(qasp, "{:.4f}"), fmt(qmin, "{:.3f}"), agree))
        P()

    # targets
    P("### Targets")
    P()
    P("| target | measured | met |")
    P("|---|---|---|")
    u6 = uni.get(1000000)
    if u6 and u6.whole:
        P("| 1e6 uniform, whole process <= %.1f s (half of Triangle -q20's ~5 s) | %s s wall%s | %s |" % (
            TARGET_1E6_WHOLE_S, fsec(u6.whole),
            (", %s s cpu" % fsec(u6.whole_cpu)) if u6.cli_cpu else "",
            "yes" if u6.whole <= TARGET_1E6_WHOLE_S else "no"))
    best = None
    for c in cases:
        if c.gen and c.tri and c.guar == "aspect" and c.tri >= 1e6:
            r = c.tri / c.gen
            if best is None or r > best[0]:
                best = (r, c.name)
    if u6 and u6.gen and u6.tri:
        r = u6.tri / u6.gen
        P("| >= 20 M triangles/s in-memory generation (1e6 uniform) | %.2f M/s | %s |" % (
            r / 1e6, "yes" if r >= TARGET_TRI_PER_S else "no"))
    if u6 and u6.lib:
        b = u6.lib["bytes_per_triangle_peak"]
        rss = u6.rss_kib
        P("| <= 48 bytes peak memory per output triangle (1e6 uniform) | %.1f B (bench_lib peak RSS)%s | %s |" % (
            b, ("; %.1f B (whole process)" % (rss * 1024 / u6.tri)) if rss and u6.tri else "",
            "yes" if b <= TARGET_BYTES_PER_TRI else "no"))
    if 10000 in uni and 1000000 in uni:
        a, b = uni[10000], uni[1000000]
        if a.gen and b.gen and a.tri and b.tri:
            r = (b.gen / b.tri) / (a.gen / a.tri)
            P("| time per triangle 1e6 / 1e4 <= 1.5x (generate, wall) | %.2fx | %s |" % (
                r, "yes" if r <= TARGET_SCALING else "no"))
            if a.lib and b.lib:
                r = (b.lib["gen_cpu_s_median"] / b.tri) / (a.lib["gen_cpu_s_median"] / a.tri)
                P("| time per triangle 1e6 / 1e4 <= 1.5x (generate, cpu) | %.2fx | %s |" % (
                    r, "yes" if r <= TARGET_SCALING else "no"))
        if a.whole and b.whole and a.tri and b.tri:
            r = (b.whole / b.tri) / (a.whole / a.tri)
            P("| time per triangle 1e6 / 1e4 <= 1.5x (whole process) | %.2fx | %s |" % (
                r, "yes" if r <= TARGET_SCALING else "no"))
    P()
    return 0


if __name__ == "__main__":
    sys.exit(main())
