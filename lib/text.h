/* text.h: lines of text input for the stream and parameter readers, checked
 * once here, and input bytes quoted for messages.
 *
 * The policy (docs/streams.md, "Text input"):
 *   - a line is at most DL_LINE_MAX bytes (without its newline); a longer
 *     one, or an unterminated run of bytes that long, is an error stating
 *     the cap, found after reading at most DL_LINE_MAX + 1 bytes of it (a
 *     200 MB line without a newline is not buffered whole);
 *   - a NUL byte is an error naming the line and the byte; a file that
 *     starts with a UTF-8 byte-order mark, or is UTF-16 (a byte-order mark
 *     FF FE / FE FF, or NUL bytes between the characters), is named as
 *     such, with what to do;
 *   - a directory is refused as such (not a bare "read error");
 *   - every input byte a message echoes goes through dl_text_quote:
 *     printable ASCII as is, anything else as \xHH, long texts cut with
 *     "...", so a binary file never writes raw bytes to the terminal.
 * Bytes 0x80..0xff (UTF-8 text) are otherwise allowed: in comments and
 * header values they pass through unchanged.
 */
#ifndef DL_TEXT_H
#define DL_TEXT_H

#include <stddef.h>
#include <stdio.h>

#include "err.h"

#ifndef DL_LINE_MAX
#define DL_LINE_MAX (1L << 20)   /* 1 MiB: a 256-column record is about 7 kB */
#endif

typedef struct dl_text {
	FILE *f;
	int own;          /* f opened here (closed by dl_text_close) */
	int fd;           /* fileno(f), or -1: read with fread */
	char *name;       /* the path, or "stdin" (owned) */
	char *buf;
	size_t size, beg, end, scan;  /* unread bytes buf[beg..end); buf[beg..scan) hold no '\n' */
	long line;        /* lines returned so far */
	int eof;
} dl_text;

/* The name messages use: the path quoted as by dl_text_quote, and when
 * that is longer than DL_TEXT_NAME_MAX bytes its first 128 and last
 * DL_TEXT_NAME_MAX - 131 bytes around "..." (so that a message, at most
 * 1023 bytes, always ends with what it says). */
#define DL_TEXT_NAME_MAX 512

/* Open path for reading (NULL or "-": stdin).  kind ("parameter file", or
 * "" for a stream) words the messages.  DL_EDATA when it cannot be opened
 * or is a directory, DL_ENOMEM; t is then closed. */
int dl_text_open(dl_text *t, const char *path, const char *kind, dl_err *e);

/* Next line into *s (NUL-terminated, without its '\n'; writable, valid until
 * the next call) and its length into *n.  Returns 1, 0 at the end of the
 * input, -1 on an error (e filled with "name:line: ...": DL_EDATA for the
 * policy above, DL_EIO for a failed read, DL_ENOMEM). */
int dl_text_get(dl_text *t, char **s, size_t *n, dl_err *e);

void dl_text_close(dl_text *t);

/* s[0..n) as text for a message, into out (size bytes, >= 8): printable
 * ASCII as is, other bytes as \xHH; cut with "..." when it does not fit.
 * Returns out. */
const char *dl_text_quote(char *out, size_t size, const char *s, size_t n);
/* The same for a NUL-terminated s. */
const char *dl_text_quotes(char *out, size_t size, const char *s);

#endif
