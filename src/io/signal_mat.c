/*
 * signal_mat.c: MATLAB .mat signals via libmatio (rules in vibra/signal_io.h).
 *
 * The variable is read whole at open (matio reads a variable at a time):
 * "name" at top level or "struct.field" one level down. The sample rate is
 * taken from a scalar sibling (sr, fs, Fs, sample_rate) when the caller gives
 * none. The header is checked before libmatio opens the file (check_header).
 * Built only when libmatio is found.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/signal_impl.h"

#ifdef VIBRA_HAVE_MATIO
#include <matio.h>

#include "io/file_impl.h"

static const char *const fs_names[] = {"sr", "fs", "Fs", "sample_rate", "fs_hz", NULL};

static int is_numeric(const matvar_t *v)
{
    switch (v->class_type) {
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
    case MAT_C_INT8:
    case MAT_C_UINT8:
    case MAT_C_INT16:
    case MAT_C_UINT16:
    case MAT_C_INT32:
    case MAT_C_UINT32:
    case MAT_C_INT64:
    case MAT_C_UINT64:
        return !v->isComplex && v->rank == 2;
    default:
        return 0;
    }
}

static size_t numel(const matvar_t *v)
{
    size_t n = 1;
    for (int i = 0; i < v->rank; i++)
        n *= v->dims[i];
    return n;
}

/* Element i of a numeric variable as a double. */
static double elem(const matvar_t *v, size_t i)
{
    switch (v->class_type) {
    case MAT_C_DOUBLE:
        return ((const double *)v->data)[i];
    case MAT_C_SINGLE:
        return ((const float *)v->data)[i];
    case MAT_C_INT8:
        return ((const signed char *)v->data)[i];
    case MAT_C_UINT8:
        return ((const unsigned char *)v->data)[i];
    case MAT_C_INT16:
        return ((const short *)v->data)[i];
    case MAT_C_UINT16:
        return ((const unsigned short *)v->data)[i];
    case MAT_C_INT32:
        return ((const int *)v->data)[i];
    case MAT_C_UINT32:
        return ((const unsigned int *)v->data)[i];
    case MAT_C_INT64:
        return (double)((const long long *)v->data)[i];
    case MAT_C_UINT64:
        return (double)((const unsigned long long *)v->data)[i];
    default:
        return NAN;
    }
}

/* Bytes the variable whose info is v will take once read: its elements, and
 * the fields of a struct or the cells of a cell array as far as the info
 * lists them (to depth 8). libmatio allocates this before reading the data:
 * a 1 KB v5 file declaring 100000 x 100000 doubles asked for 80 GB. */
static double var_bytes(const matvar_t *v, int depth)
{
    if (!v || depth > 8) return 0;
    double n = 1;
    for (int i = 0; i < v->rank; i++)
        n *= (double)v->dims[i];
    if (v->class_type != MAT_C_STRUCT && v->class_type != MAT_C_CELL)
        return n * (double)Mat_SizeOfClass(v->class_type) * (v->isComplex ? 2 : 1);
    double sum = n * (double)sizeof(void *), k = n;
    if (v->class_type == MAT_C_STRUCT) k *= Mat_VarGetNumberOfFields((matvar_t *)v);
    matvar_t *const *f = v->data;
    for (size_t i = 0; f && k <= 1e6 && i < (size_t)k; i++)
        sum += var_bytes(f[i], depth + 1);
    return k > 1e6 ? sum + k * 8 : sum;
}

/* Mat_VarRead of name once its declared size is possible: the file's size
 * for an uncompressed variable; for a compressed one (or any in v7.3,
 * HDF5) zlib's largest ratio, 1032:1, of it, and never more than the input
 * limit (1 GiB). NULL (with *too_big set) otherwise, or if there is none. */
static matvar_t *read_checked(mat_t *mat, const char *name, long long size, int *too_big)
{
    matvar_t *info = Mat_VarReadInfo(mat, name);
    if (!info) return NULL;
    int packed = info->compression != MAT_COMPRESSION_NONE || Mat_GetVersion(mat) == MAT_FT_MAT73;
    double limit = packed ? 1032.0 * (double)size + 4096 : (double)size;
    if (limit > (double)VB_FILE_MAX_BYTES) limit = (double)VB_FILE_MAX_BYTES;
    int ok = var_bytes(info, 0) <= limit;
    Mat_VarFree(info);
    if (!ok && too_big) *too_big = 1;
    return ok ? Mat_VarRead(mat, name) : NULL;
}

