#!/bin/sh
# csv-to-uff58.sh: the displacement columns of a `vibra simulate` CSV as
# Universal File dataset 58 time records (ASCII, real single precision, one
# record per channel, named after its column), for trying `vibra oma` on UFF:
#
#   sh examples/oma/csv-to-uff58.sh response.csv > response.uff
set -eu
awk -F, '
  /^#/ { next }
  !hdr { for (i = 1; i <= NF; i++) name[i] = $i; hdr = 1; next }
  { n++; t[n] = $1; for (i = 2; i <= NF; i++) v[i, n] = $i; nf = NF }
  END {
    dt = (t[n] - t[1]) / (n - 1)
    for (c = 2; c <= nf; c++) {
      if (name[c] !~ /_disp_m$/) continue
      printf "    -1\n    58\n%s\nNONE\nNONE\nNONE\nNONE\n", name[c]
      printf "    1         0    0         0 %-10s %9d %3d NONE       %9d %3d\n", "node", c - 1, 3, 0, 0
      printf "%10d%10d%10d%13.5E%13.5E%13.5E\n", 2, n, 1, 0, dt, 0
      printf "        17    0    0    0 %-20s %-20s\n", "time", "s"
      printf "         8    0    0    0 %-20s %-20s\n", "displacement", "m"
      printf "         0    0    0    0 %-20s %-20s\n", "NONE", "NONE"
      printf "         0    0    0    0 %-20s %-20s\n", "NONE", "NONE"
      for (k = 1; k <= n; k++) {
        printf "%13.5E", v[c, k]
        if (k % 6 == 0 || k == n) printf "\n"
      }
      printf "    -1\n"
    }
  }' "$1"
