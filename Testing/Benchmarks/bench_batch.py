#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""selfsim batch: subjects per minute on one rank (all cores) against mpirun -np 2 (one core
each) and two shards run side by side, in the same run, on a cohort of PSB models (the first
N of ../shared/data/psb/off, sorted by name) through repair + SSDS (20 scales) + a cohort
reduction. Prints the wall time and subjects/min of each, median of the repeats, and checks the
outputs are the same bytes. Skips without the shared data.

Usage: /usr/bin/python3 Testing/Benchmarks/bench_batch.py SELFSIM [--subjects N] [--repeats R]
"""
import argparse
import filecmp
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PSB = os.path.join(HERE, "..", "..", "..", "shared", "data", "psb", "off")

parser = argparse.ArgumentParser()
parser.add_argument("selfsim")
parser.add_argument("--subjects", type=int, default=12)
parser.add_argument("--repeats", type=int, default=3)
args = parser.parse_args()
if not os.path.isdir(PSB):
    print("skipped: ../shared/data/psb is not there")
    sys.exit(0)
models = sorted(os.listdir(PSB), key=lambda name: int(name.split(".")[0]))[:args.subjects]
work = tempfile.mkdtemp(prefix="selfsim-bench-batch-")
manifest = os.path.join(work, "manifest.csv")
with open(manifest, "w") as out:
    out.write("subject,mesh\n")
    for name in models:
        out.write("psb%s,%s\n" % (name.split(".")[0], os.path.join(os.path.abspath(PSB), name)))
pipeline = ["--repair", "--steps", "ssds", "--scales", "20", "--reduce", "SSDS",
            "--components", "3", "-q"]
environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def serial(out):
    subprocess.run([args.selfsim, "batch", manifest, "-o", out] + pipeline, check=True)


def mpi(out):
    subprocess.run(["mpirun", "-np", "2", "--oversubscribe", args.selfsim, "batch", manifest,
                    "-o", out] + pipeline, check=True, env=environment)


def shards(out):
    # Two independent jobs side by side, one core each, then the merging run (fits the reduction).
    jobs = [subprocess.Popen([args.selfsim, "batch", manifest, "-o", out, "--shard", "%d/2" % i]
                             + pipeline, env=dict(os.environ, OMP_NUM_THREADS="1"))
            for i in range(2)]
    for job in jobs:
        if job.wait() != 0:
            raise SystemExit("a shard failed")
    subprocess.run([args.selfsim, "batch", manifest, "-o", out] + pipeline, check=True)


times = {"1 rank, 2 threads": [], "mpirun -np 2": [], "2 shards + merge": []}
runs = {"1 rank, 2 threads": serial, "mpirun -np 2": mpi, "2 shards + merge": shards}
for repeat in range(args.repeats):
    for name, run in runs.items():  # interleaved, so that noise falls on all alike
        out = os.path.join(work, "%s-%d" % (name.split()[0], repeat))
        start = time.perf_counter()
        run(out)
        times[name].append(time.perf_counter() - start)
reference = os.path.join(work, "1-0")
for name in runs:
    other = os.path.join(work, "%s-0" % name.split()[0])
    for subject in os.listdir(reference):
        folder = os.path.join(reference, subject)
        if os.path.isdir(folder):
            for f in os.listdir(folder):
                if f.endswith(".vtp") and not filecmp.cmp(
                        os.path.join(folder, f), os.path.join(other, subject, f), shallow=False):
                    raise SystemExit("%s: %s/%s differs from the serial run" % (name, subject, f))
print("cohort: %d PSB models (%s … %s), repair + SSDS (20 scales) + cohort PCA" %
      (len(models), models[0], models[-1]))
base = statistics.median(times["1 rank, 2 threads"])
for name, values in times.items():
    median = statistics.median(values)
    print("%-20s median %6.2f s  %6.1f subjects/min  speed-up %.2f×  (runs: %s)" %
          (name, median, 60.0 * len(models) / median, base / median,
           ", ".join("%.2f" % v for v in values)))
print("outputs: the same bytes in all three")
shutil.rmtree(work)
