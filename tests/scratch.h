/* scratch.h: scratch files for the unit tests, in one temporary directory
 * per process under /tmp, removed at exit. */
#ifndef DL_SCRATCH_H
#define DL_SCRATCH_H

#include <stddef.h>

/* The directory (made on first use). */
const char *t_dir(void);
/* Write n bytes of data to t_dir()/name (name may hold '/': the
 * directories are made); returns the path (malloc'd, freed at exit). */
const char *t_file(const char *name, const void *data, size_t n);
/* The same for a NUL-terminated text. */
const char *t_text(const char *name, const char *text);

#endif
