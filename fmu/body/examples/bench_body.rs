//! Benchmark: real-time factor of body.fmu alone (through the FMI layer, in process) with all 44
//! excitations changed every 1 ms by a prescribed pattern, for each integrator, and where the
//! time goes. Prints numbers only: `cargo run --release -p body-fmu --example bench_body [label filter]`.

use body::{tables, vr, BodyFmu, MODEL};
use fmi2_export::{BaseType, Context, Instance, Logger};
use std::time::Instant;

fn instance(settings: &[(u32, f64)]) -> Instance<BodyFmu> {
    let mut i: Instance<BodyFmu> = Instance::new(
        Context {
            instance_name: "bench".into(),
            resources: None,
        },
        Logger::silent(),
    )
    .unwrap();
    for &(r, x) in settings {
        i.set("set", MODEL.variables[r as usize].base_type, &[r], &[x]).unwrap();
    }
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn main() {
    let seconds = 2.0;
    let h = 1e-3;
    let steps = (seconds / h) as usize;
    let cases: [(&str, Vec<(u32, f64)>); 15] = [
        ("linearly implicit Euler, fixed 1 ms, fitted paths (default)", vec![]),
        (
            "linearly implicit Euler, fixed 1 ms, exact paths",
            vec![(vr::MUSCLES_FITTED_PATHS, 0.0)],
        ),
        (
            "linearly implicit Euler, fixed 1 ms, exact paths, through a full realization (the step before fitted paths and operators)",
            vec![(vr::MUSCLES_FITTED_PATHS, 0.0), (vr::INTEGRATOR_METHOD, 7.0)],
        ),
        (
            "linearly implicit Euler, fixed 0.5 ms",
            vec![(vr::INTEGRATOR_FIXED_STEP, 5e-4)],
        ),
        (
            "default integrator, regularized friction",
            vec![(vr::CONTACT_FRICTION_MODEL, 0.0)],
        ),
        ("default integrator, muscles off", vec![(vr::MUSCLES_ENABLED, 0.0)]),
        (
            "default integrator, knee paths on the pin (no Walker knee)",
            vec![(vr::MUSCLES_WALKER_KNEE, 0.0)],
        ),
        ("default integrator, contact off", vec![(vr::CONTACT_ENABLED, 0.0)]),
        ("SemiExplicitEuler2, accuracy 1e-3", vec![(vr::INTEGRATOR_METHOD, 0.0)]),
        ("RungeKuttaMerson, accuracy 1e-3", vec![(vr::INTEGRATOR_METHOD, 1.0)]),
        (
            "SemiExplicitEuler, fixed 0.1 ms",
            vec![(vr::INTEGRATOR_METHOD, 2.0), (vr::INTEGRATOR_FIXED_STEP, 1e-4)],
        ),
        (
            "SemiExplicitEuler, fixed 1 ms",
            vec![(vr::INTEGRATOR_METHOD, 2.0), (vr::INTEGRATOR_FIXED_STEP, 1e-3)],
        ),
        ("RungeKutta3, accuracy 1e-3", vec![(vr::INTEGRATOR_METHOD, 3.0)]),
        ("Verlet, accuracy 1e-3", vec![(vr::INTEGRATOR_METHOD, 4.0)]),
        ("RungeKutta2, accuracy 1e-3", vec![(vr::INTEGRATOR_METHOD, 5.0)]),
    ];
    // an optional argument runs only the cases whose label contains it
    let only = std::env::args().nth(1).unwrap_or_default();
    for (label, settings) in cases.into_iter().filter(|(l, _)| l.contains(&only)) {
        // this machine's timings vary by ±30 % between runs: the fastest of three is reported
        let best = (0..REPEATS)
            .map(|_| measure(label, &settings, steps, h))
            .min_by(|a, b| a.wall.total_cmp(&b.wall))
            .expect("REPEATS > 0");
        println!(
            "body.fmu, {label}: real-time factor {:.2} ({:.0} µs per 1 ms step; {:.2} force evaluations per step, \
             {:.2} of them full, {:.1} µs per full one in the Rust force model = {:.0} % of the time; \
             Simbody core, integrator and outputs {:.0} %; fastest of {REPEATS})",
            seconds / best.wall,
            best.wall / steps as f64 * 1e6,
            best.evaluations as f64 / steps as f64,
            best.full as f64 / steps as f64,
            best.forces / best.full.max(1) as f64 * 1e6,
            100.0 * best.forces / best.wall,
            100.0 * (best.wall - best.forces - best.outputs) / best.wall,
        );
        if label.contains("(default)") {
            let micros = best.wall / steps as f64 * 1e6;
            println!(
                "  target for the body step: at most 25 µs; measured {micros:.1} µs: {}",
                if micros <= 25.0 { "met" } else { "missed" }
            );
        }
    }
}

const REPEATS: usize = 3;

/// One timed run: wall time, time in the force model and in reading outputs (s), evaluations.
struct Timing {
    wall: f64,
    forces: f64,
    outputs: f64,
    evaluations: i64,
    full: u64,
}

fn measure(label: &str, settings: &[(u32, f64)], steps: usize, h: f64) -> Timing {
    let mut i = instance(settings);
    let start = Instant::now();
    let mut outputs = 0.0;
    for k in 0..steps {
        let t = k as f64 * h;
        let e: Vec<f64> = (0..44)
            .map(|m| 0.1 + 0.3 * (6.0 * t + 0.7 * m as f64).sin().max(0.0))
            .collect();
        i.set("set", BaseType::Real, &tables::MUSCLE_EXCITATION, &e).unwrap();
        i.do_step(t, h)
            .unwrap_or_else(|e| panic!("{label} at t = {t}: {}", e.message));
        let o = Instant::now();
        let mut out = [0.0; 44];
        i.get("get", BaseType::Real, &tables::MUSCLE_FIBER_VELOCITY, &mut out)
            .unwrap();
        outputs += o.elapsed().as_secs_f64();
    }
    let wall = start.elapsed().as_secs_f64();
    let model = i.model();
    Timing {
        wall,
        forces: model.force_model_seconds(),
        outputs,
        evaluations: model.force_evaluations(),
        full: model.full_force_evaluations(),
    }
}
