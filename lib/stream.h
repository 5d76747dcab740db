/* stream.h: the numeric text streams every tool reads and writes.
 *
 * Format (docs/streams.md):
 *
 *   # tool = simulate                 provenance, "# key = value"
 *   # delta0_deg = 15
 *   # columns: t[s] phi[rad] ...      column names with units
 *   0 0 0 ...                         one record a line, blanks or tabs
 *                                     a blank line ends a block,
 *                                     two blank lines end a data set
 *
 * The reader keeps every "# key = value" line met before the first record
 * (the header; "# key =" is an empty value, not a missing one), and the
 * "# columns:" line.  Comment lines among the records are skipped, except
 * "# FAILED: why", the marker a failed producer ends its stream with: the
 * reader stops there with DL_EDATA naming the upstream tool and its
 * message.  A record with a field that is not a finite number in the
 * syntax of lib/num.h, or with a field count other than the header's, is
 * an error naming file and line.  Lines come through lib/text.h: capped at
 * DL_LINE_MAX bytes, NUL, byte-order marks and UTF-16 refused by name,
 * echoed bytes escaped.
 *
 * The writer sends to stdout, or to a file given with -o: then it writes to a
 * temporary file beside it and renames it into place only when the tool
 * closes it with success, so a failed run never leaves a partial file.
 * The file is the one the path names through its symbolic links (the links
 * stay); an existing file keeps its mode (and owner, where allowed).  A
 * path naming a device, FIFO or socket is opened and written in place, as
 * sort -o does (so /dev/null stays a device); a directory is refused when
 * opened, before any work.  While a temporary exists, SIGINT, SIGTERM and
 * SIGHUP (unless the program ignores or handles them) remove it and then
 * end the process with the signal's default action (status 128 + n).
 */
#ifndef DL_STREAM_H
#define DL_STREAM_H

#include <stdio.h>

#include "err.h"

#define DL_MAX_COLS 256

typedef struct dl_reader dl_reader;

/* Open path for reading ("-" or NULL: stdin) and read its header up to the
 * first record.  Returns NULL and fills e on failure. */
dl_reader *dl_reader_open(const char *path, dl_err *e);
void dl_reader_free(dl_reader *r);

/* Next record into row[0..ncols).  Returns 1 for a record, 0 at end of
 * input, -1 on error (e filled, with file and line).  *blank (may be NULL)
 * receives the number of blank lines just before this record. */
int dl_reader_next(dl_reader *r, double *row, int *blank, dl_err *e);

int dl_reader_ncols(const dl_reader *r);
const char *dl_reader_name(const dl_reader *r);   /* file name or "stdin" */
long dl_reader_line(const dl_reader *r);          /* line of the last record */
/* Column name (without unit) and unit ("" when none). */
const char *dl_reader_col(const dl_reader *r, int i);
const char *dl_reader_unit(const dl_reader *r, int i);
/* Index of the column called name, or -1 (then e says which columns exist). */
int dl_reader_find_col(const dl_reader *r, const char *name, dl_err *e);
/* Header value for key, or NULL. */
const char *dl_reader_meta(const dl_reader *r, const char *key);
/* Header value for key as a finite double; DL_EDATA when missing or bad. */
int dl_reader_meta_double(const dl_reader *r, const char *key, double *v, dl_err *e);
int dl_reader_nmeta(const dl_reader *r);
void dl_reader_meta_at(const dl_reader *r, int i, const char **key, const char **val);

/* A whole stream in memory: nrows x ncols, row-major; block[i] counts the
 * blank lines before row i (0 for rows inside a block). */
typedef struct dl_table {
	long nrows, cap;
	int ncols;
	double *v;
	int *blank;
	dl_reader *r;  /* header, names and units stay available */
} dl_table;

int dl_table_read(const char *path, dl_table *t, dl_err *e);
void dl_table_free(dl_table *t);
static inline double dl_table_at(const dl_table *t, long i, int j)
{
	return t->v[i * t->ncols + j];
}

typedef struct dl_writer dl_writer;

/* path NULL or "-": stdout.  digits: significant digits (17 round-trips). */
dl_writer *dl_writer_open(const char *path, int digits, dl_err *e);
/* dl_writer_open, then the provenance lines "# tool = prog" and
 * "# version = DL_VERSION" every tool's stream opens with. */
