/*
** rvr_history.h -- the REPL's persistent history (GNU readline's list plus
** a file).  Each line is appended to the file as it is entered, so a crash
** or os.exit loses nothing; the file is bounded to RVR_HISTORY_MAX lines.
*/
#ifndef RVR_HISTORY_H
#define RVR_HISTORY_H

#define RVR_HISTORY_MAX 1000

/* Find the file (rvr_path_history), create it with its folders, read it
** into readline's list and trim it.  Problems are reported once on stderr
** and leave the history in memory only. */
void rvr_history_open(void);

/* Add a line entered at the prompt: not empty, not all blanks, and not the
** same as the entry before it. */
void rvr_history_add(const char *line);

/* Trim the file and forget its name. */
void rvr_history_close(void);

#endif
