/*
** rvr_history.h -- the REPL's persistent history (GNU readline's list plus
** a file).  One entry per statement: a statement typed on several lines is
** one entry, its lines joined with newlines as Lua read them.  Each entry
** is appended to the file as its statement completes, so a crash or
** os.exit loses nothing; the file keeps the newest RVR_HISTORY_MAX entries.
** Sessions may share the file (it is locked while written), and a file that
** is a symbolic link is written through it.
*/
#ifndef RVR_HISTORY_H
#define RVR_HISTORY_H

#define RVR_HISTORY_MAX 1000

/* Find the file (rvr_path_history), create it with its folders, trim it
** (converting a file of the old one-line-per-entry format) and read it into
** readline's list.  Problems are reported once on stderr and leave the
** history in memory only. */
void rvr_history_open(void);

/* Add a statement entered at the prompt (it may hold newlines): not empty,
** not all blanks, and not the same as the entry before it. */
void rvr_history_add(const char *statement);

/* Trim the file and forget its name. */
void rvr_history_close(void);

#endif
