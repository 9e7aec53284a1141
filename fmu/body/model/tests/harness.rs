//! The harness trolley's rolling resistance: a taut harness brakes the upper trunk horizontally
//! with −μ·T·tanh(v/0.05 m/s), a slack one not at all, and the implicit step's damping has its
//! slope.

use body_model::body::{BodyModel, BodyParams, Linearization, NMUSCLES};
use body_model::kinematics::{NQ, TILT, TX, TY};

const MU: f64 = 0.2;

/// A model whose harness is taut by `sink` metres at `q` (negative: slack), with trolley
/// friction `mu`; the body is 1 m above the floor, so no foot force takes part.
fn hanging(mu: f64, sink: f64) -> (BodyModel, [f64; NQ]) {
    let mut q = [0.0; NQ];
    q[TY] = 2.0;
    q[TILT] = -0.05;
    let probe = BodyModel::new(BodyParams::default()).unwrap();
    let mut params = BodyParams::default();
    params.harness.rest_height = probe.harness_point_height(&q) + sink;
    params.harness.trolley_friction = mu;
    (BodyModel::new(params).unwrap(), q)
}

fn gen_and_harness(model: &BodyModel, q: &[f64; NQ], u: &[f64; NQ]) -> ([f64; NQ], f64) {
    let z = model.initial_z(q, 0.0);
    let e = vec![0.0; NMUSCLES];
    let (mut gen, mut zdot) = ([0.0; NQ], vec![0.0; z.len()]);
    model.dynamics(q, u, &z, &e, &mut gen, &mut zdot);
    (gen, model.report(q, u, &z).harness_force)
}

fn moving(vx: f64) -> [f64; NQ] {
    let mut u = [0.0; NQ];
    u[TX] = vx;
    u
}

#[test]
fn a_taut_harness_brakes_with_mu_times_its_force_and_a_slack_one_not_at_all() {
    let (free, q) = hanging(0.0, 0.05);
    let (braked, _) = hanging(MU, 0.05);
    let (free_slack, q_slack) = hanging(0.0, -0.05);
    let (braked_slack, _) = hanging(MU, -0.05);
    for vx in [-1.0, -0.02, 0.0, 0.01, 0.05, 0.3, 1.5] {
        let u = moving(vx);
        let (g0, t0) = gen_and_harness(&free, &q, &u);
        let (g1, t1) = gen_and_harness(&braked, &q, &u);
        assert_eq!(t0, t1, "the friction leaves the vertical force alone");
        assert!((t1 - 0.05 * 2000.0).abs() < 1e-6, "taut by 5 cm at 2000 N/m: {t1} N");
        // the pelvis' x translation is the trolley's direction: its generalized force is fx
        let fx = g1[TX] - g0[TX];
        let expected = -MU * t1 * (vx / 0.05_f64).tanh();
        assert!(
            (fx - expected).abs() <= 1e-9 * t1,
            "vx {vx}: fx {fx} N, expected {expected} N"
        );
        assert!(fx.abs() <= MU * t1 + 1e-9, "never more than μ·T");
        assert_eq!(g1[TY], g0[TY], "the vertical generalized force is unchanged at vx {vx}");

        let (s0, ts) = gen_and_harness(&free_slack, &q_slack, &u);
        let (s1, _) = gen_and_harness(&braked_slack, &q_slack, &u);
        assert_eq!(ts, 0.0);
        assert_eq!(s0, s1, "slack: no braking at vx {vx}");
    }
}

#[test]
fn the_implicit_steps_damping_has_the_brakes_slope() {
    let (free, q) = hanging(0.0, 0.05);
    let (braked, _) = hanging(MU, 0.05);
    for vx in [0.0, 0.02, 0.2] {
        let damping = |m: &BodyModel| {
            let z = m.initial_z(&q, 0.0);
            let e = vec![0.0; NMUSCLES];
            let mut lin = Linearization::default();
            let (mut gen, mut zdot) = ([0.0; NQ], vec![0.0; z.len()]);
            m.dynamics_recorded(&q, &moving(vx), &z, &e, &mut gen, &mut zdot, None, Some(&mut lin));
            lin.damping[TX][TX]
        };
        let slope = damping(&braked) - damping(&free);
        let h = 1e-6;
        let brake =
            |v: f64| gen_and_harness(&braked, &q, &moving(v)).0[TX] - gen_and_harness(&free, &q, &moving(v)).0[TX];
        let fd = (brake(vx + h) - brake(vx - h)) / (2.0 * h);
        assert!(slope < 0.0, "the brake damps: {slope}");
        assert!(
            (slope - fd).abs() <= 1e-4 * fd.abs(),
            "vx {vx}: slope {slope}, central difference {fd}"
        );
    }
}
