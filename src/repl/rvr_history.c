/*
** rvr_history.c -- persistent history (see rvr_history.h).
**
** The file is readline's format with timestamps: each entry is a line
** "#<seconds>" followed by the entry's lines, which is how readline (and
** bash) keep entries that hold newlines; read_history joins them back when
** history_write_timestamps is set and the file starts with a timestamp.
** Entries are written by hand with O_APPEND (one write per entry) rather
** than with append_history, which needs the file to exist and says little
** on failure.  Trimming is ours too: history_truncate_file counts lines,
** not entries, and could cut a statement in two.
**
** Sessions may share the file: appending and trimming hold flock(LOCK_EX)
** on it, so an entry appended by one is never lost to a trim by another.
** A history file that is a symbolic link is used through it: its target
** is the file read, appended to and replaced.
*/
#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <readline/readline.h>
#include <readline/history.h>

#include "rvr_history.h"
#include "rvr_paths.h"
#include "rvr_run.h"

static char *histfile = NULL;   /* a link's target; NULL: in memory only */
static int added = 0;           /* entries appended since the last trim */

static void complain(const char *what) {
  char buf[512];
  snprintf(buf, sizeof buf, "history file %s: %s: %s (history not saved)",
           histfile, what, strerror(errno));
  rvr_message(rvr_progname ? rvr_progname : "railvib", buf);
  free(histfile);
  histfile = NULL;
}

/* A timestamp line "#<digits>" starts at s. */
static int stamp_at(const char *s, const char *end) {
  return end - s >= 2 && s[0] == '#' && isdigit((unsigned char)s[1]);
}

/* Write n bytes to fd; 0 on success. */
static int write_all(int fd, const char *p, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    p += w;
    n -= (size_t)w;
  }
  return 0;
}

/* Read all of fd into a buffer from malloc; NULL on failure. */
static char *slurp(int fd, size_t *len) {
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  while (buf != NULL) {
    if (n == cap) {
      char *nb = realloc(buf, cap *= 2);
      if (nb == NULL) { free(buf); return NULL; }
      buf = nb;
    }
    ssize_t r = read(fd, buf + n, cap - n);
    if (r == 0) break;
    if (r > 0) n += (size_t)r;
    else if (errno != EINTR) { int e = errno; free(buf); errno = e; return NULL; }
  }
  *len = n;
  return buf;
}

/* Open the file (created if missing) and lock it, waiting for another
** session's lock.  trim replaces the file by rename: a lock won on a file
** that was replaced meanwhile is given up and taken on the new one.  Where
** the file system has no locks, the file is used without. */
static int open_locked(int flags) {
  for (;;) {
    int fd = open(histfile, flags | O_CREAT, 0600);
    if (fd < 0) return -1;
    int r;
    while ((r = flock(fd, LOCK_EX)) != 0 && errno == EINTR) {}
    struct stat held, now;
    int replaced = r == 0 && fstat(fd, &held) == 0 &&
        (stat(histfile, &now) != 0 ? errno == ENOENT
                                   : held.st_dev != now.st_dev || held.st_ino != now.st_ino);
    if (!replaced) return fd;
    close(fd);
  }
}

