# vibra ema: a simulated roving-response hammer test of examples/three-storey.yaml
# (FRFs by `vibra frf --no-refine`), identified and compared with `vibra modes`;
# formats, plots, report; bad input exits 2 with the message checked.
model="$SRC/examples/three-storey.yaml"
for f in floor1 floor2 floor3; do
  "$VIBRA" frf "$model" --input floor1 --output $f --quantity accelerance --from-hz 0 --to-hz 12 \
    --points 1201 --no-refine --write "$WORK/h_$f.csv"
done
write_file frfs.yaml <<'EOF2'
quantity: accelerance
frfs:
  - {file: h_floor1.csv, point: floor1, direction: +X, reference: floor1}
  - {file: h_floor2.csv, point: floor2, direction: +X, reference: floor1}
  - {file: h_floor3.csv, point: floor3, direction: +X, reference: floor1}
EOF2
"$VIBRA" modes "$model" --damped --format json >"$WORK/modes.json"

# compare_modes TOL_F TOL_Z: every mode of ema.json against modes.json (same count,
# frequencies within TOL_F relative, damping ratios within TOL_Z relative).
compare_modes() {
  python3 - "$WORK/ema.json" "$WORK/modes.json" "$1" "$2" <<'PY' || fail "modes differ from the model's"
import json, sys
e = json.load(open(sys.argv[1])); m = json.load(open(sys.argv[2]))
tf, tz = float(sys.argv[3]), float(sys.argv[4])
em, mm = e["modes"], [x for x in m["modes"] if x.get("kind") == "elastic"]
assert len(em) == len(mm), (len(em), len(mm))
for a, b in zip(em, mm):
    df = abs(a["freq_hz"] / b["freq_hz"] - 1); dz = abs(a["zeta"] / b["zeta"] - 1)
    print("f %.6g vs %.6g (%.3g %%), zeta %.5g vs %.5g (%.3g %%)" % (a["freq_hz"], b["freq_hz"], 100 * df, a["zeta"], b["zeta"], 100 * dz))
    assert df <= tf and dz <= tz
PY
}

case_begin "circle fit recovers the model's modes (0.05 % frequency, 2 % damping)"
run ema "$WORK/frfs.yaml" --method circle --format json
expect_status 0
cp "$WORK/stdout" "$WORK/ema.json"
compare_modes 5e-4 0.02
expect_stdout_has '"method": "circle"'
python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["dofs"]; assert d == ["floor1+X", "floor2+X", "floor3+X"], d' "$WORK/stdout" || fail "dofs"
expect_stdout_has '"auto_mac"'
expect_stdout_has '"fit_error"'
expect_stdout_has '"mpd_deg"'
grep -qi 'nan\|inf' "$WORK/stdout" && fail "NaN or Inf in the JSON"

case_begin "peak picking within 0.2 % frequency, 5 % damping (5 % modal damping, df 0.01 Hz)"
run ema "$WORK/frfs.yaml" --method peak --format json
expect_status 0
cp "$WORK/stdout" "$WORK/ema.json"
compare_modes 2e-3 0.05

case_begin "lscf: stabilisation diagram, selection, LSFD: 0.01 % frequency, 0.5 % damping"
run ema "$WORK/frfs.yaml" --method lscf --format json
expect_status 0
cp "$WORK/stdout" "$WORK/ema.json"
compare_modes 1e-4 5e-3
python3 - "$WORK/ema.json" <<'PY' || fail "stabilisation JSON"
import json, sys
e = json.load(open(sys.argv[1]))
o = e["stabilisation"]["orders"]
assert o[0]["order"] == 2 and o[-1]["order"] == 40, (o[0]["order"], o[-1]["order"])
st = {p["status"] for x in o for p in x["poles"]}
assert "stable" in st and st <= {"new", "freq", "damp", "vec", "stable"}, st
PY

case_begin "lsce: 0.01 % frequency, 0.5 % damping"
run ema "$WORK/frfs.yaml" --method lsce --format json
expect_status 0
cp "$WORK/stdout" "$WORK/ema.json"
compare_modes 1e-4 5e-3

