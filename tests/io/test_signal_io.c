/*
 * test_signal_io.c: the signal readers: CSV/text, sound files, MATLAB .mat,
 * UFF 58/58b, streaming, and the errors for bad input.
 *
 * Real files come from ../shared/refdata (cwru/, mfpt/, pyuff/; see
 * tests/data/README.md) and the tests that need them skip when it is absent.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <sndfile.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "refdata.h"
#include "vibra/io/signal_io.h"

static vb_signal *read_signal_text(const char *text, const char *suffix, double fs, vb_error *err,
                                   int *status)
{
    char *path = write_temp(text, suffix);
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.fs_hz = fs;
    vb_signal *sig = NULL;
    vb_error_clear(err);
    *status = vb_signal_read(path, &o, &sig, err);
    remove(path);
    free(path);
    return sig;
}

Test(signal_csv, time_column_gives_fs_and_names)
{
    vb_error err;
    int s;
    vb_signal *sig =
        read_signal_text("# a comment\ntime_s,acc_x,acc_y\n0,1,2\n0.001,3,4\n0.002,5,6\n"
                         "0.003,7,8\n",
                         ".csv", 0, &err, &s);
    cr_assert_eq(s, VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_channels, 2);
    cr_assert_eq(sig->n_samples, 4);
    check_close(sig->fs_hz, 1000, 1e-12, 0);
    cr_assert_str_eq(sig->names[1], "acc_y");
    check_close(vb_signal_channel(sig, 1)[3], 8, 0, 0);
    size_t c;
    cr_assert_eq(vb_signal_find_channel(sig, "acc_x", &c, NULL), VB_OK);
    cr_assert_eq(c, 0);
    cr_assert_eq(vb_signal_find_channel(sig, "2", &c, NULL), VB_OK);
    cr_assert_eq(c, 1);
    cr_assert_eq(vb_signal_find_channel(sig, "acc_z", &c, NULL), VB_EINVAL);
    vb_signal_free(sig);
}

Test(signal_csv, blank_separated_without_header_needs_fs)
{
    vb_error err;
    int s;
    vb_signal *sig = read_signal_text("1.5\t2\n-3e-1\t4\n", ".txt", 20000, &err, &s);
    cr_assert_eq(s, VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_channels, 2);
    check_close(vb_signal_channel(sig, 0)[1], -0.3, 1e-15, 0);
    check_close(sig->fs_hz, 20000, 0, 0);
    vb_signal_free(sig);
    sig = read_signal_text("1.5 2\n3 4\n", ".txt", 0, &err, &s);
    cr_assert_eq(s, VB_EINVAL);
    cr_assert(strstr(err.message, "sample rate"), "%s", err.message);
}

Test(signal_csv, errors_name_the_line)
{
    vb_error err;
    int s;
    read_signal_text("t,a\n0,1\n0.1,2\n0.2,abc\n", ".csv", 0, &err, &s);
    cr_assert_eq(s, VB_EPARSE);
    cr_assert_eq(err.line, 4);
    cr_assert_str_eq(err.key, "a");
    read_signal_text("t,a\n0,1\n0.1,nan\n", ".csv", 0, &err, &s);
    cr_assert_eq(s, VB_EPARSE);
    cr_assert_eq(err.line, 3);
    read_signal_text("", ".csv", 100, &err, &s);
    cr_assert_eq(s, VB_EPARSE);
    cr_assert(strstr(err.message, "no samples"));
    read_signal_text("a,b\n", ".csv", 100, &err, &s);
    cr_assert_eq(s, VB_EPARSE);
    read_signal_text("1,2\n3\n", ".csv", 100, &err, &s);
    cr_assert_eq(s, VB_EPARSE);
    cr_assert_eq(err.line, 2);
    read_signal_text("t,a\n0,1\n0.1,2\n0.35,3\n0.4,2\n", ".csv", 0, &err, &s);
    cr_assert_eq(s, VB_EPARSE); /* off the uniform grid */
    vb_signal_read_opts o = vb_signal_read_opts_default();
    vb_signal *sig = NULL;
    cr_assert_eq(vb_signal_read("/nonexistent/x.csv", &o, &sig, &err), VB_EIO);
    cr_assert_str_eq(err.file, "/nonexistent/x.csv");
}

