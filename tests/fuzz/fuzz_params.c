/* fuzz_params: parameter files (lib/params.c) on any bytes and any path.
 *
 * Input layout: byte 0 chooses the path, the rest is the file (a memory
 * file, fuzz.h).
 *   byte 0 < 240: the memory file named through 8 * byte0 "./" components
 *     ("/proc/self/./././fd/N": paths of 15 to 3840 bytes, for the
 *     long-path messages of fault E);
 *   byte 0 >= 240: a path that does not exist, made of the next up to 64
 *     bytes ('/' and NUL replaced), for the cannot-open message.
 * The file is loaded over the model's table (the keys of datasets/params),
 * then its first line is also given as a --set argument.
 * Properties: no crash, leak or undefined behaviour; a failure is DL_EDATA
 * (DL_EUSAGE for --set) or DL_ENOMEM with a printable message; every value
 * after a successful load is finite and inside its range (defaults
 * included, NAN for an optional one not given).
 */
#include "fuzz.h"

#include <math.h>
#include <string.h>

#include "model.h"
#include "params.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static char path[8192];
	dl_params p;
	dl_err e = {0};
	int code;
	size_t len;

	if (size < 1)
		return 0;
	if (data[0] < 240) {
		const char *mem = fuzz_memfile(data + 1, size - 1);   /* "/proc/self/fd/N" */
		len = (size_t)snprintf(path, sizeof path, "/proc/self/");
		for (int i = 0; i < 8 * data[0]; i++)
			len += (size_t)snprintf(path + len, sizeof path - len, "./");
		snprintf(path + len, sizeof path - len, "%s", mem + strlen("/proc/self/"));
	} else {
		len = (size_t)snprintf(path, sizeof path, "/proc/self/nx/");
		for (size_t i = 1; i < size && i <= 64; i++)
			path[len++] = (data[i] == '/' || data[i] == 0) ? '_' : (char)data[i];
		path[len] = '\0';
	}
	if (dl_params_init(&p, dl_model_param_spec, dl_model_nparams, &e) != DL_OK)
		abort();
	code = dl_params_load(&p, path, &e);
	if (code != DL_OK) {
		fuzz_check_msg(&e, DL_EDATA, DL_EDATA, DL_EDATA);
	} else {
		for (int i = 0; i < p.n; i++) {
			const dl_param_spec *sp = &p.spec[i];
			double v = p.val[i];
			if ((sp->flags & DL_P_OPTIONAL) && isnan(v))
				continue;
			if (!isfinite(v) || ((sp->flags & DL_P_GT) ? !(v > sp->lo) : !(v >= sp->lo)) ||
			    ((sp->flags & DL_P_LT) ? !(v < sp->hi) : !(v <= sp->hi)))
				fuzz_fail("a loaded value is not finite or outside its range", sp->key);
		}
	}
	/* the first line of the file as --set key=value */
	if (data[0] < 240 && size > 1) {
		char arg[256];
		size_t n = 0;
		while (1 + n < size && n < sizeof arg - 1 && data[1 + n] != '\n' && data[1 + n] != 0) {
			arg[n] = (char)data[1 + n];
			n++;
		}
		arg[n] = '\0';
		dl_err_clear(&e);
		if (dl_params_set_arg(&p, arg, &e) != DL_OK)
			fuzz_check_msg(&e, DL_EDATA, DL_EUSAGE, DL_EDATA);
	}
	dl_params_free(&p);
	return 0;
}
