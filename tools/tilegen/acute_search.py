"""Search for acute tiles (Theorem 4, Lemma 5): interior Steiner points and a
triangulation of each deformed box with every aspect ratio <= 5/3.

Method (per pattern):
  1. choose k interior points at random inside the deformed polygon;
  2. find the triangulation of boundary+interior points minimising the maximum aspect
     ratio: a branch-and-bound exact-cover search over all empty triangles inside the
     polygon, advancing a front from the boundary (each open directed edge must be
     covered by exactly one triangle on its left);
  3. for that triangulation, move the interior points to minimise the maximum aspect
     ratio (epigraph form: min t s.t. |e|^2 <= t * 2*area for every side e of every
     triangle; scipy SLSQP);
  4. repeat 2-3 until no improvement; random restarts over k and the start points;
  5. snap the interior points to the rational grid 1/D (D = 12, 24, 36, ...) and keep
     the first D for which the exact rational check of tilecommon.check_tile passes.

Needs numpy and scipy (Debian: python3-numpy python3-scipy; run with /usr/bin/python3).
Only the search needs them: --write and --check in acute_tiles.py are stdlib only.
"""
import math
import random
import sys
import time
from fractions import Fraction as F

import numpy as np
from scipy.optimize import minimize

import tilecommon as tc

EPS = 1e-12


def fboundary(labels):
    pts, keys = tc.boundary(labels)
    return [(float(x), float(y)) for x, y in pts], keys


def orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def aspect(a, b, c):
    ar = orient(a, b, c)
    if ar <= EPS:
        return math.inf
    l2 = max((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2, (c[0] - b[0]) ** 2 + (c[1] - b[1]) ** 2,
             (a[0] - c[0]) ** 2 + (a[1] - c[1]) ** 2)
    return l2 / ar


def cross_proper(a, b, c, d):
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    return ((o1 > EPS and o2 < -EPS) or (o1 < -EPS and o2 > EPS)) and \
           ((o3 > EPS and o4 < -EPS) or (o3 < -EPS and o4 > EPS))


def on_seg(p, a, b):
    if abs(orient(a, b, p)) > 1e-10:
        return False
    d = (b[0] - a[0]) * (p[0] - a[0]) + (b[1] - a[1]) * (p[1] - a[1])
    return 1e-10 < d < (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2 - 1e-10


def in_poly(p, poly):
    wn = 0
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        if a[1] <= p[1]:
            if b[1] > p[1] and orient(a, b, p) > 0:
                wn += 1
        elif b[1] <= p[1] and orient(a, b, p) < 0:
            wn -= 1
    return wn != 0


def candidates(pts, nb, cap):
    """All CCW triangles inside the polygon, empty of other points, aspect <= cap."""
    n = len(pts)
    poly = pts[:nb]
    bed = [(i, (i + 1) % nb) for i in range(nb)]
    # undirected edge validity: inside polygon, no crossing with boundary, no point on it
    ok_edge = {}
    for i in range(n):
        for j in range(i + 1, n):
            a, b = pts[i], pts[j]
            good = True
            for (u, v) in bed:
                if {u, v} == {i, j}:
                    break
            else:
                for (u, v) in bed:
                    if cross_proper(a, b, pts[u], pts[v]):
                        good = False
                        break
                if good:
                    m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
                    if not in_poly(m, poly):
                        good = False
            if good:
                for m in range(n):
                    if m != i and m != j and on_seg(pts[m], a, b):
                        good = False
                        break
            ok_edge[(i, j)] = ok_edge[(j, i)] = good
    tris = []
    for i in range(n):
        for j in range(i + 1, n):
            if not ok_edge[(i, j)]:
                continue
            for k in range(j + 1, n):
                if not (ok_edge[(i, k)] and ok_edge[(j, k)]):
                    continue
                a, b, c = pts[i], pts[j], pts[k]
                o = orient(a, b, c)
                t = (i, j, k) if o > 0 else (i, k, j)
                asp = aspect(pts[t[0]], pts[t[1]], pts[t[2]])
                fixed = t[0] < nb and t[1] < nb and t[2] < nb
                if asp > cap and not fixed:
                    continue
                pa, pb, pc = pts[t[0]], pts[t[1]], pts[t[2]]
                g = ((pa[0] + pb[0] + pc[0]) / 3, (pa[1] + pb[1] + pc[1]) / 3)
                if not in_poly(g, poly):
                    continue
                empty = True
                for m in range(n):
                    if m in t:
                        continue
                    p = pts[m]
                    if orient(pa, pb, p) > -1e-12 and orient(pb, pc, p) > -1e-12 and \
                            orient(pc, pa, p) > -1e-12:
                        empty = False
                        break
                if empty:
                    if t[0] < nb and t[1] < nb and t[2] < nb and asp > 5 / 3:
                        # fixed by the boundary and too flat: moving interior points
                        # can never improve it, so make it a last resort
                        asp = 100.0 + asp
                    tris.append((asp, t))
    tris.sort()
    return tris, ok_edge


def best_triangulation(pts, nb, cap=4.0, node_limit=200000):
    """Branch and bound for the min-max-aspect triangulation. Returns (maxasp, tris)."""
    cands, _ = candidates(pts, nb, cap)
    by_edge = {}
    for asp, (i, j, k) in cands:
        for e, w in (((i, j), k), ((j, k), i), ((k, i), j)):
            by_edge.setdefault(e, []).append((asp, (i, j, k)))
    # crossing table between undirected edges used by candidates
    und = set()
    for _, (i, j, k) in cands:
        for u, v in ((i, j), (j, k), (k, i)):
            und.add((min(u, v), max(u, v)))
    und = sorted(und)
    crosses = {e: [] for e in und}
    for x in range(len(und)):
        e = und[x]
        for y in range(x + 1, len(und)):
            f = und[y]
            if len({e[0], e[1], f[0], f[1]}) < 4:
                continue
            if cross_proper(pts[e[0]], pts[e[1]], pts[f[0]], pts[f[1]]):
                crosses[e].append(f)
                crosses[f].append(e)
    blocked = {e: 0 for e in und}
    bset = set((i, (i + 1) % nb) for i in range(nb))
    open_ = set(bset)
    used = set()
    best = [math.inf, None]
    stack = []
    nodes = [0]

    def feasible(t):
        i, j, k = t
        for u, v in ((i, j), (j, k), (k, i)):
            if (u, v) in used:
                return False
            if (u, v) in open_:
                continue
            if (v, u) in bset or (u, v) in bset:
                return False
            if blocked[(min(u, v), max(u, v))]:
                return False
        return True

    def place(t):
        i, j, k = t
        changes = []
        for u, v in ((i, j), (j, k), (k, i)):
            used.add((u, v))
            if (u, v) in open_:
                open_.discard((u, v))
                changes.append(("closed", (u, v)))
            else:
                open_.add((v, u))
                changes.append(("opened", (v, u)))
                for f in crosses[(min(u, v), max(u, v))]:
                    blocked[f] += 1
        return changes

    def unplace(t, changes):
        i, j, k = t
        for u, v in ((i, j), (j, k), (k, i)):
            used.discard((u, v))
        for kind, e in changes:
            if kind == "closed":
                open_.add(e)
            else:
                open_.discard(e)
                u, v = e[1], e[0]
                for f in crosses[(min(u, v), max(u, v))]:
                    blocked[f] -= 1

    def rec(curmax):
        nodes[0] += 1
        if nodes[0] > node_limit:
            return
        if not open_:
            best[0] = curmax
            best[1] = list(stack)
            return
        # most constrained open edge
        sel, selc = None, None
        for e in open_:
            opts = [(a, t) for a, t in by_edge.get(e, []) if a < best[0] and feasible(t)]
            if sel is None or len(opts) < len(selc):
                sel, selc = e, opts
                if not opts:
                    return
        for a, t in selc:
            if a >= best[0]:
                break
            ch = place(t)
            stack.append(t)
            rec(max(curmax, a))
            stack.pop()
            unplace(t, ch)

    rec(0.0)
    return best[0], best[1]


def optimize(pts, nb, tris, iters=200):
    n = len(pts)
    k = n - nb
    if k == 0:
        return pts, max(aspect(pts[a], pts[b], pts[c]) for a, b, c in tris)
    base = np.array(pts, dtype=float)
    z0 = np.concatenate([base[nb:].ravel(), [max(aspect(pts[a], pts[b], pts[c]) for a, b, c in tris)]])
    T = np.array(tris)

    def coords(z):
        P = base.copy()
        P[nb:] = z[:-1].reshape(k, 2)
        return P

    def cons(z):
        P = coords(z)
        t = z[-1]
        A, B, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
        ar = (B[:, 0] - A[:, 0]) * (C[:, 1] - A[:, 1]) - (B[:, 1] - A[:, 1]) * (C[:, 0] - A[:, 0])
        e1 = ((B - A) ** 2).sum(1)
        e2 = ((C - B) ** 2).sum(1)
        e3 = ((A - C) ** 2).sum(1)
        return np.concatenate([t * ar - e1, t * ar - e2, t * ar - e3])

    res = minimize(lambda z: z[-1], z0, jac=lambda z: np.eye(len(z))[-1],
                   constraints=[{"type": "ineq", "fun": cons}], method="SLSQP",
                   options={"maxiter": iters, "ftol": 1e-12})
    z = res.x
    P = coords(z)
    newpts = [tuple(p) for p in P]
    val = max(aspect(newpts[a], newpts[b], newpts[c]) for a, b, c in tris)
    if not math.isfinite(val):
        return pts, max(aspect(pts[a], pts[b], pts[c]) for a, b, c in tris)
    old = max(aspect(pts[a], pts[b], pts[c]) for a, b, c in tris)
    if val > old:
        return pts, old
    return newpts, val


def seeded_interior(poly, rng, merge=0.17, jitter=0.02, drop=0.0, extra=0):
    """Seed: the inward equilateral apex of every boundary edge, close apexes merged
    (averaged), optionally some dropped, some random points added, all jittered."""
    n = len(poly)
    pts = []
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        dx, dy = b[0] - a[0], b[1] - a[1]
        h = math.sqrt(3) / 2
        pts.append([(a[0] + b[0]) / 2 - dy * h, (a[1] + b[1]) / 2 + dx * h, 1])
    changed = True
    while changed:
        changed = False
        best = None
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                d = math.hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1])
                if d < merge and (best is None or d < best[0]):
                    best = (d, i, j)
        if best:
            _, i, j = best
            wi, wj = pts[i][2], pts[j][2]
            pts[i] = [(pts[i][0] * wi + pts[j][0] * wj) / (wi + wj),
                      (pts[i][1] * wi + pts[j][1] * wj) / (wi + wj), wi + wj]
            del pts[j]
            changed = True
    out = []
    for x, y, w in pts:
        if rng.random() < drop:
            continue
        p = (x + rng.gauss(0, jitter), y + rng.gauss(0, jitter))
        if in_poly(p, poly):
            out.append(p)
    if extra:
        r = random_interior(poly, extra, rng, mind=0.1, avoid=out)
        if r:
            out += r
    return out


