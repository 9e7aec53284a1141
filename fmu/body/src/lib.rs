//! `body.fmu`: the seed's sagittal musculoskeletal body. Simbody (C++, [`bridge`]) integrates
//! the 9-coordinate tree and the muscle states; every force comes from the Rust
//! [`body_model::body::BodyModel`]. Variables come from `modelDescription/body.toml`.
//!
//! Excitations outside [0, 1] (and NaN) are refused by the FMI layer with fmi2Error and a logged
//! message (the XML bounds them); an integrator failure or a non-finite state gives fmi2Discard
//! with the reason, and the instance can be rolled back with fmi2SetFMUstate.

pub mod bridge;

use body_model::body::{BodyModel, BodyParams, BodyScale, Ground, HarnessParams, LimitParams, NMUSCLES};
use body_model::contact::{ContactParams, FrictionModel};
use body_model::kinematics::{hip, NQ, TILT, TX, TY};
use body_model::metabolics::Model as MetabolicModel;
use bridge::ffi;
use fmi2_export::{state, Context, Logger, Model, ModelInfo, StepOutcome, Values};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// Value references per muscle, joint, foot and marker, generated from the XML.
pub mod tables {
    use super::vr;
    include!(concat!(env!("OUT_DIR"), "/tables.rs"));
}

/// Depth (m) of the lowest foot sphere in the floor for a pose placed on the ground: about the
/// static deflection under body weight.
const STANDING_DEPTH: f64 = 0.0015;
/// First integrator step after initialization (s).
const FIRST_STEP: f64 = 1e-4;
/// A pose placed by hand whose feet are deeper than this is refused.
const MAX_INITIAL_PENETRATION: f64 = 0.02;

fn flag(v: &Values, r: u32) -> bool {
    v.flag(r)
}

/// The force model's parameters from the FMU's parameter values (harness height set later).
pub fn body_params(v: &Values) -> BodyParams {
    BodyParams {
        muscles: flag(v, vr::MUSCLES_ENABLED),
        all_rigid_tendons: flag(v, vr::MUSCLES_RIGID_TENDONS),
        walker_knee: flag(v, vr::MUSCLES_WALKER_KNEE),
        fitted_paths: flag(v, vr::MUSCLES_FITTED_PATHS),
        passive_scale: v.get(vr::MUSCLES_PASSIVE_SCALE),
        contact_enabled: flag(v, vr::CONTACT_ENABLED),
        contact: ContactParams {
            stiffness: v.get(vr::CONTACT_STIFFNESS),
            dissipation: v.get(vr::CONTACT_DISSIPATION),
            static_friction: v.get(vr::CONTACT_MU_STATIC),
            dynamic_friction: v.get(vr::CONTACT_MU_DYNAMIC),
            viscous_friction: v.get(vr::CONTACT_MU_VISCOUS),
            transition_velocity: v.get(vr::CONTACT_TRANSITION_VELOCITY),
            friction: FrictionModel::of_contract(
                v.get(vr::CONTACT_FRICTION_MODEL) as i64,
                v.get(vr::CONTACT_BRISTLE_LENGTH),
                v.get(vr::CONTACT_BRISTLE_DAMPING),
            ),
        },
        harness: HarnessParams {
            enabled: flag(v, vr::HARNESS_ENABLED),
            stiffness: v.get(vr::HARNESS_STIFFNESS),
            damping: v.get(vr::HARNESS_DAMPING),
            rest_height: 0.0,
            trolley_friction: v.get(vr::HARNESS_TROLLEY_FRICTION),
        },
        limits: LimitParams {
            enabled: flag(v, vr::LIMITS_ENABLED),
            stiffness: v.get(vr::LIMITS_STIFFNESS),
            damping: v.get(vr::LIMITS_DAMPING),
        },
        ground: Ground {
            step_x: v.get(vr::GROUND_STEP_X),
            step_height: v.get(vr::GROUND_STEP_HEIGHT),
            slope: v.get(vr::GROUND_SLOPE),
        },
        scale: BodyScale {
            mass: v.get(vr::SCALE_MASS),
            strength: v.get(vr::SCALE_STRENGTH),
            group_strength: tables::SCALE_STRENGTH_GROUP.map(|r| v.get(r)),
        },
    }
}

