#!/usr/bin/env python3
"""Reference metabolic rates from OpenSim 4.6 for the body's 44 muscles (issue 21).

Builds the Rajagopal 2016 model, adds OpenSim's Umberger2010MuscleMetabolicsProbe (its default
flags) and Bhargava2004MuscleMetabolicsProbe over the seed's 44 muscles with the slow-twitch
ratios of `fmu/body/data/muscle_energetics.csv`, and writes, for random muscle states spread
over the working ranges (joint angles and speeds, so that fibers shorten and lengthen; random
activations and excitations), each muscle's inputs and both probes' rates. The committed CSV is
`fmu/body/data/metabolics_opensim.csv`; a Rust test holds the body model's rates to it.

Not part of CI (OpenSim is large):
    .venv/bin/pip install opensim==4.6
    .venv/bin/python tools/metabolics_oracle.py ../shared/data/rajagopal2016/Rajagopal2016.osim
"""
import csv
import math
import pathlib
import random
import sys

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
STATES = 36
SEED = 20261218


def slow_twitch_ratios():
    with open(ROOT / "fmu/body/data/muscle_energetics.csv") as f:
        return {row["muscle"]: float(row["slow_twitch_ratio"]) for row in csv.DictReader(f)}


def main(model_file, out_file):
    ratios = slow_twitch_ratios()
    model = osim.Model(model_file)
    umberger = osim.Umberger2010MuscleMetabolicsProbe()
    umberger.setName("umberger")
    umberger.set_report_total_metabolics_only(False)
    umberger.set_basal_rate_on(False)
    bhargava = osim.Bhargava2004MuscleMetabolicsProbe()
    bhargava.setName("bhargava")
    bhargava.set_report_total_metabolics_only(False)
    bhargava.set_basal_rate_on(False)
    names = []
    for side in ("r", "l"):
        for base, ratio in ratios.items():
            name = f"{base}_{side}"
            umberger.addMuscle(name, ratio)
            # Bhargava et al. 2004: activation heat 40 / 133 W/kg and maintenance heat 74 / 111 W/kg
            # for slow / fast fibers
            bhargava.addMuscle(name, ratio, 40.0, 133.0, 74.0, 111.0)
            names.append(name)
    model.addProbe(umberger)
    model.addProbe(bhargava)
    state = model.initSystem()
    muscles = [model.getMuscles().get(n) for n in names]
    coordinates = model.getCoordinateSet()
    sagittal = [f"{j}_{s}" for s in ("r", "l") for j in ("hip_flexion", "knee_angle", "ankle_angle")]
    rng = random.Random(SEED)
    rows = []
    for k in range(STATES):
        for c in sagittal:
            coordinate = coordinates.get(c)
            lo, hi = coordinate.getRangeMin(), coordinate.getRangeMax()
            coordinate.setValue(state, lo + (hi - lo) * rng.uniform(0.1, 0.9), False)
            # joint speeds up to 5 rad/s: fibers from fast shortening to fast lengthening
            coordinate.setSpeedValue(state, rng.uniform(-5.0, 5.0))
        model.assemble(state)
        excitations = [rng.uniform(0.0, 1.0) for _ in muscles]
        for m, u in zip(muscles, excitations):
            # activation above, at or below excitation: each branch of the activation term
            m.setActivation(state, min(1.0, max(0.01, u + rng.choice([-0.3, 0.0, 0.3]) * rng.random())))
        model.equilibrateMuscles(state)
        model.realizeVelocity(state)
        controls = model.updControls(state)
        for i, (m, u) in enumerate(zip(muscles, excitations)):
            m.setControls(osim.Vector(1, u), controls)
        model.setControls(state, controls)
        model.realizeReport(state)
        rates_u = umberger.getProbeOutputs(state)
        rates_b = bhargava.getProbeOutputs(state)
        for i, (n, m) in enumerate(zip(names, muscles)):
            rows.append({
                "state": k,
                "muscle": n,
                "max_isometric_force": m.getMaxIsometricForce(),
                "optimal_fiber_length": m.getOptimalFiberLength(),
                "max_contraction_velocity": m.getMaxContractionVelocity(),
                "excitation": m.getControl(state),
                "activation": m.getActivation(state),
                "normalized_fiber_length": m.getNormalizedFiberLength(state),
                "fiber_velocity": m.getFiberVelocity(state),
                "active_fiber_force": m.getActiveFiberForce(state),
                "passive_fiber_force": m.getPassiveFiberForce(state),
                "active_force_length_multiplier": m.getActiveForceLengthMultiplier(state),
                "umberger_mass": umberger.getMuscleMass(n),
                "umberger_rate": rates_u.get(i + 2),
                "bhargava_rate": rates_b.get(i + 2),
            })
    with open(out_file, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    shortening = sum(1 for r in rows if r["fiber_velocity"] < 0)
    print(f"{len(rows)} muscle states ({STATES} body states), {shortening} shortening → {out_file}")


if __name__ == "__main__":
    model_file = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "../shared/data/rajagopal2016/Rajagopal2016.osim")
    out_file = sys.argv[2] if len(sys.argv) > 2 else str(ROOT / "fmu/body/data/metabolics_opensim.csv")
    main(model_file, out_file)
