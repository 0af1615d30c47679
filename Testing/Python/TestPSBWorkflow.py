# SPDX-License-Identifier: GPL-3.0-or-later
"""Fast guards of the PSB workflow benchmark (Testing/Benchmarks/psb_workflow.py) on two shared
models: the measured levels of the default multi-scale classification and of the instance
split, and a correction that moves the paper's scale (its IoU drops) but not the new map.
Skipped without ../shared/data/psb (the PSB states no licence, so it is not bundled)."""
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Benchmarks"))
import psb_workflow  # noqa: E402

DATA = os.environ.get("SELFSIM_SHARED_DATA",
                      os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data")))
CACHE = os.environ.get("SELFSIM_SCRATCH", tempfile.mkdtemp(prefix="selfsim-psb-"))
HAVE_PSB = os.path.isdir(os.path.join(DATA, "psb", "labels_kalogerakis2010"))


@unittest.skipUnless(HAVE_PSB, "../shared/data/psb is not present")
class PSBWorkflowTest(unittest.TestCase):
    def run_model(self, category, model, method):
        row = psb_workflow.run_model(DATA, CACHE, category, model, "SSDS", method)
        print(f"{category} {model} {method}: IoU {row['iou_first']:.3f} -> "
              f"{row['iou_corrected']:.3f}, recovered {row['recovered_first']} -> "
              f"{row['recovered_corrected']} of {row['instances']}", flush=True)
        return row

    def test_hand_correction_never_hurts(self):
        # Hand 200: labeling the largest false-positive piece dissimilar moves the paper's scale
        # and lowers its IoU (0.64 -> 0.49 when written); the multi-scale map only gains.
        paper = self.run_model("Hand", "200", "paper")
        self.assertLess(paper["iou_corrected"], paper["iou_first"] - 0.02)
        new = self.run_model("Hand", "200", "multiscale")
        self.assertGreaterEqual(new["iou_corrected"], new["iou_first"] - 0.02)
        self.assertGreaterEqual(new["iou_first"], 0.8)       # 0.826 when written
        self.assertGreaterEqual(new["iou_corrected"], 0.85)  # 0.869
        self.assertEqual(new["recovered_first"], 4)          # one segment per finger
        self.assertEqual(new["recovered_corrected"], 4)

    def test_octopus_one_segment_per_leg(self):
        # Octopus 121: one leg labeled; the legs meet through similar body cells, and the
        # instance split still gives one segment per leg (the paper's map: 3 of 8 when written).
        new = self.run_model("Octopus", "121", "multiscale")
        self.assertGreaterEqual(new["iou_first"], 0.88)      # 0.924 when written
        self.assertGreaterEqual(new["iou_corrected"], 0.95)  # 1.000
        self.assertGreaterEqual(new["recovered_first"], 7)   # 8 of 8
        self.assertGreaterEqual(new["recovered_corrected"], 7)


if __name__ == "__main__":
    unittest.main(verbosity=2)
