"""Tests of the Python binding: every figure is measured on the returned arrays, not
taken from the library's own report. Run: python3 -m unittest discover python/tests"""
import math
import os
import tempfile
import threading
import unittest

import numpy as np

import qtmesh



def angles_and_aspect(v, t):
    """Per-triangle smallest and largest angle (degrees) and the paper's aspect ratio
    (longest side / altitude onto it), and the signed areas."""
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    area2 = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    la, lb, lc = (np.linalg.norm(b - c, axis=1), np.linalg.norm(c - a, axis=1),
                  np.linalg.norm(a - b, axis=1))
    sides = np.stack([la, lb, lc], axis=1)

    def ang(x, y, z):  # angle opposite side x
        return np.degrees(np.arccos(np.clip((y * y + z * z - x * x) / (2 * y * z), -1, 1)))

    angs = np.stack([ang(la, lb, lc), ang(lb, lc, la), ang(lc, la, lb)], axis=1)
    longest = sides.max(axis=1)
    aspect = longest * longest / np.abs(area2)  # L / (2*area/L)
    return angs.min(axis=1), angs.max(axis=1), aspect, area2 / 2


def hull_area(p):
    pts = sorted(map(tuple, p))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for q in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    for q in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    h = lower[:-1] + upper[:-1]
    return 0.5 * sum(h[i][0] * h[(i + 1) % len(h)][1] - h[(i + 1) % len(h)][0] * h[i][1]
                     for i in range(len(h)))


def edge_set(t):
    e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    return set(map(tuple, np.sort(e, axis=1)))


def segment_covered(m, i, j):
    """True when mesh edges on the segment's line join vertex i to vertex j."""
    v = m.vertices
    d = v[j] - v[i]
    on = [k for k in range(len(v))
          if abs(d[0] * (v[k][1] - v[i][1]) - d[1] * (v[k][0] - v[i][0])) <= 1e-12 * (d @ d)
          and -1e-12 <= (v[k] - v[i]) @ d <= (1 + 1e-12) * (d @ d)]
    on.sort(key=lambda k: (v[k] - v[i]) @ d)
    edges = edge_set(m.triangles)
    return all(tuple(sorted((on[q], on[q + 1]))) in edges for q in range(len(on) - 1))


SQUARE_WITH_HOLE = (
    np.array([[0, 0], [1, 0], [1, 1], [0, 1], [.4, .4], [.6, .4], [.6, .6], [.4, .6]], float),
    np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]]),
)


