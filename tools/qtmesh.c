/* qtmesh command-line tool (placeholder while the CLI is written). */
#include "qtmesh.h"
#include <stdio.h>
int main(void)
{
    printf("qtmesh %s\n", QTM_VERSION);
    return 0;
}
