#!/usr/bin/env bash
# A real Slurm run of a small sweep: starts a single-node Slurm on localhost from a temporary
# folder (no systemd, nothing under /etc), runs the 5-point test grid
# with `--slurm --wait` as a 3-task array, compares it byte for byte with a local run, checks
# that a failing task is reported with its log, and stops every daemon it started by PID.
# Exit 77 (ctest SKIP_RETURN_CODE) only where Slurm cannot start here.
# Usage: slurm_test.sh AEROBULL_BINARY SOURCE_DIR
set -u
bin=$1 src=$2
data=$src/test/scenarios/sweep/data
skip() { echo "SKIP: $*"; exit 77; }

for tool in slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null || skip "$tool not installed (scripts/setup installs Slurm)"
done
((EUID == 0)) || skip "a local slurmd needs root (SlurmUser=root)"

tmp=$(mktemp -d)
pids=()
stop_daemons() {
  squeue -h -o %i 2>/dev/null | xargs -r scancel 2>/dev/null
  # slurmd first, then slurmctld (reverse start order); each by its recorded PID
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    local pid=${pids[i]}
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do
      # a stopped daemon lingers as a zombie: kill -0 succeeds on it, /proc/PID/stat says Z
      [[ ! -e /proc/$pid/stat ]] && break
      [[ $(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null) == Z ]] && break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$tmp"
}
trap stop_daemons EXIT

# ports of our own, so that two test runs (or a real cluster) on this machine do not collide
base_port=$((20000 + ($$ % 20000) * 2))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=aerobulltest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$base_port
SlurmdPort=$((base_port + 1))
SlurmUser=root
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
SlurmdParameters=config_overrides
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]*/NodeName=localnode NodeAddr=127.0.0.1 NodeHostname=localhost/') State=UNKNOWN
PartitionName=test Nodes=localnode Default=YES MaxTime=INFINITE State=UP
CONF
grep -q '^NodeName=localnode' "$SLURM_CONF" || skip "slurmd -C gave no node line"

setsid slurmctld -D -i -f "$SLURM_CONF" </dev/null >"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
setsid slurmd -D -N localnode -f "$SLURM_CONF" </dev/null >"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 100); do
  if scontrol ping 2>/dev/null | grep -q UP && [[ $(sinfo -h -o %T 2>/dev/null) == idle ]]; then
    up=1
    break
  fi
  sleep 0.1
done
if ((up == 0)); then
  tail -3 "$tmp/log/slurmctld.log" "$tmp/log/slurmd.log" 2>/dev/null
  skip "the local Slurm did not come up within 10 s"
fi
echo "slurm up: $(sinfo -h -o '%P %D %T')"

pass=0 fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }

start=$(date +%s.%N)
"$bin" sweep "$data/tiny_grid.yaml" --slurm --wait --shards 3 --time 00:05:00 --partition test \
  --out "$tmp/slurm" >"$tmp/o" 2>"$tmp/e"; rc=$?
echo "slurm sweep took $(echo "$(date +%s.%N) - $start" | bc) s"
[[ $rc == 0 ]] && ok "--slurm --wait exits 0" || { bad "--slurm --wait exit $rc"; cat "$tmp/o" "$tmp/e"; }
[[ $(ls "$tmp/slurm/shards" 2>/dev/null | grep -c '^shard-') == 3 ]] && ok "three array tasks left their shards" \
  || bad "shards: $(ls "$tmp/slurm/shards" 2>&1)"
"$bin" sweep "$data/tiny_grid.yaml" --jobs 2 --no-plots --out "$tmp/local" >/dev/null 2>&1
cmp -s "$tmp/slurm/sweep.csv" "$tmp/local/sweep.csv" && ok "Slurm sweep.csv byte-identical to local" \
  || bad "Slurm sweep.csv differs from local"
cmp -s "$tmp/slurm/sweep.json" "$tmp/local/sweep.json" && ok "Slurm sweep.json byte-identical" \
  || bad "Slurm sweep.json differs from local"
[[ -s $tmp/slurm/force_map.png ]] && ok "maps written after the merge" || bad "no maps"

[[ $(ls "$tmp/slurm/shards/points" 2>/dev/null | wc -l) == 5 ]] && ok "the tasks left one record per point in shards/points/" \
  || bad "point records: $(ls "$tmp/slurm/shards/points" 2>&1)"

# a task that left no shard, but one of its two points' records (as one the time limit ended):
# --resume resubmits it alone, it runs only the missing point, then the shards merge
rm "$tmp/slurm/shards/shard-1-of-3.json" "$tmp/slurm/shards/points/shard-4-of-5.json" "$tmp/slurm/sweep.csv"
"$bin" sweep "$data/tiny_grid.yaml" --slurm --wait --shards 3 --time 00:05:00 --partition test \
  --resume "$tmp/slurm" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 0 ]] && grep -q 'the 1 of 3 array tasks' "$tmp/o" && cmp -s "$tmp/slurm/sweep.csv" "$tmp/local/sweep.csv" \
  && ok "--resume resubmits only the missing task; sweep.csv byte-identical" || { bad "--resume (rc $rc)"; cat "$tmp/o" "$tmp/e"; }
grep -qF '1 points on 1 jobs' "$tmp/slurm/slurm/task-1.log" && grep -qF '(1 kept from the earlier run)' "$tmp/slurm/slurm/task-1.log" \
  && ok "the resubmitted task ran only the point its records lacked" || { bad "resubmitted task's log"; cat "$tmp/slurm/slurm/task-1.log"; }

# a task that cannot run (its scene does not compile where the tasks look): named with its log
mkdir -p "$tmp/badmodels/scenes"
echo '<mujoco><worldbody><geom type="nonsense"/></worldbody></mujoco>' >"$tmp/badmodels/scenes/pushing.xml"
"$bin" --models "$tmp/badmodels" sweep "$data/tiny_grid.yaml" --slurm --wait --shards 2 \
  --out "$tmp/failing" >"$tmp/o" 2>"$tmp/e"; rc=$?
[[ $rc == 3 ]] && ok "failed tasks: exit 3" || { bad "failed tasks exit $rc"; cat "$tmp/e"; }
grep -q "slurm: task 0 of job .* failed (FAILED, exit 3:0, no shard written): see $tmp/failing/slurm/task-0.log: .*pushing.xml" "$tmp/e" \
  && ok "failed task named with state, log and its last line" || { bad "failure message"; cat "$tmp/e"; }
[[ ! -e $tmp/failing/sweep.csv ]] && ok "nothing merged from a failed array" || bad "merged anyway"

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
