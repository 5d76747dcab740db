/* num.c: see num.h. */
#include "num.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *skip_blank(const char *s)
{
	while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n')
		s++;
	return s;
}

int dl_parse_double(const char *s, double *out)
{
	char *end;
	double v;

	s = skip_blank(s);
	if (*s == '\0')
		return -1;
	errno = 0;
	v = strtod(s, &end);
	if (end == s || *skip_blank(end) != '\0')
		return -1;
	/* ERANGE on underflow returns a usable tiny/zero value; only reject overflow. */
	if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
		return -1;
	*out = v;
	return 0;
}

int dl_parse_long(const char *s, long *out)
{
	char *end;
	long v;

	s = skip_blank(s);
	if (*s == '\0')
		return -1;
	errno = 0;
	v = strtol(s, &end, 10);
	if (end == s || *skip_blank(end) != '\0' || errno == ERANGE)
		return -1;
	*out = v;
	return 0;
}

int dl_parse_list(const char *s, double *out, int max)
{
	char item[128];
	int n = 0;

	for (;;) {
		const char *comma = strchr(s, ',');
		size_t len = comma ? (size_t)(comma - s) : strlen(s);
		if (len >= sizeof item || n >= max)
			return -1;
		memcpy(item, s, len);
		item[len] = '\0';
		if (dl_parse_double(item, &out[n]) != 0)
			return -1;
		n++;
		if (!comma)
			return n;
		s = comma + 1;
	}
}

int dl_format_double(char *buf, double x, int digits)
{
	if (x == 0.0)  /* also turns -0 into 0: no "-0" in our streams */
		return (int)(strcpy(buf, "0"), 1);
	return snprintf(buf, 32, "%.*g", digits, x);
}