/* Keep the newest RVR_HISTORY_MAX entries of the file, cut at entry
** boundaries.  A file without timestamps (one entry per line, as earlier
** versions wrote) is rewritten with them.  The new file, made beside it
** with mkstemp, replaces the old by rename, so a failure leaves the old
** one whole; the lock on the old one is kept until then. */
static void trim(void) {
  int lock = open_locked(O_RDWR);       /* NFS grants LOCK_EX only to writers */
  if (lock < 0) { complain("cannot open"); return; }
  size_t len;
  char *buf = slurp(lock, &len);
  if (buf == NULL) { close(lock); complain("cannot read"); return; }
  const char *end = buf + len;
  int stamped = stamp_at(buf, end);
  size_t entries = 0;
  for (const char *p = buf; p < end; ) {       /* count the entries */
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    const char *next = nl ? nl + 1 : end;
    if (stamped ? stamp_at(p, end) : next - p > 1) entries++;
    p = next;
  }
  if ((stamped || entries == 0) && entries <= RVR_HISTORY_MAX) {
    free(buf);
    close(lock);
    return;
  }
  size_t skip = entries > RVR_HISTORY_MAX ? entries - RVR_HISTORY_MAX : 0;
  size_t tlen = strlen(histfile) + sizeof ".XXXXXX";
  char *tmp = malloc(tlen);
  if (tmp == NULL) { free(buf); close(lock); return; }
  snprintf(tmp, tlen, "%s.XXXXXX", histfile);
  int fd = mkstemp(tmp);                /* 0600, a name nobody else has */
  int bad = fd < 0;
  char stamp[32];
  int slen = snprintf(stamp, sizeof stamp, "#%lld\n", (long long)time(NULL));
  size_t k = 0;
  for (const char *p = buf; p < end && !bad; ) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    const char *next = nl ? nl + 1 : end;
    int starts = stamped ? stamp_at(p, end) : next - p > 1;
    if (starts) k++;
    if (k > skip && (stamped || starts)) {
      if (!stamped) bad = write_all(fd, stamp, (size_t)slen) != 0;
      if (!bad) bad = write_all(fd, p, (size_t)(next - p)) != 0;
      if (!bad && nl == NULL) bad = write_all(fd, "\n", 1) != 0;
    }
    p = next;
  }
  int e = errno;
  if (fd >= 0 && close(fd) != 0 && !bad) { bad = 1; e = errno; }
  if (!bad && rename(tmp, histfile) != 0) { bad = 1; e = errno; }
  if (bad && fd >= 0) unlink(tmp);
  close(lock);
  free(tmp);
  free(buf);
  if (bad) {
    errno = e;
    complain("cannot rewrite");
  }
}

void rvr_history_open(void) {
  using_history();
  stifle_history(RVR_HISTORY_MAX);
  history_write_timestamps = 1;     /* read_history joins multi-line entries */
  histfile = rvr_path_history();
  if (histfile == NULL) return;
  if (rvr_path_mkparents(histfile) != 0) { complain("cannot create its folder"); return; }
  int fd = open(histfile, O_WRONLY | O_CREAT | O_APPEND, 0600);
  if (fd < 0) { complain("cannot open"); return; }
  close(fd);
  char *target = realpath(histfile, NULL);   /* through a symbolic link */
  if (target == NULL) { complain("cannot resolve"); return; }
  free(histfile);
  histfile = target;
  trim();
  if (histfile == NULL) return;
  int r = read_history(histfile);
  if (r != 0) { errno = r; complain("cannot read"); return; }
}

static int blank(const char *s) {
  for (; *s; s++)
    if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r') return 0;
  return 1;
}

/* Append one entry, its timestamp line first, in one write under the lock
** so that sessions sharing the file do not interleave. */
static void append_entry(const char *entry) {
  char stamp[32];
  int slen = snprintf(stamp, sizeof stamp, "#%lld\n", (long long)time(NULL));
  size_t n = strlen(entry), total = (size_t)slen + n + 1;
  char *buf = malloc(total);
  if (buf == NULL) return;
  memcpy(buf, stamp, (size_t)slen);
  memcpy(buf + slen, entry, n);
  for (size_t i = (size_t)slen; i < total - 1; i++)   /* \r would end a line */
    if (buf[i] == '\r') buf[i] = ' ';
  buf[total - 1] = '\n';
  int fd = open_locked(O_WRONLY | O_APPEND);
  if (fd < 0) { free(buf); complain("cannot open"); return; }
  ssize_t w = write(fd, buf, total);
  int e = errno;
  close(fd);
  free(buf);
  if (w != (ssize_t)total) { errno = (w < 0) ? e : EIO; complain("cannot write"); return; }
  if (++added >= RVR_HISTORY_MAX / 10) {   /* keep the file bounded */
    trim();
    added = 0;
  }
}

void rvr_history_add(const char *statement) {
  if (statement == NULL || blank(statement)) return;
  HIST_ENTRY *last = history_get(history_base + history_length - 1);
  if (last != NULL && last->line != NULL && strcmp(last->line, statement) == 0)
    return;
  add_history(statement);
  if (histfile != NULL) append_entry(statement);
}

void rvr_history_close(void) {
  if (histfile != NULL) trim();
  free(histfile);
  histfile = NULL;
}
