/* test_num.c: the number syntax policy of lib/num.h, for doubles and
 * integers alike.
 *
 * Accepted: decimal numbers, with sign, point and exponent; refused: the
 * C library's extras (hex integers and floats, inf, infinity, nan,
 * nan(...)), partial numbers, overflow.  Before issue 10, strtod's extras
 * passed for doubles ("0x1p3" = 8) and failed for integers.  Oracle for
 * accepted strings: strtod / strtol on the same bytes (the value must be
 * theirs).  dl_num_scan's lengths are checked against the grammar by hand.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "tap.h"

static const char *const good_d[] = {
	"0", "-0", "+1", "1.5", "-.5", "5.", "1e5", "1E+5", "2.5e-3", "  7  ", "\t8\t", "007",
	"4.9e-324", "1e-400", "1.7976931348623157e308", "123456789012345678901234567890",
};
static const char *const bad_d[] = {
	"", " ", ".", "+", "-", "e5", ".e1", "1e", "1e+", "1.5x", "1 2", "--1", "+-1", "0x10", "0X1P3", "0x1p-2",
	"inf", "-inf", "INF", "infinity", "nan", "NaN", "nan(123)", "1e309", "-1e309", "1,5", "1_000", "\xd9\xa1",
};
static const char *const good_l[] = { "0", "-7", "+3", "007", " 42 ", "9223372036854775807", "-9223372036854775808" };
static const char *const bad_l[] = {
	"", "1.0", "1e3", "1.", "0x10", "0X1F", "inf", "nan", "9223372036854775808", "-9223372036854775809",
	"12a", "1 2", "+", "-",
};

int main(void)
{
	for (size_t i = 0; i < sizeof good_d / sizeof *good_d; i++) {
		double v = -1;
		int r = dl_parse_double(good_d[i], &v);
		ok(r == 0 && v == strtod(good_d[i], NULL), "double '%s' accepted as strtod's %.17g", good_d[i], v);
	}
	for (size_t i = 0; i < sizeof bad_d / sizeof *bad_d; i++) {
		double v = 12345;
		int r = dl_parse_double(bad_d[i], &v);
		ok(r == -1 && v == 12345, "double '%s' refused, output untouched", bad_d[i]);
	}
	for (size_t i = 0; i < sizeof good_l / sizeof *good_l; i++) {
		long v = -1;
		int r = dl_parse_long(good_l[i], &v);
		ok(r == 0 && v == strtol(good_l[i], NULL, 10), "integer '%s' accepted as %ld", good_l[i], v);
	}
	for (size_t i = 0; i < sizeof bad_l / sizeof *bad_l; i++) {
		long v = 12345;
		int r = dl_parse_long(bad_l[i], &v);
		ok(r == -1 && v == 12345, "integer '%s' refused", bad_l[i]);
	}
	/* the same policy for lists */
	{
		double out[4];
		ok(dl_parse_list("1,2.5,-3e1", out, 4) == 3 && out[2] == -30, "list of three decimals");
		ok(dl_parse_list("1,0x10", out, 4) == -1, "list with a hex item refused");
		ok(dl_parse_list("1,inf", out, 4) == -1, "list with inf refused");
	}
	/* scan lengths: the number at the start, what follows not looked at */
	{
		static const struct { const char *s; int integer; size_t len; } sc[] = {
			{ "1.5x", 0, 3 }, { "1e5e", 0, 3 }, { "1e", 0, 1 }, { "1e+", 0, 1 }, { "-.5e-3 ", 0, 6 },
			{ "0x10", 0, 1 }, { "0x10", 1, 1 }, { "12.5", 1, 2 }, { "+", 0, 0 }, { ".", 0, 0 }, { "e1", 0, 0 },
			{ "inf", 0, 0 }, { "-", 1, 0 }, { "5.", 0, 2 },
		};
		for (size_t i = 0; i < sizeof sc / sizeof *sc; i++)
			ok(dl_num_scan(sc[i].s, sc[i].integer) == sc[i].len, "scan('%s', %s) = %zu", sc[i].s,
			   sc[i].integer ? "integer" : "number", sc[i].len);
	}
	return done_testing();
}
