/* The importer's fmi2CallbackLogger. FMI 2.0 declares the logger C-variadic (a printf-style
 * format and its arguments); stable Rust cannot define variadic functions, so this shim formats
 * the message and hands it to Rust as one string. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void *fmi2ComponentEnvironment;

/* implemented in Rust (src/fmu.rs) */
extern void gait_fmi2_log_message(fmi2ComponentEnvironment env, const char *instance, int status,
                                  const char *category, const char *message);

void gait_fmi2_logger(fmi2ComponentEnvironment env, const char *instance, int status,
                      const char *category, const char *format, ...) {
    char stack[1024];
    va_list args;
    va_start(args, format);
    int n = vsnprintf(stack, sizeof stack, format ? format : "", args);
    va_end(args);
    if (n < 0) {
        gait_fmi2_log_message(env, instance, status, category, "(unformattable log message)");
        return;
    }
    if ((size_t)n < sizeof stack) {
        gait_fmi2_log_message(env, instance, status, category, stack);
        return;
    }
    char *heap = malloc((size_t)n + 1);
    if (!heap) {
        gait_fmi2_log_message(env, instance, status, category, stack);
        return;
    }
    va_start(args, format);
    vsnprintf(heap, (size_t)n + 1, format, args);
    va_end(args);
    gait_fmi2_log_message(env, instance, status, category, heap);
    free(heap);
}
