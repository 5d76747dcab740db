/* text.c: see text.h.
 *
 * Lines are cut from a buffer of our own, filled by read(2) (fread for a
 * FILE without a descriptor), because getline() has no cap: it would buffer
 * an unterminated 200 MB line whole before anyone could refuse it, and it
 * reports a NUL byte only through a length the callers used to ignore.
 * The buffer starts at 64 KiB and doubles up to DL_LINE_MAX + 2 bytes (the
 * longest line, its newline, the terminating NUL).  read(2) returns what a
 * pipe holds, so a reader sees each line as soon as it arrives.
 */
#include "text.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define TEXT_CHUNK 65536

const char *dl_text_quote(char *out, size_t size, const char *s, size_t n)
{
	static const char hex[] = "0123456789ABCDEF";
	size_t o = 0;
	for (size_t i = 0; i < n; i++) {
		unsigned char c = (unsigned char)s[i];
		size_t need = (c >= 0x20 && c < 0x7f) ? 1 : 4;
		if (o + need + 4 > size) {  /* room for "..." and the NUL */
			memcpy(out + o, "...", 3);
			o += 3;
			break;
		}
		if (need == 1) {
			out[o++] = (char)c;
		} else {
			out[o++] = '\\';
			out[o++] = 'x';
			out[o++] = hex[c >> 4];
			out[o++] = hex[c & 15];
		}
	}
	out[o] = '\0';
	return out;
}

const char *dl_text_quotes(char *out, size_t size, const char *s)
{
	return dl_text_quote(out, size, s, strlen(s));
}

int dl_text_open(dl_text *t, const char *path, const char *kind, dl_err *e)
{
	const char *raw = (!path || strcmp(path, "-") == 0) ? "stdin" : path;
	size_t len = strlen(raw);
	struct stat st;

	memset(t, 0, sizeof *t);
	t->fd = -1;
	t->name = malloc(4 * len + 8);  /* the quoted path: every byte fits */
	if (!t->name)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	dl_text_quote(t->name, 4 * len + 8, raw, len);
	if ((len = strlen(t->name)) > DL_TEXT_NAME_MAX) {  /* keep the head and the file name */
		size_t tail = DL_TEXT_NAME_MAX - 131;
		memcpy(t->name + 128, "...", 3);
		memmove(t->name + 131, t->name + len - tail, tail + 1);
	}
	if (raw == path) {
		t->f = fopen(path, "r");
		if (!t->f) {
			int code = dl_err_set(e, DL_EDATA, "%s: cannot open%s%s: %s", t->name, *kind ? " " : "", kind,
			                      strerror(errno));
			dl_text_close(t);
			return code;
		}
		t->own = 1;
	} else {
		t->f = stdin;
	}
	t->fd = fileno(t->f);
	if (t->fd >= 0 && fstat(t->fd, &st) == 0 && S_ISDIR(st.st_mode)) {
		int code = dl_err_set(e, DL_EDATA, "%s: is a directory, not a%s%s", t->name, *kind ? " " : " stream ",
		                      *kind ? kind : "file");
		dl_text_close(t);
		return code;
	}
	return DL_OK;
}

void dl_text_close(dl_text *t)
{
	if (t->own && t->f)
		fclose(t->f);
	free(t->buf);
	free(t->name);
	memset(t, 0, sizeof *t);
	t->fd = -1;
}

