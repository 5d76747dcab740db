/* test_format.c: dl_format_double, the shortest round-trip formatter.
 *
 * Oracles are the C library's exact conversions: strtod (the round trip),
 * snprintf("%.*e") (correctly rounded digits) and snprintf("%.*g").  For
 * every tested double x the output must
 *   - read back with strtod to the same bits ("0" for +-0),
 *   - be no longer than %.17g,
 *   - have the %g layout of its digits (exponent form iff the decimal
 *     exponent is < -4 or >= 17, no trailing zeros), and, on the "full"
 *     subset,
 *   - be shortest: no decimal with one digit fewer reads back as x (the only
 *     candidates are the correctly rounded one and its two neighbours), and
 *     not longer than the shortest %.{1..17}g that round-trips (equal to it
 *     except at powers of two, whose rounding interval is lopsided so that
 *     the correctly rounded digits may miss it while a neighbour hits),
 *   - equal the correctly rounded digits whenever those round-trip (the
 *     closest shortest decimal).
 * Inputs: random bit patterns over all exponents, and edge cases
 * (subnormals, DBL_MIN/MAX, powers of two and ten and their neighbours,
 * integers, the %g exponent-form switch, values with known strings).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "tap.h"

#define N_RANDOM 200000   /* round trip + length */
#define FULL_EVERY 10     /* every 10th random pattern gets the full check */

