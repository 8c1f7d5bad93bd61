// cgal_mesh2: the CGAL peer of the qtmesh benchmark.
//
//   cgal_mesh2 IN.node|IN.poly [--bbox | --square F] [--bound B] [-o OUT.ele] [--json]
//
// Reads a Triangle .node (a point set) or .poly (segments as constraints, holes as
// seeds), builds a constrained Delaunay triangulation and refines it with
// CGAL::refine_Delaunay_mesh_2 and Delaunay_mesh_size_criteria_2(B, 0): B = 0.125 by
// default, the bound on sin^2(min angle), i.e. about 20.7 degrees, and no size bound.
// A point set is meshed inside its convex hull (default), its bounding box (--bbox), or
// the square of side F times the side of its minimum bounding square, concentric with
// it (--square F; F = 2 is the root box of the quadtree in the paper, Sec. 2): the hull
// (box) edges are inserted as constraints, the points are vertices.
// Prints vertices, triangles, times, min/max angle and the maximum aspect ratio
// (longest side / altitude onto it, the paper's measure). -o writes BASE.node/BASE.ele.
// Written against CGAL's documented 2D mesh generation API. MIT licence, see LICENSE.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Delaunay_mesh_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Exact_predicates_tag Itag; // tolerate crossing input segments
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag> CDT;
typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;
typedef CDT::Vertex_handle Vertex_handle;
typedef CDT::Point Point;

struct Input {
    std::vector<Point> pts;
    std::vector<std::pair<long, long>> segs; // 0-based
    std::vector<Point> holes;
    bool is_poly = false;
};

