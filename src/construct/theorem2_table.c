/* See nonobtuse_table.h. */
#include "theorem2_table.h"
#include "theorem2_table.inc"

int qtm_nonobtuse_table_n(void) { return QTM_NOB_TABLE_N; }

int qtm_nonobtuse_table_get(int i, int j, double steiner[3][2])
{
    if (i < 0 || j < 0 || i >= QTM_NOB_TABLE_N || j >= QTM_NOB_TABLE_N)
        return 0;
    const signed short *e = qtm_nob_table[i][j];
    int any = 0;
    for (int k = 0; k < 6; k++)
        any |= e[k] != 0;
    if (!any)
        return 0;
    for (int k = 0; k < 3; k++) {
        steiner[k][0] = (double)e[2 * k] / QTM_NOB_TABLE_DEN; /* exact: small dyadic */
        steiner[k][1] = (double)e[2 * k + 1] / QTM_NOB_TABLE_DEN;
    }
    return 1;
}

void qtm_nonobtuse_table_canon(int q, int ix, int iy, int *i, int *j)
{
    *i = (q & 1) ? iy : ix;
    *j = (q & 1) ? ix : iy;
}