static long nchecked, nfail, nlopsided;

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint64_t next_u64(void)  /* splitmix64 */
{
	uint64_t z = (rng += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

static double from_bits(uint64_t b)
{
	double x;
	memcpy(&x, &b, sizeof x);
	return x;
}

static uint64_t to_bits(double x)
{
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	return b;
}

static void failure(double x, const char *got, const char *why)
{
	if (nfail++ < 10)
		diag("x = %a (%.17g): got '%s': %s", x, x, got, why);
}

static int reads_back(const char *s, double x)
{
	double y = strtod(s, NULL);
	return x == 0 ? y == 0 : to_bits(y) == to_bits(x);
}

/* The %g layout of digit string d (no trailing zeros) times 10^xp. */
static void ref_layout(char *out, int neg, const char *d, int xp)
{
	int n = (int)strlen(d);
	char *o = out;
	if (neg)
		*o++ = '-';
	if (xp < -4 || xp >= 17)
		sprintf(o, "%c%s%s", d[0], n > 1 ? "." : "", d + 1),
			sprintf(o + strlen(o), "e%c%02d", xp < 0 ? '-' : '+', abs(xp));
	else if (xp < 0)
		sprintf(o, "0.%.*s%s", -xp - 1, "0000", d);
	else if (n <= xp + 1)
		sprintf(o, "%s%.*s", d, xp + 1 - n, "0000000000000000");
	else
		sprintf(o, "%.*s.%s", xp + 1, d, d + xp + 1);
}

/* Correctly rounded n significant digits of |x|: digits (trailing zeros
 * dropped) into d, decimal exponent returned. */
static int rounded_digits(double x, int n, char *d)
{
	char e[40], *p = e, *q = d;
	snprintf(e, sizeof e, "%.*e", n - 1, fabs(x));
	for (; *p != 'e'; p++)
		if (*p != '.')
			*q++ = *p;
	while (q > d + 1 && q[-1] == '0')
		q--;
	*q = '\0';
	return atoi(p + 1);
}

/* Significant digits of our output s: first to last non-zero digit. */
static int sig_digits(const char *s)
{
	int pos = 0, first = -1, last = -1;
	for (; *s && *s != 'e'; s++) {
		if (*s < '0' || *s > '9')
			continue;
		if (*s != '0') {
			if (first < 0)
				first = pos;
			last = pos;
		}
		pos++;
	}
	return first < 0 ? 0 : last - first + 1;
}

/* Round trip, length against %.17g, no trailing zeros; 0 on failure. */
static int check_basic(double x, char *got)
{
	char ref[40];
	int len = dl_format_double(got, x, 17);
	const char *e = strchr(got, 'e');
	const char *mant_end = e ? e : got + len;

	nchecked++;
	if (len != (int)strlen(got) || len > 24)
		return failure(x, got, "bad length"), 0;
	if (!reads_back(got, x))
		return failure(x, got, "does not read back"), 0;
	if (len > snprintf(ref, sizeof ref, "%.17g", x))
		return failure(x, got, "longer than %.17g"), 0;
	if (strchr(got, '.') && (mant_end[-1] == '0' || mant_end[-1] == '.'))
		return failure(x, got, "trailing zero or point"), 0;
	return 1;
}

static void check_full(double x)
{
	char got[32], want[48], d[40], c[48];
	int n, xp, p;
	unsigned long long m;

	if (!check_basic(x, got) || x == 0)
		return;
	n = sig_digits(got);
	/* closest: the correctly rounded n digits, when they read back */
	xp = rounded_digits(x, n, d);
	snprintf(c, sizeof c, "%se%d", d, xp - (int)strlen(d) + 1);
	if (reads_back(c, fabs(x))) {
		ref_layout(want, x < 0, d, xp);
		if (strcmp(got, want) != 0)
			return failure(x, got, "not the correctly rounded digits / %g layout");
	} else if ((to_bits(x) & ((1ull << 52) - 1)) != 0) {
		return failure(x, got, "rounded digits miss, but x is no power of two");
	}
	/* shortest: no (n-1)-digit decimal reads back */
	if (n > 1) {
		xp = rounded_digits(x, n - 1, d);
		m = strtoull(d, NULL, 10);
		for (int i = (int)strlen(d); i < n - 1; i++)
			m *= 10;  /* back to n-1 digits */
		for (int dm = -1; dm <= 1; dm++) {
			snprintf(c, sizeof c, "%llue%d", m + dm, xp - (n - 2));
			if (reads_back(c, fabs(x)))
				return failure(x, got, "a decimal with fewer digits reads back");
		}
	}
	/* against the shortest %.{p}g that round-trips */
	for (p = 1; p < 17; p++) {
		snprintf(c, sizeof c, "%.*g", p, x);
		if (reads_back(c, x))
			break;
	}
	if (n > p || (n < p && (to_bits(x) & ((1ull << 52) - 1)) != 0))
		return failure(x, got, "digit count differs from the shortest %.{p}g");
	if (n < p)
		nlopsided++;
}

static void check_both_signs(double x)
{
	check_full(x);
	check_full(-x);
}

static void test_known(void)
{
	static const struct {
		double x;
		const char *s;
	} k[] = {
		{0.0, "0"}, {-0.0, "0"}, {1, "1"}, {-1.5, "-1.5"}, {100, "100"},
		{0.1, "0.1"}, {0.3, "0.3"}, {0.1 + 0.2, "0.30000000000000004"},
		{1.0 / 3, "0.3333333333333333"}, {2.0 / 3, "0.6666666666666666"},
		{1e-7, "1e-07"}, {1.5e20, "1.5e+20"}, {1e-5, "1e-05"}, {9.5e-5, "9.5e-05"},
		{1e-4, "0.0001"}, {1.25e-4, "0.000125"}, {1e16, "10000000000000000"},
		{1.2345e16, "12345000000000000"}, {1e17, "1e+17"}, {1.5e17, "1.5e+17"},
		{9007199254740992.0, "9007199254740992"}, {123456, "123456"},
		{1e22, "1e+22"}, {1e23, "1e+23"}, {9223372036854775808.0, "9.223372036854776e+18"},
		{5e-324, "5e-324"}, {1e-323, "1e-323"}, {1.5e-323, "1.5e-323"},
		{DBL_MIN, "2.2250738585072014e-308"}, {DBL_MAX, "1.7976931348623157e+308"},
		{2.2250738585072009e-308, "2.225073858507201e-308"},  /* largest subnormal */
		{1e300, "1e+300"}, {1e-300, "1e-300"}, {3.14159, "3.14159"},
		{1234.5678, "1234.5678"}, {0.001234, "0.001234"}, {-2.5e-100, "-2.5e-100"},
	};
	int bad = 0;
	char b[32];
	for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
		dl_format_double(b, k[i].x, 17);
		if (strcmp(b, k[i].s) != 0) {
			diag("%a: got '%s', want '%s'", k[i].x, b, k[i].s);
			bad++;
		}
	}
	ok(bad == 0, "%zu values with known shortest strings", sizeof k / sizeof k[0]);
}

static void test_other_digits(void)
{
	const double v[] = {M_PI, -M_E, 1e-7, 1.5e20, 123456789, 1e300, 5e-324, 0.1};
	int bad = 0;
	char b[32], r[32];
	for (int d = 1; d <= 16; d++)
		for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
			dl_format_double(b, v[i], d);
			snprintf(r, sizeof r, "%.*g", d, v[i]);
			bad += strcmp(b, r) != 0;
		}
	ok(bad == 0, "digits 1..16 print as %%.*g");
	bad = 0;
	const double nf[] = {INFINITY, -INFINITY, NAN};
	for (size_t i = 0; i < 3; i++) {
		dl_format_double(b, nf[i], 17);
		snprintf(r, sizeof r, "%.17g", nf[i]);
		bad += strcmp(b, r) != 0;
	}
	ok(bad == 0, "inf and nan print as %%.17g");
}

