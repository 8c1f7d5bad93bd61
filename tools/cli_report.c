/* Text and JSON rendering of a qtm_check_report (qtmesh check, qtmesh mesh --stats). */
#include "cli.h"
#include <math.h>
#include <string.h>

void cli_json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

static void jnum(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

typedef struct row {
    const char *name;
    size_t count;
    int fails;
} row;

/* The domain's name in the text report (full) and in JSON (short). */
static const char *domain_name(int d, int json)
{
    switch (d) {
    case QTM_DOMAIN_ROOT: return json ? "root" : "root box";
    case QTM_DOMAIN_BOX: return json ? "box" : "bounding box";
    case QTM_DOMAIN_HULL: return json ? "hull" : "convex hull";
    case QTM_DOMAIN_POLYGON: return json ? "polygon" : "polygonal domain";
    default: return "unknown";
    }
}

static const char *guarantee_name(int g)
{
    return g == QTM_GUARANTEE_NONOBTUSE ? "nonobtuse" : g == QTM_GUARANTEE_ACUTE ? "acute" : "aspect";
}

void cli_info_text(char *buf, size_t n, const qtm_mesh_info *info)
{
    int k = snprintf(buf, n, "%s, %s, bounds: aspect <= %.4g, angles >= %.4g", domain_name(info->domain, 0),
                     info->reduced ? "reduced" : "raw (not reduced)", info->max_aspect, info->min_angle_deg);
    if (k >= 0 && (size_t)k < n && info->max_angle_deg < 180.0)
        snprintf(buf + k, n - (size_t)k, " and <= %.4g", info->max_angle_deg);
}

void cli_info_text_tets(char *buf, size_t n, const qtm_mesh_info *info)
{
    if (!(info->max_aspect < INFINITY)) {
        snprintf(buf, n, "%s, Delaunay tetrahedralization of Steiner points (Theorem 10: linear size, no shape bound)",
                 domain_name(info->domain, 0));
        return;
    }
    snprintf(buf, n, "%s, %s, bounds: aspect <= %.4g, dihedral angles in [%.4g, %.4g]", domain_name(info->domain, 0),
             info->reduced ? "reduced" : "raw (not reduced)", info->max_aspect, info->min_angle_deg,
             info->max_angle_deg);
}

int cli_info_holds_tets(const qtm_mesh_info *info, const qtm_check_report *r)
{
    return r->max_aspect3 <= info->max_aspect * (1 + 1e-9) && r->min_dihedral_deg >= info->min_angle_deg - 1e-9 &&
           r->max_dihedral_deg <= info->max_angle_deg + 1e-9;
}

int cli_info_holds(const qtm_mesh_info *info, const qtm_quality *q)
{
    return q->max_aspect <= info->max_aspect * (1 + 1e-9) && q->min_angle_deg >= info->min_angle_deg - 1e-9 &&
           q->max_angle_deg <= info->max_angle_deg + 1e-9;
}

void cli_info_json(FILE *f, const qtm_mesh_info *info)
{
    fprintf(f, "{\"guarantee\": \"%s\", \"domain\": \"%s\", \"reduced\": %s, \"max_aspect\": ",
            guarantee_name(info->guarantee), domain_name(info->domain, 1),
            info->reduced ? "true" : "false");
    jnum(f, info->max_aspect);
    fprintf(f, ", \"min_angle_deg\": ");
    jnum(f, info->min_angle_deg);
    fprintf(f, ", \"max_angle_deg\": ");
    jnum(f, info->max_angle_deg);
    if (info->input_angle_deg > 0) {
        fprintf(f, ", \"input_angle_deg\": ");
        jnum(f, info->input_angle_deg);
    }
    fprintf(f, "}");
}

void cli_print_tet_report(FILE *f, const qtm_check_report *r, int json, const char *mesh_name)
{
    row rows[] = {
        {"bad_elements", r->num_bad_elements, 1},
        {"nonfinite_vertices", r->num_nonfinite, 1},
        {"duplicate_vertices", r->num_duplicate_vertices, 1},
        {"inverted", r->num_inverted, 1},
        {"zero_volume", r->num_zero_area, 1},
        {"nonmanifold_faces", r->num_nonmanifold_faces, 1},
        {"folded_faces", r->num_folded_faces, 1},
        {"hanging_vertices", r->num_hanging, 1},
        {"volume_mismatch", (size_t)r->volume_mismatch, 1},
        {"unused_vertices", r->num_unused_vertices, 0},
    };
    const size_t nrows = sizeof rows / sizeof rows[0];
    if (json) {
        fprintf(f, "{\n  \"mesh\": ");
        cli_json_string(f, mesh_name ? mesh_name : "");
        fprintf(f, ",\n  \"valid\": %s,\n  \"ok\": %s,\n", r->valid ? "true" : "false", r->valid ? "true" : "false");
        fprintf(f, "  \"vertices\": %zu,\n  \"tetrahedra\": %zu,\n  \"faces\": %zu,\n  \"boundary_faces\": %zu,\n",
                r->num_vertices, r->num_elements, r->num_faces, r->num_boundary_faces);
        fprintf(f, "  \"min_dihedral_deg\": ");
        jnum(f, r->min_dihedral_deg);
        fprintf(f, ",\n  \"max_dihedral_deg\": ");
        jnum(f, r->max_dihedral_deg);
        fprintf(f, ",\n  \"max_aspect\": ");
        jnum(f, r->max_aspect3);
        fprintf(f, ",\n  \"max_radius_edge\": ");
        jnum(f, r->max_radius_edge);
        fprintf(f, ",\n  \"volume\": ");
        jnum(f, r->volume_sum);
        fprintf(f, ",\n  \"boundary_volume\": ");
        jnum(f, r->volume_boundary);
        if (r->num_input)
            fprintf(f, ",\n  \"input_points\": %zu,\n  \"missing_input_points\": %zu", r->num_input,
                    r->num_missing_input);
        fprintf(f, ",\n  \"checks\": {\n");
        for (size_t i = 0; i < nrows; i++)
            fprintf(f, "    \"%s\": %zu%s\n", rows[i].name, rows[i].count, i + 1 < nrows ? "," : "");
        fprintf(f, "  }\n}\n");
        return;
    }
    fprintf(f, "mesh %s: %zu vertices, %zu tetrahedra, %zu faces (%zu on the boundary)\n",
            mesh_name ? mesh_name : "", r->num_vertices, r->num_elements, r->num_faces, r->num_boundary_faces);
    fprintf(f, "dihedral angles: min %.6f, max %.6f degrees\n", r->min_dihedral_deg, r->max_dihedral_deg);
    fprintf(f, "aspect ratio (longest edge / smallest height): max %.6g; radius-edge ratio: max %.6g\n",
            r->max_aspect3, r->max_radius_edge);
    fprintf(f, "volume: %.17g (enclosed by the boundary: %.17g)\n", r->volume_sum, r->volume_boundary);
    fprintf(f, "checks:\n");
    for (size_t i = 0; i < nrows; i++)
        fprintf(f, "  %-22s %12zu  %s\n", rows[i].name, rows[i].count,
                rows[i].count == 0 ? "ok" : rows[i].fails ? "FAIL" : "note");
    if (r->num_input)
        fprintf(f, "  %-22s %12zu  (%zu present bit-exact)\n", "input_points", r->num_input,
                r->num_input - r->num_missing_input);
    if (r->first_inverted >= 0)
        fprintf(f, "  first inverted tetrahedron: %lld (0-based)\n", r->first_inverted);
    if (r->first_zero_area >= 0)
        fprintf(f, "  first zero-volume tetrahedron: %lld (0-based)\n", r->first_zero_area);
    if (r->first_bad_element >= 0)
        fprintf(f, "  first bad element: %lld (0-based)\n", r->first_bad_element);
    if (r->first_nonmanifold_face[0] >= 0)
        fprintf(f, "  first face in 3+ tetrahedra: %lld-%lld-%lld (0-based vertices)\n", r->first_nonmanifold_face[0],
                r->first_nonmanifold_face[1], r->first_nonmanifold_face[2]);
    if (r->first_folded_face[0] >= 0)
        fprintf(f, "  first folded face: %lld-%lld-%lld (0-based vertices)\n", r->first_folded_face[0],
                r->first_folded_face[1], r->first_folded_face[2]);
    if (r->first_hanging >= 0)
        fprintf(f, "  first hanging vertex: %lld (0-based)\n", r->first_hanging);
    fprintf(f, "result: %s\n", r->valid ? "valid" : "INVALID");
}

void cli_print_report(FILE *f, const qtm_check_report *r, qtm_requirement req, int json,
                      const char *mesh_name, const qtm_mesh_info *info)
{
    const char *require = qtm_requirement_name(req); /* NULL: none */
    const qtm_quality *q = &r->quality;
    row rows[] = {
        {"bad_elements", r->num_bad_elements, 1},
        {"nonfinite_vertices", r->num_nonfinite, 1},
        {"duplicate_vertices", r->num_duplicate_vertices, 1},
        {"inverted", r->num_inverted, 1},
        {"zero_area", r->num_zero_area, 1},
        {"nonmanifold_edges", r->num_nonmanifold_edges, 1},
        {"folded_edges", r->num_folded_edges, 1},
        {"hanging_vertices", r->num_hanging, 1},
        {"boundary_crossings", r->num_boundary_crossings, 1},
        {"bad_windings", r->num_winding_bad, 1},
        {"missing_input_points", r->num_missing_input, 1},
        {"missing_segments", r->num_missing_segments, 1},
        {"covered_holes", r->num_covered_holes, 1},
        {"area_mismatch", (size_t)r->area_mismatch, 1},
        {"unused_vertices", r->num_unused_vertices, 0},
        {"input_points_outside", r->num_input_outside, 0},
        {"segments_outside", r->num_segments_outside, 0},
    };
    const size_t nrows = sizeof rows / sizeof rows[0];
    int ok = qtm_check_meets(r, req);
    if (json) {
        fprintf(f, "{\n  \"mesh\": ");
        cli_json_string(f, mesh_name ? mesh_name : "");
        fprintf(f, ",\n  \"valid\": %s,\n  \"ok\": %s,\n", r->valid ? "true" : "false",
                ok ? "true" : "false");
        fprintf(f, "  \"vertices\": %zu,\n  \"triangles\": %zu,\n  \"edges\": %zu,\n"
                   "  \"boundary_edges\": %zu,\n", r->num_vertices, r->num_elements, r->num_edges,
                r->num_boundary_edges);
        fprintf(f, "  \"min_angle_deg\": ");
        jnum(f, q->min_angle_deg);
        fprintf(f, ",\n  \"max_angle_deg\": ");
        jnum(f, q->max_angle_deg);
        fprintf(f, ",\n  \"max_aspect\": ");
        jnum(f, q->max_aspect);
        fprintf(f, ",\n  \"mean_aspect\": ");
        jnum(f, q->mean_aspect);
        fprintf(f, ",\n  \"obtuse_angles\": %zu,\n  \"right_angles\": %zu,\n", q->num_obtuse,
                q->num_right);
        fprintf(f, "  \"area\": ");
        jnum(f, q->area);
        fprintf(f, ",\n  \"boundary_area\": ");
        jnum(f, r->area_boundary);
        fprintf(f, ",\n  \"angle_histogram\": [");
        for (int i = 0; i < 18; i++)
            fprintf(f, "%s%zu", i ? ", " : "", q->angle_hist[i]);
        fprintf(f, "],\n  \"checks\": {\n");
        for (size_t i = 0; i < nrows; i++)
            fprintf(f, "    \"%s\": %zu,\n", rows[i].name, rows[i].count);
        fprintf(f, "    \"segments\": %zu,\n    \"holes\": %zu,\n", r->num_segments,
                r->num_holes);
        fprintf(f, "    \"input_points\": %zu,\n    \"winding_samples\": %zu,\n"
                   "    \"overlap\": %s\n  },\n",
                r->num_input, r->num_winding_samples, r->overlap ? "true" : "false");
        fprintf(f, "  \"meets\": {\"aspect4\": %s, \"polygon\": %s, \"nonobtuse\": %s, \"acute\": %s}",
                r->meets_aspect4 ? "true" : "false", r->meets_polygon ? "true" : "false",
                r->meets_nonobtuse ? "true" : "false", r->meets_acute ? "true" : "false");
        if (require)
            fprintf(f, ",\n  \"require\": \"%s\"", require);
        if (info) {
            fprintf(f, ",\n  \"construction\": ");
            cli_info_json(f, info);
            fprintf(f, ",\n  \"bounds_hold\": %s", cli_info_holds(info, q) ? "true" : "false");
        }
        fprintf(f, "\n}\n");
        return;
    }
    fprintf(f, "mesh %s: %zu vertices, %zu triangles, %zu edges (%zu on the boundary)\n",
            mesh_name ? mesh_name : "", r->num_vertices, r->num_elements, r->num_edges,
            r->num_boundary_edges);
    fprintf(f, "angles: min %.6f, max %.6f degrees; %zu obtuse, %zu right\n", q->min_angle_deg,
            q->max_angle_deg, q->num_obtuse, q->num_right);
    fprintf(f, "aspect ratio (longest side / its altitude): max %.6g, mean %.6g\n", q->max_aspect,
            q->mean_aspect);
    fprintf(f, "area: %.17g (enclosed by the boundary: %.17g)\n", q->area, r->area_boundary);
    fprintf(f, "angle histogram:\n");
    for (int i = 0; i < 18; i += 2)
        fprintf(f, "  %3d-%3d: %12zu    %3d-%3d: %12zu\n", 10 * i, 10 * i + 10, q->angle_hist[i],
                10 * i + 10, 10 * i + 20, q->angle_hist[i + 1]);
    fprintf(f, "checks:\n");
    for (size_t i = 0; i < nrows; i++)
        fprintf(f, "  %-22s %12zu  %s\n", rows[i].name, rows[i].count,
                rows[i].count == 0 ? "ok" : rows[i].fails ? "FAIL" : "note");
    if (r->num_input)
        fprintf(f, "  %-22s %12zu  (%zu present bit-exact%s)\n", "input_points", r->num_input,
                r->num_input - r->num_missing_input,
                r->num_input_outside ? "; some outside the domain, in no triangle" : "");
    if (r->num_segments)
        fprintf(f, "  %-22s %12zu  (%zu chains of mesh edges%s)\n", "input_segments", r->num_segments,
                r->num_segments - r->num_missing_segments - r->num_segments_outside,
                r->num_segments_outside ? "; the others have the domain on neither side" : "");
    if (r->domain_area > 0)
        fprintf(f, "  %-22s %12.6g  (meshed %.17g)\n", "domain_area", r->domain_area, r->area_sum_abs);
    if (r->num_holes)
        fprintf(f, "  %-22s %12zu  (%zu empty)\n", "holes", r->num_holes,
                r->num_holes - r->num_covered_holes);
    fprintf(f, "  %-22s %12zu  (%s)\n", "winding_samples", r->num_winding_samples,
            r->overlap ? "overlap FOUND" : "no overlap");
    if (r->first_inverted >= 0)
        fprintf(f, "  first inverted triangle: %lld (0-based)\n", r->first_inverted);
    if (r->first_zero_area >= 0)
        fprintf(f, "  first zero-area triangle: %lld (0-based)\n", r->first_zero_area);
    if (r->first_bad_element >= 0)
        fprintf(f, "  first bad element: %lld (0-based)\n", r->first_bad_element);
    if (r->first_nonmanifold[0] >= 0)
        fprintf(f, "  first edge in 3+ triangles: %lld-%lld (0-based vertices)\n",
                r->first_nonmanifold[0], r->first_nonmanifold[1]);
    if (r->first_hanging >= 0)
        fprintf(f, "  first hanging vertex: %lld on edge %lld-%lld (0-based)\n", r->first_hanging,
                r->first_hanging_edge[0], r->first_hanging_edge[1]);
    if (r->first_missing_segment >= 0)
        fprintf(f, "  first segment not in the mesh: %lld (0-based)\n", r->first_missing_segment);
    if (r->first_covered_hole >= 0)
        fprintf(f, "  first hole point inside a triangle: %lld (0-based)\n", r->first_covered_hole);
    if (r->first_missing_input >= 0)
        fprintf(f, "  first missing input point: %lld (0-based)\n", r->first_missing_input);
    fprintf(f, "meets: aspect4 %s, polygon %s, nonobtuse %s, acute %s\n", r->meets_aspect4 ? "yes" : "no",
            r->meets_polygon ? "yes" : "no", r->meets_nonobtuse ? "yes" : "no", r->meets_acute ? "yes" : "no");
    if (require)
        fprintf(f, "required: %s: %s\n", require, ok ? "yes" : "NO");
    if (info) {
        char buf[256];
        cli_info_text(buf, sizeof buf, info);
        fprintf(f, "construction: %s guarantee, %s: %s\n", guarantee_name(info->guarantee), buf,
                cli_info_holds(info, q) ? "hold" : "NOT MET");
    }
    fprintf(f, "result: %s\n", !r->valid ? "INVALID" : ok ? "valid" : "valid, but requirement not met");
}
