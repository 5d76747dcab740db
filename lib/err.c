/* err.c: see err.h. */
#include "err.h"

#include <stdio.h>  /* vsnprintf */
#include <string.h>

int dl_err_set(dl_err *e, int code, const char *fmt, ...)
{
	if (e) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(e->msg, sizeof e->msg, fmt, ap);
		va_end(ap);
		e->code = code;
	}
	return code;
}

int dl_err_prefix(dl_err *e, const char *fmt, ...)
{
	char head[512], old[sizeof e->msg];
	va_list ap;

	if (!e)
		return 0;
	va_start(ap, fmt);
	vsnprintf(head, sizeof head, fmt, ap);
	va_end(ap);
	memcpy(old, e->msg, sizeof old);
	snprintf(e->msg, sizeof e->msg, "%s: %s", head, old);
	return e->code;
}

void dl_err_clear(dl_err *e)
{
	if (e) {
		e->code = DL_OK;
		e->msg[0] = '\0';
	}
}
