#!/usr/bin/env bash
# After every shard of a wedge (sbatch --dependency=afterok:ARRAY_JOB_ID): checks that every
# point is there, naming any missing one, and writes OUTDIR/wedge.json and OUTDIR/sheet.png.
#   sbatch --dependency=afterok:JOB scripts/slurm/wedge-merge.sbatch OUTDIR [MORE_DIRS...]
#SBATCH --job-name=glow-wedge-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
exec "${GLOW:-glow}" wedge-merge "$@"
