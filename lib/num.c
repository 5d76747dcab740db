/* num.c: see num.h.
 *
 * Shortest round-trip output (dl_format_double at 17 digits).
 *
 * Why hand-written: the C library has no shortest round-trip formatter;
 * printf("%.17g") is exact but slow (~0.85 us a number, half of a long
 * simulate run) and prints 17 digits where fewer read back the same.  So
 * dl_format_double(.., 17) finds the shortest decimal itself, with the
 * Schubfach method (R. Giulietti, "The Schubfach way to render doubles",
 * 2020), implemented here from the paper's description.
 *
 * The method.  A finite x > 0 is c * 2^q (c the integer significand with
 * the hidden bit, q the binary exponent).  Every real in the rounding
 * interval R = [(c - 1/2) 2^q, (c + 1/2) 2^q] reads back as x (strtod
 * rounds to nearest, ties to even: the ends belong to R iff c is even); at
 * a power of two the lower neighbour is closer, so the lower end is
 * (c - 1/4) 2^q there.  Pick k = floor(log10(2^q)) (floor(log10(3/4 2^q))
 * at a power of two): the width of R in units of 10^k is then in [1, 10),
 * so R holds at most one multiple of 10^(k+1) and at least one of the two
 * integers s = floor(x / 10^k), s + 1 (times 10^k).  Hence:
 *   - if R holds exactly one of the multiples of 10^(k+1) around x, that
 *     is a shortest decimal (any shorter one is a multiple of 10^(k+1) in R
 *     too, so it is the same number; trailing zeros are dropped on output);
 *   - else the answer has the digits of s or s + 1: the one in R, or, if
 *     both are, the one closer to x (ties to even s).
 * All of that needs x/10^k and the ends of R, times 4, to the nearest
 * integer plus one "inexact" bit.  They are computed as
 * (c' * g) >> 128 with c' = 4c, 4c - 2 (or 4c - 1) and 4c + 2 shifted by
 * h in [1, 4], g = 10^-k rounded up to 128 bits (lib/pow10_table.h, made by
 * scripts/gen_pow10.c with exact bignum arithmetic), and round-to-odd:
 * set the low bit when the 64-bit fraction is non-zero.  The paper proves
 * that 128 bits of g make these round-to-odd values compare with the
 * multiples of 4 above exactly as the exact values would, for every double.
 * (Java's version scales the two smallest subnormals by 10 and skips the
 * first test for s < 100, to get the two digits Java's toString demands;
 * we want "5e-324" and "5e-323", so we do neither.)
 * Integers below 2^53 are printed
 * directly (their interval holds no other integer and no shorter decimal).
 *
 * Output follows %g: exponent form (1e-07, 1.5e+20, at least two exponent
 * digits) when the decimal exponent X is < -4 or >= 17, plain otherwise;
 * no trailing zeros, no trailing '.'.  tests/unit/test_format.c checks
 * round trip, shortness and layout against strtod/snprintf.
 */
#include "num.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "pow10_table.h"

static const char *skip_blank(const char *s)
{
	while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n')
		s++;
	return s;
}

size_t dl_num_scan(const char *s, int integer)
{
	size_t i = 0, d;
	if (s[i] == '+' || s[i] == '-')
		i++;
	for (d = i; s[i] >= '0' && s[i] <= '9'; i++)
		;
	d = i - d;  /* digits before the point */
	if (integer)
		return d ? i : 0;
	if (s[i] == '.') {
		size_t f = ++i;
		while (s[i] >= '0' && s[i] <= '9')
			i++;
		d += i - f;
	}
	if (d == 0)
		return 0;
	if (s[i] == 'e' || s[i] == 'E') {  /* an exponent only when digits follow */
		size_t j = i + 1;
		if (s[j] == '+' || s[j] == '-')
			j++;
		if (s[j] >= '0' && s[j] <= '9') {
			while (s[j] >= '0' && s[j] <= '9')
				j++;
			i = j;
		}
	}
	return i;
}