case_begin "lscf --stabilisation: the listing and the diagram figure"
run ema "$WORK/frfs.yaml" --method lscf --stabilisation --plot "$WORK/stab.svg" --plot-data "$WORK/stab.csv"
expect_status 0
expect_stdout_has '^order  40:'
expect_stdout_has '2.1841+'
grep -q '<svg' "$WORK/stab.svg" || fail "no stabilisation SVG"
run ema "$WORK/frfs.yaml" --method circle --figure stab --plot "$WORK/x.svg"
expect_status 2
expect_stderr_has 'makes no diagram'

case_begin "lscf report has the stabilisation diagram"
run ema "$WORK/frfs.yaml" --method lscf --report "$WORK/rl.html"
expect_status 0
grep -q 'Stabilisation diagram' "$WORK/rl.html" || fail "no stabilisation figure in the report"

case_begin "lscf: too few orders for a stable pole exits 1 naming them"
run ema "$WORK/frfs.yaml" --method lscf --order-max 4
expect_status 1
expect_stderr_has 'orders 2..4'

case_begin "circle poles with LSFD and residuals fit every FRF to 1 %"
run ema "$WORK/frfs.yaml" --method circle --lsfd --format json
expect_status 0
python3 - "$WORK/stdout" <<'PY' || fail "fit error above 1 %"
import json, sys
e = json.load(open(sys.argv[1]))
w = max(x["rel_error"] for x in e["fit_error"]); print("worst fit error", w); assert w < 0.01
for m in e["modes"]: assert m["mpc"] > 0.99, m["mpc"]
PY

case_begin "mode shapes: the model's first mode (MAC > 0.999 against vibra modes)"
run ema "$WORK/frfs.yaml" --method circle --lsfd --format json
cp "$WORK/stdout" "$WORK/ema.json"
python3 - "$WORK/ema.json" "$WORK/modes.json" <<'PY' || fail "shape MAC"
import json, sys
e = json.load(open(sys.argv[1])); m = json.load(open(sys.argv[2]))
mm = [x for x in m["modes"] if x.get("kind") == "elastic"]
for a, b in zip(e["modes"], mm):
    u = [complex(s["re"], s["im"]) for s in a["shape"]]
    v = [b["shape"][d] for d in ("floor1", "floor2", "floor3")]
    num = abs(sum(x.conjugate() * y for x, y in zip(u, v))) ** 2
    mac = num / (sum(abs(x) ** 2 for x in u) * sum(y * y for y in v)); print("MAC", mac)
    assert mac > 0.999
PY

case_begin "table by default, with the fit summary"
run ema "$WORK/frfs.yaml" --method circle
expect_status 0
expect_stdout_has 'zeta_pct'
expect_stdout_has 'fit error'

case_begin "plots: shapes on the geometry, MAC, FRF"
run ema "$WORK/frfs.yaml" --method circle --geometry "$SRC/examples/ema/geometry.yaml" --plot "$WORK/shapes.svg"
expect_status 0
grep -q '<svg' "$WORK/shapes.svg" || fail "no SVG written"
run ema "$WORK/frfs.yaml" --method circle --figure mac --plot "$WORK/mac.svg"
expect_status 0
grep -q '<svg' "$WORK/mac.svg" || fail "no MAC SVG"
run ema "$WORK/frfs.yaml" --method circle --lsfd --figure frf --frf 3/1 --plot "$WORK/frf.svg" --plot-data "$WORK/frf.csv"
expect_status 0
grep -q 'synthesised' "$WORK/frf.csv" || fail "plot data lacks the synthesised FRF"

case_begin "report section"
run ema "$WORK/frfs.yaml" --method circle --geometry "$SRC/examples/ema/geometry.yaml" --report "$WORK/r.html"
expect_status 0
grep -q 'Experimental modal analysis' "$WORK/r.html" || fail "no EMA section"
grep -q 'Auto-MAC' "$WORK/r.html" || fail "no MAC table"

case_begin "one CSV: labels from vibra frf's header comment"
run ema "$WORK/h_floor3.csv" --method peak --format json
expect_status 0
python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["dofs"]; assert d == ["floor3"], d' "$WORK/stdout" || fail "dofs"
run ema "$WORK/h_floor3.csv" --method peak --format json --response 3+X --reference 1+X
expect_status 0
python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["dofs"]; assert d == ["3+X"], d' "$WORK/stdout" || fail "dofs"

