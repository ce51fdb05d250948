# Issue 9: commands used in pipelines. Each case feeds one vibra command's
# output to another and checks the consumer reads vibra's own column names,
# honours --channel, and refuses what it cannot interpret (exit 2, naming the
# file, line and column). Reference values are closed forms of the SDOF
# m = 5 kg, k = 20 N/m, c = 2 N s/m: fn = 1/pi Hz = 0.318310 Hz, zeta = 0.1.
FN=0.31830988618379067

# nth "key": number of stdout (helper for comparing two runs)
json_value() { grep -o "\"$1\": [-+0-9.eE]*" "$WORK/stdout" | sed -n "${2:-1}p" | sed 's/.*: //'; }

write_file sdof.yaml <<'EOF2'
name: sdof, zeta 0.1
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
dampers:
  - {between: [ground, x], c: 2.0}
EOF2
# The same SDOF released with v0 = 0.2 m/s: an impulse of m v0 = 1 N s at t = 0.
{ cat "$WORK/sdof.yaml"; printf 'initial:\n  - {dof: x, x: 0.0, v: 0.2}\n'; } >"$WORK/free.yaml"

case_begin "frf -> damping: |H| from abs, not re (zeta 0.1, fn 1/pi Hz)"
run frf "$WORK/sdof.yaml" --input x --output x --write "$WORK/frf.csv"
expect_status 0
run damping "$WORK/frf.csv" --method halfpower --format json
expect_status 0
expect_number zeta 0.1 1e-4
expect_number freq_hz "$FN" 1e-4

case_begin "frf -> damping: --channel abs is honoured, --channel re refused"
run damping "$WORK/frf.csv" --method halfpower --channel abs --format json
expect_status 0
expect_number zeta 0.1 1e-4
run damping "$WORK/frf.csv" --method halfpower --channel re
expect_status 2
expect_stderr_has "frf.csv' line 3"
expect_stderr_has "'re' is not a magnitude"
run damping "$WORK/frf.csv" --method halfpower --channel H
expect_status 2
expect_stderr_has "no column 'H'"

case_begin "frf -> damping: |H| = sqrt(re^2 + im^2) when only re and im are given"
grep -v '^#' "$WORK/frf.csv" | cut -d, -f1-3 >"$WORK/reim.csv"
run damping "$WORK/reim.csv" --method halfpower --format json
expect_status 0
expect_number zeta 0.1 1e-4
expect_number freq_hz "$FN" 1e-4

case_begin "frequency tables are refused by the time-signal commands and logdec"
run damping "$WORK/frf.csv" --method logdec
expect_status 2
expect_stderr_has "frf.csv' line 3: freq_hz: a frequency table"
run spectrum "$WORK/frf.csv" --fs 100
expect_status 2
expect_stderr_has "a frequency table"
run levels "$WORK/frf.csv" --fs 100
expect_status 2

case_begin "a frequency table with no telling magnitude column is refused"
write_file two.csv <<'EOF2'
freq_hz,a,b
0.1,1,2
0.2,2,3
0.3,1,2
EOF2
run damping "$WORK/two.csv" --method halfpower
expect_status 2
expect_stderr_has "two.csv' line 1: cannot tell which column is the magnitude"
expect_stderr_has "channel"

case_begin "simulate -> frf-estimate -> damping (impulse response, H1 over one record)"
run simulate "$WORK/free.yaml" --duration 409.6 --dt 0.05 --write "$WORK/free.csv"
expect_status 0
awk -F, '/^t_s/ { print "t_s,force_n" } /^[0-9]/ { print $1 "," (n++ ? 0 : 20) }' \
  "$WORK/free.csv" >"$WORK/force.csv"   # 1 N s in one 0.05 s sample
run frf-estimate "$WORK/force.csv" "$WORK/free.csv" --output-channel x_disp_m --window rect \
  --nfft 8192 --output "$WORK/h1.csv"
expect_status 0
run damping "$WORK/h1.csv" --method halfpower --format json
expect_status 0
expect_number zeta 0.1 1e-3
expect_number freq_hz "$FN" 1e-3
run damping "$WORK/h1.csv" --method halfpower --channel h1_re
expect_status 2
expect_stderr_has "'h1_re' is not a magnitude"

