#!/bin/sh
# bench_batch.sh: `vibra batch` of response spectra for many records on 1 and 2 cores and
# on `mpirun -n 2`, against a Python loop over SciPy (bench/batch_rspec_scipy.py).
#
# usage: sh bench/bench_batch.sh [VIBRA] [N_RECORDS (default 2000)]
# Records: synthesised with a seeded generator (numpy default_rng(2385)): band-limited noise
# under a rise-and-decay envelope, 1 000 to 8 000 samples, dt 0.005, 0.01 or 0.02 s, as CSV.
# Spectra: SD and PSA at 5 %, 100 log-spaced periods 0.2 to 10 s (>= 10 dt, so vibra does
# not resample and both sides compute the same exact piecewise-linear response).
# vibra's time is the whole batch: its worker processes (one per --jobs, started once)
# read each CSV, compute the spectra and hand the table to the batch, which writes the
# row. Python's is measured twice: the compute loop alone (records already in memory,
# filter coefficients cached per dt and period; a bound in Python's favour) and the
# whole job (the records read with pandas.read_csv, then the same loop). `--fresh`
# (a process per task, as before the workers) is timed too.
# Prints the CPU, the times, the ratios, and the largest relative PSA difference.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
VIBRA=${1:-$here/../build/vibra}
N=${2:-2000}
PY=/usr/bin/python3 # Debian's, with python3-numpy and python3-scipy
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
export OMPI_MCA_mpi_warn_on_fork=0 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1

echo "== vibra batch: response spectra of $N records =="
lscpu 2>/dev/null | grep -E '^(Model name|CPU\(s\)|Thread)' | sed 's/^/cpu: /'
isa=$(grep -m1 -o -w -E 'avx512f|avx2|sse4_2' /proc/cpuinfo | sort -u | tr '\n' ' ')
echo "isa: $isa(vibra rspec picks its kernel at run time)"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (other work on the machine skews the times)"

$PY - "$W" "$N" <<'EOF'
import sys, numpy as np
w, n = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(2385)
with open(f"{w}/m.csv", "w") as m:
    m.write("id,command,input,options\n")
    for i in range(n):
        dt = rng.choice([0.005, 0.01, 0.02]); k = int(rng.integers(1000, 8001))
        t = np.arange(k) * dt
        x = np.convolve(rng.standard_normal(k), np.ones(5) / 5, mode="same")
        env = (t / (0.2 * t[-1] + dt)) ** 2 * np.exp(-t / (0.3 * t[-1] + dt))
        acc = 3.0 * x * env / max(env.max(), 1e-12)
        np.savetxt(f"{w}/r{i:05d}.csv", np.column_stack([t, acc]), delimiter=",",
                   fmt="%.6f,%.9g", header="time,acc (m/s^2)", comments="")
        m.write(f"r{i:05d},rspec,r{i:05d}.csv,\"--damping 0.05 --periods 0.2:10:100 --quantities sd,psa\"\n")
EOF

now() { date +%s.%N; }
timed() { # timed LABEL CMD...: run; print wall and CPU (user + sys, children included); $T, $C
  label=$1; shift
  /usr/bin/time -f "%e %U %S" -o "$W/time" "$@" >/dev/null 2>"$W/err" ||
    { echo "$label failed: $(tail -3 "$W/err")"; exit 1; }
  T=$(awk '{print $1}' "$W/time"); C=$(awk '{print $2 + $3}' "$W/time")
  printf '%-28s %8.2f s wall %8.2f s CPU\n' "$label" "$T" "$C"
}
timed "vibra batch --jobs 1" "$VIBRA" batch "$W/m.csv" --out "$W/j1.csv" --jobs 1 --quiet; t1=$T; c1=$C
timed "vibra batch --jobs 2" "$VIBRA" batch "$W/m.csv" --out "$W/j2.csv" --jobs 2 --quiet; t2=$T
timed "vibra batch --jobs 1 --fresh" "$VIBRA" batch "$W/m.csv" --out "$W/f1.csv" --jobs 1 --fresh --quiet; tf=$T
tm=""
if command -v mpirun >/dev/null 2>&1; then
  timed "mpirun -n 1 (--jobs 1)" mpirun -n 1 "$VIBRA" batch "$W/m.csv" --out "$W/mpi1.csv" --jobs 1 --quiet
  tm1=$T
  timed "mpirun -n 2 (--jobs 1 each)" mpirun -n 2 "$VIBRA" batch "$W/m.csv" --out "$W/mpi.csv" --jobs 1 --quiet
  tm=$T
fi
py=$($PY "$here/batch_rspec_scipy.py" "$W/m.csv" 0.2 10 100 "$W/check.json")
tp=$(echo "$py" | awk '{print $2}'); cp=$(echo "$py" | awk '{print $4}')
tr=$(echo "$py" | awk '{print $8}'); cr=$(echo "$py" | awk '{print $10}')
printf '%-28s %8.2f s wall %8.2f s CPU\n' "python loop (scipy lfilter)" "$tp" "$cp"
printf '%-28s %8.2f s wall %8.2f s CPU\n' "python read (pandas)" "$tr" "$cr"

$PY - "$W/j1.csv" "$W/check.json" <<'EOF'
import csv, io, json, sys
ref = json.load(open(sys.argv[2]))
worst = 0.0
for r in csv.DictReader(open(sys.argv[1], newline="")):
    if r["id"] not in ref: continue
    rows = [l for l in r["output"].splitlines() if l and not l.startswith("#")]
    got = [float(x["psa_m_s2"]) for x in csv.DictReader(io.StringIO("\n".join(rows)))]
    for g, w in zip(got, ref[r["id"]]):
        worst = max(worst, abs(g - w) / abs(w))
print(f"largest relative PSA difference vibra vs scipy (20 records x 100 periods): {worst:.2e}")
EOF
r() { echo "($1) / ($2)" | bc -l | cut -c1-6; }
echo "ratio python compute only / vibra --jobs 1: $(r "$tp" "$t1") wall, $(r "$cp" "$c1") CPU  (aim >= 20)"
echo "ratio python read + compute / vibra --jobs 1: $(r "$tp + $tr" "$t1") wall, $(r "$cp + $cr" "$c1") CPU"
echo "ratio vibra --fresh / workers (--jobs 1):    $(r "$tf" "$t1")"
echo "speed-up --jobs 1 -> --jobs 2:        $(r "$t1" "$t2")  (aim >= 1.8)"
[ -n "$tm" ] && echo "speed-up --jobs 1 -> mpirun -n 2:     $(r "$t1" "$tm")  (aim >= 1.8)"
[ -n "$tm" ] && echo "speed-up mpirun -n 1 -> -n 2:         $(r "$tm1" "$tm")  (the same launcher start-up in both)"
echo "per record, vibra --jobs 1: $(r "1000 * $t1" "$N") ms wall, $(r "1000 * $c1" "$N") ms CPU; python compute: $(r "1000 * $tp" "$N") ms wall; python read: $(r "1000 * $tr" "$N") ms wall"
