/* Context: per-thread error message, warnings and progress callback. */
#include "../core.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

qtm_context *qtm_context_new(void)
{
    return calloc(1, sizeof(qtm_context));
}

void qtm_context_free(qtm_context *ctx)
{
    free(ctx);
}

const char *qtm_context_message(const qtm_context *ctx)
{
    return ctx ? ctx->msg : "";
}

const char *qtm_context_warnings(const qtm_context *ctx)
{
    return ctx ? ctx->warn : "";
}

void qtm_context_set_progress(qtm_context *ctx, qtm_progress_fn fn, void *user)
{
    if (!ctx)
        return;
    ctx->progress = fn;
    ctx->progress_user = user;
}

qtm_status qtm__fail(qtm_context *ctx, qtm_status st, const char *fmt, ...)
{
    if (ctx) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(ctx->msg, sizeof ctx->msg, fmt, ap);
        va_end(ap);
    }
    return st;
}

qtm_status qtm__fail_vertex_limit(qtm_context *ctx, const char *fmt, ...)
{
    if (ctx) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(ctx->msg, sizeof ctx->msg, fmt, ap);
        va_end(ap);
        ctx->vertex_limit_hit = 1;
    }
    return QTM_ERR_LIMIT;
}

void qtm__warn(qtm_context *ctx, const char *fmt, ...)
{
    if (!ctx)
        return;
    size_t used = strlen(ctx->warn);
    if (used + 2 >= sizeof ctx->warn)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ctx->warn + used, sizeof ctx->warn - used - 1, fmt, ap);
    va_end(ap);
    used = strlen(ctx->warn);
    ctx->warn[used] = '\n';
    ctx->warn[used + 1] = '\0';
}

int qtm__progress(qtm_context *ctx, const char *stage, double fraction)
{
    if (ctx && ctx->progress)
        return ctx->progress(ctx->progress_user, stage, fraction);
    return 0;
}
