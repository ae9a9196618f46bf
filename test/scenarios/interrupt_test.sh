#!/usr/bin/env bash
# Interrupted and resumed work, end to end: SIGINT / SIGTERM stop `run` (with and without
# --video, and while gnuplot draws) and `sweep` (also while gnuplot draws its maps) within a
# second with exit 130 / 143, one line saying what was kept, no child process and no temporary
# file left; `sweep --resume` computes only the missing points
# and its outputs are byte-identical to a run in one go, and so does `--shard I/N --resume` for
# one shard of a Slurm array (its shard file byte-identical); a record of another grid is refused;
# SIGKILL at seeded random moments leaves the output folder as it was or complete.
# Usage: interrupt_test.sh AEROBULL_BINARY SOURCE_DIR
set -u
bin=$1 src=$2
data=$src/test/scenarios/data
grids=$src/test/scenarios/sweep/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# a killed sweep leaves its compiled scene in TMPDIR (executor.hpp): keep it in the test's folder
mkdir "$tmp/tmpdir" && export TMPDIR=$tmp/tmpdir
pass=0 fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }
now_ms() { date +%s%3N; }
# The goal is a stop within a second (measured: ~50 ms, ~100 ms with --video once its renderer
# is up); the bound is generous so a loaded machine does not fail the test: a command that
# ignored the signal would run for minutes (long_push) or to the end of the grid.
max_stop_ms=3000
# waits up to 20 s for a condition (a command), polling every 20 ms; gives up early when the
# command under test ($pid) has ended
wait_for() {
  local i
  for ((i = 0; i < 1000; ++i)); do
    "$@" && return 0
    kill -0 $pid 2>/dev/null || return 1
    sleep 0.02
  done
  return 1
}
# the ffmpeg the run $pid started, in $ffmpeg
ffmpeg_pid_of_run() { ffmpeg=$(pgrep -P $pid ffmpeg) && [[ -n $ffmpeg ]]; }
# hidden files (temporaries) in a folder, and the stages of its commands beside it
leftovers() {
  find "$1" -mindepth 1 -name '.*' 2>/dev/null
  compgen -G "$(dirname "$1")/.$(basename "$1").partial-*"
}

# a scenario that runs for minutes unless stopped
sed -e 's/^name: short_push/name: long_push/' -e 's/duration_s: 7,/duration_s: 600,/' \
  "$data/short_push.yaml" >"$tmp/long_push.yaml"

# --- SIGINT during run: exit 130 within a second, one line, nothing written -------------------
mkdir "$tmp/sigint"
"$bin" run "$tmp/long_push.yaml" --out "$tmp/sigint/run" >"$tmp/o" 2>"$tmp/e" &
pid=$!
stage_exists() { compgen -G "$tmp/sigint/.run.partial-*" >/dev/null; }
wait_for stage_exists && sleep 0.3
t0=$(now_ms)
kill -INT $pid
wait $pid
rc=$?
elapsed=$(($(now_ms) - t0))
[[ $rc == 130 ]] && ok "run: SIGINT exits 130" || { bad "run: SIGINT exit $rc"; cat "$tmp/e"; }
((elapsed < max_stop_ms)) && ok "run: stopped ${elapsed} ms after SIGINT" || bad "run: took ${elapsed} ms to stop"
[[ $(wc -l <"$tmp/e") == 1 ]] &&
  grep -qE "^aerobull run: interrupted \(SIGINT\) at t = [0-9.]+ s of phase (hover|push); nothing written to $tmp/sigint/run$" "$tmp/e" &&
  ok "run: one line saying where it stopped and that nothing was written" || { bad "run: message"; cat "$tmp/e"; }
[[ -z $(ls -A "$tmp/sigint") ]] && ok "run: no output folder, no stage left" || bad "run: left $(ls -A "$tmp/sigint")"

