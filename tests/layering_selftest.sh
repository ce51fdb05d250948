#!/bin/sh
# layering_selftest.sh: tests/layering.sh must pass on the tree as it is and fail,
# naming the fault, on a temporary copy with one deliberate fault each: an upward
# include, a *_impl.h used outside its folder, an include cycle, a file name used
# twice, a public header without visibility marks, an upward symbol in the area
# objects, an export that is not public API.
# Usage: layering_selftest.sh SOURCE_DIR
set -u
SRC=${1:?usage: layering_selftest.sh SOURCE_DIR}
CHECK=$SRC/tests/layering.sh
CC=${CC:-cc}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/layering-selftest.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fails=0

fresh() {
  rm -rf "$tmp/tree"
  mkdir -p "$tmp/tree"
  cp -R "$SRC/src" "$SRC/include" "$SRC/cli" "$tmp/tree/"
}

# expect_fail NAME PATTERN [BUILD_DIR]: the check fails and prints PATTERN.
expect_fail() {
  out=$(sh "$CHECK" "$tmp/tree" ${3:+"$3"} 2>&1)
  st=$?
  if [ $st -ne 0 ] && printf '%s\n' "$out" | grep -q -- "$2"; then
    echo "ok $1: fails with: $(printf '%s\n' "$out" | grep -- "$2" | head -1 | sed 's/^ *//')"
  else
    echo "FAIL $1: expected exit 1 and '$2', got exit $st:"
    printf '%s\n' "$out" | sed 's/^/    /'
    fails=$((fails + 1))
  fi
}

fresh
if out=$(sh "$CHECK" "$tmp/tree" 2>&1); then
  echo "ok clean copy passes"
else
  echo "FAIL clean copy:"; printf '%s\n' "$out" | sed 's/^/    /'; fails=$((fails + 1))
fi

fresh
printf '#include "vibra/modal/modal.h"\n' >>"$tmp/tree/src/base/error.c"
expect_fail "upward include (base -> modal)" "upward or sideways edge: src/base/error.c (base) includes include/vibra/modal/modal.h (modal)"

fresh
printf '#include "vibra/io/signal_io.h"\n' >>"$tmp/tree/src/signal/window.c"
expect_fail "signal uses only base (signal -> io)" "src/signal/window.c (signal) includes include/vibra/io/signal_io.h (io)"

fresh
printf '#include "signal/spectrum_impl.h"\n' >>"$tmp/tree/src/io/signal_io.c"
expect_fail "*_impl.h outside its folder" "private header used outside its folder: src/io/signal_io.c includes src/signal/spectrum_impl.h"

fresh
sed -i 's|^#include <stddef.h>|#include <stddef.h>\n#include "base/eig_sym_internal.h"|' "$tmp/tree/src/base/util_internal.h"
sed -i 's|^#include <stddef.h>|#include <stddef.h>\n#include "base/util_internal.h"|' "$tmp/tree/src/base/eig_sym_internal.h"
expect_fail "include cycle" "on a cycle: src/base/"

fresh
cp "$tmp/tree/src/base/util.c" "$tmp/tree/src/model/util.c"
expect_fail "file name used twice" "util.c: "

fresh
sed -i '/^#pragma GCC visibility/d' "$tmp/tree/include/vibra/signal/octave.h"
expect_fail "public header without visibility marks" "include/vibra/signal/octave.h: no #pragma GCC visibility"

# Symbols: a model object calling a modal function, and a library exporting a helper.
if command -v "$CC" >/dev/null 2>&1 && command -v nm >/dev/null 2>&1; then
  fresh
  b=$tmp/build
  mkdir -p "$b/CMakeFiles/vibra_model.dir/src/model" "$b/CMakeFiles/vibra_modal.dir/src/modal"
  printf 'int vb_modal_solve(void);\nint vb_model_bad(void) { return vb_modal_solve(); }\n' >"$tmp/tree/src/model/bad.c"
  printf 'int vb_modal_solve(void) { return 0; }\n' >"$tmp/tree/src/modal/solve.c"
  "$CC" -c -o "$b/CMakeFiles/vibra_model.dir/src/model/bad.c.o" "$tmp/tree/src/model/bad.c"
  "$CC" -c -o "$b/CMakeFiles/vibra_modal.dir/src/modal/solve.c.o" "$tmp/tree/src/modal/solve.c"
  expect_fail "upward symbol (model -> modal)" "src/model/bad.c.o (model) uses vb_modal_solve defined in modal" "$b"
  rm -f "$tmp/tree/src/model/bad.c" "$tmp/tree/src/modal/solve.c"
  rm -rf "$b"
  mkdir -p "$b/CMakeFiles"
  printf 'int helper_x(void) { return 1; }\nint vb_not_declared(void) { return 2; }\n' >"$tmp/x.c"
  "$CC" -shared -fPIC -o "$b/libvibra.so" "$tmp/x.c"
  expect_fail "export without vb_" "not vb_\*: helper_x" "$b"
  expect_fail "export not in a public header" "not in a public header: vb_not_declared" "$b"
else
  echo "skip symbol cases: no $CC or nm"
fi

if [ $fails -ne 0 ]; then
  echo "layering_selftest: $fails case(s) FAILED"
  exit 1
fi
echo "layering_selftest: passed"
