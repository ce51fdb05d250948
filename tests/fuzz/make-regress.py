#!/usr/bin/env python3
"""make-regress.py: write the regression inputs of tests/fuzz/regress/<target>/.

Each file is one finding of the fuzzing campaign of issue 9 (item 3), built
from its description; its name says what it broke. Run from anywhere; the
files are committed, so this is only needed to regenerate them.
"""
import os, struct, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fuzzfiles import MAT5_HEADER, v5_matrix

D = os.path.join(os.path.dirname(os.path.abspath(__file__)), "regress")


def put(target, name, data):
    d = os.path.join(D, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("latin-1"))


MODEL = "masses:\n  - {dof: a, m: 1.0}\n  - {dof: b, m: 2.0}\nsprings:\n  - {between: [ground, a], k: 100}\n"
# libfyaml ended the document silently at a byte that is not UTF-8 (Latin-1 e-acute)
put("model_yaml", "latin1-comment.yaml",
    "masses:\n  - {dof: a, m: 1.0}   # caf\xe9\n  - {dof: b, m: 2.0}\nsprings:\n"
    "  - {between: [ground, a], k: 100}\n  - {between: [a, b], k: 50}\n")
# libfyaml's directive scanner looped forever on these
put("model_yaml", "directive-nbsp-hang.yaml", b"%\xa0")
put("model_yaml", "directive-cr-hang.yaml", b"a: 1\r%\xc0\n")
put("model_yaml", "directive-utf8-nbsp.yaml", "%\u00a0\n".encode())
# aliases were never resolved: *undefined was the text "undefined"
put("model_yaml", "alias-undefined.yaml", MODEL.replace("k: 100", "k: *undefined"))
put("model_yaml", "anchor-alias.yaml", MODEL.replace("k: 100", "k: &k 100") + "  - {between: [a, b], k: *k}\n")
# a table that never ends
put("model_yaml", "table-dev-zero.yaml", MODEL + "loads:\n  - {dof: a, table: {file: /dev/zero}}\n")
put("model_yaml", "table-dev-urandom.yaml", MODEL + "loads:\n  - {ground_acceleration: {file: /dev/urandom}}\n")
put("model_yaml", "nul-byte.yaml", MODEL.encode() + b"\0  - {between: [a, b], k: 50}\n")
put("model_yaml", "subnormal.yaml", MODEL.replace("k: 100", "k: 1e-310"))

# UFF 58b: a byte count of 2^64 - 2048 moved the read position backwards forever
def uff_head(kind, func, ord_type, n, dx):
    return ("    -1\n%s\n" % kind + "NONE\n" * 5 +
            "    %d         0    0         0  x                 1   0       NONE         0   0\n" % func +
            "%10d%10d%10d%13.5e%13.5e%13.5e\n" % (ord_type, n, 1, 0.0, dx, 0.0) +
            "        17    0    0    0 time (s)             s                   \n"
            "        12    0    0    0 acc (g)              g                   \n"
            "         0    0    0    0 NONE                 NONE                \n"
            "         0    0    0    0 NONE                 NONE                \n")


# (after a dataset 2411 of 2 KB, so the position lands back inside it and
# the 58b record is read again and again)
wrap = ("    -1\n  2411\n" + "         1         1         1        11\n" * 50 + "    -1\n").encode()
wrap += uff_head("    58b     1     2          11 18446744073709549568     0     0           0           0",
                 1, 4, 8, 1e-2).encode()
wrap += struct.pack("<8d", *range(8)) + b"\n    -1\n"
put("signal_uff", "58b-nbytes-wraps.uff", wrap)
put("signal_uff", "58b-nbytes-negative.uff",
    uff_head("    58b     1     2          11       -4096     0     0           0           0", 1, 4, 8, 1e-2).encode()
    + struct.pack("<8d", *range(8)) + b"\n    -1\n")
put("signal_uff", "58b-nbytes-fraction.uff",
    uff_head("    58b     1     2          11        64.5     0     0           0           0", 1, 4, 8, 1e-2).encode()
    + struct.pack("<8d", *range(8)) + b"\n    -1\n")
# 1e11 points declared in 1 KB: allocated before any data was read
big = uff_head("    58", 1, 4, 8, 1e-2).replace("%10d%10d" % (4, 8), "%10d %s" % (4, "100000000000"), 1) + "%20.11E%20.11E\n" % (1.0, 2.0) + "    -1\n"
put("signal_uff", "58-1e11-points.uff", big + " " * (1024 - len(big)))
# out-of-range double -> int casts of header fields (UBSan float-cast-overflow)
put("signal_uff", "58-func-type-1e300.uff",
    uff_head("    58", 1, 4, 4, 1e-2).replace("    1         0    0", "1e300         0    0", 1)
    + "%20.11E%20.11E%20.11E%20.11E\n" % (1, 2, 3, 4) + "    -1\n")