# A run --video stopped by a signal: exit 128 + the signal, within bound_ms, ffmpeg ended, one
# line, no video, no temporary and no output folder.
# Usage: video_stop_case LABEL DIR SIGNAL RC BOUND_MS DELAY_S  (the signal DELAY_S after ffmpeg
# appeared)
video_stop_case() {
  local label=$1 dir=$tmp/$2 sig=$3 want_rc=$4 bound_ms=$5 delay_s=$6
  mkdir "$dir"
  "$bin" run "$tmp/long_push.yaml" --out "$dir/run" --no-plots --video "$dir/v.mp4" \
    --width 64 --height 48 --fps 5 >"$tmp/o" 2>"$tmp/e" &
  pid=$!
  if ! wait_for ffmpeg_pid_of_run; then
    wait $pid
    grep -q 'no renderer' "$tmp/e" && echo "skip $label (no renderer in this build)" ||
      { bad "$label: ffmpeg never started"; cat "$tmp/e"; }
    return
  fi
  sleep "$delay_s"
  local t0 rc elapsed
  t0=$(now_ms)
  kill -"$sig" $pid
  wait $pid
  rc=$?
  elapsed=$(($(now_ms) - t0))
  [[ $rc == "$want_rc" ]] && ok "$label: SIG$sig exits $want_rc" || { bad "$label: SIG$sig exit $rc"; cat "$tmp/e"; }
  ((elapsed < bound_ms)) && ok "$label: stopped ${elapsed} ms after SIG$sig" || bad "$label: took ${elapsed} ms"
  kill -0 "$ffmpeg" 2>/dev/null && bad "$label: ffmpeg $ffmpeg still running" || ok "$label: ffmpeg ended"
  [[ $(wc -l <"$tmp/e") == 1 ]] && grep -qE "^aerobull run: interrupted \(SIG$sig\) at t = " "$tmp/e" &&
    ok "$label: one line" || { bad "$label: message"; cat "$tmp/e"; }
  [[ -z $(ls -A "$dir") ]] && ok "$label: no video, no temporary, no output folder" ||
    bad "$label: left $(ls -A "$dir")"
}

# --- SIGINT during the video renderer's start-up (1-2.5 s here, built on a worker thread the run
# waits for, renderer_startup.hpp): within the issue's second. Measured 19-80 ms. The old binary,
# which waited for the start-up, took 1181 ms under load but 464 ms idle, so this bound alone
# does not tell the two apart on a quiet machine; RendererStartup's test checks the mechanism.
video_stop_case "video start-up" startup INT 130 1000 0
# --- SIGTERM during run --video, past the renderer's start-up: the stop comes between frames ---
video_stop_case "run --video" sigterm TERM 143 "$max_stop_ms" 3

# --- SIGTERM while gnuplot draws a plot: gnuplot ended, exit 143, nothing left ----------------
# a gnuplot that never finishes (first on PATH): without the stop the run would wait a minute
mkdir -p "$tmp/fakebin" "$tmp/plotstop"
printf '#!/bin/sh\necho $$ >>"%s/gnuplot.pids"\nexec sleep 60\n' "$tmp" >"$tmp/fakebin/gnuplot"
chmod +x "$tmp/fakebin/gnuplot"
gnuplot_started() { [[ -s $tmp/gnuplot.pids ]]; }
PATH=$tmp/fakebin:$PATH "$bin" run "$data/short_push.yaml" --out "$tmp/plotstop/run" >"$tmp/o" 2>"$tmp/e" &
pid=$!
if wait_for gnuplot_started; then
  t0=$(now_ms)
  kill -TERM $pid
  wait $pid
  rc=$?
  elapsed=$(($(now_ms) - t0))
  [[ $rc == 143 ]] && ((elapsed < max_stop_ms)) && [[ $(wc -l <"$tmp/e") == 1 ]] &&
    grep -qE "^aerobull run: interrupted \(SIGTERM\) after the run, before its outputs were in place; nothing written to $tmp/plotstop/run$" "$tmp/e" &&
    ok "run: SIGTERM while gnuplot draws stops in ${elapsed} ms, exit 143, one line" ||
    { bad "run: SIGTERM while plotting (rc $rc, ${elapsed} ms)"; cat "$tmp/e"; }
  kill -0 "$(head -n 1 "$tmp/gnuplot.pids")" 2>/dev/null && bad "run: gnuplot still running" || ok "run: gnuplot ended"
  [[ $(wc -l <"$tmp/gnuplot.pids") == 1 ]] && ok "run: no further plot started" || bad "run: $(wc -l <"$tmp/gnuplot.pids") gnuplots started"
  [[ -z $(ls -A "$tmp/plotstop") ]] && ok "run: no output folder, no stage, no plot temporaries left" ||
    bad "run: left $(ls -A "$tmp/plotstop")"
