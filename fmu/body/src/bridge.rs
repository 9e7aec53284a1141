//! The cxx bridge between the Rust FMU and the Simbody system (`src/body_system.cpp`).

use body_model::body::{BodyModel, Linearization, NMUSCLES};
use body_model::kinematics::NQ;
use std::sync::Arc;

// the force callback passes each of its arrays as one slice
#[allow(clippy::too_many_arguments)]
#[cxx::bridge(namespace = "gait")]
pub mod ffi {
    /// What the C++ side builds: segments (mass, com x, com y, izz) × 7, per side the joint
    /// offsets (hip in pelvis xy, knee in femur xy, knee in tibia xy, ankle in tibia xy).
    struct SystemSpec {
        segments: Vec<f64>,
        joints: Vec<f64>,
        gravity: f64,
        nz: usize,
        nmuscles: usize,
        /// 0 SemiExplicitEuler2, 1 RungeKuttaMerson, 2 fixed-step SemiExplicitEuler,
        /// 3 RungeKutta3, 4 Verlet, 5 RungeKutta2, 6 this crate's linearly implicit Euler
        integrator: i32,
        accuracy: f64,
        max_step: f64,
        fixed_step: f64,
    }

    extern "Rust" {
        type ForceModel;
        /// The generalized forces and state rates; with the linearization (non-empty
        /// `damping`, for the linearly implicit step), the activations' rates and slopes are
        /// left at 0 for the step to compute with its own excitations (`activation`).
        fn compute(
            self: &ForceModel,
            q: &[f64],
            u: &[f64],
            z: &[f64],
            excitation: &[f64],
            gen: &mut [f64],
            zdot: &mut [f64],
            damping: &mut [f64],
            rate_slope: &mut [f64],
            rate_speed: &mut [f64],
            rate_position: &mut [f64],
        ) -> bool;
        /// The mass matrix at q (NQ², row-major).
        fn mass_matrix(self: &ForceModel, q: &[f64], m: &mut [f64]);
        /// The activation rates and their slopes for the first `rate.len()` states.
        fn activation(self: &ForceModel, excitation: &[f64], z: &[f64], rate: &mut [f64], slope: &mut [f64]);
    }

    unsafe extern "C++" {
        include!("body/include/body_system.h");
        type BodySystem;
        fn new_body_system(spec: &SystemSpec, forces: Box<ForceModel>) -> Result<UniquePtr<BodySystem>>;
        fn set_state(self: Pin<&mut BodySystem>, t: f64, q: &[f64], u: &[f64], z: &[f64], step_hint: f64)
            -> Result<()>;
        fn predicted_step(self: &BodySystem) -> f64;
        fn get_state(self: &BodySystem, q: &mut [f64], u: &mut [f64], z: &mut [f64]);
        fn time(self: &BodySystem) -> f64;
        fn advance(self: Pin<&mut BodySystem>, t_end: f64, excitation: &[f64]) -> Result<i64>;
        fn energy(self: &BodySystem) -> f64;
        fn force_evaluations(self: &BodySystem) -> i64;
        /// Simbody's mass matrix at the current state (NQ², row-major), for tests.
        fn simbody_mass_matrix(self: &BodySystem, m: &mut [f64]) -> Result<()>;
    }
}

/// The last evaluation's state, results and muscle states. A step ends with an evaluation at
/// the state it ends on, so the outputs need no second path evaluation, and the next step's
/// first evaluation (same state, new excitations) redoes only the activation rates.
#[derive(Default)]
pub struct LastEvaluation {
    pub q: Vec<f64>,
    pub u: Vec<f64>,
    pub z: Vec<f64>,
    pub gen: Vec<f64>,
    pub zdot: Vec<f64>,
    pub muscles: Vec<body_model::body::RecordedMuscle>,
    /// when the evaluation was asked for it
    pub linearization: Option<Linearization>,
}

/// The Rust force model, called by Simbody for every force evaluation.
pub struct ForceModel {
    pub model: Arc<BodyModel>,
    pub last: Arc<std::sync::Mutex<LastEvaluation>>,
    /// wall time spent in `ForceModel::compute` (ns), for the benchmark's breakdown
    pub nanos: Arc<std::sync::atomic::AtomicU64>,
    /// evaluations that were not answered from the last one, for the benchmark
    pub full_evaluations: Arc<std::sync::atomic::AtomicU64>,
    /// the external force at the pelvis (N, x and y) held over the current step
    pub push: Arc<std::sync::Mutex<[f64; 2]>>,
}

/// Copy a matrix's rows into a flat row-major slice.
pub fn copy_rows(rows: &[[f64; NQ]], out: &mut [f64]) {
    for (row, o) in rows.iter().zip(out.chunks_mut(NQ)) {
        o.copy_from_slice(row);
    }
}

