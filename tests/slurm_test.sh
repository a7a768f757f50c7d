#!/usr/bin/env bash
# A real one-node Slurm cluster (Debian's slurmctld, slurmd and munged, started here in a
# folder of their own and inside a network namespace of their own: nothing listens outside it)
# runs a small experiment as an array of 3 shards and the merge job (slurm/submit.sh); the
# merged summary.csv, tests.csv and slopes.csv equal the single-machine run's, byte for byte.
# Then the GA as 2 islands and the pick of the best (slurm/submit_evolve.sh); an island equals
# a run of its seed on this machine.
# Exit 77 where the cluster cannot start (no Slurm or munge, not root, no network namespaces).
# usage: slurm_test.sh SWARM SRC OUT
set -u
SWARM="$(realpath "$1")"; SRC="$(realpath "$2")"; OUT="$3"
skip() { echo "SKIP: $*"; exit 77; }
for b in slurmctld slurmd munged sbatch squeue scontrol; do
  command -v "$b" > /dev/null || skip "no $b (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root here"
ns="swarm-slurm-$$"
ip netns add "$ns" 2> /dev/null || skip "cannot create a network namespace"
dir=$(mktemp -d /tmp/swarm-slurm-XXXXXX)  # short: the munge socket's path has a length limit
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
  for p in "${pids[@]}"; do  # each its 5 s to leave (a zombie has left), then KILL; reaped
    for _ in $(seq 50); do
      case "$(ps -o stat= -p "$p" 2> /dev/null)" in "" | Z*) break ;; esac
      sleep 0.1
    done
    kill -9 "$p" 2> /dev/null
    wait "$p" 2> /dev/null
  done
  # slurmstepd and job processes, if a job was still running: everything in the namespace.
  for p in $(ip netns pids "$ns" 2> /dev/null); do kill -9 "$p" 2> /dev/null; done
  ip netns delete "$ns" 2> /dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 1' TERM INT  # and so through cleanup
in_ns() { ip netns exec "$ns" "$@"; }
in_ns ip link set lo up
# Slurm resolves even numeric addresses with AI_ADDRCONFIG, which finds none where loopback is
# all there is: an address of the namespace's own on a veth pair with both ends inside it,
# reachable from nowhere else.
in_ns ip link add swarm0 type veth peer name swarm1 || skip "cannot create a veth pair"
in_ns ip addr add 10.254.0.1/32 dev swarm0
in_ns ip link set swarm0 up
in_ns ip link set swarm1 up

# munge: a key of our own, a socket in the folder.
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$OUT"
chmod 700 "$dir/munge"
dd if=/dev/urandom of="$dir/munge/key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/key"
munged --key-file="$dir/munge/key" --socket="$dir/munge/sock" --pid-file="$dir/munge/pid" \
  --log-file="$dir/munge/log" --seed-file="$dir/munge/seed" --force 2> "$OUT/munged.err" ||
  skip "munged cannot start: $(cat "$OUT/munged.err")"
pids+=("$(cat "$dir/munge/pid")")

host=$(hostname -s)
cat > "$dir/slurm.conf" <<CONF
ClusterName=swarmtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$dir/munge/sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=swarmnode NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=swarmnode Default=YES MaxTime=30 State=UP
CONF
# Slurm's autodetection misses a /sys/fs/cgroup that is a tmpfs of cgroup v1 hierarchies (as on
# this machine): name the version.
if [ "$(stat -f -c %T /sys/fs/cgroup 2> /dev/null)" = cgroup2fs ]; then
  echo "CgroupPlugin=cgroup/v2" > "$dir/cgroup.conf"
else
  echo "CgroupPlugin=cgroup/v1" > "$dir/cgroup.conf"
fi
export SLURM_CONF="$dir/slurm.conf"
in_ns slurmctld -D -f "$SLURM_CONF" > "$OUT/slurmctld.out" 2>&1 & pids+=($!)
in_ns slurmd -D -N swarmnode -f "$SLURM_CONF" > "$OUT/slurmd.out" 2>&1 & pids+=($!)
up=""
end=$((SECONDS + 30))
while [ $SECONDS -lt $end ]; do
  if in_ns timeout 3 sinfo -h -o %T 2> /dev/null | grep -q idle; then up=1; break; fi
  sleep 0.3
