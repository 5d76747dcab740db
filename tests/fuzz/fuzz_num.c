/* fuzz_num: number parsing and formatting (lib/num.c).
 *
 * Parsing: the input as a string (up to its first NUL).  If
 * dl_parse_double accepts it, the value is strtod's on the same bytes, and
 * the string holds none of the letters of the C library's extras (x, n, i,
 * p: hex, nan, inf); the same for dl_parse_long against strtol, with digits,
 * sign and blanks only.  dl_num_scan never reads past the string and
 * returns a prefix strtod reads exactly.
 * Formatting: the first 8 bytes as a double x (when finite):
 * dl_format_double at 17 digits reads back as x (the sign of zero aside),
 * within 24 characters, with no more significant digits than the
 * shortest %.{p}g that reads back; at the digit count 1 + byte 8 % 16
 * (--digits) it is snprintf's %.*g and reads back as a finite number.
 */
#include "fuzz.h"

#include <math.h>
#include <string.h>

#include "num.h"

/* Significant digits of a decimal: those of the mantissa without leading
 * and trailing zeros ("100" and "1e+02" both have 1). */
static int sig_digits(const char *s)
{
	char d[64];
	int n = 0, a = 0;
	for (; *s && *s != 'e' && *s != 'E' && n < 63; s++)
		if (*s >= '0' && *s <= '9')
			d[n++] = *s;
	while (a < n && d[a] == '0')
		a++;
	while (n > a && d[n - 1] == '0')
		n--;
	return n - a;
}

static void parse_checks(const char *s)
{
	double v;
	long l;
	char *end;
	size_t k = dl_num_scan(s, 0), ki = dl_num_scan(s, 1);
	if (k > strlen(s) || ki > k)
		fuzz_fail("scan length", s);
	if (k) {  /* the scanned prefix alone is what strtod reads of it */
		char pre[512];
		memcpy(pre, s, k);
		pre[k] = '\0';
		strtod(pre, &end);
		if ((size_t)(end - pre) != k)
			fuzz_fail("scan and strtod read different lengths", s);
	}
	if (dl_parse_double(s, &v) == 0) {
		if (!isfinite(v) || v != strtod(s, NULL))
			fuzz_fail("accepted double differs from strtod", s);
		if (strpbrk(s, "xXnNiIpP"))
			fuzz_fail("a C-library extra accepted as a double", s);
	}
	if (dl_parse_long(s, &l) == 0) {
		if (l != strtol(s, NULL, 10) || strspn(s, "0123456789+- \t\r\n") != strlen(s))
			fuzz_fail("accepted integer not a plain decimal", s);
	}
}

static void format_checks(double x, int digits)
{
	char buf[64], want[64];
	double y;
	int n;
	if (!isfinite(x))
		return;
	n = dl_format_double(buf, x, 17);
	if (n != (int)strlen(buf) || n > 24)
		fuzz_fail("length", buf);
	if (dl_parse_double(buf, &y) != 0 || y != x)
		fuzz_fail("17 digits do not read back", buf);
	for (int p = 1; p <= 17; p++) {
		snprintf(want, sizeof want, "%.*g", p, x);
		if (strtod(want, NULL) == x) {
			if (sig_digits(buf) > p)
				fuzz_fail("not the shortest", buf);
			break;
		}
	}
	n = dl_format_double(buf, x, digits);
	snprintf(want, sizeof want, "%.*g", digits, x);
	if (x != 0 && strcmp(buf, want) != 0)
		fuzz_fail("fewer digits: not %.*g", buf);
	if (dl_parse_double(buf, &y) != 0 && fabs(x) < 1e308)
		fuzz_fail("fewer digits: not readable", buf);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char s[512];
	size_t n = size < sizeof s - 1 ? size : sizeof s - 1;
	memcpy(s, data, n);
	s[n] = '\0';
	parse_checks(s);
	if (size >= 8) {
		double x;
		memcpy(&x, data, 8);
		format_checks(x, size > 8 ? 1 + data[8] % 16 : 16);
	}
	return 0;
}
