/* SPDX-License-Identifier: MIT */
/* output -- the files the generator writes (-o): written whole or not at
   all, only when their contents change */
#define _XOPEN_SOURCE 700   /* mkstemp, fchmod, realpath */
#include "output.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util.h"

/* The temporary file of an output not closed yet: removed however the
   program ends (a fatal error included). */
static char *pending;

static void remove_pending(void)
{
	if (pending)
		unlink(pending);
}

static int same_contents(const char *a, const char *b)
{
	FILE *x = fopen(a, "rb"), *y = fopen(b, "rb");
	int same = x && y;
	while (same) {
		int c = getc(x), d = getc(y);
		if (c != d)
			same = 0;
		if (c == EOF || d == EOF)
			break;
	}
	if (x)
		fclose(x);
	if (y)
		fclose(y);
	return same;
}

FILE *output_open(output_t *o, const char *path)
{
	static int registered;
	struct stat st;
	char *dir, *slash;
	int fd;
	memset(o, 0, sizeof *o);
	o->path = path;
	if (!path) {
		o->f = stdout;
		return stdout;
	}
	if (!*path) {
		error_at(NULL, 0, "-o: the file name is empty");
		return NULL;
	}
	if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode)) {
		/* write through the link, to the file it names */
		o->target = realpath(path, NULL);
		if (!o->target) {
			error_at(NULL, 0, "%s: a symbolic link to nothing (%s)", path, strerror(errno));
			return NULL;
		}
	} else {
		o->target = xstrdup(path);
	}
	if (stat(o->target, &st) == 0) {
		if (!S_ISREG(st.st_mode)) {
			error_at(NULL, 0, "%s: not a regular file; axisrot-gen writes only regular files", path);
			free(o->target);
			return NULL;
		}
		if (access(o->target, W_OK) != 0) {
			error_at(NULL, 0, "%s: %s", path, strerror(errno));
			free(o->target);
			return NULL;
		}
		o->exists = 1;
		o->mode = (unsigned)(st.st_mode & 07777);
	} else if (errno != ENOENT) {
		error_at(NULL, 0, "%s: %s", path, strerror(errno));
		free(o->target);
		return NULL;
	}
	/* the temporary file, unique, in the target's directory */
	dir = xstrdup(o->target);
	slash = strrchr(dir, '/');
	if (slash)
		slash[1] = 0;
	o->tmp = xmalloc(strlen(o->target) + 16);
	sprintf(o->tmp, "%s.%s.XXXXXX", slash ? dir : "", slash ? strrchr(o->target, '/') + 1 : o->target);
	free(dir);
	fd = mkstemp(o->tmp);
	if (fd < 0) {
		error_at(NULL, 0, "%s: cannot create a file beside it (%s)", path, strerror(errno));
		free(o->tmp);
		free(o->target);
		return NULL;
	}
	if (!registered) {
		atexit(remove_pending);
		registered = 1;
	}
	pending = o->tmp;
	/* the mode the file has, or a new file's (0666 less the umask) */
	if (!o->exists) {
		mode_t mask = umask(0);
		umask(mask);
		o->mode = 0666u & ~(unsigned)mask;
	}
	if (fchmod(fd, (mode_t)o->mode) != 0 || !(o->f = fdopen(fd, "w"))) {
		error_at(NULL, 0, "%s: %s", path, strerror(errno));
		close(fd);
		output_close(o, 0);
		return NULL;
	}
	return o->f;
}

int output_close(output_t *o, int ok)
{
	if (!o->path)
		return fflush(stdout) == 0 && ok;
	if (o->f && fclose(o->f) != 0) {
		error_at(NULL, 0, "%s: cannot write (%s)", o->path, strerror(errno));
		ok = 0;
	}
	o->f = NULL;
	if (ok && o->exists && same_contents(o->tmp, o->target)) {
		unlink(o->tmp);
	} else if (ok && rename(o->tmp, o->target) != 0) {
		error_at(NULL, 0, "%s: cannot replace it (%s)", o->path, strerror(errno));
		ok = 0;
	}
	if (!ok)
		unlink(o->tmp);
	pending = NULL;
	free(o->tmp);
	free(o->target);
	o->tmp = o->target = NULL;
	return ok;
}
