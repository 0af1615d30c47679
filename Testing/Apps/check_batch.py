# SPDX-License-Identifier: GPL-3.0-or-later
"""selfsim batch on a small cohort: the outputs of a serial run, a resumed run, a run killed
halfway and resumed, two shards followed by the merging run, and (when given) mpirun -np 2 are
the same bytes; a subject that cannot be read fails alone with its error in summary.csv; per-vertex
data columns of the manifest (GIfTI) reach the outputs.

Usage: check_batch.py SELFSIM DATA SCRATCH [MPIRUN]
"""
import csv
import filecmp
import os
import shutil
import signal
import subprocess
import sys
import time

selfsim, data, scratch = (os.path.abspath(a) for a in sys.argv[1:4])
mpirun = sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] else None
root = os.path.join(scratch, "batch")
shutil.rmtree(root, ignore_errors=True)
os.makedirs(root)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


# A per-vertex GIfTI data file for the hand (810 vertices), written by hand in ASCII, with two
# masked (NaN) vertices as a .func.gii may have.
values = " ".join("nan" if i in (5, 6) else "%.6g" % (0.001 * i) for i in range(810))
with open(os.path.join(root, "hand.thickness.func.gii"), "w") as out:
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n<GIFTI Version="1.0" NumberOfDataArrays="1">'
              '<DataArray Intent="NIFTI_INTENT_SHAPE" DataType="NIFTI_TYPE_FLOAT32" '
              'ArrayIndexingOrder="RowMajorOrder" Dimensionality="1" Dim0="810" '
              'Encoding="ASCII" Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="">'
              '<Data>%s</Data></DataArray></GIFTI>\n' % values)
shutil.copy(os.path.join(data, "joint.off"), os.path.join(root, "joint.off"))
with open(os.path.join(root, "manifest.csv"), "w", encoding="utf-8-sig") as out:  # with a BOM
    out.write("subject,mesh,Thickness\n")
    out.write("hand,%s/hand_lowres.obj,hand.thickness.func.gii\n" % data)
    out.write("joint,joint.off,\n")
    out.write("man,%s/human_man.obj,\n" % data)
    out.write("missing,%s/no_such_mesh.obj,\n" % data)
    out.write("strips,%s/hand_lowres_strips.vtp,\n" % data)
manifest = os.path.join(root, "manifest.csv")
pipeline = os.path.join(root, "pipeline.json")
with open(pipeline, "w") as out:
    out.write('{"repair": true, "steps": [{"step": "sdf", "rays": 16},'
              ' {"step": "ssds", "rays": 16, "scales": 8}],'
              ' "reduction": {"array": "SSDS", "components": 3}}\n')


def batch(out, *extra, launcher=None, codes=(3,)):
    command = (launcher or []) + [selfsim, "batch", manifest, "-o", out, "--pipeline", pipeline,
                                  "-q"] + list(extra)
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode not in codes:
        fail("%s: exit code %d\n%s" % (" ".join(command), result.returncode, result.stderr))
    return result


def outputs(folder):
    files = []
    for subject in sorted(os.listdir(folder)):
        path = os.path.join(folder, subject)
        if os.path.isdir(path):
            files += [os.path.join(subject, f) for f in sorted(os.listdir(path))
                      if f.endswith(".vtp")]
    return files + ["reduction.json"]


def same(a, b, what):
    fa, fb = outputs(a), outputs(b)
    if fa != fb:
        fail("%s: other files: %s vs %s" % (what, fa, fb))
    for f in fa:
        if not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False):
            fail("%s: %s differs" % (what, f))
    # summary.csv without the timings and the resumed flag.
    def table(folder):
        with open(os.path.join(folder, "summary.csv")) as f:
            rows = list(csv.reader(f))
        keep = [i for i, name in enumerate(rows[0])
                if not name.endswith("seconds") and name != "resumed"]
        return [[row[i] for i in keep] for row in rows]
    if table(a) != table(b):
        fail("%s: summary.csv differs" % what)
    print("ok: %s (%d files, same bytes)" % (what, len(fa)))


serial = os.path.join(root, "serial")
result = batch(serial)
with open(os.path.join(serial, "summary.csv")) as f:
    rows = {row["subject"]: row for row in csv.DictReader(f)}
if [rows[s]["status"] for s in ("hand", "joint", "man", "missing", "strips")] != \
        ["ok", "ok", "ok", "failed", "ok"]:
    fail("statuses: %s" % {s: r["status"] for s, r in rows.items()})
if "no_such_mesh.obj" not in rows["missing"]["error"] or "no such file" not in result.stderr:
    fail("the failed subject's error is not reported: %s" % rows["missing"]["error"])
if not rows["hand"]["Thickness_max"] or abs(float(rows["hand"]["Thickness_max"]) - 0.809) > 1e-6:
    fail("the manifest's data column did not reach the output: %s" % rows["hand"])
if rows["hand"]["non_finite_values"] != "2":
    fail("the masked vertices are not counted: %s" % rows["hand"]["non_finite_values"])
if rows["joint"]["genus"] != "2" or rows["man"]["vertices"] != "6890":
    fail("validation counts: %s %s" % (rows["joint"]["genus"], rows["man"]["vertices"]))
for s in ("hand", "joint", "man", "strips"):
    for step in ("repair", "sdf", "ssds", "reduced"):
        if not os.path.exists(os.path.join(serial, s, step + ".vtp")):
            fail("missing %s/%s.vtp" % (s, step))
print("ok: serial run, the missing mesh fails alone")

