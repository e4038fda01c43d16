/* The FMI 2.0 logger callback the master hands to every FMU instance.
 *
 * fmi2CallbackLogger is C-variadic (a printf format and its arguments), which stable Rust can
 * declare but not define. This shim formats the message with vsnprintf into a fixed buffer
 * (truncated to COSIM_LOG_MAX - 1 bytes) and passes it to the Rust sink whose address is the
 * first field of the environment the master registered for the instance. Every pointer may be
 * NULL; the status is passed on as the int the FMU gave, whatever its value. */
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#define COSIM_LOG_MAX 4096

typedef void (*cosim_log_sink)(void *env, const char *instance, int status, const char *category,
                                 const char *message, size_t full_length);

/* The environment's layout as far as C needs it: the sink first (Rust's #[repr(C)] LogEnv). */
typedef struct {
  cosim_log_sink sink;
} cosim_log_env;

void cosim_fmi2_logger(void *env, const char *instance, int status, const char *category,
                         const char *format, ...) {
  cosim_log_env *e = (cosim_log_env *)env;
  if (e == NULL || e->sink == NULL) return;
  char buffer[COSIM_LOG_MAX];
  const char *message = "(the FMU logged a NULL message format)";
  size_t length = 0;
  if (format != NULL) {
    va_list args;
    va_start(args, format);
    int n = vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    if (n < 0) {
      message = "(the FMU logged a message that could not be formatted)";
    } else {
      message = buffer;
      length = (size_t)n;
    }
  }
  if (message != buffer) {
    length = 0;
    while (message[length] != '\0') length++;
  }
  e->sink(env, instance, status, category, message, length);
}
