/* report: the JSON summary of a run that --report writes, for graders:
 * status, exit code, the located error, every output file, steps, peak
 * memory and time. Written to a temporary file and renamed into place. */
#include "cli.h"

#include "codec/png_io.h"
#include "diag.h"
#include "json.h"

static const char *status_name(int rc)
{
    switch (rc) {
    case EXIT_OK: return "ok";
    case EXIT_USAGE: return "usage_error";
    case EXIT_SYNTAX: return "syntax_error";
    case EXIT_IO: return "io_error";
    default: return "runtime_error";
    }
}

static void write_error(FILE *f, const ErrorInfo *e)
{
    fputs("{\"message\": ", f);
    json_write_str(f, e->msg);
    if (e->src && e->loc.first_line > 0) {
        fputs(", \"file\": ", f);
        json_write_str(f, e->src->name);
        fprintf(f, ", \"line\": %d, \"column\": %d", e->loc.first_line, e->loc.first_column);
    }
    fputs("}", f);
}

/* The report: what a grader needs without parsing the script's output. */
void cli_write_report(const Options *o, Interp *I, int rc, double seconds)
{
    char *tmp;
    RsCtx ctx;
    rs_ctx_init(&ctx);
    FILE *f = rs_atomic_open(&ctx, o->report, &tmp);
    if (!f) {
        diag_plain(stderr, "%s", ctx.err);
        return;
    }
    fputs("{\"script\": ", f);
    json_write_str(f, o->script ? o->script : "<-e>");
    fprintf(f, ", \"status\": \"%s\", \"exit_code\": %d, \"error\": ", status_name(rc), rc);
    if (rc && I && I->err.msg[0])
        write_error(f, &I->err);
    else
        fputs("null", f);
    fputs(", \"outputs\": [", f);
    for (int i = 0; I && i < I->noutputs; i++) {
        fputs(i ? ", " : "", f);
        json_write_str(f, I->outputs[i]);
    }
    fprintf(f, "], \"steps\": %llu, \"peak_memory_bytes\": %zu, \"seconds\": %.3f}\n",
            I ? (unsigned long long)I->steps : 0ull, I ? I->mem_peak : 0, seconds);
    rs_atomic_close(&ctx, f, tmp, o->report, true);
}
