/*
** rvl_fefile.c -- the reader of carbody files (the rules are in
** rvl_fefile.h).  The file is small: it is read whole, within its limit,
** into a buffer the collector owns, and closed before anything is parsed,
** so that an error never leaves it open; then each line is cut into cells
** and each cell read by a strict decimal syntax before strtod sees it.
** The samples' checks are the core's (rv_fe_check_at), which says where,
** so that its message names the line the value came from.
*/
#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_fefile.h"

#define NCELLS (RV_NBEND_MAX + 1)     /* a row's cells: the label or x, the modes */
#define NUMLEN 64                     /* a number's characters, at most NUMLEN - 1 */
#define SHOWN 40                      /* bytes of a cell a message shows */

/* The rows before the samples, in their order. */
static const char *const LABELS[] = {"f", "zeta", "mass", "x"};
static const char ROWS[] = "the rows are f, zeta, mass, x, then the samples: help \"carbody\"";

typedef struct cell {
  const char *s;
  size_t len;
} cell;

typedef struct reader {
  lua_State *L;
  const char *fn, *path;
  int fd;
  int row;                      /* the next label (0 ... 3), 4: the samples */
  int ncells;                   /* the f row's: 1 + the modes */
  unsigned line;                /* the line being read */
  unsigned labline[4];          /* the lines of the rows f, zeta, mass, x */
  unsigned sampline[RV_FE_MAXS];
  cell c[NCELLS];
  int n;                        /* cells in the line, up to NCELLS kept */
  rv_fe *fe;
} reader;

/* Close the file, then raise "fn: carbody file 'path' line L, column C
** (mode k): <fmt's text>" (line 0: no line; col 0: no column). */
static int fail(reader *r, unsigned line, int col, const char *fmt, ...) {
  char msg[400], where[80] = "";
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (r->fd >= 0) close(r->fd);
  r->fd = -1;
  if (line && col >= 2) snprintf(where, sizeof where, " line %u, column %d (mode %d)", line, col, col - 1);
  else if (line && col == 1) snprintf(where, sizeof where, " line %u, column 1", line);
  else if (line) snprintf(where, sizeof where, " line %u", line);
  const char *path = rvl_pushprintable(r->L, r->path, strlen(r->path), 200);
  return luaL_error(r->L, "%s: carbody file '%s'%s: %s", r->fn, path, where, msg);
}

/* A cell as a message shows it: quoted, its control bytes as '?'. */
static const char *shown(reader *r, const cell *c) {
  const char *s = rvl_pushprintable(r->L, c->s, c->len, SHOWN);
  return lua_pushfstring(r->L, "\"%s\"", s);
}

/* ---- the file, read whole ---- */

/* A regular file only: a pipe or a terminal could keep a load waiting,
** and a vehicle file (hostile) may name one. */
const char *rvl_notregular(const struct stat *st) {
  if (S_ISDIR(st->st_mode)) return "it is a directory, not a file";
  if (!S_ISREG(st->st_mode)) return "it is not a regular file (a device, a pipe or a socket)";
  return NULL;
}

static void regular(reader *r, const struct stat *st) {
  const char *why = rvl_notregular(st);
  if (why) fail(r, 0, 0, "%s", why);
}

/* The file into buf (RVL_FEFILE_BYTES + 1 bytes); its length. */
static size_t slurp(reader *r, char *buf) {
  struct stat st;
  size_t have = 0;
  if (stat(r->path, &st) != 0) fail(r, 0, 0, "cannot read it: %s", strerror(errno));
  regular(r, &st);                /* before open: a FIFO's open would wait */
  do r->fd = open(r->path, O_RDONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  while (r->fd < 0 && errno == EINTR && !rvl_interrupted);
  if (r->fd < 0 && rvl_interrupted) rvl_checkinterrupt(r->L);
  if (r->fd < 0) fail(r, 0, 0, "cannot read it: %s", strerror(errno));
  if (fstat(r->fd, &st) != 0) fail(r, 0, 0, "cannot read it: %s", strerror(errno));
  regular(r, &st);                /* it may have been swapped since */
  if (st.st_size > RVL_FEFILE_BYTES)
    fail(r, 0, 0, "it is %.0f bytes, past the limit of %d a carbody file may have "
         "(railvib.limits.fefile_bytes)", (double)st.st_size, RVL_FEFILE_BYTES);
  while (have <= RVL_FEFILE_BYTES) {
    ssize_t got = read(r->fd, buf + have, RVL_FEFILE_BYTES + 1 - have);
    if (got < 0 && errno == EINTR && !rvl_interrupted) continue;
    if (rvl_interrupted) {
      close(r->fd);
      r->fd = -1;
      rvl_checkinterrupt(r->L);
    }
    if (got < 0) fail(r, 0, 0, "cannot read it: %s", strerror(errno));
    if (got == 0) break;
    have += (size_t)got;
  }
  if (have > RVL_FEFILE_BYTES)
    fail(r, 0, 0, "it is longer than the limit of %d bytes a carbody file may have "
         "(railvib.limits.fefile_bytes)", RVL_FEFILE_BYTES);
  close(r->fd);
  r->fd = -1;
  return have;
}

/* ---- a line ---- */

static int blank(int ch) { return ch == ' ' || ch == '\t'; }
static int digit(int ch) { return ch >= '0' && ch <= '9'; }

/* The decimal number c ([+-]digits[.digits][(e|E)[+-]digits], at least one
** digit before the exponent, shorter than NUMLEN) into *v: 1, finite; 0,
** not such a number; -1, beyond a double's range. */
static int decimal(const cell *c, double *v) {
  const char *s = c->s;
  size_t n = c->len, i = 0, d = 0, e = 0;
  char buf[NUMLEN];
  if (i < n && (s[i] == '+' || s[i] == '-')) i++;
  for (; i < n && digit(s[i]); i++) d++;
  if (i < n && s[i] == '.')
    for (i++; i < n && digit(s[i]); i++) d++;
  if (d == 0) return 0;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    for (; i < n && digit(s[i]); i++) e++;
    if (e == 0) return 0;
  }
  if (i != n || n >= NUMLEN) return 0;
  memcpy(buf, s, n);
  buf[n] = '\0';
  {     /* the file's '.' whatever the numeric locale (os.setlocale) says */
    char *dot = strchr(buf, '.'), *end;
    if (dot) *dot = localeconv()->decimal_point[0];
    *v = strtod(buf, &end);
    if (end != buf + n) return 0;
  }
  return isfinite(*v) ? 1 : -1;
}