else
  wait $pid
  bad "run: the fake gnuplot never started"; cat "$tmp/e"
fi
rm -f "$tmp/gnuplot.pids"

# --- SIGINT during sitl (the real-time loop against the emulators): exit 130, the last line ---
"$bin" sitl "$data/short_push.yaml" --duration-s 60 --no-realtime >"$tmp/o" 2>"$tmp/e" &
pid=$!
loop_started() { grep -q 'for 60.0 s wall-clock' "$tmp/o"; }
if wait_for loop_started; then
  sleep 0.5
  t0=$(now_ms)
  kill -INT $pid
  wait $pid
  rc=$?
  elapsed=$(($(now_ms) - t0))
  # a servo set-up that timed out on a loaded machine ends sitl before the signal: not ours
  if [[ $rc == 3 ]] && grep -q 'servo set-up failed' "$tmp/e"; then
    echo "skip sitl: it failed before the signal ($(cat "$tmp/e"))"
  else
    [[ $rc == 130 ]] && ((elapsed < max_stop_ms)) &&
      tail -n 1 "$tmp/e" | grep -qE '^aerobull sitl: interrupted \(SIGINT\) after [0-9.]+ s of 60\.0 s; nothing written$' &&
      ok "sitl: SIGINT stops the loop in ${elapsed} ms, exit 130, one closing line" ||
      { bad "sitl: SIGINT (rc $rc, ${elapsed} ms)"; cat "$tmp/e"; }
  fi
else
  wait $pid
  grep -q 'no hw/ module' "$tmp/e" && echo "skip sitl (no hw/ in this build)" || { bad "sitl never started"; cat "$tmp/e"; }
fi

# --- the reference sweep, in one go ------------------------------------------------------------
t0=$(now_ms)
"$bin" sweep "$grids/tiny_grid.yaml" --jobs 2 --out "$tmp/ref_sweep" >"$tmp/o" 2>"$tmp/e"; rc=$?
sweep_ms=$(($(now_ms) - t0))
[[ $rc == 0 ]] && ok "reference sweep ($sweep_ms ms)" || { bad "reference sweep exit $rc"; cat "$tmp/e"; }
[[ $(ls "$tmp/ref_sweep/points" | wc -l) == 5 ]] && ok "sweep: one record per point in points/" ||
  bad "sweep records: $(ls "$tmp/ref_sweep/points")"
finals=$(cd "$tmp/ref_sweep" && ls *.csv *.json *.png)
same_outputs() {  # folder: every final file byte-identical to the reference's
  local f
  for f in $finals; do cmp -s "$tmp/ref_sweep/$f" "$1/$f" || return 1; done
}

# --- SIGINT while gnuplot draws a sweep's map: gnuplot ended, exit 130, the records kept ---------
PATH=$tmp/fakebin:$PATH "$bin" sweep "$grids/tiny_grid.yaml" --jobs 2 --out "$tmp/mapstop" >"$tmp/o" 2>"$tmp/e" &
pid=$!
if wait_for gnuplot_started; then
  t0=$(now_ms)
  kill -INT $pid
  wait $pid
  rc=$?
  elapsed=$(($(now_ms) - t0))
  [[ $rc == 130 ]] && ((elapsed < max_stop_ms)) && [[ $(wc -l <"$tmp/e") == 2 ]] &&
    tail -n 1 "$tmp/e" | grep -qE "^aerobull sweep: interrupted \(SIGINT\) while writing the outputs; 5 of 5 points kept in $tmp/mapstop/points/ " &&
    ok "sweep: SIGINT while gnuplot draws a map stops in ${elapsed} ms, exit 130, one line" ||
    { bad "sweep: SIGINT while plotting (rc $rc, ${elapsed} ms)"; cat "$tmp/e"; }
  kill -0 "$(head -n 1 "$tmp/gnuplot.pids")" 2>/dev/null && bad "sweep: gnuplot still running" || ok "sweep: gnuplot ended"
  [[ ! -e $tmp/mapstop/sweep.csv && -z $(leftovers "$tmp/mapstop") ]] &&
    ok "sweep: no final file, no stage, no plot temporaries" || bad "sweep: left $(ls -A "$tmp/mapstop") $(leftovers "$tmp/mapstop")"
else
  wait $pid
  bad "sweep: the fake gnuplot never started"; cat "$tmp/e"
fi
rm -f "$tmp/gnuplot.pids"

