/* state.c: see state.h. */
#include "state.h"

#include <string.h>

void dl_state_map_init(dl_state_map *s, const dl_model *m, int nx)
{
	s->m = m;
	s->n = m->def->ndof;
	s->nx = nx;
	s->size = 2 * s->n + nx;
	s->idelta = -1;
	for (int i = 0; i < s->n; i++)
		if (m->def->free[i] == DL_Z_DELTA)
			s->idelta = i;
}

void dl_state_unpack(const dl_state_map *s, double t, const double *u, double *q, double *qd)
{
	memcpy(q, u, s->n * sizeof *u);
	memcpy(qd, u + s->n, s->n * sizeof *u);
	if (s->idelta >= 0) {
		q[s->idelta] += dl_model_delta_of_t(s->m, t);
		qd[s->idelta] += s->m->p.delta0_rate;
	}
}

void dl_state_pack(const dl_state_map *s, double t, const double *q, const double *qd, double *u)
{
	memcpy(u, q, s->n * sizeof *u);
	memcpy(u + s->n, qd, s->n * sizeof *u);
	if (s->idelta >= 0) {
		u[s->idelta] -= dl_model_delta_of_t(s->m, t);
		u[s->n + s->idelta] -= s->m->p.delta0_rate;
	}
}