/* Cell j of the line as a number, or raise naming what it is. */
static double number(reader *r, int j, const char *what) {
  double v = 0;
  int ok = decimal(&r->c[j], &v);
  if (ok == 1) return v;
  fail(r, r->line, j + 1, "expected %s, a decimal number such as 0.25 or -1.5e-3%s, got %s", what,
       ok < 0 ? " within a double's range" : " (no hexadecimal, nan or inf; a '.' for the decimals)",
       shown(r, &r->c[j]));
  return 0;
}

/* Cut s[0..len) at the commas into r->c, each cell without the blanks
** around it; r->n counts them all. */
static void cut(reader *r, const char *s, size_t len) {
  size_t start = 0;
  r->n = 0;
  for (size_t i = 0; i <= len; i++)
    if (i == len || s[i] == ',') {
      size_t a = start, b = i;
      while (a < b && blank((unsigned char)s[a])) a++;
      while (b > a && blank((unsigned char)s[b - 1])) b--;
      if (r->n < NCELLS) r->c[r->n].s = s + a, r->c[r->n].len = b - a;
      r->n++;
      start = i + 1;
    }
}

/* A label row (f, zeta, mass or x): the modes' values into fe. */
static void labelrow(reader *r) {
  const char *lab = LABELS[r->row];
  static const char *const what[] = {"a frequency in Hz", "a damping ratio", "a modal mass in kg"};
  if (r->c[0].len != strlen(lab) || memcmp(r->c[0].s, lab, r->c[0].len) != 0)
    fail(r, r->line, 1, "expected the row '%s' (%s), got %s", lab, ROWS, shown(r, &r->c[0]));
  r->labline[r->row] = r->line;
  if (r->row == 0) {
    if (r->n < 2)
      fail(r, r->line, 0, "expected 'f' and each mode's frequency in Hz, a cell a mode, got no mode");
    if (r->n > NCELLS)
      fail(r, r->line, 0, "%d modes (the cells after 'f'), past the limit of %d modes "
           "(railvib.limits.fe_modes)", r->n - 1, RV_NBEND_MAX);
    r->ncells = r->n;
    r->fe->n = r->n - 1;
  }
  for (int k = 0; k < r->fe->n && r->row < 3; k++) {
    double v = number(r, k + 1, what[r->row]);
    rv_femode *md = &r->fe->mode[k];
    if (r->row == 0) md->f = v;
    else if (r->row == 1) md->zeta = v;
    else md->mass = v;
  }
  r->row++;
}

static void samplerow(reader *r) {
  int i = r->fe->mode[0].ns;
  if (i == RV_FE_MAXS)
    fail(r, r->line, 0, "more than %d samples, past the limit of a mode's shape "
         "(railvib.limits.fe_samples)", RV_FE_MAXS);
  double x = number(r, 0, "the position x in m");
  r->sampline[i] = r->line;
  for (int k = 0; k < r->fe->n; k++) {
    rv_femode *md = &r->fe->mode[k];
    md->x[i] = x;
    md->X[i] = number(r, k + 1, "the mode's shape X at x");
    md->ns = i + 1;
  }
}

