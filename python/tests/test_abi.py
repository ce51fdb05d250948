"""The ctypes mirrors (python/vibra/_types.py) against the C headers.

A small C program, generated from the mirrors themselves, prints sizeof and
offsetof of every mirrored field as the compiler lays them out; each must equal
ctypes' layout. Prefix mirrors (structs only read through pointers) check their
offsets only. Skipped when no C compiler or no headers are at hand.
"""
import ctypes
import os
import shutil
import subprocess

import pytest

from conftest import ROOT

pytest.importorskip("numpy")  # the package needs it
from vibra import _types as T  # noqa: E402
from vibra import _lib  # noqa: E402


def _c_field(name):
    return name.rstrip("_")  # lambda_ in Python is lambda in C


def _program(structs):
    lines = ["#include <stddef.h>", "#include <stdio.h>", '#include "vibra/vibra.h"',
             "int main(void) {"]
    for s in structs:
        c = s._cname_
        lines.append('printf("%s %%zu\\n", sizeof(%s));' % (c, c))
        for f in s._fields_:
            lines.append('printf("%s.%s %%zu\\n", offsetof(%s, %s));'
                         % (c, f[0], c, _c_field(f[0])))
    lines += ["return 0;", "}"]
    return "\n".join(lines) + "\n"


def test_struct_layouts_match_the_headers(tmp_path):
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc:
        pytest.skip("no C compiler")
    inc = os.path.join(ROOT, "include")
    built = os.path.join(os.path.dirname(os.path.abspath(_lib.path)), "include")  # version.h
    if not os.path.exists(os.path.join(inc, "vibra", "vibra.h")):
        pytest.skip("no headers next to the package")
    structs = T.all_structs()
    src = tmp_path / "abi.c"
    src.write_text(_program(structs))
    exe = tmp_path / "abi"
    r = subprocess.run([cc, "-std=c11", "-I", inc, "-I", built, "-I", "/usr/include/suitesparse",
                        str(src), "-o", str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    got = dict(line.split() for line in subprocess.check_output([str(exe)], text=True).splitlines())
    bad = []
    for s in structs:
        if not s._prefix_ and int(got[s._cname_]) != ctypes.sizeof(s):
            bad.append("sizeof(%s): C %s, ctypes %d" % (s._cname_, got[s._cname_],
                                                       ctypes.sizeof(s)))
        for f in s._fields_:
            off = getattr(s, f[0]).offset
            key = "%s.%s" % (s._cname_, f[0])
            if int(got[key]) != off:
                bad.append("offsetof(%s): C %s, ctypes %d" % (key, got[key], off))
    assert not bad, "\n".join(bad)
    assert len(structs) >= 30  # every mirror was checked
