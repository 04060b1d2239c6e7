/*
** rvr_repl.h -- the read-eval-print loop.
** On a terminal it reads with GNU readline (editing, completion, history
** kept in a file); otherwise it reads plain lines, still printing prompts
** (railvib -i with a pipe).  Expressions print their values; incomplete
** statements continue on the second prompt; Ctrl-C at the prompt drops
** the line, Ctrl-C while code runs interrupts it; Ctrl-D ends the loop.
** Prompts are "> " and ">> ", or the strings _PROMPT and _PROMPT2.
*/
#ifndef RVR_REPL_H
#define RVR_REPL_H

#include <lua.h>

/* Run the loop until end of input; errors are reported and the loop goes
** on.  Leaves the stack empty. */
void rvr_repl(lua_State *L);

#endif