put("signal_uff", "58b-order-1e300.uff",
    uff_head("    58b 1e300     2          11          32     0     0           0           0", 1, 4, 4, 1e-2).encode()
    + struct.pack("<4d", 1, 2, 3, 4) + b"\n    -1\n")
put("signal_uff", "58-spacing-1e300.uff",
    uff_head("    58", 1, 4, 4, 1e-2).replace("%10d%10d%10d" % (4, 4, 1), "%10d%10d%10s" % (4, 4, "1e300"), 1)
    + "%20.11E%20.11E%20.11E%20.11E\n" % (1, 2, 3, 4) + "    -1\n")
# dx = 1e300: a sample rate of 1e-300 Hz was accepted
put("signal_uff", "58-dx-1e300.uff", uff_head("    58", 1, 4, 64, 1e300)
    + "".join("%20.11E" % (i % 7) + ("\n" if i % 4 == 3 else "") for i in range(64)) + "    -1\n")

# a record in g whose values overflow when multiplied by g
put("record_at2", "g-overflow.at2",
    "PEER\nX\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    4, DT=   .0100 SEC\n"
    "  1.0E-2  1.9E+307  -1.0E-2  0.0\n")
put("record_text", "g-overflow.csv", "time,acc (g)\n0,0\n0.01,1.83e307\n0.02,-1.0e308\n")
# a text record without a header line (NULL + 0 in record_text.c)
put("record_text", "no-header.txt", "0 1\n0.01 2\n0.02 3\n")
# an error message read past the end of a buffer that is not NUL-terminated
put("record_text", "bad-token-at-end.txt", "# dt=0.01 (g)\n1\n2\n3x")
put("record_at2", "bad-token-at-end.at2", "T\nX\nUNITS OF G\nNPTS=  4, DT= .01 SEC\n 1 2 3 q")
put("record_esm", "bad-token-at-end.txt", "SAMPLING_INTERVAL_S: 0.01\nNDATA: 3\nUNITS: m/s^2\n1\n2\nz")
smc = ["2 CORRECTED"] + ["*"] * 10
ints = [-32768] * 48
ints[15] = 0
ints[16] = 3
reals = [1.7e38] * 50
reals[1] = 1e-310
smc += ["".join("%10d" % x for x in ints[i:i + 8]) for i in range(0, 48, 8)]
smc += ["".join("%15.7E" % x for x in reals[i:i + 5]) for i in range(0, 50, 5)]
# a subnormal sampling rate: dt = 1/sps overflows to Inf
put("record_smc", "sps-subnormal.smc", "\n".join(smc) + "\n1 2 3\n")
put("record_text", "dt-subnormal.txt", "# dt=4e-320 (g)\n1\n2\n3\n")

# MAT v4-like header whose name length makes libmatio allocate and zero 1.2 GB
put("signal_mat", "v4-namlen-1.2G.mat", struct.pack("<5i", 0, 1, 1, 0, 1200000000) + b"x" * 17)
put("signal_mat", "v4-dims-huge.mat", struct.pack("<5i", 0, 100000, 100000, 0, 2) + b"x\0" + b"\0" * 15)


hdr = MAT5_HEADER
# a subnormal sample rate next to the data
put("signal_mat", "v5-fs-subnormal.mat", hdr + v5_matrix("x", [float(i % 5) for i in range(64)], 64, 1)
    + v5_matrix("fs", [1.3e-321], 1, 1))

# v5 variables declaring 100000 x 100000 doubles in 256 bytes (and zlib-compressed):
# libmatio allocated 80 GB before reading the data
put("signal_mat", "v5-dims-huge.mat", hdr + v5_matrix("x", [float(i) for i in range(8)], 100000, 100000))
import zlib
z = zlib.compress(v5_matrix("x", [float(i) for i in range(8)], 100000, 100000))
put("signal_mat", "v5z-dims-huge.mat", hdr + struct.pack("<II", 15, len(z)) + z)

# a WAV header declaring 1024 channels: 530 MB for 4 KB
def wav(channels, data_bytes, rate=8000):
    fmt = struct.pack("<HHIIHH", 1, channels, rate, rate * channels * 2, channels * 2, 16)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", data_bytes)
    return b"RIFF" + struct.pack("<I", len(body) + data_bytes) + body


put("signal_wav", "1024-channels.wav", wav(1024, 4096 - 44) + bytes(4096 - 44))

# CSV: an overflowing and a subnormal sample
put("signal_csv", "overflow-sample.csv", "t,a\n0,1\n0.001,1e309\n0.002,3\n")
put("signal_csv", "subnormal-sample.csv", "t,a\n0,1\n0.001,4.9e-324\n0.002,3\n")
put("load_table", "subnormal.csv", "0,1e-310\n1,2\n")
put("load_table", "nul-byte.csv", b"0,1\n\0\n1,2\n")
put("design_spectrum", "no-rows.csv", "period_s,psa_m_s2\n")
put("design_spectrum", "overflow.csv", "period_s,psa_m_s2\n0.1,1e309\n1,2\n")