static void doline(reader *r, const char *s, size_t len) {
  size_t i = 0;
  r->line++;
  if (len > RVL_FEFILE_LINE)
    fail(r, r->line, 0, "it is longer than %d bytes, past the limit of a line "
         "(railvib.limits.fefile_line)", RVL_FEFILE_LINE);
  if (r->line == 1 && len >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0) s += 3, len -= 3;
  if (len > 0 && s[len - 1] == '\r') len--;             /* "\r\n" */
  for (size_t j = 0; j < len; j++) {
    unsigned char ch = (unsigned char)s[j];
    if ((ch < 32 && ch != '\t') || ch == 127)
      fail(r, r->line, 0, "it holds the byte %d (a control byte%s): a carbody file is text "
           "(CSV), not a binary file", ch, ch == '\r' ? ", a carriage return inside a line" : "");
  }
  while (i < len && blank((unsigned char)s[i])) i++;
  if (i == len || s[i] == '#') return;
  cut(r, s + i, len - i);
  if (r->row > 0 && r->n != r->ncells)
    fail(r, r->line, 0, "expected %d cells separated by ',' as the row f on line %u (%s, then "
         "one a mode), got %d", r->ncells, r->labline[0], r->row < 4 ? "the label" : "x", r->n);
  if (r->row < 4) labelrow(r);
  else samplerow(r);
}

static void parse(reader *r, const char *buf, size_t len) {
  size_t start = 0;
  while (start < len) {
    const char *nl = memchr(buf + start, '\n', len - start);
    size_t end = nl ? (size_t)(nl - buf) : len;
    doline(r, buf + start, end - start);
    start = end + 1;
  }
  if (r->row == 0)
    fail(r, 0, 0, "it is empty (blank lines and comments only): expected the rows f, zeta, mass, "
         "x, then the samples (help \"carbody\")");
  if (r->row < 4)
    fail(r, 0, 0, "it ends after line %u without its row '%s' (%s)", r->line, LABELS[r->row], ROWS);
}

/* The core's checks, their message at the line and cell of the value. */
static void check(reader *r, double lc) {
  rv_fe_where w;
  rv_error e = {RV_OK, ""};
  unsigned line = 0;
  int col = 0;
  if (rv_fe_check_at(r->fe, lc, &w, &e) == RV_OK) return;
  switch (w.field) {
    case RV_FE_F: case RV_FE_ZETA: case RV_FE_MASS:
      line = r->labline[w.field - RV_FE_F], col = w.mode + 2;
      break;
    case RV_FE_SHAPE: line = r->labline[3], col = w.mode + 2; break;
    case RV_FE_POS: line = r->sampline[w.sample], col = 1; break;
    case RV_FE_VAL: line = r->sampline[w.sample], col = w.mode + 2; break;
    default: break;
  }
  const char *msg = strncmp(e.msg, "carbody: ", 9) == 0 ? e.msg + 9 : e.msg;
  fail(r, line, col, "%s", msg);
}

void rvl_fefile_read(lua_State *L, const char *fn, int idx, double lc, rv_fe *fe) {
  reader r;
  size_t plen;
  int top = lua_gettop(L);
  memset(&r, 0, sizeof r);
  r.L = L, r.fn = fn, r.fd = -1, r.fe = fe;
  r.path = lua_tolstring(L, idx, &plen);
  if (strlen(r.path) != plen)
    luaL_error(L, "%s: parameter 'carbody': expected a carbody file's name without NUL bytes "
               "(\\0), got %s", fn, rvl_describe(L, idx));
  memset(fe, 0, sizeof *fe);
  char *buf = lua_newuserdatauv(L, RVL_FEFILE_BYTES + 1, 0);
  size_t len = slurp(&r, buf);
  parse(&r, buf, len);
  check(&r, lc);
  lua_settop(L, top);
}

/* core._notregular(path) -> nil, or why a file a stranger names may not be
** read from it (vehicle.load: a FIFO would keep it waiting) */
static int l_notregular(lua_State *L) {
  struct stat st;
  const char *path = luaL_checkstring(L, 1), *why;
  if (stat(path, &st) != 0) return 0;         /* io.open says why */
  why = rvl_notregular(&st);
  if (why == NULL) return 0;
  lua_pushstring(L, why);
  return 1;
}

void rvl_fefile_register(lua_State *L, int module, int limits) {
  module = lua_absindex(L, module);
  limits = lua_absindex(L, limits);
  lua_pushcfunction(L, l_notregular);
  lua_setfield(L, module, "_notregular");
  lua_pushinteger(L, RVL_FEFILE_BYTES); lua_setfield(L, limits, "fefile_bytes");
  lua_pushinteger(L, RVL_FEFILE_LINE);  lua_setfield(L, limits, "fefile_line");
  lua_pushinteger(L, RV_NBEND_MAX);     lua_setfield(L, limits, "fe_modes");
  lua_pushinteger(L, RV_FE_MAXS);       lua_setfield(L, limits, "fe_samples");
}
