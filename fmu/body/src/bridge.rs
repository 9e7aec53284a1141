//! The cxx bridge between the Rust FMU and the Simbody system (`src/body_system.cpp`).

use body_model::body::BodyModel;
use body_model::kinematics::NQ;
use std::sync::Arc;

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
        /// 0 SemiExplicitEuler2, 1 RungeKuttaMerson, 2 fixed-step SemiExplicitEuler
        integrator: i32,
        accuracy: f64,
        max_step: f64,
        fixed_step: f64,
    }

    extern "Rust" {
        type ForceModel;
        fn compute(
            self: &ForceModel,
            q: &[f64],
            u: &[f64],
            z: &[f64],
            excitation: &[f64],
            gen: &mut [f64],
            zdot: &mut [f64],
        ) -> bool;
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
    }
}

/// The last evaluation's state and muscle results: the integrator's last evaluation is usually
/// at the state it ends on, whose outputs then need no second path evaluation.
#[derive(Default)]
pub struct LastEvaluation {
    pub q: Vec<f64>,
    pub u: Vec<f64>,
    pub z: Vec<f64>,
    pub muscles: Vec<(body_model::muscle::MuscleState, f64)>,
}

/// The Rust force model, called by Simbody for every force evaluation.
pub struct ForceModel {
    pub model: Arc<BodyModel>,
    pub last: Arc<std::sync::Mutex<LastEvaluation>>,
    /// wall time spent in `ForceModel::compute` (ns), for the benchmark's breakdown
    pub nanos: Arc<std::sync::atomic::AtomicU64>,
}

impl ForceModel {
    fn compute(&self, q: &[f64], u: &[f64], z: &[f64], excitation: &[f64], gen: &mut [f64], zdot: &mut [f64]) -> bool {
        let start = std::time::Instant::now();
        let ok = self.evaluate(q, u, z, excitation, gen, zdot);
        self.nanos
            .fetch_add(start.elapsed().as_nanos() as u64, std::sync::atomic::Ordering::Relaxed);
        ok
    }

    fn evaluate(&self, q: &[f64], u: &[f64], z: &[f64], excitation: &[f64], gen: &mut [f64], zdot: &mut [f64]) -> bool {
        let (Ok(q), Ok(u), Ok(g)) = (
            <&[f64; NQ]>::try_from(q),
            <&[f64; NQ]>::try_from(u),
            <&mut [f64; NQ]>::try_from(gen),
        ) else {
            return false;
        };
        g.fill(0.0);
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        let LastEvaluation {
            q: lq,
            u: lu,
            z: lz,
            muscles,
        } = &mut *last;
        self.model
            .dynamics_recorded(q, u, z, excitation, g, zdot, Some(muscles));
        for (dst, src) in [(lq, &q[..]), (lu, &u[..]), (lz, z)] {
            dst.clear();
            dst.extend_from_slice(src);
        }
        g.iter().chain(zdot.iter()).all(|x| x.is_finite())
    }
}
