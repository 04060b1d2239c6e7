/*
** rvl_fefile.h -- a carbody file: the flexible modes a user exports from a
** finite-element program, read into the rv_fe that vehicle{carbody =
** {modes = ...}} gives (vehicle{carbody = "body.csv"}; help "carbody").
**
** The file is text, cells separated by ',' (spaces around a cell are
** dropped), one column a mode after the first, the rows labelled in it:
**   f,8.9,22.1          each mode's frequency, Hz
**   zeta,0.02,0.015     its damping ratio
**   mass,17000,35000    its modal mass, kg
**   x,bending,second    the modes' names (any text; not kept)
**   0,1,1               then the samples: x in m from 0 to lc, ascending,
**   ...                 and each mode's shape X(x) there
** in that order; blank lines and lines starting with '#' are skipped, a
** UTF-8 byte order mark and lines ended by "\r\n" are taken.  A number is
** decimal ([+-]digits[.digits][e[+-]digits]): no hexadecimal, nan, inf or
** anything after it.  1 ... RV_NBEND_MAX modes, 4 ... RV_FE_MAXS samples,
** every row as many cells as the f row; the file at most RVL_FEFILE_BYTES,
** a line RVL_FEFILE_LINE, no control bytes (a binary file is refused); a
** regular file only (a pipe or a device could keep the load waiting).
** The modes are checked by rv_fe_check_at against the carbody's length.
** It is read once: the vehicle keeps the modes, not the path.  Errors name
** fn, the file, the line, the column and mode, and what is allowed.
*/
#ifndef RVL_FEFILE_H
#define RVL_FEFILE_H

#include <lua.h>
#include "railvib.h"

#define RVL_FEFILE_BYTES (1 << 20)   /* a file: 4 modes of 64 samples take 10 kB */
#define RVL_FEFILE_LINE 4096         /* a line, a comment's too */

/* Read the carbody file named by the string at idx into *fe, checked for a
** carbody of length lc, or raise "fn: carbody file 'path' line 7, column 3
** (mode 2): ...". */
void rvl_fefile_read(lua_State *L, const char *fn, int idx, double lc, rv_fe *fe);

/* Why a file of this status may not be read as one a stranger hands us (a
** folder; a device, pipe or socket, which could keep the read waiting), or
** NULL for a regular file: the carbody file's rule and vehicle.load's. */
struct stat;
const char *rvl_notregular(const struct stat *st);

/* Put the limits into the table at limits (core.limits): fefile_bytes,
** fefile_line, fe_modes (RV_NBEND_MAX) and fe_samples (RV_FE_MAXS); and
** core._notregular(path) into the module table at module. */
void rvl_fefile_register(lua_State *L, int module, int limits);

#endif
