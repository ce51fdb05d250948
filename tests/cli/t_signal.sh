# vibra spectrum / levels / analyze / damping / frf-estimate: synthetic inputs
# with known answers, bad input, and (when present) the CWRU and UFF records.
sine_csv() { # sine_csv FILE AMPLITUDE FREQ FS N
  awk -v a="$2" -v f="$3" -v fs="$4" -v n="$5" 'BEGIN { print "time_s,acc";
    for (i = 0; i < n; i++) printf "%.9f,%.12g\n", i / fs, a * sin(2 * 3.14159265358979 * f * i / fs + 0.3) }' >"$1"
}
sine_csv "$WORK/sine.csv" 2.5 123.4 2048 32768
sh "$SRC/examples/make-signal.sh" "$WORK/machine.csv" 4 12800

case_begin "flat-top reads a sine's amplitude (first peak value)"
run spectrum "$WORK/sine.csv" --window flattop --nfft 2048 --format json --peaks 1
expect_status 0
expect_number value 2.5 1e-3
expect_number freq_hz 123.4 1e-3
expect_stdout_has '"column": "amplitude_peak_m_s2"'

case_begin "csv names quantity and unit and states the scaling"
run spectrum "$WORK/sine.csv" --scaling psd
expect_status 0
expect_stdout_has '^freq_hz,psd_m2_s4_per_hz$'
expect_stdout_has '^# one-sided power spectral density'
expect_stdout_has 'ENBW 1.5 bins'

case_begin "integration to velocity: A / (2 pi f) peak"
run spectrum "$WORK/sine.csv" --integrate velocity --format json --peaks 1 --nfft 4096
expect_status 0
expect_number value 0.0032244 2e-3
expect_stdout_has '"column": "amplitude_peak_m_s"'

case_begin "spectrogram csv"
run spectrum "$WORK/sine.csv" --spectrogram --nfft 1024 --overlap 0
expect_status 0
expect_stdout_has '^time_s,freq_hz,amplitude_peak_m_s2$'

case_begin "output file written whole"
run spectrum "$WORK/sine.csv" --output "$WORK/spec.csv"
expect_status 0
expect_stdout_empty
[ -s "$WORK/spec.csv" ] || fail "no output file"

case_begin "levels: sine statistics and ISO zone"
run levels "$WORK/machine.csv" --group 2 --foundation rigid --format json
expect_status 0
expect_number velocity_rms_mm_s 4.05 0.01
expect_stdout_has '"zone": "C"'
run levels "$WORK/sine.csv" --format json --octave 3
expect_status 0
expect_number overall_db 124.9485 1e-4
expect_stdout_has '"band_sum_db"'
expect_number rms 1.767767 1e-4
expect_number crest_factor 1.41421 1e-3
expect_number kurtosis 1.5 1e-3
expect_stdout_has '"standard": "IEC 61260-1:2014 base 10"'

case_begin "analyze names the outer race and unbalance of the example machine"
run analyze "$WORK/machine.csv" --rpm 1480 --bearing-geometry n=9,d=0.3126,D=1.537,angle=0 --format json
expect_status 0
expect_stdout_has '"fault": "outer race"'
expect_stdout_has '"fault": "unbalance"'
expect_number rpm 1480 1e-9
run analyze "$WORK/machine.csv" --format json
expect_status 0
expect_stdout_has '"shaft_estimated": true'
expect_stderr_has 'estimate'

case_begin "damping of a free decay: zeta 0.05"
awk 'BEGIN { print "t,x"; pi = 3.14159265358979; z = 0.05; wn = 2 * pi * 12; wd = wn * sqrt(1 - z * z);
  for (i = 0; i < 8000; i++) { t = i / 1000; printf "%.6f,%.12g\n", t, exp(-z * wn * t) * sin(wd * t) } }' >"$WORK/decay.csv"
run damping "$WORK/decay.csv" --method logdec --format json
expect_status 0
expect_number zeta 0.05 1e-3
expect_number freq_hz 12 1e-4
run damping "$WORK/decay.csv" --method fit --format json
expect_status 0
expect_number zeta 0.05 1e-6

case_begin "frf-estimate then half-power damping"
awk -v dir="$WORK" 'BEGIN { srand(3); fs = 1000; pi = 3.14159265358979; m = 2; wn = 2 * pi * 50; z = 0.05;
  k = m * wn * wn; c = 2 * z * m * wn; K = 2 * fs; a0 = m * K * K + c * K + k; a1 = (2 * k - 2 * m * K * K) / a0;
  a2 = (m * K * K - c * K + k) / a0; print "t,force" > dir "/in.csv"; print "t,disp" > dir "/out.csv";
  for (i = 0; i < 100000; i++) { x = rand() - 0.5; y = (x + 2 * x1 + x2) / a0 - a1 * y1 - a2 * y2;
    x2 = x1; x1 = x; y2 = y1; y1 = y; printf "%.6f,%.12g\n", i / fs, x > dir "/in.csv";
    printf "%.6f,%.12g\n", i / fs, y > dir "/out.csv" } }'
run frf-estimate "$WORK/in.csv" "$WORK/out.csv" --nfft 8192 --output "$WORK/frf.csv"
expect_status 0
run damping "$WORK/frf.csv" --method halfpower --band 20-100 --format json
expect_status 0
expect_number zeta 0.049 0.02

case_begin "bad input: empty file"
: >"$WORK/empty.csv"
run spectrum "$WORK/empty.csv" --fs 100
expect_status 2
expect_stdout_empty
expect_stderr_one_line
expect_stderr_has "no samples"

