#ifndef GFX_JSON_H
#define GFX_JSON_H
/*
 * json: writing JSON text for reports and grading results. Whatever bytes a
 * string holds (a file name, an error message quoting the script, a
 * student's printed output), what is written is valid JSON: control
 * characters are escaped and each byte that is not part of well-formed
 * UTF-8 becomes U+FFFD, so a report can always be parsed.
 */
#include <stddef.h>
#include <stdio.h>

/* Write s (NUL-terminated) as a JSON string, quotes included. */
void json_write_str(FILE *f, const char *s);

/* Write the n bytes at s (NULs allowed) as a JSON string. */
void json_write_strn(FILE *f, const char *s, size_t n);

/* Length of the well-formed UTF-8 sequence at s (at most n bytes), or 0
 * when the byte at s does not start one (overlong forms, surrogates and
 * code points past U+10FFFF are not well formed). */
size_t json_utf8_len(const unsigned char *s, size_t n);

#endif
