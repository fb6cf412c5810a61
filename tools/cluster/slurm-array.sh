#!/usr/bin/env bash
# A Monte Carlo study as a Slurm job array: one array task a shard, then one merge job that
# runs after every task has finished (afterok). Submit from the project directory:
#
#   tools/cluster/slurm-array.sh studies/thesis-meeting.toml out/thesis-meeting 200
#
# Each task runs `narrows montecarlo` with its shard taken from SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT. A shard whose file exists is skipped, so resubmitting the array
# after a failure reruns only what is missing. The merge writes runs.parquet, runs.csv,
# summary.json, the figures and the worst runs' MCAP logs. Edit the #SBATCH lines (partition,
# account, time) for your cluster; a shard of 5,000 two-ship 600 s runs takes about half a
# minute on two cores.
set -euo pipefail
study=${1:?usage: slurm-array.sh STUDY.toml OUT_DIR SHARDS}
out=${2:?usage: slurm-array.sh STUDY.toml OUT_DIR SHARDS}
shards=${3:?usage: slurm-array.sh STUDY.toml OUT_DIR SHARDS}
narrows=${NARROWS:-target/release/narrows}
mkdir -p "$out/logs"   # Slurm does not make the --output directory

array=$(sbatch --parsable \
  --job-name=narrows-mc \
  --array=0-$((shards - 1)) \
  --cpus-per-task=2 \
  --time=00:30:00 \
  --output="$out/logs/shard-%a.log" \
  --wrap="$narrows --threads \${SLURM_CPUS_PER_TASK} montecarlo $study --out $out")
echo "submitted array job $array ($shards shards)"

merge=$(sbatch --parsable \
  --job-name=narrows-mc-merge \
  --dependency=afterok:"$array" \
  --cpus-per-task=2 \
  --time=00:30:00 \
  --output="$out/logs/merge.log" \
  --wrap="$narrows merge $out --summarise")
echo "submitted merge job $merge (after $array)"
