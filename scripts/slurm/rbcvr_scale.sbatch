#!/bin/bash
# rbcvr on a Slurm cluster (docs/scale.md): one MPI rank a core, the rank
# count from the allocation. srun starts the ranks (PMIx), rbcvr sees
# PMIX_RANK and joins the world; rank 0 writes every output. Submit with
#   sbatch --nodes=4 scripts/slurm/rbcvr_scale.sbatch sweep
#   sbatch --nodes=2 scripts/slurm/rbcvr_scale.sbatch regress
#   sbatch --nodes=8 scripts/slurm/rbcvr_scale.sbatch render
#SBATCH --job-name=rbcvr-scale
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=rbcvr-scale-%j.log
set -euo pipefail

RBCVR=${RBCVR:-$PWD/build/rbcvr}   # built with RBCVR_MPI=ON against the cluster's MPI
OUT=${OUT:-$PWD/out/scale-$SLURM_JOB_ID}
mkdir -p "$OUT"
# One host thread per rank: the ranks are the parallelism.
export OMP_NUM_THREADS=1

case ${1:-sweep} in
  sweep)
    # The whole suite times a grid; the results file resumes if the job is cut off.
    srun --mpi=pmix "$RBCVR" sweep --threads 1 --size 256 \
      --encoder btc,mse,interp --rmax 0,3,5,7 --step 0.5,0.95,1.5 -o "$OUT/sweep.jsonl"
    ;;
  regress)
    # Every known-answer frame times 64 fault seeds through the RTL card.
    srun --mpi=pmix "$RBCVR" cosim --regress tests/scale/data/regress_suite.json --seeds 64 \
      --report "$OUT/regress.json"
    ;;
  render)
    # A big frame through the clocked system model, screen blocks over the ranks.
    srun --mpi=pmix "$RBCVR" render /usr/share/mricron/templates/ch2.nii.gz --size 1024 \
      --backend hls-system --vus 2 --threads 1 -o "$OUT/ch2_1024.png" \
      --save-frames "$OUT/ch2_1024.frames" --export-vectors "$OUT/ch2_1024_vectors"
    ;;
  *) echo "usage: sbatch $0 sweep|regress|render" >&2; exit 2 ;;
esac
