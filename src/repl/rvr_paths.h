/*
** rvr_paths.h -- where the program finds its Lua library, its init file and
** its history file.  Pure C, no Lua: each function returns a string from
** malloc (the caller frees it) or NULL when there is no such place.
*/
#ifndef RVR_PATHS_H
#define RVR_PATHS_H

/* The folder holding railvib/init.lua: $RAILVIB_LUADIR if set and not
** empty; else the build tree's lua/ when <dir of the executable>/../lua/
** railvib/init.lua exists (a program run from its build tree, uninstalled);
** else the installed folder RV_LUADIR; else <dir of the executable>/../
** share/railvib/lua if it holds the library (an installed tree moved, or
** installed with DESTDIR); else RV_LUADIR all the same. */
char *rvr_path_luadir(void);

/* The history file: $RAILVIB_HISTORY, else $XDG_STATE_HOME/railvib/history,
** else ~/.local/state/railvib/history; NULL if none can be named or
** RAILVIB_HISTORY is set but empty (history off). */
char *rvr_path_history(void);

/* The init file: $RAILVIB_INIT, else $XDG_CONFIG_HOME/railvib/init.lua,
** else ~/.config/railvib/init.lua.  *explicit is set to 1 when the name
** came from RAILVIB_INIT (a missing file is then an error, not a default
** that the user simply has not written).  NULL if RAILVIB_INIT is empty. */
char *rvr_path_init(int *explicit);

/* Create the folders leading to the file path (mode 0700, like mkdir -p);
** 0 on success, -1 with errno set. */
int rvr_path_mkparents(const char *path);

#endif
