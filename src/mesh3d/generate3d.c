/* The 3D branch of qtm_generate (see generate3d.h). */
#include "generate3d.h"
#include "theorem10.h"
#include "theorem9_mesher.h"

qtm_status qtm__3d_supported(qtm_context *ctx, const qtm_input *in, const qtm_options *opt)
{
    if (in->nseg || in->nhole || in->nregion)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED, "3D input with segments, holes or regions (polyhedral domains) is "
                                                   "not supported yet: only 3D point sets (Theorem 9)");
    if (opt->guarantee != QTM_GUARANTEE_ASPECT)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "in 3D only the aspect-ratio guarantee (Theorem 9) is implemented, not guarantee %d",
                         (int)opt->guarantee);
    if (opt->size_field)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "a size field is not supported for 3D point sets yet (max_size is: a uniform bound)");
    if (opt->domain != QTM_DOMAIN_ROOT && opt->domain != QTM_DOMAIN_AUTO)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "in 3D only the root box is meshed so far (domain root), not the bounding box or hull");
    return QTM_OK;
}

qtm_status qtm__mesh_points_3d(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out)
{
    qtm_status st = opt->delaunay ? qtm_mesh_theorem10(ctx, n, pts, opt, out) : qtm_mesh_theorem9(ctx, n, pts, opt, out);
    if (st == QTM_OK) {
        (*out)->reduced = 0; /* no 3D reduction yet: the mesh info says "raw" */
        (*out)->delaunay = opt->delaunay;
    }
    return st;
}