def structured_interior(labels, rng, s, g, centre, side_mode, jitter=0.0):
    """Structured seed: for every side, point(s) at depth s inside it (one at its middle,
    or for side_mode[side] == 2 two at 1/4 and 3/4); for every corner, a point on the
    diagonal at distance g from the corner (if g > 0); optionally the centre."""
    out = []
    # side frames: (origin corner, direction along side, inward normal) in label order
    frames = [((0, 1), (1, 0), (0, -1)), ((1, 0), (0, 1), (-1, 0)),
              ((0, 0), (1, 0), (0, 1)), ((0, 0), (0, 1), (1, 0))]
    for side in range(4):
        (ox, oy), (dx, dy), (nx, ny) = frames[side]
        ts = (0.25, 0.75) if side_mode[side] == 2 else ((0.5,) if side_mode[side] == 1 else ())
        for t in ts:
            out.append((ox + dx * t + nx * s[side], oy + dy * t + ny * s[side]))
    if g > 0:
        for cx, cy in ((0, 0), (1, 0), (1, 1), (0, 1)):
            out.append((abs(cx - g), abs(cy - g)))
    if centre:
        out.append((0.5, 0.5))
    return [(x + rng.gauss(0, jitter), y + rng.gauss(0, jitter)) for x, y in out]