int dl_parse_double(const char *s, double *out)
{
	size_t len;
	double v;

	s = skip_blank(s);
	len = dl_num_scan(s, 0);
	if (len == 0 || *skip_blank(s + len) != '\0')
		return -1;
	errno = 0;
	v = strtod(s, NULL);  /* reads exactly the len bytes of the syntax */
	/* ERANGE on underflow returns a usable tiny/zero value; only reject overflow. */
	if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
		return -1;
	*out = v;
	return 0;
}

int dl_parse_long(const char *s, long *out)
{
	size_t len;
	long v;

	s = skip_blank(s);
	len = dl_num_scan(s, 1);
	if (len == 0 || *skip_blank(s + len) != '\0')
		return -1;
	errno = 0;
	v = strtol(s, NULL, 10);
	if (errno == ERANGE)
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

/* (c' * g) >> 128 rounded to odd: the integer part, its low bit set when
 * the fraction is non-zero.  Dropping the low 64 bits of g.lo * c' is safe:
 * g exceeds the exact 10^-k by less than one unit of 2^-128 and c' < 2^59,
 * so an exact integer result keeps a zero fraction. */
static inline uint64_t mul_round_odd(const uint64_t g[2], uint64_t cp)
{
	unsigned __int128 lo = (unsigned __int128)g[1] * cp;
	unsigned __int128 p = (unsigned __int128)g[0] * cp + (uint64_t)(lo >> 64);
	return (uint64_t)(p >> 64) | ((uint64_t)p != 0);
}

static const char two_digits[200] =
	"00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	"40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	"8081828384858687888990919293949596979899";

/* Write the n decimal digits of v (v < 10^n) ending just before end. */
static void put_digits(char *end, uint64_t v, int n)
{
	while (n >= 8 && v >= 100000000u) {  /* 8 digits at a time in 32 bits */
		uint32_t lo = (uint32_t)(v % 100000000u);
		v /= 100000000u;
		for (int i = 0; i < 4; i++) {
			end -= 2;
			memcpy(end, two_digits + 2 * (lo % 100), 2);
			lo /= 100;
		}
		n -= 8;
	}
	uint32_t w = (uint32_t)v;  /* now v < 10^9 */
	for (; n >= 2; n -= 2) {
		end -= 2;
		memcpy(end, two_digits + 2 * (w % 100), 2);
		w /= 100;
	}
	if (n)
		*--end = (char)('0' + w);
}

static int count_digits(uint64_t v)  /* 1 <= v < 10^19 */
{
	static const uint64_t p10[] = {
		1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull,
		100000000ull, 1000000000ull, 10000000000ull, 100000000000ull,
		1000000000000ull, 10000000000000ull, 100000000000000ull,
		1000000000000000ull, 10000000000000000ull, 100000000000000000ull,
		1000000000000000000ull};
	int n = ((64 - __builtin_clzll(v)) * 1233) >> 12;  /* the digit count, or one less */
	return n + (v >= p10[n]);
}

/* Lay out f * 10^e10 (f > 0) at p in the %g style; returns the length. */
static int put_decimal(char *p, uint64_t f, int e10)
{
	int n, x;
	char *q = p;

	while (f % 100 == 0) {
		f /= 100;
		e10 += 2;
	}
	if (f % 10 == 0) {
		f /= 10;
		e10++;
	}
	n = count_digits(f);
	x = e10 + n - 1;  /* f * 10^e10 = d.ddd * 10^x */
	if (x < -4 || x >= 17) {
		put_digits(q + 1 + n, f, n);  /* digits at q[1..n], then lift the first */
		q[0] = q[1];
		if (n > 1) {
			q[1] = '.';
			q += n + 1;
		} else {
			q += 1;
		}
		*q++ = 'e';
		*q++ = x < 0 ? '-' : '+';
		if (x < 0)
			x = -x;
		if (x >= 100) {
			*q++ = (char)('0' + x / 100);
			x %= 100;
		}
		memcpy(q, two_digits + 2 * x, 2);
		q += 2;
	} else if (x < 0) {  /* 0.000ddd */
		memcpy(q, "0.0000", (size_t)(1 - x));
		q += 1 - x;
		put_digits(q + n, f, n);
		q += n;
	} else if (n <= x + 1) {  /* ddd000: an integer */
		put_digits(q + n, f, n);
		q += n;
		memset(q, '0', (size_t)(x + 1 - n));
		q += x + 1 - n;
	} else {  /* ddd.ddd: digits at q[1..n], then shift the integer part left */
		put_digits(q + 1 + n, f, n);
		memmove(q, q + 1, (size_t)(x + 1));
		q[x + 1] = '.';
		q += n + 1;
	}
	*q = '\0';
	return (int)(q - p);
}

/* Shortest round-trip decimal of finite non-zero x; see the file header. */
static int format_shortest(char *buf, double x)
{
	uint64_t bits, t, c, cb, cbl, cbr, vb, vbl, vbr, s, f;
	int bq, q, k, h, out, e10;
	char *p = buf;
	const uint64_t *g;

	memcpy(&bits, &x, sizeof bits);
	if (bits >> 63)
		*p++ = '-';
	t = bits & ((1ull << 52) - 1);
	bq = (int)(bits >> 52) & 0x7ff;
	if (bq != 0) {
		c = t | 1ull << 52;
		q = bq - 1075;
		if (q <= 0 && q >= -52 && (c & ((1ull << -q) - 1)) == 0)
			return (int)(p - buf) + put_decimal(p, c >> -q, 0);  /* integer < 2^53 */
	} else {
		c = t;
		q = -1074;
	}
	out = (int)(c & 1);  /* odd c: the ends of R round away from x */
	cb = c << 2;
	cbr = cb + 2;
	if (t != 0 || bq <= 1) {
		cbl = cb - 2;
		k = (q * 315653) >> 20;  /* floor(q log10 2), proved by gen_pow10 */
	} else {  /* power of two: the lower neighbour is half as far */
		cbl = cb - 1;
		k = (q * 315653 - 131237) >> 20;  /* floor(log10(3/4 2^q)) */
	}
	g = dl_pow10_g[-k - DL_POW10_EMIN];
	h = q + ((-k * 1741647) >> 19) + 1;  /* + floor(-k log2 10): h in [1, 4] */
	vb = mul_round_odd(g, cb << h);
	vbl = mul_round_odd(g, cbl << h);
	vbr = mul_round_odd(g, cbr << h);
	s = vb >> 2;  /* floor(x / 10^k) */
	e10 = k;
	{  /* a multiple of 10^(k+1); sp10 = 0 is never in R (vbl > 0) */
		uint64_t sp10 = s / 10 * 10, tp10 = sp10 + 10;
		int upin = vbl + out <= sp10 << 2, wpin = (tp10 << 2) + out <= vbr;
		if (upin != wpin)
			return (int)(p - buf) + put_decimal(p, upin ? sp10 : tp10, e10);
	}
	{
		uint64_t s1 = s + 1;
		int uin = vbl + out <= s << 2, win = (s1 << 2) + out <= vbr;
		if (uin != win) {
			f = uin ? s : s1;
		} else {  /* both in R: the closer, ties to even */
			uint64_t mid = (s + s1) << 1;
			f = vb < mid || (vb == mid && (s & 1) == 0) ? s : s1;
		}
	}
	return (int)(p - buf) + put_decimal(p, f, e10);
}

int dl_format_double(char *buf, double x, int digits)
{
	if (x == 0.0)  /* also turns -0 into 0: no "-0" in our streams */
		return (int)(strcpy(buf, "0"), 1);
	if (digits == 17 && isfinite(x))
		return format_shortest(buf, x);
	return snprintf(buf, 32, "%.*g", digits, x);
}

char *dl_trim(char *s)
{
	char *e;
	while (*s == ' ' || *s == '\t')
		s++;
	e = s + strlen(s);
	while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\n' || e[-1] == '\r'))
		*--e = '\0';
	return s;
}

double dl_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
