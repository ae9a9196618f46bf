#!/usr/bin/env bash
# `aerobull calibrate` end to end: bad files rejected with one line and nothing written (exit 2),
# --dry-run, an output folder that cannot be made (exit 3), a real K_x fit on short_push whose
# target is the force of a run at the paper's K_x = 22 N/m (exit 0, all outputs), and two runs
# (--jobs 1, --jobs 2) giving byte-identical fitted.yaml.
# Usage: calibrate_cli_test.sh AEROBULL_BINARY SOURCE_DIR
set -u
bin=$1 src=$2
data=$src/test/scenarios/calibration/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }

expect_rejected() {  # name, expected line pattern, calibration file
  local name=$1 pattern=$2 file=$3
  "$bin" calibrate "$file" --out "$tmp/rejected" >"$tmp/o" 2>"$tmp/e"; local rc=$?
  [[ $rc == 2 ]] && ok "$name exits 2" || bad "$name exit code $rc"
  [[ $(wc -l <"$tmp/e") == 1 ]] && grep -qE "$pattern" "$tmp/e" && ok "$name: one clear line" \
    || { bad "$name message"; cat "$tmp/e"; }
  [[ ! -e $tmp/rejected ]] && ok "$name: nothing written" || bad "$name: output written"
}
expect_rejected "bound outside the allowed range" \
  'bad_bound.yaml:4: parameters\[0\]\.max: .*out of range \(allowed: .*\) in \.\./\.\./data/short_push\.yaml' \
  "$data/bad_bound.yaml"
expect_rejected "empty targets" \
  'bad_empty_targets.yaml:5: targets: must be a non-empty list \(allowed: ' "$data/bad_empty_targets.yaml"
expect_rejected "unknown key" \
  'bad_unknown_key.yaml:2: optimizer\.tolerance: unknown key \(allowed: algorithm, max_evals, rel_tol, initial_step\)' \
  "$data/bad_unknown_key.yaml"
expect_rejected "missing file" '^nowhere\.yaml:0: \(file\): cannot open' nowhere.yaml

# the target: the push force of short_push at the paper's gains (K_x = 22 N/m), seed 3
"$bin" run "$src/test/scenarios/data/short_push.yaml" --no-plots --out "$tmp/ref" >/dev/null 2>&1
force=$(sed -n '/"name": "push"/,/force_mean_N/s/.*"force_mean_N": \([-0-9.e]*\).*/\1/p' "$tmp/ref/summary.json")
[[ -n $force ]] && ok "reference run: push force $force N" || bad "no reference force"
# kx_fit names ../../data/short_push.yaml: the same layout below $tmp
mkdir -p "$tmp/a/b" "$tmp/data"
cp "$src/test/scenarios/data/short_push.yaml" "$tmp/data/"
sed "s/FORCE/$force/" "$data/kx_fit.yaml.in" >"$tmp/a/b/kx_fit.yaml"
cal=$tmp/a/b/kx_fit.yaml

# --dry-run: the plan, nothing run or written
"$bin" calibrate "$cal" --dry-run --out "$tmp/dry" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && ok "--dry-run exits 0" || { bad "--dry-run exit $rc"; cat "$tmp/e"; }
grep -q '^parameters (1):' "$tmp/o" && grep -q 'K_x_N_m: initial 35, bounds \[10, 40\]' "$tmp/o" \
  && grep -q '^targets (1):' "$tmp/o" && grep -q '^scenarios (1' "$tmp/o" \
  && ok "--dry-run prints parameters, scenarios, targets" || { bad "--dry-run plan"; cat "$tmp/o"; }
[[ ! -e $tmp/dry ]] && ok "--dry-run writes nothing" || bad "--dry-run wrote"

# an output folder that cannot be made: exit 3, one line
touch "$tmp/file"
"$bin" calibrate "$cal" --max-evals 1 --out "$tmp/file/out" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 3 ]] && ok "unwritable --out exits 3" || { bad "unwritable --out exit $rc"; cat "$tmp/e"; }

# the fit, twice: K_x back to 22 N/m, the same bytes with 1 and 2 jobs
"$bin" calibrate "$cal" --jobs 1 --out "$tmp/fit1" >"$tmp/o1" 2>"$tmp/e1"; rc=$?
[[ $rc == 0 ]] && ok "calibrate exits 0" || { bad "calibrate exit $rc"; cat "$tmp/e1"; }
for f in fitted.yaml residuals.md convergence.csv convergence.png calibration.json; do
  [[ -s $tmp/fit1/$f ]] && ok "wrote $f" || bad "missing $f"
done
ls -A "$tmp/fit1" | grep -q '^\.' && bad "temporary files left" || ok "no temporary files left"
kx=$(sed -n 's/.*K_x_N_m: \([0-9.e+-]*\)}.*/\1/p' "$tmp/fit1/fitted.yaml")
# kKxRecoveryTol_N_m of test/common/tolerances.hpp (calibration): 0.05 N / 0.6 m + 10 x 1e-3 x 30 N/m
awk -v k="$kx" 'BEGIN { exit !(k > 22 - 0.3833 && k < 22 + 0.3833) }' \
  && ok "fitted K_x = $kx N/m (22 expected)" || { bad "fitted K_x = '$kx'"; cat "$tmp/fit1/fitted.yaml"; }
grep -q '"command": "aerobull calibrate ' "$tmp/fit1/calibration.json" \
  && ok "calibration.json holds the command" || bad "no command in calibration.json"
"$bin" calibrate "$cal" --jobs 2 --out "$tmp/fit2" >/dev/null 2>"$tmp/e2"; rc=$?
[[ $rc == 0 ]] && cmp -s "$tmp/fit1/fitted.yaml" "$tmp/fit2/fitted.yaml" \
  && cmp -s "$tmp/fit1/convergence.csv" "$tmp/fit2/convergence.csv" \
  && ok "two runs: byte-identical fitted.yaml and convergence.csv" || bad "runs differ (exit $rc)"

echo "$pass passed, $fail failed"
((fail == 0))
