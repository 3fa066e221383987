#ifndef GFX_SHA256_H
#define GFX_SHA256_H
/*
 * sha256: the SHA-256 digest (FIPS 180-4), for the fingerprints that
 * reports and grading results give of every output file and of printed
 * output. Incremental: init, feed any number of pieces, finish.
 */
#include <stddef.h>
#include <stdint.h>

typedef struct RsSha256 {
    uint32_t h[8];     /* chaining state */
    uint64_t bytes;    /* message length so far */
    uint8_t buf[64];   /* the partial block */
    size_t nbuf;       /* bytes in buf */
} RsSha256;

void rs_sha256_init(RsSha256 *s);
void rs_sha256_update(RsSha256 *s, const void *data, size_t n);
/* The 32-byte digest; s must be initialised again before reuse. */
void rs_sha256_final(RsSha256 *s, uint8_t out[32]);

/* The digest of n bytes as 64 lowercase hex digits and a NUL. */
void rs_sha256_hex(const void *data, size_t n, char out[65]);

/* The digest of a file as hex; 0, or -1 if it cannot be read (errno set). */
int rs_sha256_file(const char *path, char out[65]);

#endif