case_begin "spectrum -> damping: amplitude as is, PSD through its square root"
run spectrum "$WORK/free.csv" --channel x_disp_m --window rect --nfft 8192 --output "$WORK/sp.csv"
expect_status 0
grep -q '^freq_hz,amplitude_peak_m$' "$WORK/sp.csv" || fail "spectrum column is not amplitude_peak_m"
run damping "$WORK/sp.csv" --method halfpower --format json
expect_status 0
expect_number zeta 0.1 1e-3
run spectrum "$WORK/free.csv" --channel x_disp_m --window rect --nfft 8192 --scaling psd \
  --output "$WORK/psd.csv"
expect_status 0
run damping "$WORK/psd.csv" --method halfpower --format json
expect_status 0
expect_number zeta 0.1 1e-3
expect_number freq_hz "$FN" 1e-3

case_begin "simulate -> damping: logdec and fit on the displacement column"
run damping "$WORK/free.csv" --channel x_disp_m --method logdec --format json
expect_status 0
expect_number zeta 0.1 1e-4
run damping "$WORK/free.csv" --channel x_disp_m --method fit --format json
expect_status 0
expect_number zeta 0.1 1e-6

# Forced response at 0.25 Hz (fs 16 Hz, nfft 4096: the line falls on bin 64):
# X = (F/k) / sqrt((1 - r^2)^2 + (2 zeta r)^2), r = 0.25 pi; A = X (pi/2)^2, V = X pi/2.
{ cat "$WORK/sdof.yaml"
  printf 'loads:\n  - {dof: x, harmonic: {amplitude: 1.0, freq_hz: 0.25, phase_deg: 0}}\n'; } \
  >"$WORK/forced.yaml"
X=$(awk 'BEGIN { r = atan2(0, -1) / 4; print 0.05 / sqrt((1 - r * r) ^ 2 + (0.2 * r) ^ 2) }')
A=$(awk -v x="$X" 'BEGIN { w = atan2(0, -1) / 2; print x * w * w }')
V=$(awk -v x="$X" 'BEGIN { print x * atan2(0, -1) / 2 }')

case_begin "simulate -> spectrum: unit from the column name, amplitude of the steady state"
run simulate "$WORK/forced.yaml" --duration 1024 --dt 0.0625 --write "$WORK/forced.csv"
expect_status 0
grep -q '^t_s,x_disp_m,x_vel_m_s,x_acc_m_s2$' "$WORK/forced.csv" || fail "simulate header"
run spectrum "$WORK/forced.csv" --channel x_acc_m_s2 --nfft 4096
expect_status 0
expect_stdout_has '^freq_hz,amplitude_peak_m_s2$'
expect_near "$(csv_field 65 2)" "$A" 0.01 "acceleration amplitude at 0.25 Hz"
run spectrum "$WORK/forced.csv" --channel x_vel_m_s --nfft 4096
expect_status 0
expect_stdout_has '^freq_hz,amplitude_peak_m_s$'
expect_near "$(csv_field 65 2)" "$V" 0.01 "velocity amplitude at 0.25 Hz"

case_begin "simulate -> levels: rms in the unit of the column name"
run levels "$WORK/forced.csv" --channel x_vel_m_s --format json
expect_status 0
expect_stdout_has '"unit": "m/s"'
expect_number rms "$(awk -v v="$V" 'BEGIN { print v / sqrt(2) }')" 0.01
run levels "$WORK/forced.csv" --channel x_acc_m_s2 --format json
expect_status 0
expect_stdout_has '"unit": "m/s^2"'
expect_number rms "$(awk -v a="$A" 'BEGIN { print a / sqrt(2) }')" 0.01

case_begin "simulate -> rspec / gm / srs: the acceleration column by name; a displacement refused"
run rspec "$WORK/forced.csv"
expect_status 2
expect_stderr_has "column 'x_disp_m' holds m, not an acceleration"
run gm "$WORK/forced.csv" --column x_acc_m_s2 --format json
expect_status 0
pga=$(json_value pga_m_s2)
amax=$(awk -F, '/^[0-9]/ { a = $4 < 0 ? -$4 : $4; if (a > m) m = a } END { printf "%.17g", m }' \
  "$WORK/forced.csv")