/* More bytes at buf[end..): 1 read, 0 end of input, -1 error. */
static int fill(dl_text *t, dl_err *e)
{
	size_t room;
	if (t->beg > 0) {  /* the partial line to the front */
		memmove(t->buf, t->buf + t->beg, t->end - t->beg);
		t->end -= t->beg;
		t->scan -= t->beg;
		t->beg = 0;
	}
	if (t->end + 1 >= t->size) {  /* keep one byte for the NUL */
		size_t ns = t->size ? 2 * t->size : TEXT_CHUNK;
		char *b;
		if (ns > (size_t)DL_LINE_MAX + 2)
			ns = (size_t)DL_LINE_MAX + 2;
		if (ns <= t->size)
			return dl_err_set(e, DL_EDATA, "%s:%ld: line longer than %ld bytes, the cap of a text line "
			                  "(a binary file, or no newline?)", t->name, t->line + 1, (long)DL_LINE_MAX), -1;
		if (!(b = realloc(t->buf, ns)))
			return dl_err_set(e, DL_ENOMEM, "%s: out of memory", t->name), -1;
		t->buf = b;
		t->size = ns;
	}
	room = t->size - 1 - t->end;
	for (;;) {
		ssize_t n;
		if (t->fd >= 0) {
			n = read(t->fd, t->buf + t->end, room);
		} else {
			n = (ssize_t)fread(t->buf + t->end, 1, room, t->f);
			if (n == 0 && ferror(t->f))
				n = -1;
		}
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			return dl_err_set(e, DL_EIO, "%s: read error: %s", t->name, strerror(errno)), -1;
		t->end += (size_t)n;
		return n > 0;
	}
}

/* The encoding checks of one line s[0..n) (see text.h). */
static int check(dl_text *t, const unsigned char *s, size_t n, dl_err *e)
{
	long ln = t->line + 1;
	const unsigned char *z;
	if (ln == 1 && n >= 3 && s[0] == 0xef && s[1] == 0xbb && s[2] == 0xbf)
		return dl_err_set(e, DL_EDATA, "%s:1: the file starts with a UTF-8 byte-order mark (EF BB BF): "
		                  "save it without one", t->name);
	if (ln == 1 && n >= 2 && ((s[0] == 0xff && s[1] == 0xfe) || (s[0] == 0xfe && s[1] == 0xff)))
		return dl_err_set(e, DL_EDATA, "%s:1: UTF-16 text (byte-order mark %02X %02X): convert it to "
		                  "ASCII or UTF-8 (iconv -f UTF-16 -t UTF-8)", t->name, s[0], s[1]);
	if ((z = memchr(s, 0, n))) {
		size_t zeros[2] = { 0, 0 };
		for (size_t i = 0; i < n; i++)
			zeros[i & 1] += s[i] == 0;
		/* UTF-16 of ASCII: a NUL beside every character, all on one parity */
		if ((zeros[0] == 0 || zeros[1] == 0) && 3 * (zeros[0] + zeros[1]) >= n)
			return dl_err_set(e, DL_EDATA, "%s:%ld: UTF-16 text (NUL bytes between the characters): "
			                  "convert it to ASCII or UTF-8 (iconv -f UTF-16 -t UTF-8)", t->name, ln);
		return dl_err_set(e, DL_EDATA, "%s:%ld: NUL byte at byte %zu of the line: not a text file",
		                  t->name, ln, (size_t)(z - s) + 1);
	}
	return DL_OK;
}

int dl_text_get(dl_text *t, char **s, size_t *n, dl_err *e)
{
	for (;;) {
		char *nl = t->end > t->scan ? memchr(t->buf + t->scan, '\n', t->end - t->scan) : NULL;
		size_t len;
		int st;
		if (nl) {
			len = (size_t)(nl - (t->buf + t->beg));
			*nl = '\0';
		} else if (t->end - t->beg > (size_t)DL_LINE_MAX) {
			return dl_err_set(e, DL_EDATA, "%s:%ld: line longer than %ld bytes, the cap of a text line "
			                  "(a binary file, or no newline?)", t->name, t->line + 1, (long)DL_LINE_MAX), -1;
		} else if (t->eof) {
			if (t->end == t->beg)
				return 0;
			len = t->end - t->beg;  /* the last line, unterminated */
			t->buf[t->end] = '\0';
		} else {
			t->scan = t->end;
			if ((st = fill(t, e)) < 0)
				return -1;
			if (st == 0)
				t->eof = 1;
			continue;
		}
		*s = t->buf + t->beg;
		*n = len;
		t->beg += len + (nl != NULL);
		if (t->beg > t->end)
			t->beg = t->end;
		t->scan = t->beg;
		if (check(t, (const unsigned char *)*s, len, e) != DL_OK)
			return -1;
		t->line++;
		return 1;
	}
}
