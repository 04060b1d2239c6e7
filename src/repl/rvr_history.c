/*
** rvr_history.c -- persistent history (see rvr_history.h).
** The file is readline's plain format, one entry per line.  Lines are
** written by hand with O_APPEND (one write per line) rather than with
** append_history, which needs the file to exist and says little on
** failure; reading and trimming use readline's own functions.
*/
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <readline/readline.h>
#include <readline/history.h>

#include "rvr_history.h"
#include "rvr_paths.h"
#include "rvr_run.h"

static char *histfile = NULL;   /* NULL: in memory only */
static int added = 0;           /* lines appended since the last trim */

static void complain(const char *what) {
  char buf[512];
  snprintf(buf, sizeof buf, "history file %s: %s: %s (history not saved)",
           histfile, what, strerror(errno));
  rvr_message(rvr_progname ? rvr_progname : "railvib", buf);
  free(histfile);
  histfile = NULL;
}

void rvr_history_open(void) {
  using_history();
  stifle_history(RVR_HISTORY_MAX);
  histfile = rvr_path_history();
  if (histfile == NULL) return;
  if (rvr_path_mkparents(histfile) != 0) { complain("cannot create its folder"); return; }
  int fd = open(histfile, O_WRONLY | O_CREAT | O_APPEND, 0600);
  if (fd < 0) { complain("cannot open"); return; }
  close(fd);
  int r = read_history(histfile);
  if (r != 0) { errno = r; complain("cannot read"); return; }
  history_truncate_file(histfile, RVR_HISTORY_MAX);
}

static int blank(const char *s) {
  for (; *s; s++)
    if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r') return 0;
  return 1;
}

/* Append one entry; a pasted block with newlines is kept on one line of
** the file, since the format has one entry per line. */
static void append_line(const char *line) {
  size_t n = strlen(line);
  char *buf = malloc(n + 1);
  if (buf == NULL) return;
  for (size_t i = 0; i < n; i++) buf[i] = (line[i] == '\n') ? ' ' : line[i];
  buf[n] = '\n';
  int fd = open(histfile, O_WRONLY | O_CREAT | O_APPEND, 0600);
  if (fd < 0) { free(buf); complain("cannot open"); return; }
  ssize_t w = write(fd, buf, n + 1);
  int e = errno;
  close(fd);
  free(buf);
  if (w != (ssize_t)(n + 1)) { errno = (w < 0) ? e : EIO; complain("cannot write"); return; }
  if (++added >= RVR_HISTORY_MAX / 10) {   /* keep the file bounded */
    history_truncate_file(histfile, RVR_HISTORY_MAX);
    added = 0;
  }
}

void rvr_history_add(const char *line) {
  if (line == NULL || blank(line)) return;
  HIST_ENTRY *last = history_get(history_base + history_length - 1);
  if (last != NULL && last->line != NULL && strcmp(last->line, line) == 0)
    return;
  add_history(line);
  if (histfile != NULL) append_line(line);
}

void rvr_history_close(void) {
  if (histfile != NULL) history_truncate_file(histfile, RVR_HISTORY_MAX);
  free(histfile);
  histfile = NULL;
}
