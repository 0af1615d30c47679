# SPDX-License-Identifier: GPL-3.0-or-later
"""Nothing lost when a writer dies: `selfsim convert` is killed (SIGKILL) at random moments while
it replaces a mesh file, many times for every format it writes; the file must always be the
complete old version or the complete new one, never a mix, a truncation or missing. The killed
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
    for k in range(kills):
        if read(target) != old:
            convert(old_source, target)
        writer = subprocess.Popen([selfsim, "convert", new_source, target],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # From just after the start to just after a whole write: early kills, kills mid-write,
        # and a few after it finished.
        time.sleep(random.uniform(0.0, 1.1 * duration))
        writer.send_signal(signal.SIGKILL)
        writer.wait()
        if not os.path.exists(target):
            fail("%s: killed writer %d left no file at all" % (extension, k))
        now = read(target)
        if now == old:
            outcomes["old"] += 1
        elif now == new:
            outcomes["new"] += 1
        else:
            fail("%s: killed writer %d left %d bytes that are neither version (old %d, new %d)"
                 % (extension, k, len(now), len(old), len(new)))
        for temporary in glob.glob(target + ".tmp.*"):
            leftovers += 1
            os.remove(temporary)
    print("%-9s %d kills: the old or the new file every time" % (extension, kills))
if outcomes["old"] == 0 or outcomes["new"] == 0:
    fail("the kills never hit both sides of the rename (%s): the timing does not test anything"
         % outcomes)
print("PASSED: %d kills, %d left the old file and %d the new one; %d temporary files left by the "
      "killed writers" % (kills * len(formats), outcomes["old"], outcomes["new"], leftovers))