/// Equal bit for bit (so −0 ≠ +0 and NaN = NaN): the test for reusing an evaluation's results.
pub fn bit_equal(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

impl ForceModel {
    fn mass_matrix(&self, q: &[f64], m: &mut [f64]) {
        if let (Ok(q), true) = (<&[f64; NQ]>::try_from(q), m.len() == NQ * NQ) {
            copy_rows(&self.model.mass_matrix(q), m);
        }
    }

    fn activation(&self, excitation: &[f64], z: &[f64], rate: &mut [f64], slope: &mut [f64]) {
        BodyModel::activation_rates_and_slopes(excitation, z, rate, slope);
    }

    /// Generalized forces and state rates at (q, u, z); with non-empty `damping` (NQ² entries,
    /// row-major), `rate_slope` (nz), `rate_speed` and `rate_position` (nz × NQ, row-major),
    /// also the [`Linearization`].
    #[allow(clippy::too_many_arguments)]
    fn compute(
        &self,
        q: &[f64],
        u: &[f64],
        z: &[f64],
        excitation: &[f64],
        gen: &mut [f64],
        zdot: &mut [f64],
        damping: &mut [f64],
        rate_slope: &mut [f64],
        rate_speed: &mut [f64],
        rate_position: &mut [f64],
    ) -> bool {
        let start = std::time::Instant::now();
        let linearize = !damping.is_empty();
        let sizes = damping.len() == NQ * NQ
            && rate_slope.len() == z.len()
            && rate_speed.len() == z.len() * NQ
            && rate_position.len() == z.len() * NQ;
        let ok = (!linearize || sizes)
            && self.evaluate(
                q,
                u,
                z,
                excitation,
                gen,
                zdot,
                linearize.then_some([damping, rate_slope, rate_speed, rate_position]),
            );
        self.nanos
            .fetch_add(start.elapsed().as_nanos() as u64, std::sync::atomic::Ordering::Relaxed);
        ok
    }

    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &self,
        q: &[f64],
        u: &[f64],
        z: &[f64],
        excitation: &[f64],
        gen: &mut [f64],
        zdot: &mut [f64],
        lin_out: Option<[&mut [f64]; 4]>,
    ) -> bool {
        let (Ok(q), Ok(u), Ok(g)) = (
            <&[f64; NQ]>::try_from(q),
            <&[f64; NQ]>::try_from(u),
            <&mut [f64; NQ]>::try_from(gen),
        ) else {
            return false;
        };
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        let LastEvaluation {
            q: lq,
            u: lu,
            z: lz,
            gen: lg,
            zdot: lzd,
            muscles,
            linearization,
        } = &mut *last;
        let wanted = lin_out.is_some();
        // bit-equal state: everything but the activation rates (and slopes) is what it was
        let reuse = bit_equal(lq, q)
            && bit_equal(lu, u)
            && bit_equal(lz, z)
            && lzd.len() == zdot.len()
            && (!wanted || linearization.is_some());
        if reuse {
            g.copy_from_slice(lg);
            zdot.copy_from_slice(lzd);
        } else {
            g.fill(0.0);
            self.full_evaluations.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            // reuse the last linearization's storage; the step computes the activation rates
            // and slopes itself (`activation`)
            let mut lin = if wanted {
                Some(linearization.take().unwrap_or_else(|| Linearization {
                    activations_by_caller: true,
                    ..Linearization::default()
                }))
            } else {
                None
            };
            self.model
                .dynamics_recorded(q, u, z, excitation, g, zdot, Some(muscles), lin.as_mut());
            *linearization = lin;
            for (dst, src) in [(lq, &q[..]), (lu, &u[..]), (lz, z), (lg, &g[..]), (lzd, &zdot[..])] {
                dst.clear();
                dst.extend_from_slice(src);
            }
        }
        match (lin_out, linearization.as_ref()) {
            (Some([damping, slope, speed, position]), Some(lin)) => {
                copy_rows(&lin.damping, damping);
                // an activation's rows of ∂ż/∂u and ∂ż/∂q are zero (the step skips them): only
                // the other states' rows are copied and checked
                let rows = NMUSCLES.min(lin.rate_speed.len());
                copy_rows(&lin.rate_speed[rows..], &mut speed[rows * NQ..]);
                copy_rows(&lin.rate_position[rows..], &mut position[rows * NQ..]);
                slope.copy_from_slice(&lin.rate_slope);
                // the activations' rates and slopes are left to the step (`activation`), which
                // has the excitations of the step it begins: here they are 0
                if reuse {
                    let n = NMUSCLES.min(zdot.len());
                    zdot[..n].fill(0.0);
                }
                let finite = |x: &[f64]| x.iter().all(|v| v.is_finite());
                if !(finite(damping) && finite(slope) && finite(&speed[rows * NQ..]) && finite(&position[rows * NQ..]))
                {
                    return false;
                }
            }
            _ if reuse => BodyModel::activation_rates(excitation, z, zdot),
            _ => {}
        }
        // the push is held over the step: added to the evaluation (kept without it), never cached
        let push = *self.push.lock().unwrap_or_else(|e| e.into_inner());
        self.model.add_pelvis_push(q, push, g);
        g.iter().chain(zdot.iter()).all(|x| x.is_finite())
    }
}
