#!/usr/bin/env python3
"""OpenSim 4.6 peer of body.fmu's benchmark (issue 20): the Rajagopal 2016 model reduced as the
project's body is (the seed's 22 muscles per leg, the non-sagittal coordinates locked, the three
contact spheres per foot with the body's Hunt-Crossley values, a harness spring), driven by
excitations held over each 1 ms tick.

    python tools/opensim_peer_bench.py MODEL SECONDS tick        # a Manager per 1 ms tick (the seed's loop)
    python tools/opensim_peer_bench.py MODEL SECONDS integrate   # one integrate call

It prints `wall seconds per simulated second: X` last, which `cargo xtask bench --peer opensim`
reads. Adapted from shared/tools/opensim_peer_bench.py; the model file is Rajagopal2016.osim
(SimTK's licence: read from shared/data, never committed).
"""
import csv
import math
import pathlib
import sys
import time

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
LOCKED = ["pelvis_list", "pelvis_rotation", "pelvis_tz", "hip_adduction_r", "hip_rotation_r", "hip_adduction_l",
          "hip_rotation_l", "subtalar_angle_r", "subtalar_angle_l", "mtp_angle_r", "mtp_angle_l",
          "lumbar_extension", "lumbar_bending", "lumbar_rotation", "arm_add_r", "arm_rot_r", "arm_add_l",
          "arm_rot_l", "elbow_flex_r", "elbow_flex_l", "pro_sup_r", "pro_sup_l", "wrist_flex_r", "wrist_flex_l",
          "wrist_dev_r", "wrist_dev_l", "arm_flex_r", "arm_flex_l"]


def seed_muscles():
    with open(ROOT / "fmu/body/data/muscle_energetics.csv") as f:
        return [row["muscle"] for row in csv.DictReader(f)]


# the body's three spheres per foot in OpenSim's frames (the heel on calcn, the toes on toes; the
# body itself keeps them in its foot frame, fmu/body/data/foot_contact_spheres.csv)
SPHERES = [("heel", "calcn", (0.03, 0.01, 0.0), 0.035),
           ("toe_medial", "toes", (0.05, -0.003, 0.02), 0.02),
           ("toe_lateral", "toes", (0.05, -0.003, -0.02), 0.02)]


def build(model_file):
    model = osim.Model(model_file)
    keep = {f"{m}_{s}" for m in seed_muscles() for s in ("r", "l")}
    forces = model.updForceSet()
    for i in reversed(range(forces.getSize())):
        if forces.get(i).getName() not in keep:
            forces.remove(i)
    coordinates = model.updCoordinateSet()
    for c in LOCKED:
        if coordinates.contains(c):
            coordinates.get(c).set_locked(True)
    ground = model.getGround()
    model.addContactGeometry(osim.ContactHalfSpace(osim.Vec3(0), osim.Vec3(0, 0, -math.pi / 2), ground, "floor"))
    for side, mirror in (("r", 1.0), ("l", -1.0)):
        for sphere, body_name, (x, y, z), radius in SPHERES:
            body = model.getBodySet().get(f"{body_name}_{side}")
            name = f"{sphere}_{side}"
            model.addContactGeometry(osim.ContactSphere(radius, osim.Vec3(x, y, mirror * z), body, name))
            hc = osim.HuntCrossleyForce()
            hc.setName("contact_" + name)
            hc.setStiffness(1e7)
            hc.setDissipation(1.0)
            hc.setStaticFriction(0.9)
            hc.setDynamicFriction(0.8)
            hc.setViscousFriction(0.6)
            hc.setTransitionVelocity(0.1)
            hc.addGeometry("floor")
            hc.addGeometry(name)
            model.addForce(hc)
    torso = model.getBodySet().get("torso")
    harness = osim.PointToPointSpring(ground, osim.Vec3(0.0, 2.15, 0), torso, osim.Vec3(0, 0.5, 0), 2000.0, 0.65)
    harness.setName("harness")
    model.addForce(harness)
    brain = osim.PrescribedController()
    actuators = model.getActuators()
    for i in range(actuators.getSize()):
        brain.addActuator(actuators.get(i))
        brain.prescribeControlForActuator(actuators.get(i).getName(), osim.Constant(0.2))
    model.addController(brain)
    return model, len(keep)


def main(model_file, seconds, mode):
    model, n = build(model_file)
    state = model.initSystem()
    coordinates = model.getCoordinateSet()
    coordinates.get("pelvis_ty").setValue(state, 0.95, False)
    coordinates.get("hip_flexion_r").setValue(state, 0.2, False)
    coordinates.get("hip_flexion_l").setValue(state, -0.1, False)
    model.assemble(state)
    model.equilibrateMuscles(state)
    start = time.perf_counter()
    if mode == "integrate":
        manager = osim.Manager(model)
        manager.setIntegratorAccuracy(1e-3)
        manager.initialize(state)
        end = manager.integrate(seconds).getTime()
    else:
        tick, end, s = 1e-3, 0.0, state
        for k in range(1, int(round(seconds / tick)) + 1):
            manager = osim.Manager(model)
            manager.setIntegratorAccuracy(1e-3)
            s.setTime(end)
            manager.initialize(s)
            s = osim.State(manager.integrate(k * tick))
            end = s.getTime()
    wall = time.perf_counter() - start
    print(f"OpenSim 4.6, Rajagopal 2016 reduced ({n} muscles, 6 spheres, harness), {mode}: "
          f"{end:.3f} s simulated in {wall:.2f} s")
    print(f"wall seconds per simulated second: {wall / end:.6f}")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]), sys.argv[3])
