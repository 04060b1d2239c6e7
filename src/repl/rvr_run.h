/*
** rvr_run.h -- running Lua code for the host: protected calls with a
** traceback, Ctrl-C turned into the Lua error "interrupted!", and the
** reporting of errors.
*/
#ifndef RVR_RUN_H
#define RVR_RUN_H

#include <lua.h>

/* The program's name for messages ("railvib"); NULL inside the REPL,
** where messages carry no prefix. */
extern const char *rvr_progname;

/* Print "progname: msg" (or just msg when pname is NULL) to stderr. */
void rvr_message(const char *pname, const char *msg);

/* If status is not LUA_OK, print the error message on the top of the stack
** (with rvr_progname) and pop it.  Returns status. */
int rvr_report(lua_State *L, int status);

/* Call the function below its narg arguments like lua_pcall, with a
** traceback added to string errors, and with Ctrl-C interrupting it: the
** SIGINT handler sets rvl_interrupted and a hook that raises
** "interrupted!" in Lua code; long C loops of the binding watch the flag.
** SIGINT is back to its default when this returns. */
int rvr_docall(lua_State *L, int narg, int nres);

/* Set the handler of sig with sigaction: the given sa_flags, no signals
** blocked while it runs. */
void rvr_sethandler(int sig, void (*handler)(int), int flags);

/* Nonzero if a Ctrl-C arrived during the last rvr_docall (the terminal
** has then echoed "^C" where the cursor was). */
int rvr_sigint_seen(void);

#endif
