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

# --- bad values on the command line, as a new user types them: each exit 2 (3 for an output
# folder that cannot be one) with one line naming the option, before anything runs or is written
# expect RC PATTERN ARGS...: the exit code, stderr's first line matching PATTERN (grep -E), no
# second line but CLI11's "Run with --help" hint, and nothing in $tmp/bad
expect() {
  local want=$1 pattern=$2
  shift 2
  rm -rf "$tmp/bad"
  "$bin" "$@" >"$tmp/o" 2>"$tmp/e"
  local rc=$?
  if [[ $rc == "$want" ]] && head -n 1 "$tmp/e" | grep -qE -- "$pattern" &&
    [[ $(grep -vc '^Run with --help for more information\.$' "$tmp/e") == 1 && ! -e $tmp/bad ]]; then
    ok "${*//$'\n'/\\n} -> exit $want: $(head -n 1 "$tmp/e")"
  else
    bad "${*//$'\n'/\\n} -> exit $rc (expected $want, /$pattern/)"
    cat "$tmp/e"
  fi
}
sp=$data/short_push.yaml
grid=$src/test/scenarios/sweep/data/tiny_grid.yaml
touch "$tmp/a_file"
expect 2 '^--seed: seed 18446744073709551616 is too large \(allowed: 0 \.\. 18446744073709551615\)$' run "$sp" --seed 18446744073709551616 --out "$tmp/bad"
expect 2 '^--seed: seed nan is not a whole number' run "$sp" --seed nan --out "$tmp/bad"
expect 2 '^--out: empty \(allowed: a path\)$' run "$sp" --out ""
expect 3 "^$tmp/a_file: cannot create or write the output folder \(it is a file\)$" run "$sp" --out "$tmp/a_file"
expect 2 '^--speed: nan is not a finite number \(allowed: \[0\.1, 100\]\)$' run "$sp" --speed nan --out "$tmp/bad"
expect 2 '^--speed: inf is not a finite number' run "$sp" --speed inf --out "$tmp/bad"
expect 2 '^--video: empty' run "$sp" --video "" --out "$tmp/bad"
expect 2 '^--frames requires --video$' run "$sp" --frames "$tmp/bad/f" --out "$tmp/bad"
expect 2 '^--at: nan is not a finite number \(allowed: >= 0 s\)$' render "$sp" --at nan --png "$tmp/bad.png"
expect 2 '^--png: empty' render "$sp" --at 1 --png ""
expect 2 "^$tmp: is a directory, not a golden file \(allowed: a JSON file\)$" check "$sp" --golden "$tmp"
expect 2 "^--out: $tmp is a directory \(allowed: a golden file path\)$" golden "$sp" --out "$tmp" --seeds 1
expect 2 '^--seeds: 3 is given twice \(allowed: distinct seeds\)$' golden "$sp" --out "$tmp/bad" --seeds 3,4,3
mkdir -p "$tmp/empty_folder"
expect 2 "^$tmp/empty_folder: no scenario files \(\*\.yaml\) here" --scenarios "$tmp/empty_folder" list
expect 2 '^--shard: 0/6: N is more than the grid.s 5 points \(allowed: N in 1 \.\. 5\)$' sweep "$grid" --shard 0/6 --out "$tmp/bad"
expect 2 '^--shard: 0/99999999: N is more than' sweep "$grid" --shard 0/99999999 --out "$tmp/bad"
expect 2 '^--out: empty' sweep "$grid" --out ""
expect 2 '^--resume: empty' sweep "$grid" --resume ""
expect 2 '^--shards: 6 is more than the grid.s 5 points \(allowed: 1 \.\. 5\)$' sweep "$grid" --slurm --dry-run --shards 6 --out "$tmp/bad"
expect 2 "^--time: 'ten minutes' is not a Slurm time" sweep "$grid" --slurm --dry-run --time "ten minutes" --out "$tmp/bad"
expect 2 "^--partition: 'a\\\\n#SBATCH --mem=1' is not a partition name" sweep "$grid" --slurm --dry-run --partition $'a\n#SBATCH --mem=1' --out "$tmp/bad"
"$bin" sweep "$grid" --slurm --dry-run --time 1-00:30:00 --partition short,long --out "$tmp/bad" >"$tmp/o" 2>"$tmp/e" &&
  grep -qx '#SBATCH --time=1-00:30:00' "$tmp/o" && grep -qx '#SBATCH --partition=short,long' "$tmp/o" &&
  ok "--time D-HH:MM:SS and --partition A,B are taken" || { bad "--time / --partition good values"; cat "$tmp/e"; }
expect 2 "^$tmp:0: \(file\): is a directory, not a calibration file \(allowed: a YAML file\)$" calibrate "$tmp" --dry-run
expect 2 '^--at: nan is not a finite number' stability "$sp" --at nan
expect 2 '^--at: 1e\+09 s is not within the scenario \(allowed: \[0, 9\) s\)$' stability "$sp" --at 1e9
expect 2 '^--step-scale: 1e300 is out of range \(allowed: \[0\.001, 1000\]\)$' stability "$sp" --phase push --step-scale 1e300
if "$bin" model check --help >/dev/null 2>&1; then
  expect 2 "^aerobull model check: $tmp: is a directory, not a URDF file$" model check "$tmp" "$src/models/aerobull.xml"
  expect 2 "^aerobull model check: $tmp: is a directory, not an MJCF file$" model check "$src/models/aerobull.urdf" "$tmp"
  expect 2 "^aerobull model import: $tmp: is a directory, not a URDF file$" model import "$tmp" --out "$tmp/bad"
  expect 2 '^--out: empty' model import "$src/models/aerobull.urdf" --out ""
  expect 2 "^aerobull model import: --package x=$tmp/none: $tmp/none is not a folder" model import "$src/models/aerobull.urdf" --out "$tmp/bad" --package "x=$tmp/none"
  expect 2 "^aerobull model convert-meshes: $tmp/a_file: is a file, not a folder of meshes$" model convert-meshes "$tmp/a_file" --out "$tmp/bad"
  expect 2 '^--out: empty' model convert-meshes "$src/models/meshes" --out ""
fi
if "$bin" sitl --help 2>&1 | grep -q -- --rate-hz; then
  expect 2 '^--duration-s: nan is not a finite number \(allowed: > 0 s\)$' sitl "$sp" --duration-s nan
  expect 2 '^--rate-hz: 0\.001 is out of range \(allowed: \[1, 1000\] Hz\)$' sitl "$sp" --rate-hz 0.001
  expect 2 '^--rate-hz: nan is not a finite number' sitl "$sp" --rate-hz nan
  expect 2 '^--domain-id requires --dds$' sitl "$sp" --domain-id 5
fi
if "$bin" companion --help 2>&1 | grep -q -- --tilt-port; then
  expect 2 '^--plate-m: nan is outside the plate.s travel \(allowed: 0 \.\. 0\.18 m\)$' companion "$sp" --dds --tilt-port "$tmp" --plate-port "$tmp" --plate-m nan
  expect 2 '^--duration-s: inf is not a finite number' companion "$sp" --dds --tilt-port "$tmp" --plate-port "$tmp" --duration-s inf
fi

# unknown subcommand / option: exit 2
"$bin" fly >/dev/null 2>&1; rc=$?
[[ $rc == 2 ]] && ok "unknown command exits 2" || bad "unknown command exit $rc"
"$bin" list >"$tmp/o" 2>&1 && grep -q case1 "$tmp/o" && ok "list shows case1" || bad "list"

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