def structured_search(labels, rng, time_limit=60, log=print, target=1.55):
    bpts, _ = fboundary(labels)
    nb = len(bpts)
    best = (math.inf, None, None)
    t0 = time.time()
    while time.time() - t0 < time_limit:
        s = [rng.uniform(0.15, 0.35) for _ in range(4)]
        g = rng.choice((0, rng.uniform(0.2, 0.35)))
        centre = rng.random() < 0.5
        side_mode = [rng.choice((0, 1, 1, 2)) for _ in range(4)]
        inter = structured_interior(labels, rng, s, g, centre, side_mode,
                                    jitter=rng.choice((0.0, 0.01, 0.03)))
        # drop points too close to each other
        keep = []
        for p in inter:
            if in_poly(p, bpts) and all(math.hypot(p[0] - q[0], p[1] - q[1]) > 0.08 for q in keep):
                keep.append(p)
        pts = bpts + keep
        val, tris = best_triangulation(pts, nb, cap=4.0, node_limit=50000)
        if tris is None:
            continue
        pts, tris, val = improve(pts, nb, tris, val)
        if val < best[0] - 1e-9 or (val < best[0] + 1e-6 and len(pts) - nb < len(best[1])):
            best = (val, pts[nb:], tris)
            log("  %s k=%d: %.6f (t=%.0fs)" % (labels, len(keep), val, time.time() - t0))
            if val < target:
                break
    return best


def corner_wide(labels, c):
    """Corner angle >= 90 deg (no a side at that corner): needs an interior edge."""
    sides = {(0, 0): (2, 3), (1, 0): (2, 1), (1, 1): (0, 1), (0, 1): (0, 3)}[c]
    return all(labels[s] != "a" for s in sides)


def random_interior(poly, k, rng, mind=0.12, avoid=()):
    out = []
    tries = 0
    while len(out) < k and tries < 10000:
        tries += 1
        p = (rng.uniform(0.05, 0.95), rng.uniform(0.05, 0.95))
        if not in_poly(p, poly):
            continue
        if any(math.hypot(p[0] - q[0], p[1] - q[1]) < mind for q in out + list(poly) + list(avoid)):
            continue
        out.append(p)
    return out if len(out) == k else None


def improve(pts, nb, tris, val):
    """Alternate: optimise positions for the triangulation, re-triangulate."""
    for it in range(10):
        pts, val2 = optimize(pts, nb, tris)
        v3, tris3 = best_triangulation(pts, nb, cap=max(val2 * 1.05, 1.7))
        if tris3 is not None and v3 < val2 - 1e-9:
            tris, val = tris3, v3
            continue
        val = val2
        break
    return pts, tris, val


