# SPDX-License-Identifier: GPL-3.0-or-later
"""Nothing lost when a writer dies: `selfsim convert` is killed (SIGKILL) at random moments while
it replaces a mesh file, many times for every format it writes, and so are `similar --commit`
(a model), `reduce --fit` (a transform) and `curves -o` (curve suggestions) while they replace
theirs. The file must always be the complete old version or the complete new one, never a mix,
a truncation or missing. The killed
writer may leave its temporary file (PATH.tmp.<host>.<pid>.<n>) behind: counted and reported,
never taken for the file.

Usage: check_atomic_writes.py SELFSIM DATA SCRATCH [KILLS_PER_FORMAT]
"""
import glob
import os
import random
import shutil
import signal
import subprocess
import sys
import time

selfsim, data, scratch = (os.path.abspath(a) for a in sys.argv[1:4])
kills = int(sys.argv[4]) if len(sys.argv) > 4 else 12
root = os.path.join(scratch, "atomic")
shutil.rmtree(root, ignore_errors=True)
os.makedirs(root)
random.seed(23)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def convert(source, target):
    started = time.monotonic()
    subprocess.run([selfsim, "convert", source, target], check=True, capture_output=True)
    return time.monotonic() - started


def read(path):
    with open(path, "rb") as f:
        return f.read()


def kill_while_replacing(name, target, old, new, argv, duration, count):
    """Kills `selfsim ARGV` (which replaces target's old bytes by new ones) count times at random
    moments; the file must be old or new every time. Returns the temporary files left."""
    left = 0
    for k in range(count):
        with open(target, "wb") as f:
            f.write(old)
        writer = subprocess.Popen([selfsim] + argv, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        # From just after the start to just after a whole run: early kills, kills mid-write,
        # and a few after it finished.
        time.sleep(random.uniform(0.0, 1.1 * duration))
        writer.send_signal(signal.SIGKILL)
        writer.wait()
        if not os.path.exists(target):
            fail("%s: killed writer %d left no file at all" % (name, k))
        now = read(target)
        if now == old:
            outcomes["old"] += 1
        elif now == new:
            outcomes["new"] += 1
        else:
            fail("%s: killed writer %d left %d bytes that are neither version (old %d, new %d)"
                 % (name, k, len(now), len(old), len(new)))
        for temporary in glob.glob(target + ".tmp.*"):
            left += 1
            os.remove(temporary)
    print("%-9s %d kills: the old or the new file every time" % (name, count))
    return left


# Two different meshes: the file holds the old one, the killed writer was replacing it by the new.
old_source = os.path.join(data, "hand_lowres.obj")
new_source = os.path.join(data, "creature.vtp")
formats = [".vtp", ".vtk", ".ply", ".obj", ".stl", ".off", ".gii", ".gii.gz", "lh.white"]
outcomes = {"old": 0, "new": 0}
leftovers = 0
for extension in formats:
    name = extension if extension.startswith("lh.") else "mesh" + extension
    folder = os.path.join(root, extension.strip("."))
    os.makedirs(folder)
    target = os.path.join(folder, name)
    convert(old_source, target)
    old = read(target)
    os.makedirs(os.path.join(folder, "reference"))
    reference = os.path.join(folder, "reference", name)
    duration = convert(new_source, reference)
    new = read(reference)
    if old == new:
        fail("%s: the two versions are the same bytes" % extension)
    leftovers += kill_while_replacing(extension, target, old, new,
                                      ["convert", new_source, target], duration, kills)

# The side files: a similarity model (similar --commit), a descriptor transform (reduce --fit)
# and curve suggestions (curves -o .json), each killed while it replaces its old version.
def run(*argv):
    started = time.monotonic()
    subprocess.run([selfsim] + list(argv), check=True, capture_output=True)
    return time.monotonic() - started


side = os.path.join(root, "side")
os.makedirs(side)
signature = os.path.join(side, "joint_hks.vtp")
descriptor = os.path.join(side, "joint_rings.vtp")
run("hks", os.path.join(data, "joint.off"), "-o", signature, "--eigenpairs", "20", "--scales", "8",
    "-q")
run("rings", signature, "--descriptors", "ND-HIST", "--rings", "2", "-o", descriptor, "-q")
labels = []
for k, text in enumerate(("similar: 0 1 2 3\ndissimilar: 200 201\n", "similar: 50 51\n")):
    labels.append(os.path.join(side, "labels%d.txt" % k))
    with open(labels[-1], "w") as f:
        f.write(text)
source_curve = os.path.join(side, "source.json")
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

reader = vtkXMLPolyDataReader()
reader.SetFileName(signature)
reader.Update()
mesh = reader.GetOutput()
points = []
for face in range(3):
    cell = mesh.GetCell(face)
    xyz = [sum(mesh.GetPoint(cell.GetPointId(i))[c] for i in range(3)) / 3 for c in range(3)]
    points.append('{"face": %d, "barycentric": [0.3333333333333333, 0.3333333333333333, '
                  '0.3333333333333334], "position": [%r, %r, %r]}' % (face, *xyz))
with open(source_curve, "w") as f:
    f.write('{"format": "selfsim-surface-curves", "version": 1, "curves": [{"closed": false, '
            '"points": [%s]}]}' % ", ".join(points))


def model(target, version):
    return ["similar", signature, "--labels", labels[version], "--model", target, "--commit",
            "-o", os.path.join(side, "map.vtp"), "-q"]


def transform(target, version):
    return ["reduce", descriptor, "--descriptor", "ND_HIST", "--fit", target, "--components",
            "3" if version == 0 else "5", "-o", os.path.join(side, "reduced.vtp"), "-q"]


def curves(target, version):
    return ["curves", signature, "--curve", source_curve, "--signature", "HKS", "-o", target,
            "-k", "2" if version == 0 else "3", "--seeds", "40", "-q"]


side_kills = max(4, kills * 2 // 3)
for name, command in (("model", model), ("transform", transform), ("curves", curves)):
    folder = os.path.join(side, name)
    os.makedirs(os.path.join(folder, "reference"))
    target = os.path.join(folder, name + ".json")
    reference = os.path.join(folder, "reference", name + ".json")
    run(*command(target, 0))
    old = read(target)
    # The new version: a model commits its second set on top of the first.
    shutil.copyfile(target, reference)
    duration = run(*command(reference, 1))
    new = read(reference)
    if old == new:
        fail("%s: the two versions are the same bytes" % name)
    leftovers += kill_while_replacing(name, target, old, new, command(target, 1), duration,
                                      side_kills)

total = kills * len(formats) + 3 * side_kills
if outcomes["old"] == 0 or outcomes["new"] == 0:
    fail("the kills never hit both sides of the rename (%s): the timing does not test anything"
         % outcomes)
print("PASSED: %d kills, %d left the old file and %d the new one; %d temporary files left by the "
      "killed writers" % (total, outcomes["old"], outcomes["new"], leftovers))
