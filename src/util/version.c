/* qtm_version: the version the library was built with (include/qtmesh.h has the one
 * definition), so a program can tell a header/library mismatch at run time. */
#include "qtmesh.h"

const char *qtm_version(void)
{
    return QTM_VERSION_STRING;
}