# --- SIGINT during sweep, then --resume: only the missing points, byte-identical outputs ------
"$bin" sweep "$grids/tiny_grid.yaml" --jobs 1 --no-plots --out "$tmp/int_sweep" >"$tmp/o" 2>"$tmp/e" &
pid=$!
first_record() { compgen -G "$tmp/int_sweep/points/shard-*.json" >/dev/null; }
wait_for first_record
t0=$(now_ms)
kill -INT $pid
wait $pid
rc=$?
elapsed=$(($(now_ms) - t0))
[[ $rc == 130 ]] && ok "sweep: SIGINT exits 130" || { bad "sweep: SIGINT exit $rc"; cat "$tmp/e"; }
((elapsed < max_stop_ms)) && ok "sweep: stopped ${elapsed} ms after SIGINT" || bad "sweep: took ${elapsed} ms"
kept=$(ls "$tmp/int_sweep/points" | wc -l)
[[ $(wc -l <"$tmp/e") == 1 ]] &&
  grep -qE "^aerobull sweep: interrupted \(SIGINT\) after [0-9.]+ s; $kept of 5 points kept in $tmp/int_sweep/points/ \(resume with --resume $tmp/int_sweep\)$" "$tmp/e" &&
  ok "sweep: one line: $kept of 5 points kept, how to resume" || { bad "sweep: message"; cat "$tmp/e"; }
[[ ! -e $tmp/int_sweep/sweep.csv && -z $(leftovers "$tmp/int_sweep") ]] &&
  ok "sweep: no final file, no temporary" || bad "sweep: left $(ls -A "$tmp/int_sweep") $(leftovers "$tmp/int_sweep")"

# a grid that is not the one that made the folder: one line naming the record and what differs
sed -e 's/^seed: 11/seed: 12/' -e "s|^base: |base: $grids/|" "$grids/tiny_grid.yaml" >"$tmp/other_grid.yaml"
before=$(ls -lR --time-style=full-iso "$tmp/int_sweep")
"$bin" sweep "$tmp/other_grid.yaml" --resume "$tmp/int_sweep" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 && $(wc -l <"$tmp/e") == 1 ]] &&
  grep -qE "^$tmp/int_sweep/points/shard-[0-9]-of-5\.json: made by another sweep: its seed is 11, the grid's 12 " "$tmp/e" &&
  [[ $(ls -lR --time-style=full-iso "$tmp/int_sweep") == "$before" ]] &&
  ok "--resume with another grid: exit 2, one line naming the record and the seed, nothing changed" ||
  { bad "--resume with another grid (rc $rc)"; cat "$tmp/e"; }

"$bin" sweep "$grids/tiny_grid.yaml" --resume "$tmp/int_sweep" --jobs 2 >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -qF "$((5 - kept)) points on 2 jobs" "$tmp/e" &&
  ok "--resume runs only the $((5 - kept)) missing points" || { bad "--resume (rc $rc)"; cat "$tmp/e"; }
same_outputs "$tmp/int_sweep" && ok "--resume: $(echo $finals) byte-identical to the one-go run" ||
  bad "--resume: outputs differ from the one-go run"
[[ -z $(leftovers "$tmp/int_sweep") ]] && ok "--resume: no temporary files" || bad "--resume: left $(leftovers "$tmp/int_sweep")"

# --- one --shard of a Slurm array, interrupted, then resumed from its points' records -----------
# shard 0 of 2 holds points 0, 2, 4; shard 1 of 2 shares the folder (as Slurm tasks share --out)
"$bin" sweep "$grids/tiny_grid.yaml" --shard 0/2 --jobs 1 --out "$tmp/ref_shard" >"$tmp/o" 2>"$tmp/e" ||
  { bad "reference shard run"; cat "$tmp/e"; }
"$bin" sweep "$grids/tiny_grid.yaml" --shard 1/2 --jobs 1 --out "$tmp/shard" >"$tmp/o" 2>"$tmp/e" ||
  { bad "shard 1/2 run"; cat "$tmp/e"; }
[[ $(ls "$tmp/shard/points") == "$(printf 'shard-1-of-5.json\nshard-3-of-5.json')" ]] &&
  ok "--shard 1/2: one record per point of the shard in points/" || bad "--shard records: $(ls "$tmp/shard/points")"
