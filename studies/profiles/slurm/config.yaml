# Snakemake 7 profile: every task of the study (a path or a level of one case and seed) as a
# Slurm batch job, the levels of a case on whichever nodes are free. Needs a file system shared
# by the nodes and the submit host (the tasks share checkpoints and results as files), the
# demkit binary built where every node can run it, and Snakemake on the submit host:
#   ./kit study paper --profile studies/profiles/slurm
# Stamp, assemble, publish and tables run on the submit host (localrules in studies/Snakefile).
# Per job: 1 CPU, resources.mem_mb (500 MB; 2 GB for the 10 000-particle sample) and
# resources.runtime minutes (3 x the cost estimate of studies/study_lib.py, at least 10).
# Add the site's own options (partition, account, qos) to the sbatch line.
cluster: "mkdir -p runs/slurm && sbatch --parsable --job-name=demkit-{rule}-{wildcards.name} --cpus-per-task={threads} --mem={resources.mem_mb} --time={resources.runtime} --output=runs/slurm/%j.log"
cluster-status: "status.py"  # resolved in this folder
cluster-cancel: "scancel"
jobs: 200
latency-wait: 60
max-jobs-per-second: 5
max-status-checks-per-second: 1
restart-times: 1
printshellcmds: true