class PointSets(unittest.TestCase):
    def setUp(self):
        self.pts = np.random.default_rng(7).random((300, 2))

    def check_bounds(self, m):
        lo, hi, aspect, area = angles_and_aspect(m.vertices, m.triangles)
        self.assertTrue((area > 0).all(), "every triangle counterclockwise")
        self.assertGreaterEqual(lo.min(), m.info["min_angle_deg"] - 1e-9)
        self.assertLessEqual(hi.max(), m.info["max_angle_deg"] + 1e-9)
        self.assertLessEqual(aspect.max(), m.info["max_aspect"] * (1 + 1e-12))
        q = m.quality()
        self.assertAlmostEqual(q["min_angle_deg"], lo.min(), places=6)
        self.assertAlmostEqual(q["max_aspect"], aspect.max(), delta=1e-9 * aspect.max())
        self.assertEqual(q["num_elements"], len(m.triangles))
        return area

    def test_default_is_hull_reduced_and_bounded(self):
        m = qtmesh.mesh(self.pts)
        self.assertEqual(m.info["domain"], "hull")
        self.assertTrue(m.info["reduced"])
        self.assertEqual(m.info["max_aspect"], 5.0)
        self.assertTrue(np.array_equal(m.vertices[:300], self.pts), "input points first, bit-exact")
        self.assertTrue(np.array_equal(m.input_map, np.arange(300)))
        area = self.check_bounds(m)
        self.assertAlmostEqual(area.sum(), hull_area(self.pts), places=12)
        # economical: a few triangles per point, like Triangle -q20 (about 3)
        self.assertLess(len(m.triangles), 6 * len(self.pts))

    def test_guarantees_in_root_box(self):
        for g, lo_bound, hi_bound, asp in (("aspect", None, None, 4.0), ("nonobtuse", None, 90.0, 2.0),
                                            ("acute", 36.86989764584402, 80.0, 5.0 / 3.0)):
            m = qtmesh.mesh(self.pts[:60], guarantee=g, domain="root")
            self.assertEqual(m.info["guarantee"], g)
            self.assertEqual(m.info["domain"], "root")
            self.assertLessEqual(m.info["max_aspect"], asp + 1e-12)
            lo, hi, aspect, _ = angles_and_aspect(m.vertices, m.triangles)
            self.assertLessEqual(aspect.max(), asp * (1 + 1e-9), g)
            if hi_bound:
                self.assertLessEqual(hi.max(), hi_bound + 1e-7, g)
            if lo_bound:
                self.assertGreaterEqual(lo.min(), lo_bound - 1e-7, g)

    def test_raw_is_larger_and_bounded(self):
        red = qtmesh.mesh(self.pts)
        raw = qtmesh.mesh(self.pts, raw=True)
        self.assertFalse(raw.info["reduced"])
        self.assertGreater(len(raw.triangles), len(red.triangles))
        self.check_bounds(raw)

    def test_size_bounds_every_edge(self):
        m = qtmesh.mesh(self.pts[:50], size=0.05)
        t = m.triangles
        e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
        lengths = np.linalg.norm(m.vertices[e[:, 0]] - m.vertices[e[:, 1]], axis=1)
        self.assertLessEqual(lengths.max(), 0.05 * (1 + 1e-12))

    def test_size_field_callback_and_background_mesh(self):
        # h = 0.01 + |x - 0.5| (50x graded): every edge <= h at its midpoint
        def h(x, y):
            return 0.01 + abs(x - 0.5)
        bv = np.array([[0, 0], [0.5, 0], [1, 0], [0, 1], [0.5, 1], [1, 1]], dtype=float)
        bt = np.array([[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]])
        bh = 0.01 + np.abs(bv[:, 0] - 0.5)
        for field in (h, (bv, bt, bh)):
            m = qtmesh.mesh(self.pts[:50], size_field=field)
            t = m.triangles
            e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
            a, b = m.vertices[e[:, 0]], m.vertices[e[:, 1]]
            mid = 0.5 * (a + b)
            inside = (mid >= 0).all(axis=1) & (mid <= 1).all(axis=1)
            self.assertTrue(inside.all())
            self.assertLessEqual((np.linalg.norm(a - b, axis=1) / (0.01 + np.abs(mid[:, 0] - 0.5))).max(), 1 + 1e-9)
            self.check_bounds(m)
        with self.assertRaises(qtmesh.QtmeshError):
            qtmesh.mesh(self.pts[:50], size_field=(bv, bt[:, ::-1], bh))  # clockwise triangles
        with self.assertRaises(qtmesh.QtmeshError):
            qtmesh.mesh(self.pts[:50], size_field=lambda x, y: 0.0)

    def test_duplicates_merged_with_warning(self):
        p = np.vstack([self.pts[:20], self.pts[3:4]])
        m = qtmesh.mesh(p)
        self.assertEqual(m.num_duplicates_merged, 1)
        self.assertEqual(m.input_map[20], m.input_map[3])
        self.assertIn("duplicate", m.warnings)
        with self.assertRaises(qtmesh.QtmeshError) as cm:
            qtmesh.mesh(p, strict=True)
        self.assertEqual(cm.exception.kind, "input")

    def test_two_threads_give_the_sequential_meshes(self):
        a, b = self.pts[:150], self.pts[150:]
        want = [qtmesh.mesh(a).triangles, qtmesh.mesh(b).triangles]
        got = [None, None]

        def run(k, p):
            got[k] = qtmesh.mesh(p).triangles

        ts = [threading.Thread(target=run, args=(0, a)), threading.Thread(target=run, args=(1, b))]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        self.assertTrue(np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1]))


