/* format_bench.c: cost of dl_format_double(.., 17) (shortest round trip)
 * against its peer, snprintf("%.17g"), measured in the same run, plus a
 * long round-trip soak.  Never part of make check.
 *
 * usage: format_bench [-n N] [-r REPEAT] [-s SOAK] [STREAM]
 *   -n N       random doubles per set (default 1000000)
 *   -r REPEAT  passes over each set, alternating ours and snprintf; the
 *              best of each is kept (default 3)
 *   -s SOAK    also soak SOAK random bit patterns (all exponents): every
 *              one must strtod back to its bits; every 16th must also be
 *              shortest (no decimal with one digit fewer reads back)
 *   STREAM     a numeric stream (e.g. simulate output): its numbers are a
 *              further set
 * Sets: uniform random bit patterns (NaN/Inf excluded), uniform in
 * [-1000, 1000], and the stream's numbers.  Prints ns per number and bytes
 * per number for both, and the ratio snprintf / ours.
 *
 * build: make && cc -Ilib -O2 -march=x86-64-v2 bench/format_bench.c build/libdl.a -lm \
 *            -o build/bench/format_bench
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "num.h"

static uint64_t rng = 0x243f6a8885a308d3ull;
static uint64_t next_u64(void)  /* splitmix64 */
{
	uint64_t z = (rng += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

static double random_finite(void)
{
	for (;;) {
		uint64_t b = next_u64();
		double x;
		if (((b >> 52) & 0x7ff) == 0x7ff)
			continue;
		memcpy(&x, &b, sizeof x);
		return x;
	}
}

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int fmt_ours(char *b, double x) { return dl_format_double(b, x, 17); }
static int fmt_snprintf(char *b, double x) { return snprintf(b, 32, "%.17g", x); }

/* One pass of fmt over v: seconds; *bytes = output bytes per number. */
static double time_pass(int (*fmt)(char *, double), const double *v, long n, double *bytes)
{
	char b[32];
	long total = 0;
	double t0 = now();
	for (long i = 0; i < n; i++)
		total += fmt(b, v[i]);
	t0 = now() - t0;
	*bytes = (double)total / n;
	return t0;
}

/* Passes of the two alternate, and each keeps its best, so that load from
 * other processes does not land on one side only. */
static void report(const char *name, const double *v, long n, int rep)
{
	double bo = 0, bs = 0, to = INFINITY, ts = INFINITY;
	for (int r = 0; r < rep; r++) {
		to = fmin(to, time_pass(fmt_ours, v, n, &bo));
		ts = fmin(ts, time_pass(fmt_snprintf, v, n, &bs));
	}
	to *= 1e9 / n;
	ts *= 1e9 / n;
	printf("%-28s %9ld  %8.1f %8.1f  %6.2fx  %6.2f %6.2f\n", name, n, to, ts, ts / to, bo, bs);
}

/* Numbers of a stream: every blank-separated field of the non-# lines. */
static double *read_stream(const char *path, long *n)
{
	FILE *f = fopen(path, "r");
	char line[8192];
	long cap = 1 << 20;
	double *v = malloc(cap * sizeof *v);
	*n = 0;
	if (!f || !v) {
		fprintf(stderr, "format_bench: %s: cannot read\n", path);
		exit(1);
	}
	while (fgets(line, sizeof line, f)) {
		char *p = line, *end;
		if (*p == '#')
			continue;
		for (;;) {
			double x = strtod(p, &end);
			if (end == p)
				break;
			if (*n == cap && !(v = realloc(v, (cap *= 2) * sizeof *v))) {
				fprintf(stderr, "format_bench: out of memory\n");
				exit(1);
			}
			v[(*n)++] = x;
			p = end;
		}
	}
	fclose(f);
	return v;
}

/* 1 when some decimal with one significant digit fewer than s reads back as
 * x > 0: the candidates are the correctly rounded one and its neighbours. */
static int has_shorter(double x, const char *s)
{
	int n = 0, first = -1, last = -1, xp;
	char e[40], c[48], *p;
	unsigned long long m = 0;

	for (; *s && *s != 'e'; s++)
		if (*s >= '0' && *s <= '9') {
			if (*s != '0') {
				if (first < 0)
					first = n;
				last = n;
			}
			n++;
		}
	n = last - first + 1;
	if (n <= 1)
		return 0;
	snprintf(e, sizeof e, "%.*e", n - 2, x);  /* n-1 digits: d.ddd e XP */
	for (p = e; *p != 'e'; p++)
		if (*p != '.')
			m = 10 * m + (unsigned)(*p - '0');
	xp = atoi(p + 1);
	for (int d = -1; d <= 1; d++) {
		snprintf(c, sizeof c, "%llue%d", m + d, xp - (n - 2));
		if (strtod(c, NULL) == x)
			return 1;
	}
	return 0;
}

static int soak(long n)
{
	long bad_rt = 0, bad_short = 0, nshort = 0;
	double t0 = now();
	char b[32];

	for (long i = 0; i < n; i++) {
		double x = random_finite(), y;
		dl_format_double(b, x, 17);
		y = strtod(b, NULL);
		if (x == 0 ? y != 0 : memcmp(&x, &y, sizeof x) != 0) {
			if (bad_rt++ < 10)
				fprintf(stderr, "soak: %a -> '%s' does not read back\n", x, b);
		} else if (i % 16 == 0 && x != 0) {
			nshort++;
			if (has_shorter(fabs(x), b) && bad_short++ < 10)
				fprintf(stderr, "soak: %a -> '%s' is not shortest\n", x, b);
		}
		if ((i & ((1L << 24) - 1)) == 0 && i && isatty(2))
			fprintf(stderr, "soak: %ld/%ld\r", i, n);
	}
	printf("soak: %ld random bit patterns in %.1f s: %ld do not read back; "
	       "%ld checked for shortest: %ld not shortest\n",
	       n, now() - t0, bad_rt, nshort, bad_short);
	return bad_rt || bad_short;
}

int main(int argc, char **argv)
{
	long n = 1000000, nsoak = 0, ns;
	int rep = 3, opt;
	double *v;

	while ((opt = getopt(argc, argv, "n:r:s:")) != -1) {
		if (opt == 'n')
			n = atol(optarg);
		else if (opt == 'r')
			rep = atoi(optarg);
		else if (opt == 's')
			nsoak = atol(optarg);
		else {
			fprintf(stderr, "usage: format_bench [-n N] [-r REPEAT] [-s SOAK] [STREAM]\n");
			return 2;
		}
	}
	if (n < 1 || rep < 1) {
		fprintf(stderr, "format_bench: -n and -r must be positive\n");
		return 2;
	}
	v = malloc(n * sizeof *v);
	if (!v)
		return 1;
	printf("%-28s %9s  %8s %8s  %7s  %6s %6s\n", "set", "numbers", "ours", "%.17g",
	       "ratio", "B/ours", "B/%.17g");
	printf("%-28s %9s  %8s %8s\n", "", "", "ns/num", "ns/num");
	for (long i = 0; i < n; i++)
		v[i] = random_finite();
	report("random bit patterns", v, n, rep);
	for (long i = 0; i < n; i++)
		v[i] = 2000 * ((double)(next_u64() >> 11) * 0x1p-53) - 1000;
	report("uniform [-1000, 1000]", v, n, rep);
	free(v);
	if (optind < argc) {
		v = read_stream(argv[optind], &ns);
		report(argv[optind], v, ns, rep);
		free(v);
	}
	return nsoak > 0 ? soak(nsoak) : 0;
}
