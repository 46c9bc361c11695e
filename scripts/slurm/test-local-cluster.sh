#!/usr/bin/env bash
# A real, one-node Slurm cluster on localhost, not a mock: installs slurm-wlm and munge when
# missing, writes a slurm.conf for this machine (2 CPUs) in a scratch directory, starts munged,
# slurmctld and slurmd there (on free ports, with their own key and socket, so nothing of the
# machine's own configuration is touched), submits a 4-shard wedge and a 4-tile render as job
# arrays with their merge jobs (submit-wedge.sh, submit-tiles.sh), waits, and compares the
# results bit for bit with the same wedge and frame rendered here without Slurm. Stops the
# daemons it started, whatever happens.
#   scripts/slurm/test-local-cluster.sh [BUILD_DIR]      (as root: slurmd runs jobs as root)
# ctest runs it as slurm.local_cluster; docs/farm.md says how long it takes.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$repo/build/release}" && pwd)
glow="$build/glow"
started=$(date +%s)

if [[ $(id -u) -ne 0 ]]; then
  # 77: ctest reports the test as skipped, with this message.
  echo "test-local-cluster: SKIPPED: needs root (slurmd starts jobs as their user; here, as root)" >&2
  exit 77
fi
for p in slurm-wlm munge; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    echo "test-local-cluster: installing slurm-wlm and munge"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge > /dev/null
    break
  fi
done

work=$(mktemp -d /tmp/glow-slurm.XXXXXX)
chmod 755 "$work"  # munged wants its socket's directory searchable
pids=()
stop() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [[ $status -ne 0 ]]; then
    echo "test-local-cluster: FAILED; daemon and job logs:" >&2
    tail -n 20 "$work"/*.log "$work"/farm/*/logs/*.log 2>/dev/null >&2 || true
  fi
  rm -rf "$work"
  exit $status
}
trap stop EXIT

# munged with its own key and socket.
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$work/munge.key"
munged --foreground --force --socket="$work/munge.socket" --key-file="$work/munge.key" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munged.seed" \
  > "$work/munged.out.log" 2>&1 &
pids+=($!)

read -r ctldPort slurmdPort < <(python3 -c "
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(('127.0.0.1', 0))
print(*(x.getsockname()[1] for x in s))")
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=glowtest
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctldPort
SlurmdPort=$slurmdPort
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=glow Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
for _ in $(seq 50); do [[ -S "$work/munge.socket" ]] && break; sleep 0.1; done
slurmctld -D -f "$SLURM_CONF" > "$work/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N localhost > "$work/slurmd.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  [[ "$(sinfo -h -o %T 2>/dev/null)" == idle ]] && break
  sleep 0.2
done
[[ "$(sinfo -h -o %T)" == idle ]] || { echo "test-local-cluster: the node never became idle" >&2; exit 1; }
echo "test-local-cluster: cluster up in $(($(date +%s) - started)) s: $(sinfo -h -o '%P %D node, %c CPUs, %T')"

# The work: a small preset on the "shared filesystem" (here, the scratch directory).
cd "$work"
mkdir -p farm local
python3 - "$repo/resources/default.json" "$work/scene.json" <<'PY'
import json, sys
preset = json.load(open(sys.argv[1]))
for mesh in preset["meshes"]:
    if mesh.get("strands", {}).get("count", 0) > 0:
        mesh["strands"]["count"] = 60
json.dump(preset, open(sys.argv[2], "w"), indent=2)
PY
wedge_options=(--vary /discharge/alpha0=20,60,180 --vary /discharge/solver/integrator=euler,rk4
               --resolution 64x36 --spp 2)
render_options=(--resolution 64x36 --spp 2)
export GLOW="$glow"
"$repo/scripts/slurm/submit-wedge.sh" 4 scene.json farm/wedge "${wedge_options[@]}"
"$repo/scripts/slurm/submit-tiles.sh" 4 scene.json farm/tiles farm/frame.exr "${render_options[@]}"

# Meanwhile, the same work without Slurm.
"$glow" wedge scene.json "${wedge_options[@]}" -o local/wedge > /dev/null 2>&1
"$glow" render scene.json "${render_options[@]}" -o local/frame.exr > /dev/null 2>&1

for _ in $(seq 600); do
  [[ -z "$(squeue -h -o %i)" ]] && break
  sleep 0.5
done
[[ -z "$(squeue -h -o %i)" ]] || { echo "test-local-cluster: jobs still queued after 300 s:" >&2; squeue >&2; exit 1; }

# Every job completed, the merges after their arrays.
for f in farm/wedge/wedge.json farm/wedge/sheet.png farm/frame.exr; do
  [[ -f "$f" ]] || { echo "test-local-cluster: $f was not written (a job failed?)" >&2; exit 1; }
done
for i in 0 1 2 3; do
  [[ -f farm/wedge/wedge-shard-$i-of-4.json && -f farm/tiles/tile-$i.exr ]] ||
    { echo "test-local-cluster: shard or tile $i missing" >&2; exit 1; }
done

# Bit for bit: every wedge point and the sheet byte for byte; the merged frame channel by channel.
for f in local/wedge/point-*.exr local/wedge/sheet.png; do
  cmp -s "$f" "farm/wedge/$(basename "$f")" ||
    { echo "test-local-cluster: farm/wedge/$(basename "$f") differs from the local wedge" >&2; exit 1; }
done
idiff -q -fail 0 -failpercent 0 -warn 0 local/frame.exr farm/frame.exr > /dev/null ||
  { echo "test-local-cluster: the merged tiles differ from the whole frame" >&2; exit 1; }
echo "test-local-cluster: passed in $(($(date +%s) - started)) s: 6-point wedge in 4 shards and a 4-tile frame" \
  "on Slurm $(sinfo -V | cut -d' ' -f2) equal the local renders bit for bit"
