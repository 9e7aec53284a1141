//! Benchmark: cost of one 1 ms step of the whole network (8 CPGs, RK4), without FMI.
//! Prints numbers only: `cargo bench -p cpg-network --bench network_step`.

use cpg_network::{Inputs, Network, Params};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let steps = 200_000;
    for (label, epsilon) in [("learning off", 0.0), ("Hebbian learning on", 0.5)] {
        let mut params = Params::default();
        params.rg.epsilon = epsilon;
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let mut net = Network::new(params, &Inputs::default()).unwrap();
            let mut inputs = Inputs::default();
            let start = Instant::now();
            for k in 0..steps {
                let t = k as f64 * 1e-3;
                inputs.mlr_rhythm = (4.4 * t).sin();
                inputs.heel_force[0] = 400.0 * (3.0 * t).sin().abs();
                inputs.fiber_velocity[0][0][0] = 0.3 * (2.0 * t).sin();
                net.step(black_box(&inputs), 1e-3).unwrap();
                black_box(net.outputs());
            }
            best = best.min(start.elapsed().as_secs_f64() / steps as f64);
        }
        println!(
            "cpg-network, {label}: {:.3} µs per 1 ms step of all 8 CPGs (best of 5 × {steps})",
            best * 1e6
        );
    }
    let start = Instant::now();
    let n = 20;
    for _ in 0..n {
        black_box(Network::new(Params::default(), &Inputs::default()).unwrap());
    }
    println!(
        "cpg-network: {:.2} ms to build a network (limit cycle and phases)",
        start.elapsed().as_secs_f64() / n as f64 * 1e3
    );
}
