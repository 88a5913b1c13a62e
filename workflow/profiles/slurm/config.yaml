# A SLURM cluster: `snakemake --workflow-profile workflow/profiles/slurm --configfile config/paper.yaml`
# from the login node, in a checkout on a filesystem every node mounts (results/ and the checkpoints live
# there). Each job (every pulse series, single pulse, sweep and analysis) is one sbatch job of
# snakemake-executor-plugin-slurm; it asks for the rule's threads (--cpus-per-task), mem_mb (--mem) and
# runtime [min] (--time), derived from the scene and the measured engine cost (src/grains/resources.py).
# The site's account and partition go on the command line: --default-resources slurm_account=NAME
# slurm_partition=NAME (with neither, the plugin picks the user's default account and partition).
executor: slurm                   # submit jobs through snakemake-executor-plugin-slurm (environment.txt)
jobs: 100                         # at most 100 jobs queued or running at once
latency-wait: 60                  # seconds to wait for a finished job's outputs on the shared filesystem
rerun-incomplete: true            # a job killed half-way (wall time, node failure) is run again
retries: 1                        # ... and a failed job resubmitted once: it resumes from its checkpoint
keep-going: true                  # a failed job does not stop the independent pulse chains
max-status-checks-per-second: 1   # how often Snakemake may query sacct
slurm-init-seconds-before-status-checks: 20   # wait before the first sacct query after a submission
slurm-keep-successful-logs: false # keep SLURM's own job logs (.snakemake/slurm_logs/) only for failed jobs