/* Run the loop (the variadic part: it may hold commas); one test point. */
#define CHECK_SET(name, ...)                                              \
	do {                                                                  \
		long f0 = nfail, c0 = nchecked;                                   \
		__VA_ARGS__                                                       \
		ok(nfail == f0, "%s (%ld values)", name, nchecked - c0);          \
	} while (0)

int main(void)
{
	test_known();
	test_other_digits();

	CHECK_SET("random bit patterns, all exponents: round trip, length", {
		for (long i = 0; i < N_RANDOM; i++) {
			uint64_t b = next_u64();
			char got[32];
			if (((b >> 52) & 0x7ff) == 0x7ff)  /* NaN, Inf */
				continue;
			if (i % FULL_EVERY == 0)
				check_full(from_bits(b));
			else
				check_basic(from_bits(b), got);
		}
	});
	CHECK_SET("random doubles in [-1e3, 1e3] and [0, 1)", {
		for (long i = 0; i < 10000; i++) {
			double u = (double)(next_u64() >> 11) * 0x1p-53;
			check_full(u);
			check_full(2000 * u - 1000);
		}
	});
	CHECK_SET("subnormals: smallest, largest, random", {
		for (uint64_t b = 1; b <= 3000; b++)
			check_both_signs(from_bits(b));
		for (uint64_t b = 0; b < 3000; b++)
			check_full(from_bits((1ull << 52) - 1 - b));
		for (int i = 0; i < 3000; i++)
			check_full(from_bits(next_u64() & ((1ull << 52) - 1)));
	});
	CHECK_SET("DBL_MIN, DBL_MAX and their neighbours", {
		for (int i = -50; i <= 50; i++)
			check_both_signs(from_bits(to_bits(DBL_MIN) + i));
		for (int i = 0; i < 100; i++)
			check_both_signs(from_bits(to_bits(DBL_MAX) - i));
	});
	CHECK_SET("every power of two and its neighbours", {
		for (int e = -1074; e <= 1023; e++) {
			double x = ldexp(1, e);
			check_both_signs(x);
			check_full(nextafter(x, 0));
			check_full(nextafter(x, INFINITY));
		}
	});
	CHECK_SET("every power of ten and its neighbours", {
		for (int e = -323; e <= 308; e++) {
			char s[16];
			snprintf(s, sizeof s, "1e%d", e);
			double x = strtod(s, NULL);
			check_both_signs(x);
			check_full(nextafter(x, 0));
			check_full(nextafter(x, INFINITY));
		}
	});
	CHECK_SET("integers: 1..20000, near 2^53, random below 2^53", {
		for (int i = 1; i <= 20000; i++)
			check_full(i);
		for (int i = 0; i < 2000; i++) {
			check_full(9007199254740992.0 - i);
			check_full(9007199254740992.0 + 2.0 * i);
			check_both_signs((double)(next_u64() >> 11));
		}
	});
	CHECK_SET("near the %g exponent-form switch (1e-5, 1e-4, 1e16, 1e17)", {
		const double sw[] = {1e-5, 1e-4, 1e16, 1e17};
		for (int j = 0; j < 4; j++) {
			double x = sw[j], y = sw[j];
			for (int i = 0; i < 500; i++) {
				check_both_signs(x);
				check_both_signs(y);
				x = nextafter(x, 0);
				y = nextafter(y, INFINITY);
			}
			for (int i = 1; i < 1000; i++)
				check_full(sw[j] * (1 + i * 1e-3));  /* 1.001e16, 9.99e-5 ... */
		}
	});
	CHECK_SET("fractions p/q and multiples of 0.1, 0.001", {
		for (int a = 1; a <= 60; a++)
			for (int b = 1; b <= 60; b++)
				check_both_signs((double)a / b);
		for (int i = 1; i <= 5000; i++) {
			check_full(i * 0.1);
			check_full(i * 0.001);
			check_full(i * 1e-3 * 1e-3);
		}
	});
	diag("%ld values checked; %ld checks (both signs) at powers of two shorter than any %%.{p}g",
	     nchecked, nlopsided);
	ok(nlopsided > 0, "the lopsided power-of-two cases were reached");
	return done_testing();
}
