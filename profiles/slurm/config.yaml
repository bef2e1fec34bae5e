# SLURM cluster through snakemake-executor-plugin-slurm:
#   snakemake --profile profiles/slurm --workflow-profile none
# (without the last option Snakemake also loads profiles/default as the workflow profile, and its
# one thread a simulation overrides the four below)
# Each simulation asks for 4 cores (numba threads = snakemake threads) and the runtime that the
# study's cost model predicts (the 'runtime' resource of rules simulate and simulate_stability). Set your account/partition below.
executor: slurm
jobs: 64
latency-wait: 60
rerun-incomplete: true
keep-going: true
retries: 1
set-threads:
  simulate: 4
  simulate_stability: 4
default-resources:
  mem_mb: 4000
  runtime: 30
  # slurm_account: my_account
  # slurm_partition: standard
set-resources:
  simulate:
    mem_mb: 8000
  simulate_stability:
    mem_mb: 8000
