#!/usr/bin/env bash
# `aerobull sweep` end to end: bad grids rejected with one line and nothing written, --jobs 1
# and --jobs 2 identical, 3 shards merged byte-identical to a one-go run, the maps written,
# --dry-run, and a clear error without sbatch.
# Usage: sweep_cli_test.sh AEROBULL_BINARY SOURCE_DIR
set -u
bin=$1 src=$2
data=$src/test/scenarios/sweep/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }

# bad grids: exit 2, one line file:line: field: ..., nothing written
expect_rejected() {  # name, expected line pattern, aerobull arguments...
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" --out "$tmp/rejected" >"$tmp/o" 2>"$tmp/e"; local rc=$?
  [[ $rc == 2 ]] && ok "$name exits 2" || bad "$name exit code $rc"
  [[ $(wc -l <"$tmp/e") == 1 ]] && grep -qE "$pattern" "$tmp/e" && ok "$name: one clear line" \
    || { bad "$name message"; cat "$tmp/e"; }
  [[ ! -e $tmp/rejected ]] && ok "$name: nothing written" || bad "$name: output written"
}
expect_rejected "unknown parameter" \
  'bad_unknown_parameter.yaml:5: parameters\.wind_m_s: unknown parameter \(allowed: delta_p_m, ' \
  sweep "$data/bad_unknown_parameter.yaml"
expect_rejected "empty range" \
  'bad_empty_range.yaml:5: parameters\.l_m: empty range: to 0 is below from 0\.1 \(allowed: ' \
  sweep "$data/bad_empty_range.yaml"
expect_rejected "too many points without --yes" \
  'tiny_grid.yaml:1: \(grid\): 5 points is more than --max-points 4 \(allowed: --yes' \
  sweep "$data/tiny_grid.yaml" --max-points 4
expect_rejected "bad shard" '^--shard: 3/3: I must be below N' sweep "$data/tiny_grid.yaml" --shard 3/3

# --yes lifts the limit; --jobs 1 and --jobs 2 give the same bytes
"$bin" sweep "$data/tiny_grid.yaml" --max-points 4 --yes --jobs 1 --no-plots --out "$tmp/j1" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && ok "--yes runs a grid above --max-points" || { bad "--yes exit $rc"; cat "$tmp/e"; }
"$bin" sweep "$data/tiny_grid.yaml" --jobs 2 --out "$tmp/j2" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && ok "sweep --jobs 2 exits 0" || { bad "sweep exit $rc"; cat "$tmp/e"; }
cmp -s "$tmp/j1/sweep.csv" "$tmp/j2/sweep.csv" && ok "--jobs 1 and --jobs 2: identical sweep.csv" \
  || bad "--jobs 1 vs 2 differ"
for f in sweep.csv sweep.json force_map.png stability_map.png speed_ratio_map.png force_factor.png; do
  [[ -s $tmp/j2/$f ]] && ok "wrote $f" || bad "missing $f"
done
ls -A "$tmp/j2" | grep -q '^\.' && bad "temporary files left behind" || ok "no temporary files left"
[[ $(wc -l <"$tmp/j2/sweep.csv") == 6 ]] && ok "one row per point" || bad "row count"

# the stability option: the least-damped mode per point, its map and the CSV behind it
"$bin" sweep "$data/stability_grid.yaml" --jobs 2 --out "$tmp/stab" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && [[ -s $tmp/stab/damping_map.png ]] && [[ $(wc -l <"$tmp/stab/stability_map.csv") == 3 ]] \
  && ok "stability: damping_map.png and stability_map.csv" || { bad "stability sweep (rc $rc)"; cat "$tmp/e"; }

# 3 shards, merged: byte-identical to the one-go run
for i in 0 1 2; do
  "$bin" sweep "$data/tiny_grid.yaml" --shard "$i/3" --jobs 1 --out "$tmp/shards" >/dev/null 2>"$tmp/e" \
    || { bad "shard $i/3"; cat "$tmp/e"; }
done
[[ $(ls "$tmp/shards" | grep -c "^shard-") == 3 && $(ls "$tmp/shards/points" | wc -l) == 5 ]] && ok "three shard files, a record per point in points/" || bad "shard files: $(ls "$tmp/shards")"
"$bin" sweep merge "$tmp/shards" --out "$tmp/merged" --no-plots >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && ok "merge exits 0" || { bad "merge exit $rc"; cat "$tmp/e"; }
cmp -s "$tmp/merged/sweep.csv" "$tmp/j2/sweep.csv" && ok "merged sweep.csv byte-identical to one run" \
  || bad "merged sweep.csv differs"
cmp -s "$tmp/merged/sweep.json" "$tmp/j2/sweep.json" && ok "merged sweep.json byte-identical" \
  || bad "merged sweep.json differs"
rm "$tmp/shards/shard-1-of-3.json"
"$bin" sweep merge "$tmp/shards" --out "$tmp/incomplete" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 ]] && grep -q 'shard 1 of 3 is missing' "$tmp/e" && [[ ! -e $tmp/incomplete ]] \
  && ok "merge names a missing shard, exit 2, nothing written" || { bad "incomplete merge (rc $rc)"; cat "$tmp/e"; }

# Slurm without a cluster: --dry-run prints the script only; no sbatch is one clear line
"$bin" sweep "$data/tiny_grid.yaml" --slurm --dry-run --shards 3 --out "$tmp/dry" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -q '^#SBATCH --array=0-2$' "$tmp/o" && grep -q 'SLURM_ARRAY_TASK_ID' "$tmp/o" \
  && [[ ! -e $tmp/dry ]] && ok "--dry-run prints the array script, writes nothing" || { bad "dry run"; cat "$tmp/o" "$tmp/e"; }
PATH=/nonexistent "$bin" sweep "$data/tiny_grid.yaml" --slurm --out "$tmp/nosbatch" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 3 ]] && grep -q 'sbatch not found on PATH' "$tmp/e" && [[ $(wc -l <"$tmp/e") == 1 ]] \
  && ok "no sbatch: exit 3, one line" || { bad "no sbatch (rc $rc)"; cat "$tmp/e"; }

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
