#!/usr/bin/env python3
"""Muscle-path geometry from OpenSim 4.6 for the body's 22 right-leg muscles (issue 21, item 6).

For a grid of right hip, knee and ankle angles (every other coordinate at 0; OpenSim assembles
the Walker knee and the patella), writes each muscle's MTU length as OpenSim reports it
(`GeometryPath.getLength`), the length of the path OpenSim itself holds at that pose (its
current path points, straight parts plus each wrap's arc length), and its moment arms about the
three joints (`computeMomentArm`). The two lengths agree for every single-wrap path; for the
gastrocnemii (two wraps each) `getLength` can be shorter than OpenSim's own final path: it is
kept from an earlier pass of OpenSim's wrap iteration. The committed CSV is
`fmu/body/data/opensim_muscle_geometry.csv`; a Rust test holds the body model's paths to it.

Not part of CI (OpenSim is large):
    .venv/bin/pip install opensim==4.6
    .venv/bin/python tools/geometry_oracle.py ../shared/data/rajagopal2016/Rajagopal2016.osim
"""
import csv
import itertools
import math
import pathlib
import sys

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
# the four poses of the shared oracle, then a grid over the joints' working ranges in gait
POSES = [(0, 0, 0), (30, 60, 10), (-10, 5, -20), (60, 90, 20)] + list(
    itertools.product((-20, 0, 25, 50), (0, 20, 45, 70), (-25, -10, 0, 15))
)


def right_leg_muscles():
    with open(ROOT / "fmu/body/data/seed_muscle_selection.csv") as f:
        return [r["muscle"] for r in csv.DictReader(f) if r["in_default_22_set"] == "yes"]


def path_length(state, path):
    """The length of the path OpenSim holds: its straight parts and its wraps' arcs."""
    points = path.getCurrentPath(state)
    total = 0.0
    for k in range(points.getSize() - 1):
        a, b = points.get(k), points.get(k + 1)
        wa, wb = a.getWrapObject(), b.getWrapObject()
        if wa is not None and wb is not None and wa.getName() == wb.getName():
            total += osim.PathWrapPoint.safeDownCast(b).getWrapLength(state)
        else:
            pa = a.getParentFrame().findStationLocationInGround(state, a.getLocation(state))
            pb = b.getParentFrame().findStationLocationInGround(state, b.getLocation(state))
            total += math.dist([pa[i] for i in range(3)], [pb[i] for i in range(3)])
    return total


def main(model_file, out_file):
    model = osim.Model(model_file)
    state = model.initSystem()
    coords = model.getCoordinateSet()
    joints = [coords.get(n) for n in ("hip_flexion_r", "knee_angle_r", "ankle_angle_r")]
    muscles = right_leg_muscles()
    rows = []
    seen = set()
    for pose in POSES:
        if pose in seen:
            continue
        seen.add(pose)
        for c in coords:
            if not c.get_locked():
                c.setValue(state, 0.0, False)
        for c, deg in zip(joints, pose):
            c.setValue(state, math.radians(deg), False)
        model.assemble(state)
        model.realizePosition(state)
        for name in muscles:
            path = model.getMuscles().get(name).getGeometryPath()
            arms = [path.computeMomentArm(state, c) for c in joints]
            rows.append([*pose, name, f"{path.getLength(state):.6f}", f"{path_length(state, path):.6f}"]
                        + [f"{a:.6f}" for a in arms])
    with open(out_file, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["hip_flexion_deg", "knee_angle_deg", "ankle_angle_deg", "muscle", "mtu_length_m",
                    "path_length_m", "moment_arm_hip_m", "moment_arm_knee_m", "moment_arm_ankle_m"])
        w.writerows(rows)
    print(f"{len(rows)} rows ({len(seen)} poses) -> {out_file}")


if __name__ == "__main__":
    model_file = sys.argv[1] if len(sys.argv) > 1 else str(ROOT.parent / "shared/data/rajagopal2016/Rajagopal2016.osim")
    out_file = sys.argv[2] if len(sys.argv) > 2 else str(ROOT / "fmu/body/data/opensim_muscle_geometry.csv")
    main(model_file, out_file)
