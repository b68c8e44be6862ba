#!/usr/bin/env bash
# Joins the N shards that shard.sbatch wrote into OUT_DIR/merged.json.
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID --kill-on-invalid-dep=yes \
#     merge.sbatch OUT_DIR N MERGE_COMMAND...
#
# runs   MERGE_COMMAND... OUT_DIR/shard-0-of-N.json ... > OUT_DIR/merged.json
# e.g.   merge.sbatch /scratch/me/sweep 4 reckon sweep merge --json
# afterok on an array waits for every task and holds if any fails;
# --kill-on-invalid-dep=yes then cancels this job instead of leaving it
# pending for ever.
#SBATCH --job-name=reckon-merge
#SBATCH --ntasks=1
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: sbatch --dependency=afterok:JOB merge.sbatch OUT_DIR N MERGE_COMMAND..." >&2
  exit 2
fi
out=$1
n=$2
shift 2

# Every shard by name, not a glob: a shard missing (or one left from a run
# with another N) is an error here rather than a merge that is not complete.
shards=()
for ((i = 0; i < n; i++)); do
  f="$out/shard-$i-of-$n.json"
  if [ ! -f "$f" ]; then
    echo "merge.sbatch: $f is missing" >&2
    exit 1
  fi
  shards+=("$f")
done

dest="$out/merged.json"
part="$dest.part.${SLURM_JOB_ID:-$$}"
trap 'rm -f "$part"' EXIT
echo "merge.sbatch: $* ${shards[*]} > $dest" >&2
"$@" "${shards[@]}" >"$part"
mv -f "$part" "$dest"
