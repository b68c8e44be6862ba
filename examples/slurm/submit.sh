#!/usr/bin/env bash
# Submits a sharded reckon command to Slurm: an array of N shards
# (shard.sbatch) and a merge job (merge.sbatch) that starts only once every
# shard has succeeded. Prints the two job ids.
#
#   submit.sh -n N -o OUT_DIR [-m 'MERGE COMMAND'] [SBATCH_OPTION...] -- COMMAND...
#
#   examples/slurm/submit.sh -n 8 -o /scratch/$USER/kalman \
#       --partition=short --time=00:20:00 --mem-per-cpu=500M \
#       -- "$PWD/build/apps/reckon/reckon" sweep "$PWD/src/sim/examples/kalman-1a.toml" \
#          --delays 0:0.3:0.01 --runs 20 --json
#
# COMMAND gets --shard I/N appended by each task. Without -m the merge is
# "COMMAND[0] sweep merge --json" when COMMAND is a sweep; anything else
# (a study, say) names its merge with -m. SBATCH_OPTIONs (one word each,
# --name=value) go to both sbatch calls. OUT_DIR and the paths in COMMAND
# must be on a file system every node sees (the jobs start in the folder
# submit.sh was run from). See docs/slurm.md.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() {
  echo "usage: submit.sh -n N -o OUT_DIR [-m 'MERGE COMMAND'] [SBATCH_OPTION...] -- COMMAND..." >&2
  exit 2
}

n="" out="" merge="" sbatch_opts=()
while [ $# -gt 0 ]; do
  case $1 in
    -n) n=${2:-}; shift 2 || usage ;;
    -o) out=${2:-}; shift 2 || usage ;;
    -m) merge=${2:-}; shift 2 || usage ;;
    --) shift; break ;;
    --*=*) sbatch_opts+=("$1"); shift ;;
    *) echo "submit.sh: unknown option $1 (sbatch options are one word: --name=value)" >&2; usage ;;
  esac
done
if [ $# -eq 0 ] || [ -z "$out" ]; then usage; fi
if ! [[ $n =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: -n $n: the number of shards must be a whole number >= 1" >&2
  exit 2
fi
cmd=("$@")

if [ -n "$merge" ]; then
  read -r -a merge_cmd <<<"$merge"
elif [ "${cmd[1]:-}" = sweep ]; then
  merge_cmd=("${cmd[0]}" sweep merge --json)
else
  echo "submit.sh: ${cmd[*]} is not a sweep: say how to merge its shards with -m 'COMMAND'" >&2
  exit 2
fi

# Slurm writes its logs where --output says but makes no folders: make them
# here, on the submitting host, with an absolute path the nodes share.
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)

# --parsable: sbatch prints just the id (";cluster" on a multi-cluster site).
array_id=$(sbatch --parsable "${sbatch_opts[@]}" --array="0-$((n - 1))" \
  --output="$out/logs/shard-%A_%a.out" \
  "$here/shard.sbatch" "$out" "${cmd[@]}")
array_id=${array_id%%;*}
if ! merge_id=$(sbatch --parsable "${sbatch_opts[@]}" \
  --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.out" \
  "$here/merge.sbatch" "$out" "$n" "${merge_cmd[@]}"); then
  # The shards are queued already: say so, rather than leave them unnamed.
  echo "submit.sh: array job $array_id is queued but its merge job was refused;" \
    "merge by hand once it is done, or: scancel $array_id" >&2
  exit 1
fi
merge_id=${merge_id%%;*}

echo "array job $array_id: $n shards -> $out/shard-I-of-$n.json"
echo "merge job $merge_id (afterok:$array_id) -> $out/merged.json"
echo "logs in $out/logs; watch with: squeue -j $array_id,$merge_id"