"$bin" sweep "$grids/tiny_grid.yaml" --shard 0/2 --jobs 1 --out "$tmp/shard" >"$tmp/o" 2>"$tmp/e" &
pid=$!
first_shard_record() { [[ -e $tmp/shard/points/shard-0-of-5.json ]]; }
wait_for first_shard_record
kill -TERM $pid
wait $pid
rc=$?
kept=$(ls "$tmp/shard/points" | grep -cE 'shard-[024]-of-5')
[[ $rc == 143 && $(wc -l <"$tmp/e") == 1 ]] &&
  grep -qE "^aerobull sweep: interrupted \(SIGTERM\) after [0-9.]+ s; $kept of 3 points kept in $tmp/shard/points/ \(resume with --resume $tmp/shard --shard 0/2\)$" "$tmp/e" &&
  [[ ! -e $tmp/shard/shard-0-of-2.json ]] &&
  ok "--shard: SIGTERM exits 143, one line: $kept of 3 points kept, how to resume" ||
  { bad "--shard: SIGTERM (rc $rc)"; cat "$tmp/e"; }
"$bin" sweep "$grids/tiny_grid.yaml" --shard 0/2 --resume "$tmp/shard" --jobs 1 >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -qF "$((3 - kept)) points on 1 jobs" "$tmp/e" && grep -qF "($kept kept from the earlier run)" "$tmp/e" &&
  ok "--shard --resume runs only the $((3 - kept)) missing points of the shard" || { bad "--shard --resume (rc $rc)"; cat "$tmp/e"; }
cmp -s "$tmp/shard/shard-0-of-2.json" "$tmp/ref_shard/shard-0-of-2.json" &&
  ok "--shard --resume: shard-0-of-2.json byte-identical to an uninterrupted shard run" ||
  bad "--shard --resume: the shard file differs"
[[ -e $tmp/shard/points/shard-1-of-5.json && -e $tmp/shard/points/shard-3-of-5.json && -z $(leftovers "$tmp/shard") ]] &&
  ok "--shard: the other shard's records untouched, no temporary" || bad "--shard: points/ now $(ls -A "$tmp/shard/points")"
# a shard run without --resume starts from zero: its own records replaced, the other shard's kept
"$bin" sweep "$grids/tiny_grid.yaml" --shard 1/2 --jobs 1 --out "$tmp/shard" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -qF "2 points on 1 jobs" "$tmp/e" && ! grep -q 'kept from' "$tmp/e" &&
  [[ $(ls "$tmp/shard/points" | wc -l) == 5 ]] && "$bin" sweep merge "$tmp/shard" --no-plots --out "$tmp/shard_merged" >/dev/null 2>&1 &&
  cmp -s "$tmp/shard_merged/sweep.csv" "$tmp/ref_sweep/sweep.csv" &&
  ok "--shard without --resume runs all its points; the two shards merge to the one-go sweep.csv" ||
  { bad "--shard from zero (rc $rc)"; cat "$tmp/e"; }
# another grid's records in the shared folder: refused in one line, nothing changed
before=$(ls -lR --time-style=full-iso "$tmp/shard")
"$bin" sweep "$tmp/other_grid.yaml" --shard 0/2 --resume "$tmp/shard" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 && $(wc -l <"$tmp/e") == 1 ]] && grep -qE "^$tmp/shard/points/shard-0-of-5\.json: made by another sweep: its seed is 11, the grid's 12 " "$tmp/e" &&
  [[ $(ls -lR --time-style=full-iso "$tmp/shard") == "$before" ]] &&
  ok "--shard --resume with another grid: exit 2, one line, nothing changed" || { bad "--shard --resume other grid (rc $rc)"; cat "$tmp/e"; }

# --- --slurm --resume: the per-point records are the shards of an N-point array; with tasks 1
# and 3 missing, only those are submitted (--dry-run: the script, nothing written)
mkdir -p "$tmp/resub/shards"
for i in 0 2 4; do cp "$tmp/ref_sweep/points/shard-$i-of-5.json" "$tmp/resub/shards/"; done
"$bin" sweep "$grids/tiny_grid.yaml" --slurm --dry-run --shards 5 --resume "$tmp/resub" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -qx '#SBATCH --array=1,3' "$tmp/o" &&
  grep -qF -- "--shard \"\${SLURM_ARRAY_TASK_ID}/5\" --resume '$tmp/resub/shards'" "$tmp/o" &&
  ok "--slurm --resume submits only the tasks whose shards are missing (1,3 of 5), each with --resume" ||
  { bad "--slurm --resume --dry-run (rc $rc)"; cat "$tmp/o" "$tmp/e"; }
