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

/// The Rust force model, called by Simbody for every force evaluation.
pub struct ForceModel(pub Arc<BodyModel>);

impl ForceModel {
    fn compute(&self, q: &[f64], u: &[f64], z: &[f64], excitation: &[f64], gen: &mut [f64], zdot: &mut [f64]) -> bool {
        let (Ok(q), Ok(u), Ok(g)) = (
            <&[f64; NQ]>::try_from(q),
            <&[f64; NQ]>::try_from(u),
            <&mut [f64; NQ]>::try_from(gen),
        ) else {
            return false;
        };
        g.fill(0.0);
        self.0.dynamics(q, u, z, excitation, g, zdot);
        g.iter().chain(zdot.iter()).all(|x| x.is_finite())
    }
}
