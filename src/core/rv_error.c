/*
** rv_error.c -- recording errors for the caller.
*/
#include <stdarg.h>
#include <stdio.h>
#include "rv_error.h"

rv_status rv_seterr(rv_error *e, rv_status code, const char *fmt, ...) {
  if (e != NULL) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
    e->code = code;
  }
  return code;
}

const char *rv_strstatus(rv_status code) {
  switch (code) {
    case RV_OK: return "ok";
    case RV_EINVAL: return "invalid value";
    case RV_ENAME: return "unknown name";
    case RV_ENOMEM: return "out of memory";
    case RV_ENUMERIC: return "numerical failure";
    case RV_ECANCEL: return "cancelled";
  }
  return "unknown status";
}
