# vibra sdof: the calculator against its closed forms, and bad input.
case_begin "sdof: issue example m=5 k=20 v0=0.02 gives x = 0.01 sin 2t"
run sdof --m 5 --k 20 --v0 0.02 --format json
expect_status 0
expect_number omega_n_rad_s 2 1e-15
expect_number free_amplitude_m 0.01 1e-15
expect_number c_critical_ns_m 20 1e-15
expect_stdout_has '"damping_class": "undamped"'

case_begin "sdof: overdamped has no damped frequency and no x/a resonance"
run sdof --m 5 --k 10 --zeta 2 --format json
expect_status 0
expect_stdout_has '"omega_d_rad_s": null'
expect_stdout_has '"omega_res_displacement_rad_s": null'
expect_stdout_has '"omega_res_acceleration_rad_s": null'
expect_stdout_has '"damping_class": "overdamped"'
if [ -x /usr/bin/python3 ]; then # JSON validity (python3 may be absent)
  /usr/bin/python3 -c 'import json, sys; json.load(sys.stdin)' <"$WORK/stdout" || fail "invalid JSON"
fi

case_begin "sdof: forced response at r = sqrt(2) transmits exactly F0"
run sdof --m 2 --k 800 --zeta 0.3 --F0 7 --freq-hz 4.5015816 --format json
expect_status 0
expect_number force_transmissibility 1 1e-7

case_begin "sdof: table lists the log decrement"
run sdof --m 5 --k 20 --zeta 0.1
expect_status 0
expect_stdout_has 'log_decrement'
expect_stdout_has 'underdamped'

case_begin "sdof: missing --k exits 2 with one line"
run sdof --m 5
expect_status 2
expect_stdout_empty
expect_stderr_one_line

case_begin "sdof: negative mass exits 2"
run sdof --m -5 --k 20
expect_status 2
expect_stdout_empty
expect_stderr_has 'm must'

# Issue 9
case_begin "sdof issue 9: phase lag at undamped resonance is undefined, not 0"
run sdof --m 1 --k 39.47841760435743 --F0 1 --freq-hz 1 --format json
expect_status 0
expect_stdout_has '"phase_lag_rad": null'
run sdof --m 1 --k 39.47841760435743 --F0 1 --freq-hz 1
expect_stdout_has 'phase lag *undefined'

case_begin "sdof issue 9: free response of a critically damped and an overdamped oscillator"
run sdof --m 5 --k 10 --zeta 1 --x0 2 --format json
expect_status 0
expect_stdout_has '"free_response": "x = (C1 + C2 t) exp(s t)"'
expect_number free_c2_m_s 2.8284271247461903 1e-14
run sdof --m 5 --k 10 --zeta 2 --x0 2 --v0 1 --format json
expect_number free_c1_m 2.358824683611183 1e-12
expect_number free_s2_1_s -5.2779168675293686 1e-12

case_begin "sdof issue 9: Q and bandwidth name their response; friction and hysteresis"
run sdof --m 2 --k 800 --zeta 0.05 --F0 30 --freq-hz 3 --friction 5 --loss-factor 0.05 --format json
expect_status 0
expect_stdout_has '"half_power_bandwidth_x_rad_s"'
expect_stdout_has '"c_eq_friction_ns_m"'
expect_number c_eq_hysteretic_ns_m 2.1220659078919377 1e-12
run sdof --m 2 --k 800 --zeta 0.05
expect_stdout_has 'velocity'
run sdof --m 2 --k 800 --friction 5
expect_status 2