Test(signal_csv, streaming_reader_selects_a_channel)
{
    char text[64 * 1024];
    size_t used = (size_t)snprintf(text, sizeof text, "time,x,y\n");
    for (int i = 0; i < 1000; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "%.6f,%d,%d\n", i / 500.0, i, -i);
    char *path = write_temp(text, ".csv");
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.channel = "y";
    o.calibration = 2.0;
    vb_signal_reader *r;
    cr_assert_eq(vb_signal_reader_open(path, &o, &r, NULL), VB_OK);
    cr_assert_eq(vb_signal_reader_n_channels(r), 1);
    cr_assert_str_eq(vb_signal_reader_name(r, 0), "y");
    check_close(vb_signal_reader_fs_hz(r), 500, 1e-9, 0);
    double buf[37];
    size_t got, total = 0;
    do {
        cr_assert_eq(vb_signal_reader_read(r, 37, buf, &got, NULL), VB_OK);
        for (size_t i = 0; i < got; i++)
            check_close(buf[i], -2.0 * (double)(total + i), 0, 0);
        total += got;
    } while (got);
    cr_assert_eq(total, 1000);
    vb_signal_reader_close(r);
    remove(path);
    free(path);
}

/* 16-bit PCM written with libsndfile reads back to full scale * calibration. */
Test(signal_sndfile, wav_roundtrip_with_calibration)
{
    char path[] = "/tmp/vibra-test-wav-XXXXXX";
    int fd = mkstemp(path);
    close(fd);
    SF_INFO info = {0};
    info.samplerate = 8000;
    info.channels = 2;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE *sf = sf_open(path, SFM_WRITE, &info);
    cr_assert(sf);
    short frames[2 * 800];
    for (int i = 0; i < 800; i++) {
        frames[2 * i] = (short)(16384 * sin(2 * 3.14159265358979 * 100 * i / 8000.0));
        frames[2 * i + 1] = (short)(i - 400);
    }
    sf_writef_short(sf, frames, 800);
    sf_close(sf);
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.format = "sndfile";
    o.calibration = 9.80665; /* full scale = 1 g */
    o.unit = "m/s^2";
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(path, &o, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_samples, 800);
    cr_assert_eq(sig->n_channels, 2);
    check_close(sig->fs_hz, 8000, 0, 0);
    cr_assert_str_eq(sig->unit, "m/s^2");
    for (int i = 0; i < 800; i++) {
        check_close(vb_signal_channel(sig, 0)[i], frames[2 * i] / 32768.0 * 9.80665, 1e-15, 1e-15);
        check_close(vb_signal_channel(sig, 1)[i], (i - 400) / 32768.0 * 9.80665, 1e-15, 1e-15);
    }
    vb_signal_free(sig);
    remove(path);
}

Test(signal_mat, cwru_drive_end_variable)
{
    const char *p = refdata_file("cwru/12k_DE_OR007at6_0.mat");
    if (!p) cr_skip_test("refdata cwru/ absent");
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.fs_hz = 12000;
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_str_eq(sig->names[0], "X130_DE_time"); /* first vector in the file */
    cr_assert_eq(sig->n_samples, 121991);            /* SOURCES.md */
    vb_signal_free(sig);
    o.channel = "X130_FE_time";
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_samples, 121991);
    vb_signal_free(sig);
    o.channel = "X999_DE_time";
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_EINVAL);
    cr_assert_str_eq(err.key, "X999_DE_time");
    o.channel = NULL;
    o.fs_hz = 0; /* CWRU files carry no sample rate */
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_EINVAL);
}

Test(signal_mat, mfpt_struct_field_and_its_sample_rate)
{
    const char *p = refdata_file("mfpt/OuterRaceFault_vload_1.mat");
    if (!p) cr_skip_test("refdata mfpt/ absent");
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.channel = "bearing.gs";
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_samples, 146484);
    check_close(sig->fs_hz, 48828, 0, 0); /* bearing.sr */
    vb_signal_free(sig);
    o.channel = NULL; /* first vector: bearing.gs */
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_str_eq(sig->names[0], "bearing.gs");
    vb_signal_free(sig);
}

