//! The linearization used by body.fmu's linearly implicit step: its state-rate slopes equal the
//! dynamics' own derivatives (central differences) at a loaded, moving stance; its damping is
//! symmetric negative semidefinite there, and equals ∂gen/∂u where nothing slides.

use body_model::body::{BodyModel, BodyParams, Linearization, NMUSCLES};
use body_model::kinematics::{hip, NQ, TILT, TX, TY};

/// Both feet 3 mm into the floor, moving forward and sinking, muscles half active, bristles
/// partly deflected.
fn stance(model: &BodyModel) -> ([f64; NQ], [f64; NQ], Vec<f64>) {
    let mut q = [0.0; NQ];
    q[TY] = 0.95;
    q[TILT] = -0.05;
    q[hip(0)] = 0.2;
    q[hip(0) + 1] = 0.3;
    q[hip(0) + 2] = 0.1;
    q[hip(1)] = -0.1;
    q[hip(1) + 1] = 0.1;
    let q = model.on_ground(q, 0.003);
    let mut u = [0.0; NQ];
    u[TX] = 0.3;
    u[TY] = -0.05;
    u[TILT] = 0.2;
    u[hip(0) + 1] = -0.5;
    u[hip(1) + 2] = 0.4;
    let mut z = model.initial_z(&q, 0.5);
    let bristles = z.len() - 6;
    for (k, x) in z.iter_mut().enumerate().skip(NMUSCLES) {
        if k >= bristles {
            *x = 0.001 * (k % 3) as f64;
        }
    }
    (q, u, z)
}

fn forces(model: &BodyModel, q: &[f64; NQ], u: &[f64; NQ], z: &[f64], e: &[f64]) -> ([f64; NQ], Vec<f64>) {
    let mut gen = [0.0; NQ];
    let mut zdot = vec![0.0; z.len()];
    model.dynamics(q, u, z, e, &mut gen, &mut zdot);
    (gen, zdot)
}

#[test]
fn damping_and_rate_slopes_equal_central_differences() {
    let model = BodyModel::new(BodyParams::default()).unwrap();
    let (q, u, z) = stance(&model);
    let e: Vec<f64> = (0..NMUSCLES).map(|m| 0.2 + 0.02 * m as f64 % 0.7).collect();
    let mut lin = Linearization::default();
    let (mut gen, mut zdot) = ([0.0; NQ], vec![0.0; z.len()]);
    model.dynamics_recorded(&q, &u, &z, &e, &mut gen, &mut zdot, None, Some(&mut lin));
    let (gen0, zdot0) = forces(&model, &q, &u, &z, &e);
    assert_eq!(gen, gen0, "linearizing changes nothing else");
    assert_eq!(zdot, zdot0);
    let loaded: f64 = lin.damping.iter().flatten().map(|d| d.abs()).sum();
    assert!(loaded > 1e3, "the stance contact damps: Σ|D| = {loaded}");
    for i in 0..NQ {
        for j in 0..i {
            let (a, b) = (lin.damping[i][j], lin.damping[j][i]);
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                "D[{i}][{j}] = {a}, D[{j}][{i}] = {b}"
            );
        }
    }
    for k in 0..50 {
        let x: Vec<f64> = (0..NQ).map(|i| ((k * NQ + i) as f64 * 0.73).sin()).collect();
        let xdx: f64 = (0..NQ)
            .map(|i| (0..NQ).map(|j| x[i] * lin.damping[i][j] * x[j]).sum::<f64>())
            .sum();
        assert!(xdx <= 1e-9, "xᵀDx = {xdx} > 0");
    }
    let h = 1e-6;
    // at rest with undeflected bristles nothing slides: D is the whole ∂gen/∂u
    let rest = [0.0; NQ];
    let mut z_rest = z.clone();
    z_rest[z.len() - 6..].fill(0.0);
    let mut still = Linearization::default();
    model.dynamics_recorded(&q, &rest, &z_rest, &e, &mut gen, &mut zdot, None, Some(&mut still));
    for j in 0..NQ {
        let (mut up, mut down) = (rest, rest);
        up[j] += h;
        down[j] -= h;
        let (gp, _) = forces(&model, &q, &up, &z_rest, &e);
        let (gm, _) = forces(&model, &q, &down, &z_rest, &e);
        for i in 0..NQ {
            let fd = (gp[i] - gm[i]) / (2.0 * h);
            let d = still.damping[i][j];
            assert!(
                (d - fd).abs() <= 1e-3 * fd.abs().max(1.0),
                "∂gen[{i}]/∂u[{j}] at rest: linearization {d}, central difference {fd}"
            );
        }
    }
    for j in 0..NQ {
        let (mut up, mut down) = (u, u);
        up[j] += h;
        down[j] -= h;
        let (zp, zm) = (forces(&model, &q, &up, &z, &e).1, forces(&model, &q, &down, &z, &e).1);
        for i in NMUSCLES..z.len() {
            let fd = (zp[i] - zm[i]) / (2.0 * h);
            let r = lin.rate_speed[i][j];
            assert!(
                (r - fd).abs() <= 1e-3 * fd.abs().max(1.0),
                "∂ż[{i}]/∂u[{j}]: linearization {r}, central difference {fd}"
            );
        }
    }
    for i in 0..z.len() {
        let (mut zp, mut zm) = (z.clone(), z.clone());
        zp[i] += h;
        zm[i] -= h;
        let fd = (forces(&model, &q, &u, &zp, &e).1[i] - forces(&model, &q, &u, &zm, &e).1[i]) / (2.0 * h);
        let s = lin.rate_slope[i];
        assert!(
            (s - fd).abs() <= 1e-3 * fd.abs().max(1.0),
            "∂ż[{i}]/∂z[{i}]: linearization {s}, central difference {fd}"
        );
    }
}

