#define _GNU_SOURCE /* sigabbrev_np */
/* cc_report: the JSON report of a C program's run, in the format of
 * gfxlab --report (docs/turboc.md lists the fields), written to a temporary
 * file beside the target and renamed into place. */
#include "gfxcc.h"

#include "core/json.h"
#include "core/sha256.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef GFXCC_VERSION
#define GFXCC_VERSION "0"
#endif

/* {====== JSON strings (invalid UTF-8 becomes U+FFFD) ======} */

static void json_str(FILE *f, const char *s)
{
    if (s)
        json_write_str(f, s);
    else
        fputs("null", f);
}

/* {====== Output files ======} */

static const char *kind_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    static const char *const kinds[] = {"png", "gif", "txt", "html", "jpg", "jpeg", "bmp",
                                        "svg", "csv", "json", NULL};
    for (int i = 0; dot && kinds[i]; i++)
        if (strcasecmp(dot + 1, kinds[i]) == 0)
            return kinds[i];
    return "file";
}

/* Width and height of a PNG or GIF, and a GIF's frame count. */
static void image_info(const char *path, const char *kind, int *w, int *h, int *frames)
{
    *w = *h = *frames = -1;
    FILE *f = fopen(path, "rb");
    if (!f)
        return;
    unsigned char b[24];
    size_t n = fread(b, 1, sizeof b, f);
    if (strcmp(kind, "png") == 0 && n >= 24 && memcmp(b + 12, "IHDR", 4) == 0) {
        *w = (int)((unsigned)b[16] << 24 | (unsigned)b[17] << 16 | (unsigned)b[18] << 8 | b[19]);
        *h = (int)((unsigned)b[20] << 24 | (unsigned)b[21] << 16 | (unsigned)b[22] << 8 | b[23]);
    } else if (strcmp(kind, "gif") == 0 && n >= 13 && memcmp(b, "GIF8", 4) == 0) {
        *w = b[6] | b[7] << 8;
        *h = b[8] | b[9] << 8;
        *frames = 0;
        long pos = 13 + ((b[10] & 0x80) ? 3L << ((b[10] & 7) + 1) : 0);
        int c;
        while (fseek(f, pos, SEEK_SET) == 0 && (c = fgetc(f)) != EOF && c != 0x3B) {
            if (c == 0x2C) { /* image descriptor, optional local table, LZW data */
                unsigned char d[9];
                if (fread(d, 1, 9, f) != 9)
                    break;
                if (d[8] & 0x80)
                    fseek(f, 3L << ((d[8] & 7) + 1), SEEK_CUR);
                fgetc(f);
                (*frames)++;
            } else if (c == 0x21)
                fgetc(f);
            else
                break;
            int len;
            while ((len = fgetc(f)) > 0)
                fseek(f, len, SEEK_CUR);
            pos = ftell(f);
        }
    }
    fclose(f);
}

static void write_output(FILE *f, const char *out_dir, const CcOutput *o)
{
    char path[4400], hex[65] = "";
    snprintf(path, sizeof path, "%s/%s", out_dir, o->path);
    struct stat sb;
    long long bytes = stat(path, &sb) == 0 ? (long long)sb.st_size : 0;
    const char *kind = kind_of(o->path);
    int w, h, frames;
    image_info(path, kind, &w, &h, &frames);
    if (rs_sha256_file(path, hex) != 0)
        hex[0] = 0;
    fputs("{\"path\": ", f);
    json_str(f, o->path);
    fprintf(f, ", \"kind\": \"%s\", \"bytes\": %lld", kind, bytes);
    if (w >= 0)
        fprintf(f, ", \"width\": %d, \"height\": %d", w, h);
    if (frames >= 0)
        fprintf(f, ", \"frames\": %d", frames);
    fprintf(f, ", \"sha256\": \"%s\", \"implicit\": %s}", hex, o->implicit ? "true" : "false");
}

/* {====== The report ======} */

