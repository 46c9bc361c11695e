#!/usr/bin/env bash
# Submits a wedge as an N-task job array and its merge as a job that runs after all of them
# succeed (--dependency=afterok). Prints the two job ids.
#   scripts/slurm/submit-wedge.sh N PRESET OUTDIR [glow wedge options...]
# Extra sbatch options (partition, account, time) go in $SBATCH_OPTIONS, e.g. "--partition=render".
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shards=$1 preset=$2 outdir=$3
shift 3
mkdir -p "$outdir/logs"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array=0-$((shards - 1)) --output="$outdir/logs/shard-%a.log" \
  "$here/wedge-array.sbatch" "$preset" "$outdir" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterok:"$array" --output="$outdir/logs/merge.log" \
  "$here/wedge-merge.sbatch" "$outdir")
echo "wedge array job $array ($shards shards), merge job $merge"
