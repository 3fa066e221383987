/* gr_probe: the values a finished run computed, for a spec's computes()
 * tests. `gfxlab --probe EXPR --probe-out FILE` evaluates each EXPR in the
 * script's globals after it ran (under the same limits) and writes their
 * values as JSON to FILE — outside the output folder, where the sandboxed
 * script cannot write. */
#include "grade.h"

#include "codec/png_io.h"
#include "gr_json.h"
#include "interp.h"
#include "core/json.h"
#include "resolve.h"

#include <stdlib.h>
#include <string.h>

void gr_value_json(Interp *I, FILE *f, Value v, int depth)
{
    if (depth > 32) {
        fputs("null", f);
        return;
    }
    switch (v.type) {
    case VAL_NIL:
    case VAL_UNDEF: fputs("null", f); return;
    case VAL_BOOL: fputs(v.as.b ? "true" : "false", f); return;
    case VAL_NUM: gj_write_num(f, v.as.num, true); return;
    case VAL_COLOR: {
        Color c = v.as.color;
        if (c.a == 255)
            fprintf(f, "\"#%02x%02x%02x\"", c.r, c.g, c.b);
        else
            fprintf(f, "\"#%02x%02x%02x%02x\"", c.r, c.g, c.b, c.a);
        return;
    }
    default: break;
    }
    Obj *o = v.as.obj;
    if (o->type == OBJ_STR) {
        json_write_strn(f, AS_STR(v)->chars, AS_STR(v)->len);
    } else if (o->type == OBJ_LIST || o->type == OBJ_TUPLE) {
        int n = o->type == OBJ_LIST ? AS_LIST(v)->len : ((ObjTuple *)o)->len;
        const Value *items = o->type == OBJ_LIST ? AS_LIST(v)->items : ((ObjTuple *)o)->items;
        fputc('[', f);
        for (int i = 0; i < n; i++) {
            fputs(i ? ", " : "", f);
            gr_value_json(I, f, items[i], depth + 1);
        }
        fputc(']', f);
    } else if (o->type == OBJ_XFORM) {
        const ObjXform *x = (const ObjXform *)o;
        int d = x->dim + 1;
        fputc('[', f);
        for (int r = 0; r < d; r++) {
            fputs(r ? ", [" : "[", f);
            for (int c = 0; c < d; c++) {
                fputs(c ? ", " : "", f);
                gj_write_num(f, x->m[r * d + c], true);
            }
            fputc(']', f);
        }
        fputc(']', f);
    } else {
        StrBuf b;
        sb_init(&b);
        val_format_brief(I, &b, v, 200); /* a function, an image, ...: short */
        json_write_strn(f, b.s ? b.s : "", b.len);
        sb_free(&b);
    }
}

/* Evaluate one expression; its value is left in the global __gfx_probe. */
static int probe_one(Interp *I, const char *expr, Value *out)
{
    static const char prefix[] = "let __gfx_probe = (";
    size_t n = strlen(expr);
    char *code = malloc(sizeof prefix + n + 3);
    if (!code)
        return 70;
    memcpy(code, prefix, sizeof prefix - 1);
    memcpy(code + sizeof prefix - 1, expr, n);
    memcpy(code + sizeof prefix - 1 + n, ")\n", 3);
    int rc = interp_run(I, "<probe>", code, strlen(code), false);
    free(code);
    if (rc == 0)
        *out = I->globals[rv_global(I, "__gfx_probe")].value;
    return rc;
}

int gr_probe_write(Interp *I, const char *const *exprs, int n, const char *path)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    char *tmp;
    FILE *f = rs_atomic_open(&ctx, path, &tmp);
    if (!f)
        return -1;
    fputs("{\"results\": [", f);
    for (int i = 0; i < n; i++) {
        Value v;
        int rc = probe_one(I, exprs[i], &v);
        fputs(i ? ", {\"expr\": " : "{\"expr\": ", f);
        json_write_str(f, exprs[i]);
        if (rc == 0) {
            fputs(", \"value\": ", f);
            gr_value_json(I, f, v, 0);
        } else {
            fputs(", \"error\": ", f);
            json_write_str(f, I->err.msg);
        }
        fputc('}', f);
    }
    fputs("]}\n", f);
    return rs_atomic_close(&ctx, f, tmp, path, true) == RS_OK ? 0 : -1;
}
