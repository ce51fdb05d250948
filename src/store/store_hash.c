/*
 * store_hash.c: SHA-256 content hashes of stored measurements (FIPS 180-4),
 * computed with nettle's sha256_init / sha256_update / sha256_digest. A
 * measurement is recognised by the hash of its file's bytes, so the same file
 * added twice is stored once whatever its name.
 *
 * A file is hashed in 64 KiB blocks (bounded memory for any length). Validated
 * (tests/store/test_store_add.c) against the FIPS 180-2 appendix B vectors:
 * "abc", the 448-bit message "abcdbcde...nopq" and one million 'a'.
 */
#include <errno.h>
#include <nettle/sha2.h>
#include <stdio.h>
#include <string.h>

#include "vibra/store/store.h"

static void to_hex(const unsigned char d[SHA256_DIGEST_SIZE], char hex[65])
{
    static const char digit[] = "0123456789abcdef";
    for (int i = 0; i < SHA256_DIGEST_SIZE; i++) {
        hex[2 * i] = digit[d[i] >> 4];
        hex[2 * i + 1] = digit[d[i] & 15];
    }
    hex[64] = '\0';
}

void vb_sha256_hex(const void *data, size_t n, char hex[65])
{
    struct sha256_ctx c;
    unsigned char d[SHA256_DIGEST_SIZE];
    sha256_init(&c);
    sha256_update(&c, n, data);
    sha256_digest(&c, sizeof d, d);
    to_hex(d, hex);
}

int vb_sha256_file(const char *path, char hex[65], vb_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        int e = errno;
        vb_error_set(err, VB_EIO, "cannot open '%s': %s", path, strerror(e));
        vb_error_locate(err, path, 0, 0, NULL);
        return VB_EIO;
    }
    struct sha256_ctx c;
    unsigned char buf[1 << 16], d[SHA256_DIGEST_SIZE];
    sha256_init(&c);
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, f)) > 0)
        sha256_update(&c, got, buf);
    int bad = ferror(f);
    int e = errno;
    fclose(f);
    if (bad) {
        vb_error_set(err, VB_EIO, "cannot read '%s': %s", path, strerror(e));
        vb_error_locate(err, path, 0, 0, NULL);
        return VB_EIO;
    }
    sha256_digest(&c, sizeof d, d);
    to_hex(d, hex);
    return VB_OK;
}