"$bin" sweep "$grids/tiny_grid.yaml" --slurm --dry-run --shards 4 --resume "$tmp/resub" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 2 && $(wc -l <"$tmp/e") == 1 ]] && grep -q 'shard-[0-9]-of-5.json: a shard of 5, not of --shards 4' "$tmp/e" &&
  ok "--slurm --resume with another --shards: exit 2, one line" || { bad "--slurm --resume --shards 4 (rc $rc)"; cat "$tmp/e"; }

# --- SIGKILL at seeded random moments: as it was, or complete ---------------------------------
# kill times: fractions 0 .. 1.25 of the reference's wall time, from a fixed seed; this one
# gives 0.150 and 0.804 for `run` (in the simulation, in the plotting) and 0.433 and 0.876 for
# `sweep` (while the points run, while the maps are drawn)
RANDOM=581
kill_after() {  # pid, reference wall time [ms]: sleeps a seeded fraction of it, then SIGKILL
  local delay_ms=$(($2 * (RANDOM % 1250) / 1000))
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -KILL "$1" 2>/dev/null
  wait "$1" 2>/dev/null
  killed_at="$delay_ms ms of $2"
}
t0=$(now_ms)
"$bin" run "$data/short_push.yaml" --out "$tmp/ref_run" >/dev/null 2>"$tmp/e" || { bad "reference run"; cat "$tmp/e"; }
run_ms=$(($(now_ms) - t0))
for k in 1 2; do
  dir=$tmp/kill/run$k
  "$bin" run "$data/short_push.yaml" --out "$dir" >/dev/null 2>&1 &
  kill_after $! $run_ms
  complete=yes
  for f in $(ls -A "$tmp/ref_run"); do cmp -s "$tmp/ref_run/$f" "$dir/$f" || complete=no; done
  if [[ ! -e $dir ]]; then
    ok "run killed at $killed_at: no output folder"
  elif [[ $complete == yes && $(ls -A "$dir") == "$(ls -A "$tmp/ref_run")" ]]; then
    ok "run killed at $killed_at: complete"
  else
    bad "run killed at $killed_at: partial output: $(ls -A "$dir")"
  fi
done

for k in 1 2; do
  dir=$tmp/kill/sweep$k
  "$bin" sweep "$grids/tiny_grid.yaml" --jobs 2 --out "$dir" >/dev/null 2>&1 &
  kill_after $! $sweep_ms
  partial=""
  for f in $finals; do [[ -e $dir/$f ]] && ! cmp -s "$dir/$f" "$tmp/ref_sweep/$f" && partial+=" $f"; done
  for f in "$dir"/points/shard-*.json; do
    [[ -e $f ]] && ! cmp -s "$f" "$tmp/ref_sweep/points/$(basename "$f")" && partial+=" $(basename "$f")"
  done
  [[ -z $partial ]] && ok "sweep killed at $killed_at: every file there complete ($(ls "$dir/points" 2>/dev/null | wc -l) records)" ||
    bad "sweep killed at $killed_at: partial files:$partial"
  # (the plots were compared after the SIGINT above: the text outputs suffice here)
  "$bin" sweep "$grids/tiny_grid.yaml" --resume "$dir" --jobs 2 --no-plots >/dev/null 2>"$tmp/e"; rc=$?
  if [[ -d $dir ]]; then
    [[ $rc == 0 ]] && cmp -s "$dir/sweep.csv" "$tmp/ref_sweep/sweep.csv" &&
      cmp -s "$dir/sweep.json" "$tmp/ref_sweep/sweep.json" && [[ -z $(leftovers "$dir") ]] &&
      ok "sweep killed at $killed_at, resumed: byte-identical outputs, no temporary" ||
      { bad "sweep killed at $killed_at, resumed (rc $rc)"; cat "$tmp/e"; }
  else
    [[ $rc == 2 ]] && grep -q 'no such folder' "$tmp/e" && ok "--resume of a folder never made: exit 2" ||
      { bad "--resume of a missing folder (rc $rc)"; cat "$tmp/e"; }
  fi
done

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
