# SPDX-License-Identifier: GPL-3.0-or-later
"""Image regression test of the SSDS example: render and compare with the stored baseline.

Run under a display (scripts/test.sh uses xvfb-run). With SELFSIM_UPDATE_BASELINES=1 the
baseline is rewritten instead.
"""
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Documentation", "examples"))

import ssds_picture  # noqa: E402
from vtkmodules.vtkTestingRendering import vtkTesting  # noqa: E402

DATA = os.path.join(HERE, "..", "..", "Data")
BASELINE = os.path.join(HERE, "..", "Data", "Baseline", "joint_ssds.png")


def main():
    polydata, _ = ssds_picture.compute_ssds(os.path.join(DATA, "joint.off"), scales=20, rays=32)
    out = os.path.join(tempfile.mkdtemp(), "joint_ssds.png")
    ssds_picture.render(polydata, 10, out, size=(400, 400))
    if os.environ.get("SELFSIM_UPDATE_BASELINES") == "1" or not os.path.exists(BASELINE):
        if os.environ.get("SELFSIM_UPDATE_BASELINES") != "1":
            print("missing baseline %s (run with SELFSIM_UPDATE_BASELINES=1)" % BASELINE)
            return 1
        shutil.copyfile(out, BASELINE)
        print("baseline written:", BASELINE)
        return 0
    # VTK's regression test (vtkTesting, as vtkRegressionTestImage runs it), threshold 10.
    testing = vtkTesting()
    for argument in ("-V", BASELINE, "-T", os.path.dirname(out)):
        testing.AddArgument(argument)
    if testing.RegressionTest(out, 10.0) == vtkTesting.PASSED:
        return 0
    print("the picture and its difference from the baseline are in", os.path.dirname(out))
    return 1


if __name__ == "__main__":
    sys.exit(main())