/* pyuff tests/test_58.py: the binary 58b twin holds the same record as the
 * ASCII file (ASCII has 6 significant digits: rtol 5e-6). */
Test(signal_uff, ascii_and_binary_58_agree)
{
    const char *pa = refdata_file("pyuff/Sample_UFF58_ascii.uff");
    if (!pa) cr_skip_test("refdata pyuff/ absent");
    char a_path[4096];
    snprintf(a_path, sizeof a_path, "%s", pa);
    const char *pb = refdata_file("pyuff/Sample_UFF58b_bin.uff");
    vb_signal *a = NULL, *b = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(a_path, NULL, &a, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_signal_read(pb, NULL, &b, &err), VB_OK, "%s", err.message);
    cr_assert_eq(a->n_samples, 79292);
    cr_assert_eq(b->n_samples, 79292);
    check_close(a->fs_hz, 1.0 / 1.52588e-05, 1e-12, 0);
    check_close(b->fs_hz, a->fs_hz, 1e-12, 0);
    cr_assert_str_eq(a->unit, "Pa");
    cr_assert_str_eq(a->names[0], "Mic 01.0Scalar");
    check_close(a->data[0], -1.47553e-02, 1e-15, 0);
    for (size_t i = 0; i < a->n_samples; i++)
        check_close(b->data[i], a->data[i], 5e-6, 1e-9);
    vb_signal_free(a);
    vb_signal_free(b);
}

Test(signal_uff, partly_filled_last_line_and_errors)
{
    const char *p = refdata_file("pyuff/time-history-not-all-columns-filled.uff");
    if (!p) cr_skip_test("refdata pyuff/ absent");
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(p, NULL, &sig, &err), VB_OK, "%s", err.message);
    cr_assert(sig->n_samples > 0);
    vb_signal_free(sig);
    const char *bad = "    -1\n    58\nID\nNONE\nNONE\nNONE\nNONE\n"
                      "    1         0    0         0 x 1 1 NONE 0 0\n"
                      "         2         3         1  0.00000E+00  1.00000E-03  0.00000E+00\n"
                      "        17    0    0    0 time                 s\n"
                      "         1    0    0    0 Acc                  m/s^2\n"
                      "         0    0    0    0 NONE                 NONE\n"
                      "         0    0    0    0 NONE                 NONE\n"
                      "  1.00000E+00  x.00000E+00  3.00000E+00\n    -1\n";
    char *path = write_temp(bad, ".uff");
    cr_assert_eq(vb_signal_read(path, NULL, &sig, &err), VB_EPARSE);
    cr_assert_eq(err.line, 14);
    remove(path);
    free(path);
}

/* NASA/IMS snapshot: 20480 rows of 8 tab-separated channels, no header, 20 kHz
 * given (refdata/ims/SOURCES.md); the first row is in the file. */
Test(signal_csv, ims_eight_channel_text)
{
    const char *p = refdata_file("ims/IMS_1st_test_2003.10.22.12.06.24.txt");
    if (!p) cr_skip_test("refdata ims/ absent");
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.fs_hz = 20000;
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(p, &o, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_channels, 8);
    cr_assert_eq(sig->n_samples, 20480);
    check_close(vb_signal_channel(sig, 0)[0], -0.022, 0, 0);
    check_close(vb_signal_channel(sig, 7)[1], -0.122, 0, 0);
    cr_assert_str_eq(sig->names[4], "ch5");
    vb_signal_free(sig);
}

/* pyuff binary8byte.uff: a 58b record of 8-byte reals, "sine 5 Hz" sampled at
 * 100 Hz (dx 0.01 s), 250 points: x_i = sin(2 pi 5 i / 100). The values in
 * the file drift from the exact sine by up to 2.4e-6 at the end (they were
 * computed in single precision), hence atol 1e-5. */
