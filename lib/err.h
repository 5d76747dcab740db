/* err.h: error values shared by every module of libdl.
 *
 * The library never prints and never exits.  A function that can fail takes a
 * dl_err * as its last argument, fills it on failure and returns the code.  A
 * tool turns the filled value into one line on stderr, "tool: message", and
 * exits with the code (lib/cli.h: dl_cli_exit, dl_cli_error; with the stream
 * writer, the only code in lib/ that writes to a standard stream).  Codes double as exit statuses (docs/streams.md, "Exit codes"):
 *
 *   DL_OK      0  success
 *   DL_EDATA   1  bad input data: a stream, a parameter file, a value
 *   DL_EUSAGE  2  bad command line
 *   DL_ENUM    3  numerical failure: integrator error, singular pencil,
 *                 no convergence
 *   DL_EIO     4  a read or write failed (disk full, closed pipe)
 *   DL_ENOMEM  5  out of memory
 */
#ifndef DL_ERR_H
#define DL_ERR_H

#include <stdarg.h>

enum { DL_OK = 0, DL_EDATA = 1, DL_EUSAGE = 2, DL_ENUM = 3, DL_EIO = 4, DL_ENOMEM = 5 };

typedef struct dl_err {
	int code;        /* one of the DL_E* values; DL_OK when nothing failed */
	char msg[1024];  /* one line, no trailing newline, no tool name */
} dl_err;

/* Fill *e (when e is not NULL) and return code.  printf-style message. */
int dl_err_set(dl_err *e, int code, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* Prefix the existing message with "context: " (for example a file name). */
int dl_err_prefix(dl_err *e, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

void dl_err_clear(dl_err *e);


#endif
