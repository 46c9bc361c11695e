#!/usr/bin/env bash
# Submits a frame as an N-tile job array and the merge as a job that runs after all of them
# succeed (--dependency=afterok). Prints the two job ids.
#   scripts/slurm/submit-tiles.sh N PRESET OUTDIR FRAME.exr [glow render options...]
# Merge options (e.g. --denoise) go in $GLOW_MERGE_OPTIONS; sbatch options in $SBATCH_OPTIONS.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tiles=$1 preset=$2 outdir=$3 frame=$4
shift 4
mkdir -p "$outdir/logs"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array=0-$((tiles - 1)) --output="$outdir/logs/tile-%a.log" \
  "$here/tiles-array.sbatch" "$preset" "$outdir" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterok:"$array" --output="$outdir/logs/merge.log" \
  "$here/tiles-merge.sbatch" "$outdir" "$frame" ${GLOW_MERGE_OPTIONS:-})
echo "tile array job $array ($tiles tiles), merge job $merge"
