/* num.h: strict number parsing and round-trip number output (and the wall
 * clock the timings in stream headers use).
 *
 * No tool calls setlocale(), so the process stays in the "C" locale and
 * strtod()/printf() use '.' whatever LANG or LC_NUMERIC say.  That is the
 * whole of our locale handling, and tests/cli/simulate.sh and
 * tests/cli/stft.sh check it with a comma locale in the environment.
 */
#ifndef DL_NUM_H
#define DL_NUM_H

#include <stddef.h>

/* The number syntax, one policy for data fields, header values, parameter
 * files and options (docs/streams.md, "Numbers"): decimal only,
 *     number  = [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]
 *     integer = [+-] digits
 * C-library extras are refused alike for doubles and integers: hex
 * ("0x1p3", "0x10"), "inf", "infinity", "nan", "nan(...)", and (for the
 * integer form) fractions and exponents.  Overflow is refused; underflow
 * reads as the nearest subnormal or zero, as strtod gives it.
 *
 * Length of the number (integer != 0: the integer) at the start of s under
 * that syntax, 0 when s does not start with one.  What follows is not
 * looked at: "1.5x" scans 3. */
size_t dl_num_scan(const char *s, int integer);

/* Parse all of s as a finite double in the syntax above.  Leading/trailing
 * blanks are allowed, anything else (empty, "1.5x", "nan", "inf", "0x10",
 * overflow) returns -1. */
int dl_parse_double(const char *s, double *out);

/* Parse all of s as a decimal long; -1 on anything else or overflow. */
int dl_parse_long(const char *s, long *out);

/* Parse a comma-separated list of finite doubles ("1,2,3") into out[0..max);
 * returns the count, or -1 on a bad item or more than max items. */
int dl_parse_list(const char *s, double *out, int max);

/* Write x into buf (at least 32 bytes); returns the length.  digits == 17:
 * the shortest decimal that strtod reads back as x (closest to x among the
 * shortest), in the %g layout: exponent form (1e-07, 1.5e+20) when the
 * decimal exponent is < -4 or >= 17, no trailing zeros; at most 24 chars.
 * Other digits: printf's %.*g.  +-0 prints "0"; inf and nan as %g does. */
int dl_format_double(char *buf, double x, int digits);

/* Blanks (space, tab, CR, LF) off both ends of s, in place; returns the
 * first non-blank character. */
char *dl_trim(char *s);

/* Monotonic wall-clock time [s] (the timings tools report). */
double dl_now(void);

#endif
