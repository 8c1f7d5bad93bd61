/* Theorem 2 on the hard inputs: no angle above 90 degrees (right angles allowed), aspect
 * ratio <= 2, valid, conforming, input points bit-exact, covers the root box; size on
 * the graded pairs grows like log(alpha). */
#include "hard_inputs.h"
#include "mesh_asserts.h"

int main(void)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    tma_max_angle = 90.0;
    return hard_inputs_suite(&opt, 2.0, 1);
}