static void write_error(FILE *f, const CcResult *r)
{
    if (!r->error.message[0]) {
        fputs("null", f);
        return;
    }
    fputs("{\"message\": ", f);
    json_str(f, r->error.message);
    if (r->error.file[0] && r->error.line > 0) {
        fputs(", \"file\": ", f);
        json_str(f, r->error.file);
        fprintf(f, ", \"line\": %d, \"column\": %d", r->error.line, r->error.column);
    }
    fputs("}", f);
}

static void write_limits(FILE *f, const CcLimits *l)
{
    fprintf(f, "{\"cpu_seconds\": %g, \"wall_seconds\": %g, \"steps\": %lld, "
               "\"memory_bytes\": %lld, \"depth\": %lld, \"max_side\": %lld, "
               "\"max_pixel_bytes\": %lld, \"stdout_bytes\": %lld, \"output_files\": %lld, "
               "\"output_bytes\": %lld, \"frames\": %lld, \"virtual_seconds\": %g}",
            l->cpu_seconds, l->wall_seconds, l->steps, l->memory_bytes, l->depth, l->max_side,
            l->max_pixel_bytes, l->stdout_bytes, l->output_files, l->output_bytes, l->frames,
            l->virtual_seconds);
}

static void write_body(FILE *f, const CcOptions *o, const char *out_dir, const CcResult *r)
{
    fprintf(f, "{\"gfxlab\": \"%s\", \"script\": ", GFXCC_VERSION);
    json_str(f, o->source);
    fprintf(f, ", \"language\": \"%s\", \"sandboxed\": %s, \"isolation\": \"%s\"",
            cc_is_cxx(o) ? "c++" : "c", r->sandboxed ? "true" : "false",
            r->isolation ? r->isolation : "none");
    fprintf(f, ", \"status\": \"%s\", \"exit_code\": %d, \"program_exit_code\": ",
            r->status ? r->status : "runtime_error", r->exit_code);
    if (r->program_status >= 0)
        fprintf(f, "%d", r->program_status);
    else
        fputs("null", f);
    fputs(", \"error\": ", f);
    write_error(f, r);
    fputs(", \"limit\": ", f);
    if (r->limit_name[0]) {
        fputs("{\"name\": ", f);
        json_str(f, r->limit_name);
        fprintf(f, ", \"value\": %.17g}", r->limit_value);
    } else
        fputs("null", f);
    if (r->signal > 0) {
        fprintf(f, ", \"signal\": {\"number\": %d, \"name\": \"SIG%s\"}", r->signal,
                sigabbrev_np(r->signal) ? sigabbrev_np(r->signal) : "UNKNOWN");
    } else
        fputs(", \"signal\": null", f);
    fputs(", \"limits\": ", f);
    write_limits(f, &o->lim);
    fputs(", \"outputs\": [", f);
    for (int i = 0; i < r->noutputs; i++) {
        fputs(i ? ", " : "", f);
        write_output(f, out_dir, &r->outputs[i]);
    }
    char hex[65];
    rs_sha256_hex(r->out_text ? r->out_text : "", r->out_kept, hex);
    fprintf(f, "], \"stdout\": {\"bytes\": %lld, \"kept\": %zu, \"truncated\": %s, \"sha256\": "
               "\"%s\", \"text\": ",
            r->out_total, r->out_kept, r->out_total > (long long)r->out_kept ? "true" : "false",
            hex);
    json_write_strn(f, r->out_text ? r->out_text : "", r->out_kept);
    fprintf(f, "}, \"steps\": 0, \"peak_memory_bytes\": %lld, \"cpu_seconds\": %.3f, "
               "\"seconds\": %.3f}\n",
            r->peak_memory, r->cpu_seconds, r->seconds);
}

int cc_write_report(const CcOptions *o, const char *out_dir, const CcResult *r)
{
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp%ld", o->report, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        cc_warn("cannot write the report '%s': %s", o->report, strerror(errno));
        return -1;
    }
    write_body(f, o, out_dir ? out_dir : ".", r);
    if (fclose(f) != 0 || rename(tmp, o->report) != 0) {
        cc_warn("cannot write the report '%s': %s", o->report, strerror(errno));
        unlink(tmp);
        return -1;
    }
    return 0;
}
