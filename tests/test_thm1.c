/* Theorem 1 on the hard inputs: valid, conforming, input points bit-exact, covers the
 * root box, aspect ratio <= 4; size on the graded pairs grows like log(alpha). */
#include "hard_inputs.h"

int main(void)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    return hard_inputs_suite(&opt, 4.0, 1);
}
