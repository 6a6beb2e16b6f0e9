# SLURM through submitit (hydra-submitit-launcher): one array task per job, i.e. per solve.
#   mlcbs-experiment -m experiment=main scale=paper hydra/launcher=slurm hydra.launcher.partition=NAME
#       [hydra.launcher.timeout_min=90] [hydra.launcher.mem_gb=16] [hydra.launcher.array_parallelism=500]
# Run it from a folder on the shared file system (results, logs and submitit's files must be visible to the
# nodes): rows are appended under flock, which NFS v4 and Lustre honour. Every option of submitit_slurm can be
# overridden (qos, account, constraint, additional_parameters, setup, ...).
defaults:
  - submitit_slurm

partition: null          # sbatch --partition (null: the cluster's default)
timeout_min: ${job_minutes:${time_limit},${time_limit_by_map}}   # the longest solve's limit, plus 10 minutes
mem_gb: 8                # per job; the solver stops at 80% of the job's cgroup limit (status memory_limit)
cpus_per_task: 1
tasks_per_node: 1
array_parallelism: 256   # jobs running at once
