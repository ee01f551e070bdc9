#!/usr/bin/env python3
"""Snakemake's cluster-status command for Slurm: prints running, success or failed for a job id
(sacct's state; a job that sacct does not know yet is running). A job that Slurm ended for its
time or memory limit is failed, so Snakemake restarts it (restart-times) instead of waiting."""
import subprocess
import sys

job = sys.argv[1]
r = subprocess.run(["sacct", "-j", job, "--format", "State", "--noheader", "--parsable2", "-X"],
                   capture_output=True, text=True)
state = (r.stdout.split() or ["PENDING"])[0].rstrip("+")
if state == "COMPLETED":
    print("success")
elif state in ("PENDING", "RUNNING", "REQUEUED", "RESIZING", "SUSPENDED", "CONFIGURING",
               "COMPLETING"):
    print("running")
else:
    print("failed")