/* A scalar sample rate among the fields of st (or top-level variables of mat). */
static double find_fs(mat_t *mat, matvar_t *st, long long size)
{
    for (const char *const *n = fs_names; *n; n++) {
        matvar_t *v =
            st ? Mat_VarGetStructFieldByName(st, *n, 0) : read_checked(mat, *n, size, NULL);
        double fs = 0;
        if (v && is_numeric(v) && numel(v) == 1 && v->data) fs = elem(v, 0);
        if (!st && v) Mat_VarFree(v);
        if (fs > 0 && isfinite(fs)) return fs;
    }
    return 0;
}

/* First numeric vector field of struct st; NULL if none. */
static matvar_t *first_vector_field(matvar_t *st, const char **field)
{
    unsigned n = Mat_VarGetNumberOfFields(st);
    char *const *names = Mat_VarGetStructFieldnames(st);
    for (unsigned i = 0; i < n; i++) {
        matvar_t *f = Mat_VarGetStructFieldByName(st, names[i], 0);
        if (f && is_numeric(f) && numel(f) > 1) {
            *field = names[i];
            return f;
        }
    }
    return NULL;
}

/* Name of the first variable holding a numeric vector (or a struct with one). */
static int default_name(mat_t *mat, char *buf, size_t n, long long size)
{
    Mat_Rewind(mat);
    matvar_t *info;
    int found = 0;
    while (!found && (info = Mat_VarReadNextInfo(mat)) != NULL) {
        if (is_numeric(info) && numel(info) > 1) {
            snprintf(buf, n, "%s", info->name);
            found = 1;
        } else if (info->class_type == MAT_C_STRUCT) {
            matvar_t *full = read_checked(mat, info->name, size, NULL);
            const char *field = NULL;
            if (full && first_vector_field(full, &field)) {
                snprintf(buf, n, "%s.%s", info->name, field);
                found = 1;
            }
            if (full) Mat_VarFree(full);
        }
        Mat_VarFree(info);
    }
    return found;
}

/* Copy the numeric matrix v (columns = channels, or a vector) into a signal. */
static int to_signal(const matvar_t *v, const char *name, double fs, vb_signal **out, vb_error *err)
{
    size_t rows = v->dims[0], cols = v->dims[1];
    if (rows == 1 || cols == 1) {
        rows = rows * cols;
        cols = 1;
    }
    int s = vb_signal_create(rows, cols, fs > 0 ? fs : 1.0, out, err);
    if (s) return s;
    (*out)->fs_hz = fs;
    for (size_t j = 0; j < cols; j++)
        for (size_t i = 0; i < rows; i++)
            vb_signal_channel(*out, j)[i] = elem(v, j * rows + i);
    for (size_t j = 0; !s && j < cols; j++) {
        char nm[256];
        if (cols == 1)
            snprintf(nm, sizeof nm, "%s", name);
        else
            snprintf(nm, sizeof nm, "%s(:,%zu)", name, j + 1);
        s = vb_signal_set_name(*out, j, nm, err);
    }
    return s;
}

static int load_var(vb_signal_reader *r, mat_t *mat, const char *name, long long size,
                    vb_error *err)
{
    char top[256];
    snprintf(top, sizeof top, "%s", name);
    char *dot = strchr(top, '.');
    if (dot) *dot = '\0';
    int too_big = 0;
    matvar_t *var = read_checked(mat, top, size, &too_big);
    if (!var && too_big)
        return vb_signal_fail_line(err, VB_EPARSE, r->path, 0, name,
                                   "the variable declares more data than the file's %lld bytes "
                                   "can hold",
                                   size);
    if (!var)
        return vb_signal_fail_line(err, VB_EINVAL, r->path, 0, name,
                                   "no such variable in the file");
    matvar_t *v = var;
    if (dot && !(v = Mat_VarGetStructFieldByName(var, dot + 1, 0))) {
        Mat_VarFree(var);
        return vb_signal_fail_line(err, VB_EINVAL, r->path, 0, name, "no such struct field");
    }
    int s = VB_OK;
    if (!is_numeric(v) || !v->data || numel(v) < 1)
        s = vb_signal_fail_line(err, VB_EPARSE, r->path, 0, name,
                                "not a real numeric vector or matrix");
    vb_signal *sig = NULL;
    if (!s) s = to_signal(v, name, find_fs(mat, dot ? var : NULL, size), &sig, err);
    if (!s)
        s = vb_signal_reader_adopt(r, sig, err);
    else
        vb_signal_free(sig);
    Mat_VarFree(var);
    return s;
}

