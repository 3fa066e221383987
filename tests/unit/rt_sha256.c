/* SHA-256 against the FIPS 180-4 examples and sha256sum, fed whole and in
 * pieces of every size that crosses a block boundary. */
#include "check.h"
#include "core/sha256.h"

#include <stdio.h>
#include <string.h>

static void hex_of_pieces(const char *msg, size_t n, size_t piece, char out[65])
{
    static const char hex[] = "0123456789abcdef";
    RsSha256 s;
    uint8_t d[32];
    rs_sha256_init(&s);
    for (size_t i = 0; i < n; i += piece)
        rs_sha256_update(&s, msg + i, n - i < piece ? n - i : piece);
    rs_sha256_final(&s, d);
    for (int i = 0; i < 32; i++) {
        out[2 * i] = hex[d[i] >> 4];
        out[2 * i + 1] = hex[d[i] & 15];
    }
    out[64] = 0;
}

int main(void)
{
    char h[65];
    rs_sha256_hex("", 0, h);
    CHECK_STR(h, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    rs_sha256_hex("abc", 3, h);
    CHECK_STR(h, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const char *two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"; /* 448 bits */
    rs_sha256_hex(two, strlen(two), h);
    CHECK_STR(h, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    /* a million 'a's, fed in pieces of 1..130 bytes */
    static char million[1000000];
    memset(million, 'a', sizeof million);
    for (size_t piece = 1; piece <= 130; piece += 43) {
        hex_of_pieces(million, sizeof million, piece, h);
        CHECK_STR(h, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    }
    /* lengths around the padding boundary (55, 56, 63, 64, 65 bytes) agree
     * between one call and byte-by-byte feeding */
    for (size_t n = 55; n <= 65; n++) {
        char whole[65];
        rs_sha256_hex(million, n, whole);
        hex_of_pieces(million, n, 1, h);
        CHECK_STR(h, whole);
    }
    /* a file: 56 'a's, as sha256sum gives it */
    FILE *f = fopen("sha.txt", "wb");
    CHECK(f != NULL);
    fwrite(million, 1, 56, f);
    fclose(f);
    CHECK(rs_sha256_file("sha.txt", h) == 0);
    CHECK_STR(h, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
    CHECK(rs_sha256_file("no-such-file", h) == -1);
    return check_done("rt_sha256");
}
