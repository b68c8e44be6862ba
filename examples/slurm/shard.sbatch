#!/usr/bin/env bash
# One shard of a sharded reckon command per task of a Slurm job array.
#
#   sbatch --array=0-$((N-1)) shard.sbatch OUT_DIR COMMAND...
#
# runs   COMMAND... --shard I/N > OUT_DIR/shard-I-of-N.json
# where I counts from 0 within the array and N is the array's size, and
# "{shard}" anywhere in COMMAND's words becomes "I-of-N" (so each task of a
# study writes its own --out folder), e.g.
#   sbatch --array=0-3 shard.sbatch /scratch/me/sweep \
#     reckon sweep kalman-1a.toml --delays 0:0.2:0.0333 --json
# merge.sbatch, submitted with --dependency=afterok on this array, joins the
# shards; submit.sh does both. See docs/slurm.md.
#
# Partition, time and memory are the cluster's business: give them on the
# sbatch line or as SBATCH_PARTITION / SBATCH_TIMELIMIT / SBATCH_MEM_PER_CPU.
#SBATCH --job-name=reckon-shard
#SBATCH --ntasks=1
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) shard.sbatch OUT_DIR COMMAND..." >&2
  exit 2
fi
out=$1
shift
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "shard.sbatch: SLURM_ARRAY_TASK_ID is not set: submit it as an array (sbatch --array=0-(N-1))" >&2
  exit 2
fi

# --shard I/N counts I from 0 to N-1. Array task ids are whatever --array
# said (0-3 and 1-4 are both common), so I is the id less the array's
# smallest, and N is the number of tasks. That names every shard exactly
# once only if the ids are contiguous: with 0-6:2 or 0,2,5 some I would pass
# N-1 and some shards would never run, so such arrays are refused.
min=${SLURM_ARRAY_TASK_MIN:?}
max=${SLURM_ARRAY_TASK_MAX:?}
n=${SLURM_ARRAY_TASK_COUNT:?}
if [ $((max - min + 1)) -ne "$n" ]; then
  echo "shard.sbatch: array ids $min..$max hold $n tasks: they must be contiguous (--array=0-$((n - 1)))" >&2
  exit 2
fi
i=$((SLURM_ARRAY_TASK_ID - min))

# Written aside and renamed when the command has succeeded, so a failed or
# killed task leaves no half shard for the merge to read.
dest="$out/shard-$i-of-$n.json"
part="$dest.part.${SLURM_JOB_ID:-$$}"
trap 'rm -f "$part"' EXIT
cmd=()
for word in "$@"; do cmd+=("${word//\{shard\}/$i-of-$n}"); done
echo "shard.sbatch: task $SLURM_ARRAY_TASK_ID on $(hostname -s): ${cmd[*]} --shard $i/$n > $dest" >&2
"${cmd[@]}" --shard "$i/$n" >"$part"
mv -f "$part" "$dest"
