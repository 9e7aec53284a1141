//! Benchmark: cost of one force evaluation of the body model (44 muscles with paths, contact,
//! harness, limits) and of its parts. Prints numbers only: `cargo bench -p body-model`.

use body_model::body::{BodyModel, BodyParams, NMUSCLES};
use body_model::kinematics::NQ;
use std::hint::black_box;
use std::time::Instant;

fn time(label: &str, n: usize, mut f: impl FnMut()) {
    let start = Instant::now();
    for _ in 0..n {
        f();
    }
    println!(
        "body-model, {label}: {:.2} µs",
        start.elapsed().as_secs_f64() / n as f64 * 1e6
    );
}

fn main() {
    let model = BodyModel::new(BodyParams::default()).unwrap();
    let q = model.on_ground([0.05, 0.0, 0.94, 0.3, 0.4, -0.1, -0.2, 0.1, 0.05], 0.001);
    let u = [0.1, 1.0, 0.05, 1.0, -2.0, 0.5, -1.0, 1.5, 0.2];
    let z = model.initial_z(&q, 0.2);
    let e = vec![0.3; NMUSCLES];
    let mut zdot = vec![0.0; model.nz()];
    time("one force evaluation (dynamics)", 20_000, || {
        let mut g = [0.0; NQ];
        model.dynamics(black_box(&q), &u, &z, &e, &mut g, &mut zdot);
        black_box(g);
    });
    // what a communication point's new outputs cost (the FMU computes them once per step)
    let report = model.report(&q, &u, &z);
    let umberger = body_model::metabolics::Model::Umberger2010;
    time("44 metabolic rates (Umberger 2010, per output step)", 100_000, || {
        black_box(model.metabolic_rates(umberger, black_box(&e), &report));
    });
    let pose = model.pose(&q);
    time("44 path evaluations", 20_000, || {
        for m in 0..NMUSCLES {
            black_box(model.paths.evaluate(m, &pose, &q));
        }
    });
    for m in [0, 2, 8, 12, 14, 21] {
        time(&format!("path of {}", model.muscles[m].name), 100_000, || {
            black_box(model.paths.evaluate(m, &pose, &q));
        });
    }
}