/// Initial coordinates and speeds from the parameters (before placing on the ground).
pub fn initial_pose(v: &Values) -> ([f64; NQ], [f64; NQ]) {
    let mut q = [0.0; NQ];
    let mut u = [0.0; NQ];
    q[TILT] = v.get(vr::INIT_PELVIS_TILT);
    q[TX] = v.get(vr::INIT_PELVIS_TX);
    q[TY] = v.get(vr::INIT_PELVIS_TY);
    u[TILT] = v.get(vr::INIT_PELVIS_TILT_SPEED);
    u[TX] = v.get(vr::INIT_PELVIS_VX);
    u[TY] = v.get(vr::INIT_PELVIS_VY);
    for j in 0..6 {
        let i = hip(j / 3) + j % 3;
        q[i] = v.get(tables::INIT_JOINT_ANGLE[j]);
        u[i] = v.get(tables::INIT_JOINT_SPEED[j]);
    }
    (q, u)
}

/// A built simulation: the Rust force model and the Simbody system around it.
struct Simulation {
    model: Arc<BodyModel>,
    system: cxx::UniquePtr<ffi::BodySystem>,
    /// the fixed parameter values it was built from
    built_from: Vec<f64>,
    /// integrator steps since initialization
    steps: i64,
    /// time in the force model (ns)
    force_nanos: Arc<std::sync::atomic::AtomicU64>,
    full_evaluations: Arc<std::sync::atomic::AtomicU64>,
    last: Arc<std::sync::Mutex<bridge::LastEvaluation>>,
    /// the pelvis push the force model adds, set from the inputs before each step
    push: Arc<std::sync::Mutex<[f64; 2]>>,
    /// the values a step writes its outputs into before they replace the instance's (kept
    /// between steps for its storage)
    scratch: Option<Values>,
    /// the states before and after a step (kept between steps for their storage)
    step_states: (SavedBody, SavedBody),
}

/// The FMU state of the simulation.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
struct SavedBody {
    time: f64,
    /// the integrator's next step size
    step: f64,
    steps: i64,
    q: Vec<f64>,
    u: Vec<f64>,
    z: Vec<f64>,
}

fn parameter_values(v: &Values) -> Vec<f64> {
    MODEL
        .variables
        .iter()
        .filter(|x| x.causality == fmi2_export::Causality::Parameter)
        .map(|x| v.get(x.vr))
        .collect()
}

impl Simulation {
    fn build(values: &Values, harness_rest_height: f64) -> Result<Simulation, String> {
        let mut params = body_params(values);
        params.harness.rest_height = harness_rest_height;
        let model = Arc::new(BodyModel::new(params)?);
        let segs = body_model::body::segments(&model.data);
        let g = &model.paths.geometry;
        let spec = ffi::SystemSpec {
            segments: segs.iter().flat_map(|s| [s.mass, s.com[0], s.com[1], s.izz]).collect(),
            joints: (0..2)
                .flat_map(|s| {
                    let (h, kf, kt, at) = (
                        g.hip_in_pelvis[s],
                        g.knee_in_femur[s],
                        g.knee_in_tibia[s],
                        g.ankle_in_tibia[s],
                    );
                    [h[0], h[1], kf[0], kf[1], kt[0], kt[1], at[0], at[1]]
                })
                .collect(),
            gravity: values.get(vr::GRAVITY),
            nz: model.nz(),
            nmuscles: NMUSCLES,
            integrator: values.get(vr::INTEGRATOR_METHOD) as i32,
            accuracy: values.get(vr::INTEGRATOR_ACCURACY),
            max_step: values.get(vr::INTEGRATOR_MAX_STEP),
            fixed_step: values.get(vr::INTEGRATOR_FIXED_STEP),
        };
        let force_nanos = Arc::new(std::sync::atomic::AtomicU64::new(0));
        let full_evaluations = Arc::new(std::sync::atomic::AtomicU64::new(0));
        let last = Arc::new(std::sync::Mutex::new(bridge::LastEvaluation::default()));
        let push = Arc::new(std::sync::Mutex::new([0.0; 2]));
        let forces = bridge::ForceModel {
            model: model.clone(),
            last: last.clone(),
            nanos: force_nanos.clone(),
            full_evaluations: full_evaluations.clone(),
            push: push.clone(),
        };
        let system =
            ffi::new_body_system(&spec, Box::new(forces)).map_err(|e| format!("building the Simbody system: {e}"))?;
        Ok(Simulation {
            model,
            system,
            built_from: parameter_values(values),
            steps: 0,
            force_nanos,
            full_evaluations,
            last,
            push,
            scratch: None,
            step_states: Default::default(),
        })
    }