/* The MAT-file checks made before libmatio sees the file, so that a header
 * cannot make it allocate more than the file holds (a 37-byte "v4" file
 * with a 1.2e9-byte name length made Mat_Open allocate and zero 1.2 GB).
 * v5 and v7.3 (MATLAB "MAT-File Format", 2019): a 128-byte header whose
 * last 4 bytes are the version (0x0100, or 0x0200 for v7.3, which is HDF5
 * with its signature at byte 512) and the endian indicator "IM" or "MI".
 * v4: no file header; each matrix is a 20-byte header (type MOPT, mrows,
 * ncols, imagf, namlen as int32 in the file's byte order), the name, then
 * mrows·ncols elements (twice with imagf), which must fit in the file. */
static unsigned long long get_u32(const unsigned char *p, int big)
{
    return big ? (unsigned long long)p[0] << 24 | (unsigned)p[1] << 16 | (unsigned)p[2] << 8 | p[3]
               : (unsigned long long)p[3] << 24 | (unsigned)p[2] << 16 | (unsigned)p[1] << 8 | p[0];
}

static int is_v5_header(const unsigned char *h, long long size)
{
    if (size < 128 || !((h[126] == 'I' && h[127] == 'M') || (h[126] == 'M' && h[127] == 'I')))
        return 0;
    int big = h[126] == 'M';
    unsigned long long version =
        big ? (unsigned)h[124] << 8 | h[125] : (unsigned)h[125] << 8 | h[124];
    if (version == 0x0100) return 1;
    return version == 0x0200 && size >= 520 && memcmp(h + 512, "\x89HDF\r\n\x1a\n", 8) == 0;
}

/* A v5 miMATRIX element of n bytes at offset at: its array flags,
 * dimensions and name sub-elements are there, of the types and sizes the
 * format fixes (flags: miUINT32, 8 bytes; dimensions: miINT32, at least two;
 * name: miINT8), fit in it, and a cell or struct array declares no more
 * elements than it has room for (8 bytes each at least). libmatio allocates
 * names and element tables from these fields while it reads the variable's
 * info, and it takes the flags as 8 bytes whatever their tag says (a name
 * length of 1.4e9 in a 564-byte element made it allocate 1.4 GB; flags
 * tagged 520 bytes long hid a 2^31-byte name behind them). */
static int v5_matrix_fits(FILE *f, long long at, unsigned long long n, int big)
{
    static const unsigned long long want_type[3] = {6, 5, 1}; /* miUINT32, miINT32, miINT8 */
    unsigned char b[512];
    size_t got = fseek(f, (long)at, SEEK_SET) ? 0 : fread(b, 1, n < sizeof b ? n : sizeof b, f);
    unsigned long long p = 0, klass = 0;
    double numel = 1;
    int k = 0;
    for (; k < 3 && p + 8 <= got; k++) {
        unsigned long long type = get_u32(b + p, big), len = get_u32(b + p + 4, big);
        if (type >> 16) { /* small element: length in the upper half, data in 4 bytes */
            if ((type >> 16) > 4 || (type & 0xFFFF) != want_type[k] || k == 0) return 0;
            p += 8;
            continue;
        }
        if (type != want_type[k] || len > n - p - 8) return 0;
        if ((k == 0 && len != 8) || (k == 1 && (len < 8 || len % 4))) return 0;
        if (k == 0 && p + 12 <= got) klass = get_u32(b + p + 8, big) & 0xFF;
        for (unsigned long long d = 0; k == 1 && d + 4 <= len && p + 12 + d <= got; d += 4)
            numel *= (double)get_u32(b + p + 8 + d, big);
        p += 8 + ((len + 7) & ~7ull);
    }
    if (k < 3) return 0; /* the three sub-elements are not all there (or not read) */
    int table = klass == 1 || klass == 2 || klass == 3; /* cell, struct, object */
    return !table || numel <= (double)(n / 8);
}

/* v5: every top-level data element fits in the file, and so do the header
 * parts of the uncompressed matrices (a compressed one is checked by
 * read_checked once libmatio has inflated its info). */
