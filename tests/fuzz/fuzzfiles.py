"""fuzzfiles.py: MAT-file pieces shared by make-seeds.py and make-regress.py."""
import struct

# A v5 file header: 116 bytes of text, 8 of subsystem offset, version 0x0100, "IM".
_TEXT = b"MATLAB 5.0 MAT-file, Platform: GLNXA64, Created on: Thu Dec 17 05:00:00 2026"
MAT5_HEADER = _TEXT + b" " * (116 - len(_TEXT)) + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM"


def v5_matrix(name, vals, rows_, cols):
    """An uncompressed miMATRIX element of doubles (the dimensions may lie)."""
    nm = name.encode()
    nm_p = nm + b"\0" * ((8 - len(nm) % 8) % 8)
    body = struct.pack("<II", 6, 8) + struct.pack("<II", 6, 0)
    body += struct.pack("<II", 5, 8) + struct.pack("<ii", rows_, cols)
    body += struct.pack("<II", 1, len(nm)) + nm_p
    body += struct.pack("<II", 9, 8 * len(vals)) + struct.pack("<%dd" % len(vals), *vals)
    return struct.pack("<II", 14, len(body)) + body
