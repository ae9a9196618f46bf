#!/usr/bin/env bash
# End-to-end checks of the aerobull command: exit codes, one-line errors, no partial output.
# Usage: cli_test.sh AEROBULL_BINARY SOURCE_DIR
set -u
bin=$1 src=$2
data=$src/test/scenarios/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }

# an invalid scenario: exit 2, one line naming file:line: field (allowed ...), nothing written
"$bin" run "$data/broken_field.yaml" --out "$tmp/broken" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 ]] && ok "invalid scenario exits 2" || bad "invalid scenario exit code $rc"
[[ $(wc -l <"$tmp/e") == 1 ]] && grep -qE '^.*broken_field.yaml:5: phases\[1\]\.plate_m: 0\.5 is out of range \(allowed: \[0, 0\.18\]\)$' "$tmp/e" \
  && ok "one error line with file, line, field and range" || { bad "error line"; cat "$tmp/e"; }
[[ ! -e $tmp/broken ]] && ok "nothing written for an invalid scenario" || bad "output folder created"

# a scene that exists but does not compile: exit 3, one line naming the file
mkdir -p "$tmp/models/scenes"
echo '<mujoco><worldbody><body><geom type="nonsense"/></body></worldbody></mujoco>' >"$tmp/models/scenes/pushing.xml"
"$bin" --models "$tmp/models" run "$data/short_push.yaml" --out "$tmp/badmodel" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 3 ]] && ok "broken model exits 3" || bad "broken model exit code $rc"
grep -q "pushing.xml" "$tmp/e" && [[ $(wc -l <"$tmp/e") == 1 ]] && ok "broken model: one line naming the file" \
  || { bad "broken model message"; cat "$tmp/e"; }

# a good run: exit 0 and every output
"$bin" run "$data/short_push.yaml" --out "$tmp/run" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && ok "short push runs, exit 0" || { bad "short push exit $rc"; cat "$tmp/e"; }
for f in timeseries.csv summary.json push.png rotors.png attitude.png force_vs_delta_p.png; do
  [[ -s $tmp/run/$f ]] && ok "wrote $f" || bad "missing $f"
done
ls -A "$tmp/run" | grep -q '^\.' && bad "temporary files left behind" || ok "no temporary files left"
grep -q '"force_mean_N"' "$tmp/run/summary.json" && ok "summary has force_mean_N" || bad "summary fields"
# the hover's plate settles a fraction of a millimetre below zero: the table prints 0.000
grep -qE -- '(^| )-0\.0+( |$)' "$tmp/o" && { bad "a negative zero in the result table"; cat "$tmp/o"; } \
  || ok "no negative zero in the result table"

# report: the paper's peak rotor speed beside the whole phase's max / p99 (not the settled max),
# the force oscillation's frequency shown only when the oscillation verdict is not stable
mkdir -p "$tmp/rep"
cat >"$tmp/rep/summary.json" <<'JSON'
{"scenario": "case2", "phases": [{"name": "push_0.8", "completed": true, "l_m": 0.0,
 "force_mean_N": 17.4, "force_std_N": 0.06, "force_p99_N": 17.5, "force_max_N": 17.6,
 "force_oscillation_amplitude_N": 0.8, "force_oscillation_freq_Hz": 1.5,
 "omega_ratio_max_back": 0.62, "omega_ratio_max_front": 0.5, "verdict": "stable",
 "oscillation_verdict": "oscillating", "whole_phase": {"omega_ratio_max_back": 0.88,
 "omega_ratio_p99_back": 0.8}}]}
JSON
"$bin" report "$tmp/rep" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -qF '| case2 | push_0.8 | 0.8 | 0.00 | 20 | 17.4 +- 0.06 | 17.5 / 17.6 | 0.80 at 1.50 Hz | 0.85 | 0.88 / 0.80 | 0.62 / 0.50 |' "$tmp/o" \
  && grep -qF '| stable / oscillating |' "$tmp/o" && ok "report: whole-phase peaks beside the paper's" \
  || { bad "report row (rc $rc)"; cat "$tmp/o" "$tmp/e"; }

# a negative seed is an error naming the option, not 2^64 - 1; nothing runs
"$bin" run "$data/short_push.yaml" --seed -1 --out "$tmp/negative_seed" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 ]] && grep -q -- '--seed' "$tmp/e" && grep -q 'not a whole number' "$tmp/e" \
  && [[ ! -e $tmp/negative_seed ]] && ok "negative seed exits 2 naming --seed" \
  || { bad "negative seed (rc $rc)"; cat "$tmp/e"; }

# unknown subcommand / option: exit 2
"$bin" fly >/dev/null 2>&1; rc=$?
[[ $rc == 2 ]] && ok "unknown command exits 2" || bad "unknown command exit $rc"
"$bin" list >"$tmp/o" 2>&1 && grep -q case1 "$tmp/o" && ok "list shows case1" || bad "list"

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