expect_near "$pga" "$amax" 1e-12 "gm PGA vs the largest |x_acc_m_s2|"
run rspec "$WORK/forced.csv" --column x_acc_m_s2 --periods 0.01:0.02:2
expect_status 0
expect_stdout_has 'units in file m/s2'
expect_near "$(csv_field 1 8)" "$amax" 0.01 "PSA(0.01 s) vs PGA"
run srs "$WORK/forced.csv" --column 3 --freqs 1:2
expect_status 0

case_begin "rspec -> rsa: units from the column name (accel_g), PSA carried over exactly"
printf '3.1415926535897931\n3.3\n' >"$WORK/periods.txt"   # T of the SDOF, 2 pi sqrt(m/k) = pi
run rspec "$SRC/examples/data/ground-accel.csv" --periods-file "$WORK/periods.txt" \
  --damping 0.02,0.05 --format csv
expect_status 0
cp "$WORK/stdout" "$WORK/rs.csv"
psa=$(grep '^0.05,3.14' "$WORK/rs.csv" | cut -d, -f8)
run rsa "$WORK/sdof.yaml" --spectrum "$WORK/rs.csv" --format json
expect_status 0
expect_number psa_m_s2 "$psa" 1e-12
expect_number sd_m "$(awk -v a="$psa" 'BEGIN { printf "%.17g", a / 4 }')" 1e-12
run rsa "$WORK/sdof.yaml" --spectrum "$WORK/rs.csv" --damping 0.03
expect_status 2
expect_stderr_has 'damping 0.03'
expect_stderr_has 'the file has damping 0.02, 0.05'

case_begin "design spectrum in g (psa_g) -> rsa: the same base shear as in m/s2"
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$SRC/examples/design-spectrum.csv" --format json
expect_status 0
want=$(json_value base_shear_n)
grep -v '^#' "$SRC/examples/design-spectrum.csv" |
  awk -F, 'NR == 1 { print "period_s,psa_g"; next } { printf "%s,%.17g\n", $1, $2 / 9.80665 }' \
  >"$WORK/psa_g.csv"
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/psa_g.csv" --format json
expect_status 0
expect_number base_shear_n "$want" 1e-12

case_begin "spectrum --spectrogram output is refused as a time signal"
run spectrum "$WORK/forced.csv" --channel x_acc_m_s2 --spectrogram --nfft 256 --output "$WORK/sg.csv"
expect_status 0
run levels "$WORK/sg.csv"
expect_status 2
expect_stderr_has "sg.csv' line [0-9]*: freq_hz: a frequency table"

case_begin "spectrum -> rspec / gm is refused: a frequency table is not a record"
run spectrum "$WORK/forced.csv" --channel x_acc_m_s2 --nfft 4096 --output "$WORK/spa.csv"
expect_status 0
run rspec "$WORK/spa.csv"
expect_status 2
expect_stderr_has "spa.csv' line [0-9]*: column 1 is 'freq_hz': a frequency table"
run gm "$WORK/spa.csv" --units m/s2
expect_status 2
expect_stderr_has "a frequency table"

case_begin "simulate -> levels: the velocity column gives the overall velocity directly"
vrms=$(awk -v v="$V" 'BEGIN { printf "%.17g", 1000 * v / sqrt(2) }')
run levels "$WORK/forced.csv" --channel x_vel_m_s --nfft 4096 --band 0.1-7.9 --group 2 --format json
expect_status 0
expect_stdout_has '"velocity_from": "velocity"'
expect_number velocity_rms_mm_s "$vrms" 0.002
expect_stdout_has '"zone": "D"'
run levels "$WORK/forced.csv" --channel x_acc_m_s2 --nfft 4096 --band 0.1-7.9 --format json
expect_status 0
expect_stdout_has '"velocity_from": "acceleration"'
expect_number velocity_rms_mm_s "$vrms" 0.002
run levels "$WORK/forced.csv" --channel x_disp_m --group 2
expect_status 2
expect_stderr_has "needs an acceleration (m/s^2, g) or a velocity"

case_begin "simulate -> analyze: a velocity column is refused, naming file, channel and unit"
run analyze "$WORK/forced.csv" --channel x_vel_m_s --rpm 15
expect_status 2
expect_stderr_has "forced.csv' channel 'x_vel_m_s' is in m/s: the diagnosis needs an acceleration"
run analyze "$WORK/forced.csv" --channel x_acc_m_s2 --rpm 15 --format json
expect_status 0
expect_stdout_has '"channel": "x_acc_m_s2"'