# ---- bad input ----
case_begin "mismatched grids: both files and the first differing line named"
"$VIBRA" frf "$model" --input floor1 --output floor2 --quantity accelerance --from-hz 0 --to-hz 12 \
  --points 601 --no-refine --write "$WORK/h_coarse.csv"
sed 's/h_floor2.csv/h_coarse.csv/' "$WORK/frfs.yaml" >"$WORK/bad_grid.yaml"
run ema "$WORK/bad_grid.yaml" --method peak
expect_status 2
expect_stderr_has "h_coarse.csv' line 5 has 0.02 Hz where"
expect_stderr_has "h_floor1.csv' line 5 has 0.01 Hz"
expect_stderr_one_line

case_begin "a band with no data"
run ema "$WORK/frfs.yaml" --method peak --band 50:60
expect_status 2
expect_stderr_has 'band 50:60 Hz holds 0 lines'

case_begin "refined grid of vibra frf: refused at its line, suggesting --no-refine"
"$VIBRA" frf "$model" --input floor1 --output floor3 --quantity accelerance --from-hz 0 --to-hz 12 \
  --points 121 --write "$WORK/refined.csv"
run ema "$WORK/refined.csv"
expect_status 2
expect_stderr_has 'not uniform'
expect_stderr_has '\-\-no-refine'
expect_stderr_has "refined.csv' line [0-9]"

case_begin "non-rectangular set: the missing pairs listed"
write_file rect.yaml <<'EOF2'
frfs:
  - {file: h_floor1.csv, point: floor1, direction: +X, reference: floor1}
  - {file: h_floor2.csv, point: floor2, direction: +X, reference: floor1}
  - {file: h_floor3.csv, point: floor3, direction: +X, reference: floor2}
EOF2
run ema "$WORK/rect.yaml"
expect_status 2
expect_stderr_has 'not rectangular'
expect_stderr_has 'floor3+X/floor1+X'
expect_stderr_has 'floor1+X/floor2+X'

case_begin "manifest: unknown key, missing file, bad direction"
write_file key.yaml <<'EOF2'
frfs:
  - {file: h_floor1.csv, point: floor1, dirction: +X, reference: floor1}
EOF2
run ema "$WORK/key.yaml"
expect_status 2
expect_stderr_has "line 2"
expect_stderr_has "dirction"
write_file nofile.yaml <<'EOF2'
frfs:
  - {file: nothere.csv, point: floor1, reference: floor1}
EOF2
run ema "$WORK/nofile.yaml"
[ "$STATUS" -ne 0 ] || fail "a missing file passed"
expect_stderr_has 'nothere.csv'
write_file dir.yaml <<'EOF2'
frfs:
  - {file: h_floor1.csv, point: floor1, direction: up, reference: floor1}
EOF2
run ema "$WORK/dir.yaml"
expect_status 2
expect_stderr_has "direction 'up'"

case_begin "bad options exit 2"
run ema "$WORK/frfs.yaml" --band 5
expect_status 2
run ema "$WORK/frfs.yaml" --method prony
expect_status 2
run ema "$WORK/frfs.yaml" --order-min 0
expect_status 2

case_begin "real UFF PSD records (pyuff sample) are refused: no FRF among them"
psd="$SRC/../shared/refdata/pyuff/sample_dataset58_psd.uff"
if [ -r "$psd" ]; then
  run ema "$psd"
  expect_status 2
  expect_stderr_has 'no FRF (function type 4)'
  expect_stderr_has 'PSD (function type 9)'
fi

case_begin "UFF 58 and 58b FRF records: one SDOF mode (12.3 Hz, 2 %) by the circle fit, exactly"
for f in ascii-two-frfs binary-two-frfs; do
  run ema "$SRC/tests/fuzz/corpus/frfset_uff/$f.uff" --method circle --format json
  expect_status 0
  expect_number freq_hz 12.3 1e-5
  expect_number zeta 0.02 1e-4
done