    fn state(&self) -> SavedBody {
        let mut s = SavedBody::default();
        self.state_into(&mut s);
        s
    }

    /// [`Simulation::state`] into `s`, reusing its storage.
    fn state_into(&self, s: &mut SavedBody) {
        s.q.resize(NQ, 0.0);
        s.u.resize(NQ, 0.0);
        s.z.resize(self.model.nz(), 0.0);
        self.system.get_state(&mut s.q, &mut s.u, &mut s.z);
        s.time = self.system.time();
        s.step = self.system.predicted_step();
        s.steps = self.steps;
    }

    /// One communication step of length `h` from the state the system holds, into `before`
    /// and `after` (storage the caller keeps).
    fn step(&mut self, h: f64, values: &mut Values, before: &mut SavedBody, after: &mut SavedBody) -> StepOutcome {
        self.state_into(before);
        let excitation = tables::MUSCLE_EXCITATION.map(|r| values.get(r));
        *self.push.lock().unwrap_or_else(|e| e.into_inner()) =
            [values.get(vr::PELVIS_PUSH_X), values.get(vr::PELVIS_PUSH_Y)];
        let t_end = before.time + h;
        match self.system.pin_mut().advance(t_end, &excitation) {
            Ok(n) => self.steps += n,
            Err(e) => {
                // leave the state where the step began
                let _ = self
                    .system
                    .pin_mut()
                    .set_state(before.time, &before.q, &before.u, &before.z, before.step);
                return StepOutcome::Discard(format!("integration from t = {} failed: {e}", before.time));
            }
        }
        self.state_into(after);
        let mut next = self.scratch.take().unwrap_or_else(|| values.clone());
        next.clone_from(values);
        self.write_outputs(after, &mut next);
        let finite = after.q.iter().chain(&after.u).chain(&after.z).all(|x| x.is_finite()) && next.all_finite();
        if !finite {
            let _ = self
                .system
                .pin_mut()
                .set_state(before.time, &before.q, &before.u, &before.z, before.step);
            self.steps = before.steps;
            self.scratch = Some(next);
            return StepOutcome::Discard(format!(
                "the state or an output became non-finite in the step from t = {}",
                before.time
            ));
        }
        self.scratch = Some(std::mem::replace(values, next));
        StepOutcome::Ok
    }