class Polygons(unittest.TestCase):
    def test_square_with_hole(self):
        p, s = SQUARE_WITH_HOLE
        m = qtmesh.mesh(p, segments=s, holes=[[.5, .5]], segment_markers=np.arange(1, 9))
        self.assertEqual(m.info["domain"], "polygon")
        _, _, aspect, area = angles_and_aspect(m.vertices, m.triangles)
        self.assertAlmostEqual(area.sum(), 0.96, places=12)
        self.assertLessEqual(aspect.max(), m.info["max_aspect"] * (1 + 1e-12))
        for i, j in s:
            self.assertTrue(segment_covered(m, i, j), "segment %d-%d in the mesh" % (i, j))
        # the segment edges returned carry the markers of the segments they lie on
        self.assertGreaterEqual(len(m.segments), 8)
        for (i, j), mk in zip(m.segments, m.segment_markers):
            k = next(q for q, (a, b) in enumerate(s)
                     if segment_covered_by(m.vertices, a, b, i, j))
            self.assertEqual(mk, k + 1)
        nb = m.neighbor_table()
        self.assertEqual(nb.shape, m.triangles.shape)
        for t in range(len(nb)):
            for k in range(3):
                u = nb[t, k]
                if u >= 0:
                    self.assertIn(t, nb[u])
        boundary = int((nb < 0).sum())
        self.assertEqual(boundary, len(m.segments), "every boundary edge is a segment edge here")

    def test_regions_carry_float_attributes(self):
        p = np.array([[0, 0], [2, 0], [2, 1], [0, 1], [1, 0], [1, 1]], float)
        s = [[0, 4], [4, 1], [1, 2], [2, 5], [5, 3], [3, 0], [4, 5]]
        m = qtmesh.mesh(p, segments=s, regions=[[0.5, 0.5, 1.5, 0], [1.5, 0.5, 3e9, 0]])
        self.assertIsNotNone(m.triangle_attributes)
        c = m.vertices[m.triangles].mean(axis=1)
        want = np.where(c[:, 0] < 1, 1.5, 3e9)
        self.assertTrue(np.array_equal(m.triangle_attributes, want), "attributes exact per side")

    def test_point_attributes_and_markers_carried(self):
        p, s = SQUARE_WITH_HOLE
        attr = np.arange(len(p), dtype=float) * 0.25 + 0.1
        m = qtmesh.mesh(p, segments=s, holes=[[.5, .5]], point_attributes=attr,
                        point_markers=np.full(len(p), 7, dtype=np.int32))
        self.assertEqual(m.vertex_attributes.shape, (len(m.vertices), 1))
        self.assertTrue(np.array_equal(m.vertex_attributes[:len(p), 0], attr))
        self.assertTrue((m.vertex_markers[:len(p)] == 7).all())

    def test_to_meshio_round_trip(self):
        import meshio

        p, s = SQUARE_WITH_HOLE
        m = qtmesh.mesh(p, segments=s, holes=[[.5, .5]])
        mm = m.to_meshio()
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "m.vtu")
            mm.write(path)
            back = meshio.read(path)
        self.assertTrue(np.array_equal(back.points[:, :2], m.vertices))
        tri = [c.data for c in back.cells if c.type == "triangle"][0]
        self.assertTrue(np.array_equal(tri, m.triangles))
        lines = [c.data for c in back.cells if c.type == "line"]
        self.assertEqual(len(lines[0]) if lines else 0, len(m.segments))


def segment_covered_by(v, a, b, i, j):
    """True when mesh edge i-j lies on input segment a-b."""
    d = v[b] - v[a]
    for k in (i, j):
        w = v[k] - v[a]
        if abs(d[0] * w[1] - d[1] * w[0]) > 1e-12 * (d @ d) or not (-1e-12 <= w @ d <= (1 + 1e-12) * (d @ d)):
            return False
    return True


class Errors(unittest.TestCase):
    def test_library_messages_become_exceptions(self):
        with self.assertRaises(qtmesh.QtmeshError) as cm:
            qtmesh.mesh([[0, 0], [1, math.nan], [1, 1]])
        self.assertEqual(cm.exception.kind, "input")
        self.assertIn("not finite", str(cm.exception))
        with self.assertRaises(qtmesh.QtmeshError) as cm:  # crossing segments
            qtmesh.mesh([[0, 0], [1, 1], [0, 1], [1, 0]], segments=[[0, 1], [2, 3]])
        self.assertIn("segment", str(cm.exception))
        with self.assertRaises(qtmesh.QtmeshError) as cm:
            qtmesh.mesh(np.random.default_rng(1).random((200, 2)), max_vertices=50)
        self.assertEqual(cm.exception.kind, "limit")
        with self.assertRaises(qtmesh.QtmeshError) as cm:  # no nonobtuse PSLG mesher yet
            qtmesh.mesh([[0, 0], [1, 0], [1, 1], [0, 1]], segments=[[0, 1], [1, 2], [2, 3], [3, 0]],
                        guarantee="nonobtuse")
        self.assertEqual(cm.exception.kind, "unsupported")

    def test_split_crossings(self):
        sq = [[0, 0], [1, 0], [1, 1], [0, 1], [0.1, 0.2], [0.9, 0.7], [0.2, 0.8], [0.7, 0.15]]
        seg = [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [6, 7]]
        with self.assertRaises(qtmesh.QtmeshError) as cm:
            qtmesh.mesh(sq, segments=seg)
        self.assertIn("cross", str(cm.exception))
        m = qtmesh.mesh(sq, segments=seg, split_crossings=True)
        self.assertIn("crossing point", m.warnings)
        self.assertEqual(len(m.input_map), 8)
        np.testing.assert_array_equal(m.vertices[m.input_map], np.array(sq, dtype=float))
        self.assertAlmostEqual(float(m.quality()["area"]), 1.0, places=12)

    def test_bad_arrays_are_value_errors(self):
        with self.assertRaises(ValueError):
            qtmesh.mesh(np.zeros((4, 3)))
        with self.assertRaises(ValueError):
            qtmesh.mesh([[0, 0], [1, 0], [0, 1]], segments=[[0, 5]])
        with self.assertRaises(ValueError):
            qtmesh.mesh([[0, 0], [1, 0], [0, 1]], guarantee="pretty")
        with self.assertRaises(ValueError):
            qtmesh.mesh([[0, 0], [1, 0], [0, 1]], domain="sphere")

    def test_version(self):
        self.assertRegex(qtmesh.version(), r"^\d+\.\d+\.\d+")


if __name__ == "__main__":
    unittest.main()