def search_pattern(labels, kmin, kmax, restarts, rng, log=print, time_limit=120,
                   hops=40, target=5 / 3 - 0.02):
    bpts, keys = fboundary(labels)
    nb = len(bpts)
    best = (math.inf, None, None)
    t0 = time.time()
    for k in range(kmin, kmax + 1):
        kbest = (math.inf, None, None)
        for r in range(restarts):
            if time.time() - t0 > time_limit:
                break
            inter = None
            wide = [c for c in ((0, 0), (1, 0), (1, 1), (0, 1)) if corner_wide(labels, c)]
            if r % 2 == 0 and k >= len(wide):
                seeds = []
                for cx, cy in wide:
                    d = rng.uniform(0.12, 0.3)
                    seeds.append((abs(cx - d), abs(cy - d)))
                rest = random_interior(bpts, k - len(wide), rng,
                                       mind=min(0.12, 0.5 / math.sqrt(k + 1)), avoid=seeds)
                if rest is not None:
                    inter = seeds + rest
            if inter is None:
                inter = random_interior(bpts, k, rng, mind=min(0.12, 0.5 / math.sqrt(k + 1)))
            if inter is None:
                continue
            pts = bpts + inter
            val, tris = best_triangulation(pts, nb, cap=4.0)
            if tris is None:
                continue
            pts, tris, val = improve(pts, nb, tris, val)
            if val < kbest[0] - 1e-9:
                kbest = (val, pts, tris)
        # basin hopping around the best of this k
        if kbest[1] is not None:
            for h in range(hops):
                if time.time() - t0 > time_limit:
                    break
                sc = rng.choice((0.02, 0.05, 0.1))
                pts = kbest[1][:nb] + [(x + rng.gauss(0, sc), y + rng.gauss(0, sc))
                                       for x, y in kbest[1][nb:]]
                if not all(in_poly(p, bpts) for p in pts[nb:]):
                    continue
                val, tris = best_triangulation(pts, nb, cap=4.0)
                if tris is None:
                    continue
                pts, tris, val = improve(pts, nb, tris, val)
                if val < kbest[0] - 1e-9:
                    kbest = (val, pts, tris)
        if kbest[0] < best[0] - 1e-9:
            best = (kbest[0], kbest[1][nb:], kbest[2])
        log("  %s k=%d: best %.6f (overall %.6f) t=%.0fs" % (labels, k, kbest[0], best[0], time.time() - t0))
        if best[0] <= target:
            break
    return best


def snap(labels, inter, tris, max_over=None,
         dens=(12, 24, 36, 48, 60, 72, 84, 96, 108, 120, 144, 180, 240)):
    """Round interior points to the grid 1/D and improve by lattice descent; return
    (D, exact points, check result) for the first D whose exact worst aspect is <= 5/3
    (and <= max_over if given) and which passes the full exact check."""
    bpts, _ = tc.boundary(labels)
    for D in dens:
        q = [(F(round(x * D), D), F(round(y * D), D)) for x, y in inter]
        q = lattice_descent(bpts, q, tris, D)
        w = exact_worst(bpts, q, tris)
        if w > tc.ASPECT2_MAX or (max_over is not None and w > F(max_over) ** 2):
            continue
        try:
            res = tc.check_tile(labels, q, tris)
        except AssertionError:
            continue
        return D, q, res
    return None, None, None


def exact_worst(bpts, q, tris):
    pts = bpts + q
    w = F(0)
    for a, b, c in tris:
        if tc.orient(pts[a], pts[b], pts[c]) <= 0:
            return F(10 ** 9)
        w = max(w, tc.aspect2(pts[a], pts[b], pts[c]))
    return w


def lattice_descent(bpts, q, tris, D, rounds=20):
    q = list(q)
    cur = exact_worst(bpts, q, tris)
    h = F(1, D)
    for _ in range(rounds):
        improved = False
        for i in range(len(q)):
            for dx, dy in ((h, 0), (-h, 0), (0, h), (0, -h), (h, h), (-h, -h), (h, -h), (-h, h)):
                cand = list(q)
                cand[i] = (q[i][0] + dx, q[i][1] + dy)
                w = exact_worst(bpts, cand, tris)
                if w < cur:
                    q, cur, improved = cand, w, True
        if not improved:
            break
    return q


if __name__ == "__main__":
    rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
    pats = sys.argv[1].split(",") if len(sys.argv) > 1 else tc.CANONICAL
    for p in pats:
        v, inter, tris = search_pattern(p, int(sys.argv[3]), int(sys.argv[4]), 30, rng, time_limit=float(sys.argv[5]))
        print(p, v, inter, tris)
