/* The FMI 2.0 logger is printf-like and variadic:
 *   void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
 *               fmi2String category, fmi2String message, ...);
 * Stable Rust cannot define such a function, so this shim formats the message with vsnprintf and passes the
 * finished string to the Rust sink stored as the first field of the environment (see src/fmi2/logger.rs).
 * Keeping the sink in the environment, not as an extern symbol, avoids any link-order dependency. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*cosim_sink)(void *env, const char *instance, int status, const char *category,
                           const char *message);

struct cosim_log_env {
    cosim_sink sink;
};

void cosim_fmi2_logger(void *env, const char *instance, int status, const char *category,
                       const char *format, ...) {
    char small[1024];
    va_list args;
    va_list again;
    int needed;
    char *big;
    struct cosim_log_env *e = (struct cosim_log_env *)env;

    if (e == NULL || e->sink == NULL) {
        return;
    }
    if (format == NULL) {
        e->sink(env, instance, status, category, "");
        return;
    }
    va_start(args, format);
    va_copy(again, args);
    needed = vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (needed < 0) {
        /* An encoding error: pass the unformatted text rather than nothing. */
        e->sink(env, instance, status, category, format);
    } else if ((size_t)needed < sizeof small) {
        e->sink(env, instance, status, category, small);
    } else {
        big = (char *)malloc((size_t)needed + 1);
        if (big != NULL) {
            vsnprintf(big, (size_t)needed + 1, format, again);
            e->sink(env, instance, status, category, big);
            free(big);
        } else {
            e->sink(env, instance, status, category, small); /* truncated but still useful */
        }
    }
    va_end(again);
}