done
if [ -z "$up" ]; then
  cp "$dir"/*.log "$OUT"/ 2> /dev/null
  skip "the one-node cluster did not come up in time (logs in $OUT)"
fi

# The experiment: ch. 4's scalability set (4 to 64 robots, CPFA and MPFA: a scaling set, so it
# has slopes), 3 replicates of 30 simulated s, from scenario copies of that length.
scen="$dir/scenarios"
mkdir -p "$scen"
cp -r "$SRC"/scenarios/* "$scen"/
sed -i 's/duration_s: [0-9.]*/duration_s: 30/' "$scen"/ch4-scalability-r*.yaml
flags=(--replicates 3 --scenarios "$scen")
"$SWARM" experiment ch4-scalability "${flags[@]}" --threads 2 --quiet --out "$dir/one" \
  > "$OUT/one.out" 2>&1 || { echo "FAIL the single-machine run"; tail -5 "$OUT/one.out"; exit 1; }

# On the cluster: 3 shards and the merge, as a user submits them.
ids=$(in_ns env SWARM="$SWARM" "$SRC/slurm/submit.sh" ch4-scalability 3 "$dir/cluster" "${flags[@]}" \
  2> "$OUT/submit.err") || { echo "FAIL submit.sh: $(cat "$OUT/submit.err")"; exit 1; }
echo "submitted: $ids"
merge=$(echo "$ids" | sed -n 's/.*merge \([0-9]*\).*/\1/p')
for _ in $(seq 600); do  # at most 120 s
  [ -z "$(in_ns squeue -h -o %i 2> /dev/null)" ] && break
  sleep 0.2
done
cp "$dir"/cluster/*.out "$OUT"/ 2> /dev/null
state=$(in_ns scontrol show job "$merge" 2> /dev/null | sed -n 's/.*JobState=\([A-Z]*\).*/\1/p')
fail=0
if [ "$state" != "COMPLETED" ]; then
  echo "FAIL the merge job $merge: state '${state:-gone}' (its output: $OUT/slurm-merge.out)"
  cp "$dir"/*.log "$OUT"/ 2> /dev/null
  fail=1
fi
for k in 1 2 3; do
  [ -f "$dir/cluster/shard-$k/shard.json" ] || { echo "FAIL shard $k wrote no shard.json"; fail=1; }
done
for f in summary.csv tests.csv slopes.csv; do
  if cmp -s "$dir/one/$f" "$dir/cluster/merged/$f"; then
    echo "ok   $f of 3 shards merged on the cluster equals the single-machine run's"
  else
    echo "FAIL $f differs from the single-machine run's"; fail=1
  fi
done

# The GA as 2 islands and the pick of the best (slurm/submit_evolve.sh): tiny, on ch5-small.
ga=(--duration 30 --population 4 --generations 2 --min-generations 1 --placements 1)
ids=$(in_ns env SWARM="$SWARM" PICK_PLACEMENTS=2 "$SRC/slurm/submit_evolve.sh" \
  "$SRC/scenarios/ch5-small.yaml" 2 "$dir/ga" 7 -- "${ga[@]}" 2> "$OUT/submit_evolve.err") ||
  { echo "FAIL submit_evolve.sh: $(cat "$OUT/submit_evolve.err")"; exit 1; }
echo "submitted: $ids"
for _ in $(seq 600); do
  [ -z "$(in_ns squeue -h -o %i 2> /dev/null)" ] && break
  sleep 0.2
done
cp "$dir"/ga/*.out "$OUT"/ 2> /dev/null
rows=$(tail -n +2 "$dir/ga/islands.csv" 2> /dev/null | wc -l)
if [ "$rows" -eq 2 ] && "$SWARM" run "$dir/ga/best.yaml" --duration 5 --quiet > /dev/null 2>&1; then
  echo "ok   2 GA islands re-scored on common placements; the best's set runs"
else
  echo "FAIL the GA islands: islands.csv has $rows rows (pick: $OUT/slurm-pick.out)"; fail=1
fi
# An island is its seed alone: island 2 (seed 7 + 1000) again on this machine, the same GA.
"$SWARM" evolve "$SRC/scenarios/ch5-small.yaml" --seed 1007 --out "$dir/island-2-again" --quiet \
  "${ga[@]}" > /dev/null 2>&1
if [ -f "$dir/ga/island-2/generations.csv" ] &&
   cmp -s <(cut -d, -f1-5,7- "$dir/ga/island-2/generations.csv") \
          <(cut -d, -f1-5,7- "$dir/island-2-again/generations.csv"); then
  echo "ok   island 2's generations equal a run of its seed on this machine (wall_s aside)"
else
  echo "FAIL island 2's generations differ from a run of its seed"; fail=1
fi
exit $fail
