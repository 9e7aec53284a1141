#!/usr/bin/env bash
# A search on a Slurm allocation: a Ray head on the first node, a Ray worker on every other
# node, then `gait optimize --ray` from the head. Run from the installation (built, FMUs
# packaged, .venv with Ray on a shared file system): `sbatch tools/ray/slurm.sh recipes/robust-walk.toml`.
#SBATCH --job-name=gait-search
#SBATCH --nodes=4
#SBATCH --exclusive
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=12:00:00
set -euo pipefail
recipe=${1:?give a recipe}
ray=.venv/bin/ray
nodes=($(scontrol show hostnames "$SLURM_JOB_NODELIST"))
head=${nodes[0]}
head_ip=$(srun --nodes=1 --ntasks=1 -w "$head" hostname --ip-address | awk '{print $1}')
port=6379
srun --nodes=1 --ntasks=1 -w "$head" "$ray" start --head --node-ip-address="$head_ip" --port=$port \
    --num-cpus="$SLURM_CPUS_PER_TASK" --disable-usage-stats --block &
sleep 15
for node in "${nodes[@]:1}"; do
    srun --nodes=1 --ntasks=1 -w "$node" "$ray" start --address="$head_ip:$port" \
        --num-cpus="$SLURM_CPUS_PER_TASK" --block &
done
sleep 15
# a checkpoint after every generation: resubmit with --resume to continue a search cut by the time limit
target/release/gait optimize "$recipe" --ray "$head_ip:$port" --out "out/optimize/$(basename "$recipe" .toml)-slurm" "${@:2}"