dl_writer *dl_writer_open_tool(const char *path, int digits, const char *prog, const char *version, dl_err *e);
void dl_writer_meta(dl_writer *w, const char *key, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void dl_writer_meta_double(dl_writer *w, const char *key, double v);
/* The rows x cols COLUMN-major X as "# key = x11 x12 ... x1c x21 ..."
 * (row-major, 17 digits). */
void dl_writer_meta_matrix(dl_writer *w, const char *key, int rows, int cols, const double *X);
/* Copy every header line of r (except its columns) as provenance of an
 * upstream tool, each key prefixed with prefix (e.g. "in."), or as is if
 * prefix is NULL. */
void dl_writer_meta_from(dl_writer *w, const dl_reader *r, const char *prefix);
/* "t[s] phi[rad] ..." */
void dl_writer_columns(dl_writer *w, const char *spec);
void dl_writer_comment(dl_writer *w, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void dl_writer_row(dl_writer *w, const double *v, int n);
void dl_writer_blank(dl_writer *w, int nlines);
FILE *dl_writer_file(dl_writer *w);
/* ok != 0: flush, check, rename into place; returns DL_OK or DL_EIO.
 * ok == 0: discard a -o file.  Frees w either way. */
int dl_writer_close(dl_writer *w, int ok, dl_err *e);
/* The single exit path of a tool: close w (NULL allowed) keeping the
 * output only when code is DL_OK (a stream on stdout cut short by a failure
 * ends with the line "# FAILED: <e's message>"); returns code, or the
 * close's failure (with e filled) when code was DL_OK and the final write
 * failed. */
int dl_writer_finish(dl_writer *w, int code, dl_err *e);

/* ---- spectrogram helpers: a column on a uniform grid, a column to pick,
 * blocks of rows (stft writes one block per frame, ridges reads them) ---- */

/* One column of a stream in memory, with its time grid. */
typedef struct dl_series {
	double *x;   /* n samples (malloc'd: dl_series_free) */
	long n;
	double t0;   /* first time; 0 without a time column */
	double dt;   /* step of the checked grid, s; 0 when not checked */
} dl_series;

/* Read the records left in r: column ix of each into s->x and, when it >= 0,
 * column it as time (s->t0 its first value).  When tol > 0 the times must be
 * a uniform grid: increasing, each within tol steps of the grid through the
 * first time with the mean step of the records so far, at least two records,
 * a step that is a normal double (a subnormal step leaves no tolerance and no
 * finite rate); s->dt is then that mean step.  DL_OK, or DL_EDATA naming the
 * line where the grid breaks, followed by ": fix" when fix is not NULL (what
 * to try); s holds nothing on failure. */
int dl_reader_series(dl_reader *r, int ix, int it, double tol, const char *fix, dl_series *s, dl_err *e);
void dl_series_free(dl_series *s);

/* The column called name; or, when name is NULL, the only column besides
 * skip (-1: none skipped).  Returns its index, or -1 with e: DL_EDATA when
 * there is no such column, DL_EUSAGE when several could be meant ("choose
 * <what> (one of: a b)"). */
int dl_reader_pick_col(const dl_reader *r, const char *name, int skip, const char *what, dl_err *e);

/* Blocks of rows "t y_k v_k,0 .. v_k,width-1", k < ny, one block per
 * dl_blocks_put, a blank line between blocks (gnuplot's scans): y is
 * formatted once here (formatting is most of a spectrogram's write time).
 * binary: float64 records (t, y_k, v_k...) in machine byte order instead,
 * no blank lines.  w stays the caller's; write errors show at its close. */
typedef struct dl_blocks dl_blocks;
dl_blocks *dl_blocks_alloc(dl_writer *w, const double *y, int ny, int width, int binary, dl_err *e);
void dl_blocks_put(dl_blocks *b, double t, const double *v);
/* The binary form's last header lines, before the first block: what a
 * record holds (names: its columns, "t f value"), "# binary_skip = S" and
 * the gnuplot command that reads nblocks blocks, then a comment line that
 * pads the header to S bytes, a multiple of 512 so that gnuplot's skip= is
 * round.  bytes: the size of the header written so far. */
void dl_blocks_binary_header(dl_blocks *b, long bytes, long nblocks, const char *names);
void dl_blocks_free(dl_blocks *b);

/* One block read back from a stream of three columns "t y v": the records
 * up to a blank line or a change of t, y increasing within the block. */
typedef struct dl_block {
	double t;        /* column 0, the same on every row */
	double *y, *v;   /* columns 1 and 2 of the n rows */
	int n, cap;
	double next[3];  /* the first record of the next block, once read */
	int pending;
} dl_block;

/* Next block of r (which has three columns): 1 with a block in b, 0 at the
 * end, -1 on error (e names file and line). */
int dl_reader_block(dl_reader *r, dl_block *b, dl_err *e);
void dl_block_free(dl_block *b);

#endif
