/* The public checker (include/qtmesh_check.h): argument checks, the report's size
 * contract, and requirements by name, over qtm_check_mesh_pslg (mesh_check.c). */
#include "mesh_check.h"
#include "tet_check.h"
#include <stddef.h>
#include <string.h>

/* The report of 0.1 ended before the tetrahedral fields: programs built against it
 * pass that size and get exactly that many bytes. */
#define REPORT_SIZE_0_1 offsetof(qtm_check_report, num_faces)

static qtm_status check_full(qtm_context *ctx, const qtm_mesh *m, const qtm_input *input, qtm_check_report *rep)
{
    if (m->dim == 3 && m->npe == 4) {
        if (input && input->dim != 3)
            return qtm__fail(ctx, QTM_ERR_USAGE, "check_mesh: a tetrahedral mesh needs a 3D input, not dimension %d",
                             input->dim);
        if (input && (input->nseg || input->nhole))
            return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                             "check_mesh: segments or holes of a 3D input are not supported");
        return qtm_check_tets(ctx, m, input ? input->pts : NULL, input ? input->n : 0, rep);
    }
    if (input && input->dim != 2)
        return qtm__fail(ctx, QTM_ERR_USAGE, "check_mesh: the input has dimension %d, not 2",
                         input->dim);
    if (!input)
        return qtm_check_mesh_points(ctx, m, NULL, 0, rep);
    /* a point set is checked as points only: no PSLG part to look at */
    qtm_check_pslg pg = {input->seg, input->nseg, input->holes, input->nhole};
    return qtm_check_mesh_pslg(ctx, m, input->pts, input->n, pg.nseg || pg.nholes ? &pg : NULL,
                               rep);
}

qtm_status qtm_check_mesh(qtm_context *ctx, const qtm_mesh *m, const qtm_input *input,
                          qtm_check_report *rep)
{
    if (!rep)
        return qtm__fail(ctx, QTM_ERR_USAGE, "check_mesh: rep is NULL");
    /* Only sizes of released layouts are accepted: a garbage size means an
     * uninitialised report, and writing sizeof bytes into it could overrun. */
    size_t size = rep->size;
    if (size != sizeof *rep && size != REPORT_SIZE_0_1)
        return qtm__fail(ctx, QTM_ERR_USAGE,
                         "check_mesh: rep->size is %zu, this library's report has %zu bytes "
                         "(call qtm_check_report_init first)", rep->size, sizeof *rep);
    if (!m)
        return qtm__fail(ctx, QTM_ERR_USAGE, "check_mesh: no mesh given");
    qtm_check_report full;
    memset(&full, 0, sizeof full);
    qtm_status st = check_full(ctx, m, input, &full);
    if (st == QTM_OK || full.size == sizeof full) {
        full.size = size;
        memcpy(rep, &full, size);
    }
    return st;
}

/* Indexed by qtm_requirement; [QTM_REQUIRE_NONE] has no name. */
static const char *const req_names[] = {NULL, "aspect4", "polygon", "nonobtuse", "acute"};
#define NREQ (sizeof req_names / sizeof req_names[0])

int qtm_check_meets(const qtm_check_report *rep, qtm_requirement req)
{
    if (!rep || !rep->valid)
        return 0;
    switch (req) {
    case QTM_REQUIRE_NONE: return 1;
    case QTM_REQUIRE_ASPECT4: return rep->meets_aspect4;
    case QTM_REQUIRE_POLYGON: return rep->meets_polygon;
    case QTM_REQUIRE_NONOBTUSE: return rep->meets_nonobtuse;
    case QTM_REQUIRE_ACUTE: return rep->meets_acute;
    }
    return 0;
}

qtm_status qtm_requirement_from_name(qtm_context *ctx, const char *name, qtm_requirement *out)
{
    if (!name || !out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "requirement_from_name: %s is NULL",
                         name ? "out" : "name");
    for (size_t i = 1; i < NREQ; i++)
        if (strcmp(name, req_names[i]) == 0) {
            *out = (qtm_requirement)i;
            return QTM_OK;
        }
    return qtm__fail(ctx, QTM_ERR_USAGE,
                     "unknown requirement '%s' (expected aspect4, polygon, nonobtuse or acute)",
                     name);
}

const char *qtm_requirement_name(qtm_requirement req)
{
    return (size_t)req < NREQ ? req_names[req] : NULL;
}