/// A caller that computes the activation rates itself (the linearly implicit step) gets the same
/// forces, fiber and bristle rates and linearization, with the activations' rates and slopes at
/// 0; `activation_rates_and_slopes` then gives exactly what the full evaluation did.
#[test]
fn activations_left_to_the_caller_change_nothing_else() {
    let model = BodyModel::new(BodyParams::default()).unwrap();
    let (q, u, z) = stance(&model);
    let e: Vec<f64> = (0..NMUSCLES).map(|m| 0.1 + 0.03 * m as f64 % 0.8).collect();
    let (mut gen, mut zdot) = ([0.0; NQ], vec![0.0; z.len()]);
    let mut full = Linearization::default();
    model.dynamics_recorded(&q, &u, &z, &e, &mut gen, &mut zdot, None, Some(&mut full));
    let (mut gen_left, mut zdot_left) = ([0.0; NQ], vec![1.0; z.len()]);
    let mut left = Linearization {
        activations_by_caller: true,
        ..Linearization::default()
    };
    model.dynamics_recorded(&q, &u, &z, &e, &mut gen_left, &mut zdot_left, None, Some(&mut left));
    assert_eq!(gen_left, gen);
    assert_eq!(zdot_left[NMUSCLES..], zdot[NMUSCLES..]);
    assert!(zdot_left[..NMUSCLES].iter().all(|&r| r == 0.0));
    assert!(left.rate_slope[..NMUSCLES].iter().all(|&s| s == 0.0));
    assert_eq!(left.rate_slope[NMUSCLES..], full.rate_slope[NMUSCLES..]);
    assert_eq!(
        (left.damping, &left.rate_speed, &left.rate_position),
        (full.damping, &full.rate_speed, &full.rate_position)
    );
    let (mut rate, mut slope) = (vec![0.0; NMUSCLES], vec![0.0; NMUSCLES]);
    BodyModel::activation_rates_and_slopes(&e, &z, &mut rate, &mut slope);
    assert_eq!(rate, zdot[..NMUSCLES]);
    assert_eq!(slope, full.rate_slope[..NMUSCLES]);
    assert!(
        rate.iter().any(|&r| r != 0.0),
        "the excitations differ from the activations"
    );
}
