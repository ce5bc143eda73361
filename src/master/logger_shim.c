/* The master's FMI 2.0 logger. fmi2CallbackLogger is C-variadic, which Rust
 * cannot define on stable; this shim formats the message with vsnprintf (a
 * stack buffer, or a heap buffer for long messages) and passes the finished
 * text to the Rust sink named in the component environment. No global state:
 * the environment pointer the master gives each instance carries the sink. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*wheelroad_log_sink)(void *user, const char *instance, int status,
                                   const char *category, const char *message);

/* Layout shared with src/master/logger.rs (#[repr(C)] LogEnv). */
struct wheelroad_log_env {
    wheelroad_log_sink sink;
    void *user;
};

void wheelroad_fmi2_logger(void *env, const char *instance, int status,
                           const char *category, const char *message, ...) {
    struct wheelroad_log_env *e = (struct wheelroad_log_env *)env;
    char stack[1024];
    char *buf = stack;
    va_list ap;
    int n;
    if (!e || !e->sink) return;
    if (!message) { e->sink(e->user, instance, status, category, "(null message)"); return; }
    va_start(ap, message);
    n = vsnprintf(stack, sizeof stack, message, ap);
    va_end(ap);
    if (n < 0) { e->sink(e->user, instance, status, category, message); return; }
    if ((size_t)n >= sizeof stack) {
        buf = (char *)malloc((size_t)n + 1);
        if (!buf) { e->sink(e->user, instance, status, category, stack); return; }
        va_start(ap, message);
        vsnprintf(buf, (size_t)n + 1, message, ap);
        va_end(ap);
    }
    e->sink(e->user, instance, status, category, buf);
    if (buf != stack) free(buf);
}