Test(signal_uff, binary_8_byte_sine)
{
    const char *p = refdata_file("pyuff/binary8byte.uff");
    if (!p) cr_skip_test("refdata pyuff/ absent");
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(p, NULL, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_samples, 250);
    check_close(sig->fs_hz, 100, 1e-12, 0);
    cr_assert_str_eq(sig->unit, "g");
    for (size_t i = 0; i < sig->n_samples; i++)
        check_close(sig->data[i], sin(2 * 3.14159265358979323846 * 5 * (double)i / 100), 0, 1e-5);
    vb_signal_free(sig);
}

/* Issue 9: column names in vibra's style state units. */
Test(signal_csv, column_names_state_units)
{
    static const struct {
        const char *name, *unit;
    } cases[] = {
        {"acc_m_s2", "m/s^2"},
        {"acc_g", "g"},
        {"acc_gal", "gal"},
        {"acc_cm_s2", "cm/s^2"},
        {"vel_mm_s", "mm/s"},
        {"x_vel_m_s", "m/s"},
        {"disp_m", "m"},
        {"disp_um", "um"},
        {"spring1_force_n", "N"},
        {"k_force_n_m", "N*m"},
        {"th_acc_rad_s2", "rad/s^2"},
        {"p_Pa", "Pa"},
        {"ACC_G", "g"},
        {"amplitude_peak_m_s2", "m/s^2"},
    };
    char u[VB_SIGNAL_UNIT_MAX];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cr_assert_eq(vb_column_unit(cases[i].name, u, sizeof u), 1, "%s", cases[i].name);
        cr_assert_str_eq(u, cases[i].unit, "%s", cases[i].name);
    }
    static const char *const none[] = {
        "acc", "x_x", "g", "_g", "t_s", "freq_hz", "h1_mag", "acc_gx", "psd_m2_s4_per_hz", ""};
    for (size_t i = 0; i < sizeof none / sizeof none[0]; i++) {
        cr_assert_eq(vb_column_unit(none[i], u, sizeof u), 0, "%s", none[i]);
        cr_assert_str_eq(u, "");
    }
}

Test(signal_csv, unit_from_the_chosen_column)
{
    const char *text = "t_s,x_disp_m,x_acc_g\n0,1,2\n0.01,3,4\n0.02,5,6\n";
    char *path = write_temp(text, ".csv");
    vb_signal_read_opts o = vb_signal_read_opts_default();
    vb_signal_reader *r;
    o.channel = "x_acc_g";
    cr_assert_eq(vb_signal_reader_open(path, &o, &r, NULL), VB_OK);
    cr_assert_str_eq(vb_signal_reader_unit(r), "g");
    vb_signal_reader_close(r);
    o.channel = "1";
    cr_assert_eq(vb_signal_reader_open(path, &o, &r, NULL), VB_OK);
    cr_assert_str_eq(vb_signal_reader_unit(r), "m");
    vb_signal_reader_close(r);
    o.channel = NULL; /* two channels with different units: none for the whole */
    cr_assert_eq(vb_signal_reader_open(path, &o, &r, NULL), VB_OK);
    cr_assert_str_eq(vb_signal_reader_unit(r), "");
    vb_signal_reader_close(r);
    o.channel = "x_acc_g";
    o.unit = "m/s^2"; /* the caller's unit wins */
    cr_assert_eq(vb_signal_reader_open(path, &o, &r, NULL), VB_OK);
    cr_assert_str_eq(vb_signal_reader_unit(r), "m/s^2");
    vb_signal_reader_close(r);
    remove(path);
    free(path);
}

Test(signal_csv, frequency_tables_are_not_signals)
{
    vb_error err;
    int s;
    vb_signal *sig = read_signal_text("# vibra frf\nfreq_hz,re,im,abs,phase_deg\n0,1,0,1,0\n"
                                      "1,2,0,2,0\n",
                                      ".csv", 1, &err, &s);
    cr_assert_null(sig);
    cr_assert_eq(s, VB_EPARSE);
    cr_assert_eq(err.line, 2);
    cr_assert_str_eq(err.key, "freq_hz");
    sig = read_signal_text("time_s,freq_hz,psd\n0,1,2\n0,2,3\n", ".csv", 1, &err, &s);
    cr_assert_null(sig);
    cr_assert_eq(s, VB_EPARSE);
    cr_assert(strstr(err.message, "frequency table"), "%s", err.message);
}