static double cpu_s()
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static double now_s()
{
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Reads the next non-empty, non-comment line split into tokens.
static bool next_tokens(std::istream &in, std::vector<std::string> &tok)
{
    std::string line;
    while (std::getline(in, line)) {
        size_t h = line.find('#');
        if (h != std::string::npos) line.erase(h);
        std::istringstream ss(line);
        tok.clear();
        std::string t;
        while (ss >> t) tok.push_back(t);
        if (!tok.empty()) return true;
    }
    return false;
}

static void fail(const std::string &msg)
{
    std::fprintf(stderr, "cgal_mesh2: %s\n", msg.c_str());
    std::exit(2);
}

// Reads the point section of a .node/.poly; returns the index base (0 or 1).
static long read_points(std::istream &in, const std::string &name, Input &inp,
                        std::vector<long> &ids)
{
    std::vector<std::string> tok;
    if (!next_tokens(in, tok)) fail(name + ": empty file");
    long n = std::atol(tok[0].c_str());
    if (tok.size() > 1 && std::atoi(tok[1].c_str()) != 2) fail(name + ": dimension must be 2");
    if (n == 0 && inp.is_poly) return -1; // points are in the .node file
    inp.pts.reserve((size_t)n);
    ids.reserve((size_t)n);
    for (long i = 0; i < n; i++) {
        if (!next_tokens(in, tok) || tok.size() < 3) fail(name + ": short point list");
        ids.push_back(std::atol(tok[0].c_str()));
        inp.pts.push_back(Point(std::strtod(tok[1].c_str(), nullptr),
                                std::strtod(tok[2].c_str(), nullptr)));
    }
    return 0;
}

static Input read_input(const std::string &path)
{
    Input inp;
    std::ifstream in(path);
    if (!in) fail("cannot open " + path);
    inp.is_poly = path.size() > 5 && path.compare(path.size() - 5, 5, ".poly") == 0;
    std::vector<long> ids;
    long r = read_points(in, path, inp, ids);
    if (r < 0) { // .poly with 0 points: BASE.node holds them
        std::string node = path.substr(0, path.size() - 5) + ".node";
        std::ifstream nin(node);
        if (!nin) fail("cannot open " + node);
        Input tmp;
        read_points(nin, node, tmp, ids);
        inp.pts = tmp.pts;
    }
    if (!inp.is_poly) return inp;
    std::unordered_map<long, long> index; // file id -> 0-based
    for (size_t i = 0; i < ids.size(); i++) index[ids[i]] = (long)i;
    std::vector<std::string> tok;
    if (!next_tokens(in, tok)) fail(path + ": missing segment count");
    long m = std::atol(tok[0].c_str());
    for (long i = 0; i < m; i++) {
        if (!next_tokens(in, tok) || tok.size() < 3) fail(path + ": short segment list");
        long a = std::atol(tok[1].c_str()), b = std::atol(tok[2].c_str());
        if (!index.count(a) || !index.count(b)) fail(path + ": segment with unknown vertex");
        inp.segs.push_back({index[a], index[b]});
    }
    if (next_tokens(in, tok)) {
        long h = std::atol(tok[0].c_str());
        for (long i = 0; i < h; i++) {
            if (!next_tokens(in, tok) || tok.size() < 3) fail(path + ": short hole list");
            inp.holes.push_back(Point(std::strtod(tok[1].c_str(), nullptr),
                                      std::strtod(tok[2].c_str(), nullptr)));
        }
    }
    return inp;
}

int main(int argc, char **argv)
{
    std::string in_path, out_path;
    bool bbox = false, json = false;
    double bound = 0.125, square = 0.0;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        if (a == "--bbox") bbox = true;
        else if (a == "--json") json = true;
        else if (a == "--square" && i + 1 < argc) square = std::atof(argv[++i]);
        else if (a == "--bound" && i + 1 < argc) bound = std::atof(argv[++i]);
        else if (a == "-o" && i + 1 < argc) out_path = argv[++i];
        else if (!a.empty() && a[0] != '-' && in_path.empty()) in_path = a;
        else fail("usage: cgal_mesh2 IN.node|IN.poly [--bbox | --square F] [--bound B] "
                  "[-o OUT.ele] [--json]");
    }
    if (in_path.empty()) fail("no input file");

    double t0 = now_s();
    Input inp = read_input(in_path);
    double t_read = now_s() - t0;
    if (inp.pts.size() < 3) fail("need at least 3 points");

    double c0 = cpu_s();
    t0 = now_s();
    CDT cdt;
    if (inp.is_poly) {
        std::vector<Vertex_handle> vh(inp.pts.size());
        Vertex_handle hint;
        for (size_t i = 0; i < inp.pts.size(); i++) {
            vh[i] = hint == Vertex_handle() ? cdt.insert(inp.pts[i])
                                            : cdt.insert(inp.pts[i], hint->face());
            hint = vh[i];
        }
        for (auto &s : inp.segs)
            if (vh[s.first] != vh[s.second]) cdt.insert_constraint(vh[s.first], vh[s.second]);
    } else {
        cdt.insert(inp.pts.begin(), inp.pts.end()); // spatially sorted bulk insertion
        if (bbox || square > 0.0) {
            double x0 = inp.pts[0].x(), x1 = x0, y0 = inp.pts[0].y(), y1 = y0;
            for (auto &p : inp.pts) {
                x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
                y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
            }
            if (square > 0.0) {
                double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
                double h = 0.5 * square * std::max(x1 - x0, y1 - y0);
                // Rounding can put cx - h an ulp inside x0 when F = 1: keep every point
                // in the domain (an extreme point just outside would leave a vertex
                // outside and make the box edges cross the mesh).
                x0 = std::min(x0, cx - h); x1 = std::max(x1, cx + h);
                y0 = std::min(y0, cy - h); y1 = std::max(y1, cy + h);
            }
            Point c[4] = {Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)};
            Vertex_handle v[4];
            for (int k = 0; k < 4; k++) v[k] = cdt.insert(c[k]);
            for (int k = 0; k < 4; k++) cdt.insert_constraint(v[k], v[(k + 1) % 4]);
        } else {
            std::vector<std::pair<Vertex_handle, Vertex_handle>> hull;
            CDT::Face_circulator fc = cdt.incident_faces(cdt.infinite_vertex()), done(fc);
            if (fc != nullptr) do {
                int i = fc->index(cdt.infinite_vertex());
                hull.push_back({fc->vertex(cdt.cw(i)), fc->vertex(cdt.ccw(i))});
            } while (++fc != done);
            for (auto &e : hull) cdt.insert_constraint(e.first, e.second);
        }
    }
    size_t nv_in = cdt.number_of_vertices();
    double t_cdt = now_s() - t0;

    t0 = now_s();
    Criteria crit(bound, 0.0);
    if (inp.holes.empty())
        CGAL::refine_Delaunay_mesh_2(cdt, crit);
    else
        CGAL::refine_Delaunay_mesh_2(cdt, inp.holes.begin(), inp.holes.end(), crit, false);
    double t_refine = now_s() - t0;
    double t_cpu = cpu_s() - c0; // CDT + refine

    // Quality of the faces in the domain.
    size_t ntri = 0, nobtuse = 0;
    double min_ang = 180.0, max_ang = 0.0, max_asp = 0.0, area = 0.0;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->is_in_domain()) continue;
        ntri++;
        Point p[3] = {f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()};
        double cross = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) -
                       (p[1].y() - p[0].y()) * (p[2].x() - p[0].x());
        area += 0.5 * cross;
        double lmax2 = 0.0;
        for (int k = 0; k < 3; k++) {
            const Point &a = p[k], &b = p[(k + 1) % 3], &c = p[(k + 2) % 3];
            double ux = b.x() - a.x(), uy = b.y() - a.y();
            double vx = c.x() - a.x(), vy = c.y() - a.y();
            double ang = std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
            min_ang = std::min(min_ang, ang);
            max_ang = std::max(max_ang, ang);
            if (ang > 90.0 + 1e-9) nobtuse++;
            lmax2 = std::max(lmax2, ux * ux + uy * uy);
        }
        double asp = cross != 0.0 ? lmax2 / std::fabs(cross) : INFINITY; // l^2 / (2A)
        max_asp = std::max(max_asp, asp);
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    double maxrss_mib = (double)ru.ru_maxrss / 1024.0;

    if (!out_path.empty()) {
        std::string base = out_path;
        if (base.size() > 4 && base.compare(base.size() - 4, 4, ".ele") == 0)
            base.erase(base.size() - 4);
        std::map<Vertex_handle, size_t> id;
        FILE *fn = std::fopen((base + ".node").c_str(), "w");
        FILE *fe = std::fopen((base + ".ele").c_str(), "w");
        if (!fn || !fe) fail("cannot write " + base + ".node/.ele");
        std::fprintf(fn, "%zu 2 0 0\n", cdt.number_of_vertices());
        size_t k = 0;
        for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
            id[v] = ++k;
            std::fprintf(fn, "%zu %.17g %.17g\n", k, v->point().x(), v->point().y());
        }
        std::fprintf(fe, "%zu 3 0\n", ntri);
        k = 0;
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
            if (f->is_in_domain())
                std::fprintf(fe, "%zu %zu %zu %zu\n", ++k, id[f->vertex(0)], id[f->vertex(1)],
                             id[f->vertex(2)]);
        std::fclose(fn);
        std::fclose(fe);
    }

    size_t npts = inp.pts.size();
    const char *domain = inp.is_poly ? "pslg" : (square > 0.0 ? "square" : (bbox ? "bbox" : "hull"));
    if (json) {
        std::printf("{\"domain\": \"%s\", \"input_points\": %zu, \"input_segments\": %zu, \"vertices\": %zu, "
                    "\"triangles\": %zu, \"triangles_per_point\": %.4f, \"read_s\": %.6f, "
                    "\"cdt_s\": %.6f, \"refine_s\": %.6f, \"cpu_s\": %.6f, \"min_angle_deg\": %.6f, "
                    "\"max_angle_deg\": %.6f, \"max_aspect\": %.6f, \"num_obtuse\": %zu, "
                    "\"area\": %.17g, \"maxrss_mib\": %.1f}\n",
                    domain, npts, inp.segs.size(), (size_t)cdt.number_of_vertices(), ntri,
                    (double)ntri / (double)npts, t_read, t_cdt, t_refine, t_cpu, min_ang, max_ang,
                    max_asp, nobtuse, area, maxrss_mib);
    } else {
        std::printf("input points    %zu (%zu distinct), segments %zu, holes %zu\n", npts,
                    nv_in, inp.segs.size(), inp.holes.size());
        std::printf("domain          %s\n", domain);
        std::printf("criteria        sin^2(min angle) >= %g, no size bound\n", bound);
        std::printf("vertices        %zu\n", (size_t)cdt.number_of_vertices());
        std::printf("triangles       %zu (%.3f per input point)\n", ntri,
                    (double)ntri / (double)npts);
        std::printf("time read       %.4f s\n", t_read);
        std::printf("time CDT        %.4f s\n", t_cdt);
        std::printf("time refine     %.4f s\n", t_refine);
        std::printf("cpu CDT+refine  %.4f s\n", t_cpu);
        std::printf("min angle       %.4f deg\n", min_ang);
        std::printf("max angle       %.4f deg (%zu obtuse angles)\n", max_ang, nobtuse);
        std::printf("max aspect      %.4f (longest side / altitude)\n", max_asp);
        std::printf("max RSS         %.1f MiB\n", maxrss_mib);
    }
    return 0;
}
