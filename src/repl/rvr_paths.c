/*
** rvr_paths.c -- the program's places in the file system (see rvr_paths.h).
** XDG base directories: a relative XDG_* value is invalid by the spec and
** is ignored, falling back to the default under $HOME.
*/
#include <errno.h>
#include <limits.h>
#include <pwd.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "rvr_paths.h"

#ifndef RV_LUADIR
#define RV_LUADIR "/usr/local/share/railvib/lua"
#endif

/* A string from malloc built like printf; NULL if out of memory. */
static char *xprintf(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  if (n < 0) return NULL;
  char *s = malloc((size_t)n + 1);
  if (s == NULL) return NULL;
  va_start(ap, fmt);
  vsnprintf(s, (size_t)n + 1, fmt, ap);
  va_end(ap);
  return s;
}

static const char *getenv_nonempty(const char *name) {
  const char *v = getenv(name);
  return (v != NULL && v[0] != '\0') ? v : NULL;
}

static const char *home_dir(void) {
  const char *h = getenv_nonempty("HOME");
  if (h == NULL) {
    const struct passwd *pw = getpwuid(getuid());
    if (pw != NULL && pw->pw_dir != NULL && pw->pw_dir[0] != '\0')
      h = pw->pw_dir;
  }
  return h;
}

/* $XDG_var/railvib/file, else ~/dflt/railvib/file. */
static char *xdg_file(const char *var, const char *dflt, const char *file) {
  const char *x = getenv_nonempty(var);
  if (x != NULL && x[0] == '/')
    return xprintf("%s/railvib/%s", x, file);
  const char *h = home_dir();
  return h ? xprintf("%s/%s/railvib/%s", h, dflt, file) : NULL;
}

/* Cut the last component off path (in place); 0 if there is none. */
static int cut_last(char *path) {
  char *slash = strrchr(path, '/');
  if (slash == NULL) return 0;
  *(slash == path ? slash + 1 : slash) = '\0';
  return 1;
}

/* dir, if dir/railvib/init.lua can be read; else NULL (dir is freed). */
static char *if_library(char *dir) {
  char *probe = dir ? xprintf("%s/railvib/init.lua", dir) : NULL;
  int found = probe != NULL && access(probe, R_OK) == 0;
  free(probe);
  if (found) return dir;
  free(dir);
  return NULL;
}

char *rvr_path_luadir(void) {
  const char *env = getenv_nonempty("RAILVIB_LUADIR");
  if (env != NULL) return xprintf("%s", env);
  char exe[PATH_MAX], *dir;
  char *tree = NULL;              /* the folder above the executable's */
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    if (cut_last(exe) && cut_last(exe)) tree = exe;
  }
  const char *sep = (tree && strcmp(tree, "/") != 0) ? "/" : "";
  /* build/railvib beside lua/: the program run from its build tree */
  if (tree && (dir = if_library(xprintf("%s%slua", tree, sep))) != NULL)
    return dir;
  if ((dir = if_library(xprintf("%s", RV_LUADIR))) != NULL)
    return dir;
  /* PREFIX/bin/railvib beside PREFIX/share: an installed tree moved */
  if (tree && (dir = if_library(xprintf("%s%sshare/railvib/lua", tree, sep))) != NULL)
    return dir;
  return xprintf("%s", RV_LUADIR);
}

char *rvr_path_history(void) {
  const char *env = getenv("RAILVIB_HISTORY");
  if (env != NULL) return env[0] ? xprintf("%s", env) : NULL;
  return xdg_file("XDG_STATE_HOME", ".local/state", "history");
}

char *rvr_path_init(int *explicit) {
  const char *env = getenv("RAILVIB_INIT");
  *explicit = env != NULL;
  if (env != NULL) return env[0] ? xprintf("%s", env) : NULL;
  return xdg_file("XDG_CONFIG_HOME", ".config", "init.lua");
}

int rvr_path_mkparents(const char *path) {
  char *p = xprintf("%s", path);
  if (p == NULL) { errno = ENOMEM; return -1; }
  int r = 0;
  /* create every prefix ending before a '/', skipping the root */
  for (char *s = strchr(p + 1, '/'); s != NULL; s = strchr(s + 1, '/')) {
    *s = '\0';
    if (mkdir(p, 0700) != 0 && errno != EEXIST) { r = -1; break; }
    *s = '/';
  }
  if (r != 0) { int e = errno; free(p); errno = e; return -1; }
  free(p);
  return 0;
}
