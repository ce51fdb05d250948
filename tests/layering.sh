#!/bin/sh
# layering.sh: the area layering of DESIGN.md ("Layout: areas"), checked.
#
# Usage: layering.sh SOURCE_DIR [BUILD_DIR]
#
# From the sources (always):
#  1. every quoted #include of src/, include/vibra/ and cli/ goes to the same or a
#     lower area: base < model < modal < response < {spectra, rotor, machine,
#     isolation} < nonlinear; signal uses only base; ident uses only base and
#     signal; io < store < write < plot < report sit above the core (and signal,
#     ident); cli above all; include/vibra/vibra.h (the umbrella
#     header) may include every public header and is used by nobody in the library;
#  2. a *_impl.h is included only from its own folder (src/AREA/);
#  3. no cycle between files in the include graph;
#  4. every file name (with its extension) is unique in src/, include/, cli/,
#     tests/ (but test data: tests/data, fuzz corpora and regression inputs), bench/ and examples/; every public header include/vibra/AREA/*.h
#     wraps its declarations in #pragma GCC visibility push(default) / pop and
#     is included by the umbrella header include/vibra/vibra.h.
# From the build (when BUILD_DIR holds one):
#  5. every undefined vb_* symbol of an area's objects (CMakeFiles/vibra_AREA.dir)
#     is defined in the same or a lower area;
#  6. every symbol libvibra.so exports starts with vb_ and is declared in a public
#     header (include/vibra/); everything else is hidden.
# Prints what it found; exits 1 with one line per violation.
set -u
SRC=${1:?usage: layering.sh SOURCE_DIR [BUILD_DIR]}
BUILD=${2:-}
cd "$SRC" || exit 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/layering.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

