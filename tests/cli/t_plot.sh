# --plot / --plot-data on `vibra modes`, and `vibra report`. Without PLplot both
# must refuse with exit 2 and say why; with it the cases below run.
"$VIBRA" modes "$SRC/examples/sdof.yaml" --plot "$WORK/probe.svg" >/dev/null 2>"$WORK/probe.err"
if grep -q 'PLplot' "$WORK/probe.err"; then
  case_begin "without PLplot, --plot and report exit 2"
  run modes "$SRC/examples/sdof.yaml" --plot "$WORK/m.svg"
  expect_status 2
  expect_stdout_empty
  run report "$SRC/examples/sdof.yaml" -o "$WORK/r.html"
  expect_status 2
else

case_begin "modes --plot draws three mode shapes as SVG"
run modes "$SRC/examples/three-storey.yaml" --plot "$WORK/modes.svg" --plot-data "$WORK/modes.csv"
expect_status 0
expect_stdout_has 'freq_hz'
xmllint --noout "$WORK/modes.svg" 2>/dev/null || fail "modes.svg does not parse as XML"
n=$(grep -c 'fill:none;[^"]*stroke:rgb(0%,44.705882%,69.803922%)' "$WORK/modes.svg")
[ "$n" -eq 3 ] || fail "$n mode-shape lines, want 3"
rows=$(wc -l <"$WORK/modes.csv")
[ "$rows" -eq 13 ] || fail "modes.csv has $rows lines, want header + 3 modes x 4 levels"
grep -q '^1,1,mode 1 · 2.18[0-9]* Hz,0,0,$' "$WORK/modes.csv" || fail "ground point of mode 1 missing"

case_begin "png and pdf by extension"
run modes "$SRC/examples/three-storey.yaml" --plot "$WORK/m.png"
expect_status 0
head -c 8 "$WORK/m.png" | od -c | grep -q 'P   N   G' || fail "not a PNG"
run modes "$SRC/examples/three-storey.yaml" --plot "$WORK/m.pdf"
expect_status 0
[ "$(head -c 4 "$WORK/m.pdf")" = "%PDF" ] || fail "not a PDF"

case_begin "unknown plot extension exits 2 before any output"
run modes "$SRC/examples/three-storey.yaml" --plot "$WORK/m.jpg"
expect_status 2
expect_stdout_empty
expect_stderr_one_line
expect_stderr_has '.svg, .png or .pdf'
[ ! -e "$WORK/m.jpg" ] || fail "m.jpg was created"

case_begin "plot into a missing directory exits 3, nothing on stdout"
run modes "$SRC/examples/three-storey.yaml" --plot "$WORK/no/such/dir/m.svg"
expect_status 3
expect_stdout_empty
expect_stderr_has "m.svg"

# vibra report

case_begin "report writes one self-contained HTML page"
run report "$SRC/examples/three-storey.yaml" -o "$WORK/r.html"
expect_status 0
expect_stdout_empty
grep -q '<svg' "$WORK/r.html" || fail "no inline SVG"
grep -q 'Natural frequencies' "$WORK/r.html" || fail "no modes table"
grep -qiE '<script|<img|<link' "$WORK/r.html" && fail "external resources"

case_begin "report --output long form and --title"
run report "$SRC/examples/two-dof.yaml" --output "$WORK/t.html" --title "Design review"
expect_status 0
grep -q '<h1>Design review</h1>' "$WORK/t.html" || fail "title not used"

case_begin "report without -o exits 2"
run report "$SRC/examples/three-storey.yaml"
expect_status 2
expect_stdout_empty
expect_stderr_one_line

case_begin "report of a missing model exits 3, no file"
run report "$WORK/none.yaml" -o "$WORK/none.html"
expect_status 3
[ ! -e "$WORK/none.html" ] || fail "none.html was written"

fi