# Resumed: nothing recomputed, nothing rewritten.
stamp = os.path.getmtime(os.path.join(serial, "man", "ssds.vtp"))
batch(serial)
with open(os.path.join(serial, "summary.csv")) as f:
    resumed = {row["subject"]: row["resumed"] for row in csv.DictReader(f)}
if resumed != {"hand": "1", "joint": "1", "man": "1", "missing": "0", "strips": "1"}:
    fail("resume: %s" % resumed)
if os.path.getmtime(os.path.join(serial, "man", "ssds.vtp")) != stamp:
    fail("resume rewrote a complete output")
# An output removed: only its subject runs again.
os.remove(os.path.join(serial, "joint", "sdf.vtp"))
batch(serial)
with open(os.path.join(serial, "summary.csv")) as f:
    resumed = {row["subject"]: row["resumed"] for row in csv.DictReader(f)}
if resumed["joint"] != "0" or resumed["man"] != "1":
    fail("an incomplete subject was not run again: %s" % resumed)
# An input changed (rewritten, so a new modification time): only its subject runs again.
time.sleep(0.05)
shutil.copy(os.path.join(data, "joint.off"), os.path.join(root, "joint.off"))
batch(serial)
with open(os.path.join(serial, "summary.csv")) as f:
    resumed = {row["subject"]: row["resumed"] for row in csv.DictReader(f)}
if resumed["joint"] != "0" or resumed["hand"] != "1":
    fail("a subject whose mesh changed was not run again: %s" % resumed)
# Another component count: the subjects are complete, only the reduction is fitted again.
with open(os.path.join(root, "pipeline4.json"), "w") as out:
    out.write(open(pipeline).read().replace('"components": 3', '"components": 4'))
result = subprocess.run([selfsim, "batch", manifest, "-o", serial, "--pipeline",
                         os.path.join(root, "pipeline4.json"), "-q"], capture_output=True,
                        text=True)
with open(os.path.join(serial, "summary.csv")) as f:
    resumed = {row["subject"]: row["resumed"] for row in csv.DictReader(f)}
if set(resumed[s] for s in ("hand", "joint", "man", "strips")) != {"1"}:
    fail("a new component count ran the subjects again: %s" % resumed)
batch(serial)  # back to 3 components for the comparisons below
print("ok: resumed runs skip complete subjects and redo incomplete or changed ones")

# Killed halfway (SIGKILL), then resumed: the same bytes as the serial run, no temporary files.
killed = os.path.join(root, "killed")
for delay in (0.15, 0.4):
    process = subprocess.Popen([selfsim, "batch", manifest, "-o", killed, "--pipeline", pipeline,
                                "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(delay)
    process.send_signal(signal.SIGKILL)
    process.wait()
batch(killed)
leftovers = [f for _, _, names in os.walk(killed) for f in names if ".tmp." in f]
if leftovers:
    fail("temporaries of the killed runs were left: %s" % leftovers)
same(serial, killed, "killed twice, then resumed")

# Shards, then the run that merges them and fits the reduction.
sharded = os.path.join(root, "sharded")
for shard in ("0/2", "1/2"):
    batch(sharded, "--shard", shard, codes=(0, 3))  # shard 0/2 has no failing subject
if not os.path.exists(os.path.join(sharded, "summary.shard0of2.csv")):
    fail("no shard summary")
if os.path.exists(os.path.join(sharded, "reduction.json")):
    fail("a shard fitted the cohort reduction alone")
batch(sharded)
same(serial, sharded, "two shards, then merged")

if mpirun:
    parallel = os.path.join(root, "mpi")
    environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                       OMPI_MCA_rmaps_base_oversubscribe="1")
    command = [mpirun, "-np", "2", "--oversubscribe", selfsim, "batch", manifest, "-o", parallel,
               "--pipeline", pipeline, "-q"]
    result = subprocess.run(command, capture_output=True, text=True, env=environment)
    if not os.path.exists(os.path.join(parallel, "summary.csv")):
        fail("mpirun: no summary (exit %d)\n%s" % (result.returncode, result.stderr))
    same(serial, parallel, "mpirun -np 2")

# Bad manifests and pipelines: exit code 2 and a message.
for bad, expected in ((["--pipeline", os.path.join(root, "nope.json")], "cannot read"),
                      (["--steps", "sdf,frobnicate"], "unknown step")):
    result = subprocess.run([selfsim, "batch", manifest, "-o", os.path.join(root, "bad")] + bad,
                            capture_output=True, text=True)
    if result.returncode != 2 or expected not in result.stderr:
        fail("%s: exit %d, %s" % (bad, result.returncode, result.stderr))
with open(os.path.join(root, "twice.csv"), "w") as out:
    out.write("subject,mesh\na,%s/joint.off\na,%s/joint.off\n" % (data, data))
result = subprocess.run([selfsim, "batch", os.path.join(root, "twice.csv"), "-o",
                         os.path.join(root, "bad"), "--steps", "sdf"], capture_output=True,
                        text=True)
if result.returncode != 2 or "appears twice" not in result.stderr:
    fail("duplicate subject ids: %s" % result.stderr)
with open(os.path.join(root, "reserved.csv"), "w") as out:
    out.write("subject,mesh\nsummary,%s/joint.off\n" % data)
result = subprocess.run([selfsim, "batch", os.path.join(root, "reserved.csv"), "-o",
                         os.path.join(root, "bad"), "--steps", "sdf"], capture_output=True,
                        text=True)
if result.returncode != 2 or "own files" not in result.stderr:
    fail("a reserved subject id: %s" % result.stderr)
print("ok: bad manifests and pipelines")