    /// Write every output for the state `s` (the one the system holds now).
    fn write_outputs(&self, s: &SavedBody, v: &mut Values) {
        let q: [f64; NQ] = s.q.as_slice().try_into().expect("9 coordinates");
        let u: [f64; NQ] = s.u.as_slice().try_into().expect("9 speeds");
        let rep = {
            let last = self.last.lock().unwrap_or_else(|e| e.into_inner());
            // bit-equal state: the recorded muscle results are exactly what a report computes
            let same = bridge::bit_equal(&last.q, &s.q)
                && bridge::bit_equal(&last.u, &s.u)
                && bridge::bit_equal(&last.z, &s.z);
            self.model.report_with(&q, &u, &s.z, same.then_some(&last.muscles[..]))
        };
        for j in 0..6 {
            let i = hip(j / 3) + j % 3;
            v.set(tables::JOINT_ANGLE[j], q[i]);
            v.set(tables::JOINT_SPEED[j], u[i]);
            v.set(tables::JOINT_LIMIT_TORQUE[j], rep.limit_torque[j]);
            v.set(tables::JOINT_MOMENT[j], rep.muscle_moment[j]);
            v.set(tables::JOINT_POWER[j], rep.muscle_moment[j] * u[i]);
        }
        v.set(vr::PELVIS_TILT, q[TILT]);
        v.set(vr::PELVIS_TX, q[TX]);
        v.set(vr::PELVIS_TY, q[TY]);
        v.set(vr::PELVIS_VX, u[TX]);
        v.set(vr::PELVIS_VY, u[TY]);
        v.set(vr::PELVIS_TILT_SPEED, u[TILT]);
        v.set(vr::COM_X, rep.com[0]);
        v.set(vr::COM_Y, rep.com[1]);
        v.set(vr::COM_VX, rep.com_velocity[0]);
        for side in 0..2 {
            let sp = &rep.spheres[side];
            v.set(tables::FOOT_HEEL_FORCE[side], sp[0][1]);
            let toe_load = sp[1][1] + sp[2][1];
            v.set(tables::FOOT_TOE_FORCE[side], toe_load);
            v.set(tables::FOOT_GRF_X[side], sp.iter().map(|f| f[0]).sum());
            v.set(tables::FOOT_GRF_Y[side], sp.iter().map(|f| f[1]).sum());
            let cv = &rep.contact_vx[side];
            v.set(tables::FOOT_HEEL_CONTACT_VX[side], cv[0]);
            let toe_vx = if toe_load > 0.0 {
                (sp[1][1] * cv[1] + sp[2][1] * cv[2]) / toe_load
            } else {
                0.0
            };
            v.set(tables::FOOT_TOE_CONTACT_VX[side], toe_vx);
        }
        for m in 0..NMUSCLES {
            v.set(tables::MUSCLE_ACTIVATION[m], rep.activation[m]);
            v.set(tables::MUSCLE_FIBER_VELOCITY[m], rep.muscles[m].fiber_velocity);
            v.set(tables::MUSCLE_FORCE[m], rep.muscles[m].force);
            v.set(tables::MUSCLE_LENGTH[m], rep.mtu_length[m]);
            let muscle = &self.model.muscles[m];
            v.set(
                tables::MUSCLE_FIBER_LENGTH[m],
                rep.muscles[m].fiber_length / muscle.optimal_length,
            );
            v.set(
                tables::MUSCLE_NORMALIZED_FORCE[m],
                rep.muscles[m].force / muscle.max_force,
            );
        }
        let model = match v.get(vr::METABOLICS_MODEL) as i64 {
            1 => MetabolicModel::Bhargava2004,
            _ => MetabolicModel::Umberger2010,
        };
        let excitation = tables::MUSCLE_EXCITATION.map(|r| v.get(r));
        let rates = self.model.metabolic_rates(model, &excitation, &rep);
        for (m, rate) in rates.iter().enumerate() {
            v.set(tables::MUSCLE_METABOLIC_RATE[m], *rate);
        }
        let muscles: f64 = rates.iter().sum();
        v.set(vr::METABOLICS_MUSCLE_POWER, muscles);
        v.set(
            vr::METABOLICS_POWER,
            muscles + v.get(vr::METABOLICS_BASAL_RATE) * self.model.mass(),
        );
        let cubed = (0..NMUSCLES)
            .map(|m| self.model.muscles[m].max_force * rep.activation[m].powi(3))
            .sum();
        v.set(vr::EFFORT_ACTIVATION_CUBED, cubed);
        v.set(vr::HARNESS_FORCE, rep.harness_force);
        for (k, (name, m)) in rep.markers.iter().enumerate() {
            debug_assert_eq!(*name, tables::MARKER_NAMES[k]);
            v.set(tables::MARKER_X[k], m[0]);
            v.set(tables::MARKER_Y[k], m[1]);
            v.set(tables::MARKER_VX[k], m[2]);
        }
        v.set(vr::INTEGRATOR_STEPS, self.steps as f64);
    }
}

/// The body as an FMI model.
pub struct BodyFmu {
    sim: Option<Simulation>,
}

impl BodyFmu {
    /// Total energy (kinetic + gravitational) of the current state, for tests.
    pub fn energy(&self) -> Option<f64> {
        self.sim.as_ref().map(|s| s.system.energy())
    }

    /// Simbody's and the force model's mass matrices at the current state, for tests.
    pub fn mass_matrices(&self) -> Option<([f64; NQ * NQ], [f64; NQ * NQ])> {
        let sim = self.sim.as_ref()?;
        let mut simbody = [0.0; NQ * NQ];
        sim.system.simbody_mass_matrix(&mut simbody).ok()?;
        let st = sim.state();
        let q: [f64; NQ] = st.q.try_into().ok()?;
        let mut ours = [0.0; NQ * NQ];
        bridge::copy_rows(&sim.model.mass_matrix(&q), &mut ours);
        Some((simbody, ours))
    }

    /// Force evaluations so far, for benchmarks.
    pub fn force_evaluations(&self) -> i64 {
        self.sim.as_ref().map_or(0, |s| s.system.force_evaluations())
    }

