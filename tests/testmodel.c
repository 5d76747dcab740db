/* testmodel.c: see testmodel.h. */
#include "testmodel.h"

#include <stdio.h>
#include <stdlib.h>

#include "cli.h"
#include "setup.h"

dl_model test_model(const char *name, const char *pfile, const char *const *sets, int nset)
{
	dl_setup s = {0};
	dl_params p;
	dl_model m;
	dl_err e = {0};
	char path[4096];
	dl_init();  /* GSL's handler off, as every tool's start-up */
	s.model = name;
	if (pfile) {
		const char *top = getenv("DL_TOP");
		snprintf(path, sizeof path, "%s/datasets/params/%s", top ? top : ".", pfile);
		dl_setup_add_pfile(&s, path, &e);
	}
	for (int i = 0; i < nset; i++)
		dl_setup_add_set(&s, sets[i], &e);
	if (dl_setup_model(&s, &p, &m, &e) != DL_OK) {
		printf("Bail out! %s\n", e.msg);
		exit(1);
	}
	dl_params_free(&p);
	return m;
}