static int v5_elements_fit(FILE *f, long long size, int big)
{
    unsigned char t[8];
    long long at = 128;
    while (size - at >= 8) {
        if (fseek(f, (long)at, SEEK_SET) || fread(t, 1, 8, f) != 8) return 0;
        unsigned long long type = get_u32(t, big), n = get_u32(t + 4, big);
        if (type >> 16) return 1; /* a small element at top level: let libmatio judge */
        if (n > (unsigned long long)(size - at - 8)) return 0;
        if (type == 14 && !v5_matrix_fits(f, at + 8, n, big)) return 0;
        at += 8 + (long long)(type == 15 ? n : (n + 7) & ~7ull);
    }
    return 1;
}

/* Bytes of the v4 matrix whose header is h (0 for a bad header), or -1. */
static long long v4_matrix_bytes(const unsigned char *h, int big, long long left)
{
    unsigned long long type = get_u32(h, big), rows = get_u32(h + 4, big),
                       cols = get_u32(h + 8, big), imagf = get_u32(h + 12, big),
                       namlen = get_u32(h + 16, big);
    static const unsigned elem[] = {8, 4, 4, 2, 2, 1};
    unsigned long long m = type / 1000, o = type / 100 % 10, p = type / 10 % 10, t = type % 10;
    if (type >= 5000 || m != (unsigned)big || o != 0 || p > 5 || t > 2 || imagf > 1 ||
        rows > INT32_MAX || cols > INT32_MAX || namlen < 1 || namlen > 4096)
        return -1;
    unsigned long long need = 20 + namlen;
    if ((long long)need > left) return -1;
    unsigned long long per = elem[p] * (imagf + 1), space = (unsigned long long)left - need;
    if (rows && cols && (rows * cols > space / per)) return -1;
    return (long long)(need + rows * cols * per);
}

static int is_v4_file(FILE *f, long long size)
{
    unsigned char h[20];
    int big = -1;
    long long at = 0;
    while (size - at >= 20) {
        if (fseek(f, (long)at, SEEK_SET) || fread(h, 1, 20, f) != 20) return 0;
        if (big < 0) big = v4_matrix_bytes(h, 0, size) > 0 ? 0 : 1;
        long long n = v4_matrix_bytes(h, big, size - at);
        if (n <= 0) return 0;
        at += n;
    }
    return at > 0;
}

static int check_header(const char *path, long long *size_out, vb_error *err)
{
    long long size = 0;
    if (!vb_file_is_regular(path, &size))
        return vb_signal_fail_line(err, VB_EIO, path, 0, NULL,
                                   "cannot open as a .mat file: it must be a regular file "
                                   "(libmatio seeks in it), not standard input, a pipe or a "
                                   "device");
    FILE *f = fopen(path, "rb");
    if (!f) return vb_signal_fail_line(err, VB_EIO, path, 0, NULL, "cannot open the file");
    unsigned char h[520] = {0};
    size_t got = fread(h, 1, sizeof h, f);
    int v5 = is_v5_header(h, (long long)got < size ? (long long)got : size), big = h[126] == 'M';
    int v73 = v5 && (big ? h[124] : h[125]) == 0x02; /* HDF5 after the header */
    int ok = v5 ? v73 || v5_elements_fit(f, size, big) : is_v4_file(f, size);
    fclose(f);
    if (!ok)
        return vb_signal_fail_line(err, VB_EPARSE, path, 0, NULL,
                                   "not a MATLAB .mat file (v4, v5 or v7.3), or its headers "
                                   "declare more than its %lld bytes hold",
                                   size);
    *size_out = size;
    return VB_OK;
}

static int mat_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    long long size = 0;
    int s0 = check_header(path, &size, err);
    if (s0) return s0;
    mat_t *mat = Mat_Open(path, MAT_ACC_RDONLY);
    if (!mat) return vb_signal_fail_line(err, VB_EPARSE, path, 0, NULL, "not a MATLAB .mat file");
    char name[256];
    int s = VB_OK;
    if (o->channel)
        snprintf(name, sizeof name, "%s", o->channel);
    else if (!default_name(mat, name, sizeof name, size))
        s = vb_signal_fail_line(err, VB_EPARSE, path, 0, NULL, "no numeric vector in the file");
    if (!s) s = load_var(r, mat, name, size, err);
    Mat_Close(mat);
    return s;
}

#else

static int mat_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)r;
    (void)o;
    return vb_signal_fail_line(err, VB_EUNSUPPORTED, path, 0, NULL,
                               "built without libmatio: .mat files cannot be read");
}

#endif

const vb_signal_backend vb_signal_backend_mat = {
    "mat", ".mat", mat_open, vb_signal_mem_read, NULL, 1,
};