    /// Force evaluations so far that were not answered from the previous one (same state, only
    /// the activation rates redone), for benchmarks.
    pub fn full_force_evaluations(&self) -> u64 {
        self.sim
            .as_ref()
            .map_or(0, |s| s.full_evaluations.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// Wall time spent in the Rust force model so far (s), for benchmarks.
    pub fn force_model_seconds(&self) -> f64 {
        self.sim.as_ref().map_or(0.0, |s| {
            s.force_nanos.load(std::sync::atomic::Ordering::Relaxed) as f64 * 1e-9
        })
    }
}

impl Model for BodyFmu {
    fn info() -> &'static ModelInfo {
        &MODEL
    }

    fn new(_: &Context) -> Result<Self, String> {
        Ok(BodyFmu { sim: None })
    }

    fn initialize(&mut self, start: f64, values: &mut Values, log: &Logger) -> Result<(), String> {
        let probe = BodyModel::new(body_params(values))?;
        let (mut q, u) = initial_pose(values);
        if flag(values, vr::INIT_ON_GROUND) {
            q = probe.on_ground(q, STANDING_DEPTH);
        } else {
            let low = probe.lowest_foot_point(&q);
            if low < -MAX_INITIAL_PENETRATION {
                // a shaped ground is named too: a step or slope under the feet is as likely the cause
                let ground = if probe.params.ground.is_level() {
                    String::new()
                } else {
                    format!(
                        " (the ground there: ground.step_x = {} m, ground.step_height = {} m, ground.slope = {} rad)",
                        values.get(vr::GROUND_STEP_X),
                        values.get(vr::GROUND_STEP_HEIGHT),
                        values.get(vr::GROUND_SLOPE)
                    )
                };
                return Err(format!(
                    "the initial pose puts a foot {:.1} cm through the floor{ground} (at most {:.0} cm allowed; \
                     raise init.pelvis_ty, move the ground or set init.on_ground)",
                    -low * 100.0,
                    MAX_INITIAL_PENETRATION * 100.0
                ));
            }
        }
        let rest = probe.harness_point_height(&q) - values.get(vr::HARNESS_DROP);
        let z = probe.initial_z(&q, values.get(vr::INIT_ACTIVATION));
        let mut sim = Simulation::build(values, rest)?;
        sim.system
            .pin_mut()
            .set_state(start, &q, &u, &z, FIRST_STEP)
            .map_err(|e| format!("initial state: {e}"))?;
        sim.write_outputs(&sim.state(), values);
        values.set(vr::BODY_MASS, probe.mass());
        log.event(&format!(
            "body placed with the pelvis at {:.4} m, harness pulls below {:.4} m",
            q[TY], rest
        ));
        self.sim = Some(sim);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, values: &mut Values, _log: &Logger) -> StepOutcome {
        let Some(sim) = self.sim.as_mut() else {
            return StepOutcome::Error("the body was not initialized".into());
        };
        let (mut before, mut after) = std::mem::take(&mut sim.step_states);
        let outcome = sim.step(h, values, &mut before, &mut after);
        sim.step_states = (before, after);
        outcome
    }

    fn save(&self) -> Vec<u8> {
        state::encode(&self.sim.as_ref().map(|s| s.state()))
    }

    fn restore(&mut self, bytes: &[u8], values: &Values) -> Result<(), String> {
        let saved: Option<SavedBody> = state::decode(bytes)?;
        let Some(saved) = saved else {
            self.sim = None;
            return Ok(());
        };
        let params = parameter_values(values);
        let rebuild = !matches!(&self.sim, Some(s) if s.built_from == params);
        if rebuild {
            // the harness height is part of the saved parameters' consequences: recompute it
            let probe = BodyModel::new(body_params(values))?;
            let (mut q, _) = initial_pose(values);
            if flag(values, vr::INIT_ON_GROUND) {
                q = probe.on_ground(q, STANDING_DEPTH);
            }
            let rest = probe.harness_point_height(&q) - values.get(vr::HARNESS_DROP);
            self.sim = Some(Simulation::build(values, rest)?);
        }
        let sim = self.sim.as_mut().expect("built");
        if saved.z.len() != sim.model.nz() || saved.q.len() != NQ || saved.u.len() != NQ {
            return Err("the saved body state has the wrong size for these parameters".into());
        }
        sim.steps = saved.steps;
        sim.system
            .pin_mut()
            .set_state(saved.time, &saved.q, &saved.u, &saved.z, saved.step)
            .map_err(|e| e.to_string())
    }
}

fmi2_export::export_fmu!(BodyFmu);

#[cfg(test)]
mod tests;
