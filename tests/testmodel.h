/* testmodel.h: a model for a unit test, built the way the tools build it. */
#ifndef DL_TESTMODEL_H
#define DL_TESTMODEL_H

#include "model.h"

/* Model `name` ("2dof", "3dof") from the parameter file pfile (a name in
 * datasets/params/ below $DL_TOP, or NULL for the built-in defaults) and
 * the "key=value" overrides sets[0..nset).  Bails out of the TAP run on
 * error. */
dl_model test_model(const char *name, const char *pfile, const char *const *sets, int nset);

#endif
