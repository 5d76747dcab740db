/* scratch.c: see scratch.h. */
#define _GNU_SOURCE
#include "scratch.h"

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[64];
static char *paths[256];
static int npaths;

static int rm_one(const char *p, const struct stat *st, int flag, struct FTW *f)
{
	(void)st, (void)flag, (void)f;
	return remove(p);
}

static void cleanup(void)
{
	if (dir[0])
		nftw(dir, rm_one, 16, FTW_DEPTH | FTW_PHYS);
	for (int i = 0; i < npaths; i++)
		free(paths[i]);
}

const char *t_dir(void)
{
	if (!dir[0]) {
		strcpy(dir, "/tmp/dl-test-XXXXXX");
		if (!mkdtemp(dir)) {
			perror("mkdtemp");
			exit(99);
		}
		atexit(cleanup);
	}
	return dir;
}

const char *t_file(const char *name, const void *data, size_t n)
{
	char *p;
	FILE *f;
	if (asprintf(&p, "%s/%s", t_dir(), name) < 0)
		exit(99);
	for (char *s = p + strlen(dir) + 1; (s = strchr(s, '/')); s++) {  /* the directories */
		*s = '\0';
		mkdir(p, 0700);
		*s = '/';
	}
	if (!(f = fopen(p, "wb")) || fwrite(data, 1, n, f) != n || fclose(f) != 0) {
		perror(p);
		exit(99);
	}
	if (npaths < (int)(sizeof paths / sizeof *paths))
		paths[npaths++] = p;
	return p;
}

const char *t_text(const char *name, const char *text)
{
	return t_file(name, text, strlen(text));
}
