/* fuzz.h: shared by the libFuzzer harnesses of tests/fuzz (make fuzz).
 *
 * The readers take a path, so each input is put in a memory file
 * (memfd_create) and read through "/proc/self/fd/N": the readers' own
 * fopen, fstat and read(2) paths run, and nothing touches the disk.  A
 * property that fails calls fuzz_fail, which aborts: libFuzzer reports it
 * as a finding with the input that caused it.
 */
#ifndef DL_FUZZ_H
#define DL_FUZZ_H

#define _GNU_SOURCE
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

#include "err.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static inline void fuzz_fail(const char *what, const char *detail)
{
	fprintf(stderr, "fuzz property failed: %s (%s)\n", what, detail ? detail : "");
	abort();
}

/* A failure the library reported: one of the codes c1, c2, c3 (or
 * DL_ENOMEM), a non-empty message of printable ASCII only (every echoed
 * input byte escaped). */
static inline void fuzz_check_msg(const dl_err *e, int c1, int c2, int c3)
{
	if (e->code != c1 && e->code != c2 && e->code != c3 && e->code != DL_ENOMEM)
		fuzz_fail("failure code", e->msg);
	if (!e->msg[0])
		fuzz_fail("empty message", NULL);
	for (const char *s = e->msg; *s; s++)
		if ((unsigned char)*s < 0x20 || (unsigned char)*s >= 0x7f)
			fuzz_fail("raw byte in a message", e->msg);
}

/* The path of a memory file holding data[0..size) (one file per process,
 * rewritten for every input). */
static inline const char *fuzz_memfile(const uint8_t *data, size_t size)
{
	static int fd = -1;
	static char path[64];
	if (fd < 0) {
		fd = memfd_create("dl-fuzz", 0);
		if (fd < 0) {
			perror("memfd_create");
			abort();
		}
		snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
	}
	if (ftruncate(fd, 0) != 0 || (size && pwrite(fd, data, size, 0) != (ssize_t)size)) {
		perror("memfd");
		abort();
	}
	return path;
}

#endif