case_begin "bad input: text in a numeric column names the line"
printf 't,a\n0,1\n0.001,2\n0.002,abc\n0.003,4\n' >"$WORK/text.csv"
run levels "$WORK/text.csv"
expect_status 2
expect_stdout_empty
expect_stderr_has "line 4"
expect_stderr_one_line

case_begin "bad input: NaN sample"
printf 't,a\n0,1\n0.001,nan\n0.002,3\n' >"$WORK/nan.csv"
run spectrum "$WORK/nan.csv"
expect_status 2
expect_stderr_has "line 3"

case_begin "bad input: fs <= 0"
run spectrum "$WORK/sine.csv" --fs 0
expect_status 2
expect_stderr_one_line
run spectrum "$WORK/sine.csv" --fs -5
expect_status 2

case_begin "bad input: nfft larger than the record"
run spectrum "$WORK/sine.csv" --nfft 65536
expect_status 2
expect_stdout_empty
expect_stderr_has "larger than the record"

case_begin "bad input: band above Nyquist"
run levels "$WORK/sine.csv" --band 10-5000
expect_status 2
expect_stderr_has "Nyquist"
run analyze "$WORK/machine.csv" --rpm 1480 --bearing BPFO=3.58,BPFI=5.41,BSF=2.35,FTF=0.39 --env-band 5000-9000
expect_status 2
expect_stderr_has "Nyquist"

case_begin "bad input: unreadable file exits 3"
run spectrum "$WORK/nonexistent.csv" --fs 100
expect_status 3
expect_stdout_empty

case_begin "bad input: bad option values"
run analyze "$WORK/machine.csv" --bearing BPFO=x
expect_status 2
run spectrum "$WORK/sine.csv" --window hanning
expect_status 2
run damping "$WORK/decay.csv"
expect_status 2

REF=${VIBRA_REFDATA:-$SRC/../shared/refdata}
if [ -f "$REF/cwru/12k_DE_OR007at6_0.mat" ]; then
  case_begin "CWRU outer race 0.007 in: envelope line at BPFO, fault named"
  run analyze "$REF/cwru/12k_DE_OR007at6_0.mat" --fs 12000 --unit g --rpm 1796 \
    --bearing BPFO=3.5848,BPFI=5.4152,BSF=2.3568,FTF=0.39828 --format json
  expect_status 0
  expect_stdout_has '"fault": "outer race"'
fi
if [ -f "$REF/pyuff/Sample_UFF58b_bin.uff" ]; then
  case_begin "UFF 58 ASCII and binary give the same levels"
  run levels "$REF/pyuff/Sample_UFF58_ascii.uff" --format json
  expect_status 0
  a=$(grep -o '"rms": [-+0-9.eE]*' "$WORK/stdout" | head -1 | sed 's/.*: //')
  run levels "$REF/pyuff/Sample_UFF58b_bin.uff" --format json
  expect_status 0
  expect_number rms "$a" 1e-5
fi

case_begin "plots: spectrum, spectrogram and diagnosis figures"
run spectrum "$WORK/sine.csv" --plot "$WORK/spec.svg" --output "$WORK/s.csv"
expect_status 0
[ -s "$WORK/spec.svg" ] || fail "no spectrum plot"
run spectrum "$WORK/sine.csv" --spectrogram --nfft 1024 --plot "$WORK/sg.svg" --output "$WORK/sg.csv"
expect_status 0
[ -s "$WORK/sg.svg" ] || fail "no spectrogram plot"
run analyze "$WORK/machine.csv" --rpm 1480 --bearing-geometry n=9,d=0.3126,D=1.537,angle=0 --plot "$WORK/d.svg"
expect_status 0
[ -s "$WORK/d.svg" ] || fail "no diagnosis plot"
run spectrum "$WORK/sine.csv" --plot "$WORK/spec.gif"
expect_status 2
expect_stdout_empty

case_begin "levels: acceleration in g gives the same velocity as in m/s^2"
awk -F, 'NR == 1 { print; next } { printf "%s,%.12g\n", $1, $2 / 9.80665 }' "$WORK/machine.csv" >"$WORK/machine_g.csv"
run levels "$WORK/machine.csv" --format json
v=$(grep -o '"velocity_rms_mm_s": [-+0-9.eE]*' "$WORK/stdout" | sed 's/.*: //')
run levels "$WORK/machine_g.csv" --unit g --format json
expect_status 0
expect_number velocity_rms_mm_s "$v" 1e-9

case_begin "report of a signal file: levels, ISO zone, findings, figure"
run report "$WORK/machine.csv" -o "$WORK/r.html" --rpm 1480 --bearing-geometry n=9,d=0.3126,D=1.537,angle=0 --group 2
expect_status 0
grep -q 'outer race' "$WORK/r.html" || fail "report lacks the outer-race finding"
grep -q 'zone C' "$WORK/r.html" || fail "report lacks the ISO zone"
grep -q '<svg' "$WORK/r.html" || fail "report lacks the figure"
run report "$WORK/machine.csv" -o "$WORK/r2.html" --rpm -5
expect_status 2

case_begin "output to a FIFO writes into it and leaves it a FIFO (never renamed over)"
mkfifo "$WORK/pipe"
cat "$WORK/pipe" >"$WORK/pipe.out" &
run spectrum "$WORK/sine.csv" --output "$WORK/pipe"
wait
expect_status 0
[ -p "$WORK/pipe" ] || fail "the FIFO was replaced"
grep -q '^freq_hz,' "$WORK/pipe.out" || fail "nothing came through the FIFO"