# Rank of an area and whether area $1 may use area $2 (same logic in awk below).
AREA_AWK='
function rank(a) {
    if (a == "base") return 0;
    if (a == "model") return 1;
    if (a == "modal") return 2;
    if (a == "response") return 3;
    if (a == "spectra" || a == "rotor" || a == "machine" || a == "isolation") return 4;
    if (a == "nonlinear") return 5;
    if (a == "signal") return 1;
    if (a == "ident") return 2;
    if (a == "io") return 10;
    if (a == "store") return 11;
    if (a == "write") return 12;
    if (a == "plot") return 13;
    if (a == "report") return 14;
    if (a == "umbrella") return 15;
    if (a == "cli") return 16;
    return -1;
}
function allowed(from, to) {
    if (from == to || to == "base") return 1;
    if (rank(from) < 0 || rank(to) < 0) return 0;
    if (from == "signal") return 0;             # signal uses only base
    if (from == "ident") return to == "signal";  # ident: only base and signal
    if (to == "signal") return rank(from) >= 10; # and only ident, io and above use them
    if (to == "ident") return rank(from) >= 10;
    if (to == "umbrella") return from == "cli";
    return rank(to) < rank(from);
}
function area_of(path,   p) {
    if (path == "include/vibra/vibra.h") return "umbrella";
    if (path == "include/vibra/version.h.in") return "base";
    if (path ~ /^cli\//) return "cli";
    p = path;
    sub(/^(src|include\/vibra|tests)\//, "", p);
    sub(/\/.*$/, "", p);
    return p;
}'

# --- 1-3: the include graph -------------------------------------------------
files=$(find src include/vibra cli -type f \( -name '*.c' -o -name '*.cc' -o -name '*.h' \) | sort)
: >"$tmp/edges"
# shellcheck disable=SC2086
awk 'match($0, /^[ \t]*#[ \t]*include[ \t]*"[^"]*"/) {
        s = substr($0, RSTART, RLENGTH); sub(/^[^"]*"/, "", s); sub(/"$/, "", s);
        print FILENAME, s }' $files |
while read -r f inc; do
  dir=${f%/*}
  t=""
  case $inc in
    vibra/version.h) t=include/vibra/version.h.in ;;
    *) for cand in "$dir/$inc" "include/$inc" "src/$inc" "cli/$inc"; do
         if [ -f "$cand" ]; then t=$cand; break; fi
       done ;;
  esac
  case $t in *..*|*./*) t=$(echo "$t" | sed 's|/\./|/|g; s|[^/]*/\.\./||g') ;; esac
  echo "$f ${t:-?} $inc"
done >"$tmp/edges"
nedges=$(wc -l <"$tmp/edges")
nfiles=$(echo "$files" | wc -l)
echo "layering: $nfiles files, $nedges quoted includes"

awk "$AREA_AWK"'
{
    from = $1; to = $2; inc = $3;
    if (to == "?") { print "  unresolved include: " from " includes \"" inc "\""; bad++; next }
    fa = area_of(from); ta = area_of(to);
    if (!allowed(fa, ta)) {
        print "  upward or sideways edge: " from " (" fa ") includes " to " (" ta ")"; bad++;
    }
    if (to ~ /_impl\.h$/) {
        fd = from; sub(/\/[^\/]*$/, "", fd); td = to; sub(/\/[^\/]*$/, "", td);
        if (fd != td) { print "  private header used outside its folder: " from " includes " to; bad++ }
    }
}
END { exit bad > 0 }' "$tmp/edges" >"$tmp/out1"
st=$?
if [ $st -ne 0 ]; then
  echo "layering: FAIL: include edges break the area ranks or *_impl.h privacy:"
  cat "$tmp/out1"; fail=1
else
  echo "layering: ok: every include goes to the same or a lower area; *_impl.h stay in their folders"
fi

# Cycles: peel off files that include nothing left or that nothing left includes
# (Kahn, both ways); what remains is on a cycle.
awk '
$2 != "?" && $1 != $2 { if (!((($1) SUBSEP ($2)) in seen)) { seen[$1, $2] = 1; out[$1]++; in_[$2]++; src[++n] = $1; dst[n] = $2 } }
$2 != "?" { node[$1] = 1; node[$2] = 1 }
END {
    changed = 1;
    while (changed) {
        changed = 0;
        for (v in node) if (!(v in gone) && (out[v] == 0 || in_[v] == 0)) { gone[v] = 1; changed = 1;
            for (i = 1; i <= n; i++) if (!(i in cut) && (dst[i] == v || src[i] == v)) {
                cut[i] = 1; out[src[i]]--; in_[dst[i]]-- } }
    }
    for (i = 1; i <= n; i++) if (!(i in cut) && !(src[i] in gone) && !(dst[i] in gone)) {
        print "  on a cycle: " src[i] " includes " dst[i]; bad++ }
    exit bad > 0
}' "$tmp/edges" >"$tmp/out2"
if [ $? -ne 0 ]; then
  echo "layering: FAIL: include cycle between files:"; cat "$tmp/out2"; fail=1
else
  echo "layering: ok: no include cycle between files"
fi

# --- 4: unique file names ---------------------------------------------------
find src include cli tests bench examples -type f 2>/dev/null | grep -v -e '/data/' -e '^tests/fuzz/corpus/' -e '^tests/fuzz/regress/' |
  awk -F/ '{ n = $NF; c[n]++; p[n] = p[n] " " $0 } END { for (n in c) if (c[n] > 1) print "  " n ":" p[n] }' |
  sort >"$tmp/out3"
if [ -s "$tmp/out3" ]; then
  echo "layering: FAIL: file names used more than once:"; cat "$tmp/out3"; fail=1
else
  echo "layering: ok: every file name is unique"
fi

# --- 4b: every public header marks its declarations for export -------------
for h in $(find include/vibra -mindepth 2 -name '*.h' | sort); do
  grep -q '^#pragma GCC visibility push(default)' "$h" && grep -q '^#pragma GCC visibility pop' "$h" ||
    echo "  $h: no #pragma GCC visibility push(default) / pop around its declarations"
done >"$tmp/out4"
for h in $(cd include && find vibra -mindepth 2 -name '*.h' | sort); do
  grep -q "^#include \"$h\"" include/vibra/vibra.h ||
    echo "  include/$h: not included by the umbrella header include/vibra/vibra.h"
done >>"$tmp/out4"
if [ -s "$tmp/out4" ]; then
  echo "layering: FAIL: public headers not marked for export or not in vibra/vibra.h:"; cat "$tmp/out4"; fail=1
else
  echo "layering: ok: every public header exports its declarations (visibility push/pop) and is in vibra/vibra.h"
fi

# --- 5-6: symbols of the build ----------------------------------------------
if [ -n "$BUILD" ] && [ -d "$BUILD/CMakeFiles" ]; then
  : >"$tmp/syms"
  for d in "$BUILD"/CMakeFiles/vibra_*.dir; do
    area=${d##*/vibra_}; area=${area%.dir}
    objs=$(find "$d" -name '*.o' | sort)
    [ -n "$objs" ] || continue
    for o in $objs; do
      # an object left over from a source that is gone (renamed) is not part of the build
      rel=${o#"$d"/}; [ -f "${rel%.o}" ] || continue
      nm -P "$o" | awk -v a="$area" -v o="${o#"$BUILD"/}" '$1 ~ /^vb_/ {
        if ($2 == "U") print "U", a, $1, o; else if ($2 ~ /[TDBRCGS]/) print "D", a, $1, o }'
    done >>"$tmp/syms"
  done
  nsym=$(grep -c '^D' "$tmp/syms")
  echo "layering: $nsym vb_* definitions in the area objects"
  awk "$AREA_AWK"'
  $1 == "D" { def[$3] = $2 }
  $1 == "U" { use[++n] = $0; ua[n] = $2; us[n] = $3; uo[n] = $4 }
  END {
      for (i = 1; i <= n; i++) {
          if (!(us[i] in def)) continue;   # defined outside the library areas (none expected)
          if (!allowed(ua[i], def[us[i]])) {
              print "  " uo[i] " (" ua[i] ") uses " us[i] " defined in " def[us[i]]; bad++ }
      }
      exit bad > 0
  }' "$tmp/syms" >"$tmp/out5"
  if [ $? -ne 0 ]; then
    echo "layering: FAIL: symbols used from a higher area:"; cat "$tmp/out5"; fail=1
  else
    echo "layering: ok: every vb_* symbol an area uses is defined in it or a lower area"
  fi

  so=$(ls "$BUILD"/libvibra.so 2>/dev/null)
  if [ -n "$so" ]; then
    nm -D --defined-only "$so" | awk '$2 ~ /[TDBRVWGSi]/ && $3 !~ /^(_init|_fini|_edata|_end|__bss_start)$/ && $3 !~ /^__(asan|ubsan|sanitizer|odr_asan|lsan)/ { print $3 }' |
      sed 's/@.*//' | sort -u >"$tmp/exports"
    find include/vibra -name '*.h' | xargs cat |
      sed -n 's/.*\<\(vb_[A-Za-z0-9_]*\)[[:space:]]*(.*/\1/p; s/^extern .*\<\(vb_[A-Za-z0-9_]*\)[[:space:]]*[;[].*/\1/p' |
      sort -u >"$tmp/declared"
    nexp=$(wc -l <"$tmp/exports")
    echo "layering: libvibra.so exports $nexp symbols"
    grep -v '^vb_' "$tmp/exports" | sed 's/^/  not vb_*: /' >"$tmp/out6"
    grep '^vb_' "$tmp/exports" | comm -23 - "$tmp/declared" | sed 's/^/  not in a public header: /' >>"$tmp/out6"
    if [ -s "$tmp/out6" ]; then
      echo "layering: FAIL: exported symbols that are not public API:"; cat "$tmp/out6"; fail=1
    else
      echo "layering: ok: every exported symbol is a vb_* declared in include/vibra/"
    fi
  fi
else
  echo "layering: no build directory given: symbol checks skipped"
fi

if [ $fail -ne 0 ]; then
  echo "layering: FAILED (see DESIGN.md, Layout: areas, and README.md, Layout)"
  exit 1
fi
echo "layering: passed"
