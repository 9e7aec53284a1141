//! The whole body model's forces: 44 muscles, foot contact, harness, joint limits, as
//! generalized forces on the 9 coordinates, plus the muscle state derivatives. The multibody
//! dynamics (mass matrix, gravity, integration) is the caller's (Simbody in the FMU).
//!
//! States `z`: 44 activations, then the normalized fiber length of every compliant muscle in
//! muscle order, then (bristle friction only) the deflection of the 6 contact spheres' bristles
//! (right heel, toe 1, toe 2, left ...).

use crate::contact::{sphere_contact, ContactParams, FrictionModel};
use crate::data::{ModelData, SegmentData};
use crate::kinematics::{foot, hip, shank, thigh, Pose, NQ, NSEG, PELVIS, TY};
use crate::metabolics::{Energetics, Model as MetabolicModel};
use crate::muscle::{activation_derivative, activation_derivative_and_slope, Muscle, MuscleState, MIN_ACTIVATION};
use crate::path::{KneeMap, PathModel, PathState};
use crate::path_fit::FittedPaths;
use std::sync::Arc;

pub const NMUSCLES: usize = 44;
/// The report's markers, in its order: the head, then per side (right, left) hip, knee, ankle,
/// heel and toe.
pub const MARKERS: [&str; 11] = [
    "head", "hip_r", "knee_r", "ankle_r", "heel_r", "toe_r", "hip_l", "knee_l", "ankle_l", "heel_l", "toe_l",
];
/// Joint ranges (rad): hip flexion [−30°, 120°], knee flexion [0°, 120°], ankle [−40°, 30°].
pub const JOINT_RANGES: [(f64, f64); 3] = [
    (-0.5235987755982988, 2.0943951023931953),
    (0.0, 2.0943951023931953),
    (-0.6981317007977318, 0.5235987755982988),
];
const DEG: f64 = std::f64::consts::PI / 180.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarnessParams {
    pub enabled: bool,
    pub stiffness: f64,
    pub damping: f64,
    /// Height (m) of the attachment point below which the harness pulls.
    pub rest_height: f64,
    /// Trolley rolling resistance: horizontal braking up to this × the harness force.
    pub trolley_friction: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitParams {
    pub enabled: bool,
    /// N·m/rad past the limit.
    pub stiffness: f64,
    /// N·m·s/rad, faded in over the first degree past the limit.
    pub damping: f64,
}

/// Switches and constants of the force model.
/// The body made heavier or stronger than Rajagopal's: every segment's mass and inertia by
/// `mass`, every muscle's Fmax by `strength` and its group's factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyScale {
    pub mass: f64,
    pub strength: f64,
    /// per CPG group, in [`GROUPS`]' order
    pub group_strength: [f64; 8],
}

/// The ground the feet meet: level at height 0, or a slope through the origin, with a step of
/// `step_height` (+ up) from `step_x` on. A step is a change of height: a sphere meets the
/// surface under its centre (the riser's face is not a wall).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ground {
    pub step_x: f64,
    pub step_height: f64,
    /// rad, + = uphill forward
    pub slope: f64,
}

impl Ground {
    pub fn is_level(&self) -> bool {
        self.step_height == 0.0 && self.slope == 0.0
    }

    /// The surface height under x.
    pub fn height(&self, x: f64) -> f64 {
        x * self.slope.tan() + if x >= self.step_x { self.step_height } else { 0.0 }
    }
}

/// The seed's muscle groups (`seed_muscle_selection.csv` codes), in the order of the CPG's
/// `{cpg}.{half}` (hip1.flex, hip1.ext, …, ankle.ext).
pub const GROUPS: [&str; 8] = ["H1F", "H1E", "H2F", "H2E", "KF", "KE", "AF", "AE"];

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyParams {
    pub muscles: bool,
    pub all_rigid_tendons: bool,
    /// Scale of every muscle's passive fiber force (1 = Rajagopal).
    pub passive_scale: f64,
    /// The knee-crossing muscles' paths follow the Walker knee's tibial motion (see
    /// [`crate::path::WalkerKnee`]); off: the shank's pin alone.
    pub walker_knee: bool,
    /// the paths as fitted functions of the joint angles ([`crate::path_fit`]); off: the exact
    /// geometry at every evaluation
    pub fitted_paths: bool,
    pub contact_enabled: bool,
    pub contact: ContactParams,
    pub harness: HarnessParams,
    pub limits: LimitParams,
    pub scale: BodyScale,
    pub ground: Ground,
}

impl Default for BodyParams {
    fn default() -> Self {
        use crate::contract as c;
        BodyParams {
            muscles: c::MUSCLES_ENABLED,
            all_rigid_tendons: c::MUSCLES_RIGID_TENDONS,
            passive_scale: c::MUSCLES_PASSIVE_SCALE,
            walker_knee: c::MUSCLES_WALKER_KNEE,
            fitted_paths: c::MUSCLES_FITTED_PATHS,
            contact_enabled: c::CONTACT_ENABLED,
            contact: ContactParams::default(),
            harness: HarnessParams {
                enabled: c::HARNESS_ENABLED,
                stiffness: c::HARNESS_STIFFNESS,
                damping: c::HARNESS_DAMPING,
                // the FMU places it `harness.drop` below the start height; a model alone hangs
                // its harness here
                rest_height: 1.3,
                trolley_friction: c::HARNESS_TROLLEY_FRICTION,
            },
            limits: LimitParams {
                enabled: c::LIMITS_ENABLED,
                stiffness: c::LIMITS_STIFFNESS,
                damping: c::LIMITS_DAMPING,
            },
            ground: Ground {
                step_x: c::GROUND_STEP_X,
                step_height: c::GROUND_STEP_HEIGHT,
                slope: c::GROUND_SLOPE,
            },
            scale: BodyScale {
                mass: c::SCALE_MASS,
                strength: c::SCALE_STRENGTH,
                group_strength: [
                    c::SCALE_STRENGTH_HIP1_FLEX,
                    c::SCALE_STRENGTH_HIP1_EXT,
                    c::SCALE_STRENGTH_HIP2_FLEX,
                    c::SCALE_STRENGTH_HIP2_EXT,
                    c::SCALE_STRENGTH_KNEE_FLEX,
                    c::SCALE_STRENGTH_KNEE_EXT,
                    c::SCALE_STRENGTH_ANKLE_FLEX,
                    c::SCALE_STRENGTH_ANKLE_EXT,
                ],
            },
        }
    }
}

/// Forward-difference steps of the [`Linearization`]: speeds (m/s or rad/s) and states.
const FD_SPEED: f64 = 1e-7;
const FD_STATE: f64 = 1e-7;

/// The stiff parts of the dynamics' Jacobian at one state, for a linearly implicit step: the
/// dissipative part of the generalized forces' slopes in the speeds, each state rate's slope in
/// its own state (activation, fiber length, bristle deflection) and the bristle rates' slopes
/// in the speeds. Position stiffness and the couplings between states are left out: at a 1 ms
/// step the damping terms limit stability, not those.
///
/// `damping` holds each force's slope along its own direction (contact normal, friction along
/// the floor, muscle along its path, harness, limit at its joint), kept only where it damps:
/// it is symmetric and negative semidefinite, so M − h·D is positive definite. The cross slopes
/// (friction ∝ normal force, whose damping depends on the vertical speed) are left out: they
/// are not damping and made the step matrix indefinite at a sliding touchdown. Where a force
/// has no cross slope and damps (a contact at rest, muscles lengthening), `damping` is ∂gen/∂u.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Linearization {
    /// The dissipative part of ∂gen_i/∂u_j, row i (see above).
    pub damping: [[f64; NQ]; NQ],
    /// ∂ż_i/∂z_i.
    pub rate_slope: Vec<f64>,
    /// ∂ż_i/∂u: the bristle deflections move with the contact points like coordinates, so a
    /// stable step updates them with the new speeds (as q), not the old ones.
    pub rate_speed: Vec<[f64; NQ]>,
    /// ∂ż_i/∂q: a fiber follows its MTU length; an implicit fiber step without this term lags
    /// behind the joints' motion.
    pub rate_position: Vec<[f64; NQ]>,
    /// Set by a caller that computes the activation rates and their slopes itself
    /// ([`BodyModel::activation_rates_and_slopes`]): the linearly implicit step does, with the
    /// excitations of the step it begins, so those of an evaluation at a step's end were never
    /// used (44 `tanh` per step). Their entries of ż and of `rate_slope` are then left at 0.
    pub activations_by_caller: bool,
}

impl Linearization {
    fn reset(&mut self, nz: usize) {
        self.damping = [[0.0; NQ]; NQ];
        self.rate_slope.clear();
        self.rate_slope.resize(nz, 0.0);
        self.rate_speed.clear();
        self.rate_speed.resize(nz, [0.0; NQ]);
        self.rate_position.clear();
        self.rate_position.resize(nz, [0.0; NQ]);
    }

    /// A force `c·(g·u)` along the generalized direction `g`.
    fn add_damping(&mut self, g: &[f64; NQ], c: f64) {
        for (row, gi) in self.damping.iter_mut().zip(g) {
            for (d, gj) in row.iter_mut().zip(g) {
                *d += c * gi * gj;
            }
        }
    }

    /// A point force whose slope in the point's velocity is `slope` (∂f_a/∂v_b), at a point of
    /// Jacobian `j` (∂p/∂q_i per coordinate): its damping part diag(min(∂fx/∂vx, 0),
    /// min(∂fy/∂vy, 0)) adds j_iᵀ·C·j_k.
    fn add_point_damping(&mut self, j: &[[f64; 2]; NQ], slope: [[f64; 2]; 2]) {
        let c = [slope[0][0].min(0.0), slope[1][1].min(0.0)];
        for (row, ji) in self.damping.iter_mut().zip(j) {
            for (d, jk) in row.iter_mut().zip(j) {
                *d += c[0] * ji[0] * jk[0] + c[1] * ji[1] * jk[1];
            }
        }
    }
}

/// A muscle's results of one force evaluation, kept for the report at the same state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RecordedMuscle {
    pub state: MuscleState,
    /// MTU length (m)
    pub length: f64,
    /// its moment about each joint (hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l; N·m, + in
    /// the coordinate's + direction)
    pub joint_moment: [f64; 6],
}

/// A muscle's moments about the six joints from its force and its path's gradient.
fn joint_moments(force: f64, gradient: &[f64; NQ]) -> [f64; 6] {
    std::array::from_fn(|j| -force * gradient[hip(j / 3) + j % 3])
}

/// Everything worth reporting at one state.
/// Fixed-size, so that the FMU's report of every step allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub activation: [f64; NMUSCLES],
    pub muscles: [MuscleState; NMUSCLES],
    pub mtu_length: [f64; NMUSCLES],
    /// Per side: (fx, fy) of heel, toe 1, toe 2.
    pub spheres: [[[f64; 2]; 3]; 2],
    /// Per side: forward velocity of the contact (lowest) point of heel, toe 1, toe 2 while it
    /// touches the floor, else 0.
    pub contact_vx: [[f64; 3]; 2],
    pub harness_force: f64,
    /// Per joint hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l (OpenSim signs).
    pub limit_torque: [f64; 6],
    /// The muscles' net moment about each joint (same order and signs).
    pub muscle_moment: [f64; 6],
    pub com: [f64; 2],
    pub com_velocity: [f64; 2],
    /// head, then per side hip, knee, ankle, heel, toe ([`MARKERS`]): (x, y, vx).
    pub markers: [(&'static str, [f64; 3]); MARKERS.len()],
}

impl Default for Report {
    fn default() -> Self {
        Report {
            activation: [0.0; NMUSCLES],
            muscles: [MuscleState::default(); NMUSCLES],
            mtu_length: [0.0; NMUSCLES],
            spheres: Default::default(),
            contact_vx: Default::default(),
            harness_force: 0.0,
            limit_torque: [0.0; 6],
            muscle_moment: [0.0; 6],
            com: [0.0; 2],
            com_velocity: [0.0; 2],
            markers: MARKERS.map(|name| (name, [0.0; 3])),
        }
    }
}

#[derive(Debug, Clone)]
pub struct BodyModel {
    pub data: ModelData,
    pub paths: PathModel,
    /// the paths' fitted functions, when [`BodyParams::fitted_paths`]
    pub fitted: Option<Arc<FittedPaths>>,
    pub muscles: Vec<Muscle>,
    /// Each muscle's mass and fiber types, for the metabolic rates.
    pub energetics: Vec<Energetics>,
    /// For each muscle, the index of its fiber-length state among the compliant ones.
    fiber_state: Vec<Option<usize>>,
    /// how many muscles have a fiber-length state (the bristle states follow theirs)
    fiber_states: usize,
    pub params: BodyParams,
    /// Sphere centres in the foot frame per side, and radii.
    spheres: [[[f64; 3]; 3]; 2],
    radii: [f64; 3],
    /// the segments' mass properties in the order of the kinematics ([`segments`])
    segments: [SegmentData; NSEG],
}

/// Segment parameters in the order of the kinematics (pelvis/HAT, thigh, shank, foot × 2).
pub fn segments(d: &ModelData) -> [SegmentData; NSEG] {
    [d.hat, d.thigh, d.shank, d.foot, d.thigh, d.shank, d.foot]
}

impl BodyScale {
    /// The model data of the scaled body: masses and inertias (the same geometry, a denser
    /// body), and each muscle's Fmax.
    pub fn applied(&self, mut data: ModelData) -> ModelData {
        for s in [&mut data.hat, &mut data.thigh, &mut data.shank, &mut data.foot] {
            s.mass *= self.mass;
            s.izz *= self.mass;
        }
        for m in &mut data.muscles {
            let group = GROUPS.iter().position(|g| *g == m.group).unwrap_or(4);
            m.max_force *= self.strength * self.group_strength[group];
        }
        data
    }
}

fn limit_torque(p: &LimitParams, q: f64, qd: f64, (lo, hi): (f64, f64)) -> f64 {
    let fade = |d: f64| (d / DEG).min(1.0);
    if q > hi {
        let d = q - hi;
        (-p.stiffness * d - p.damping * qd * fade(d)).min(0.0)
    } else if q < lo {
        let d = lo - q;
        (p.stiffness * d - p.damping * qd * fade(d)).max(0.0)
    } else {
        0.0
    }
}

impl BodyModel {
    pub fn new(params: BodyParams) -> Result<BodyModel, String> {
        let data = params.scale.applied(ModelData::load());
        let paths = PathModel::new(&data, params.walker_knee)?;
        let fitted = if params.fitted_paths {
            Some(FittedPaths::for_paths(&paths)?)
        } else {
            None
        };
        let muscles: Vec<Muscle> = data
            .muscles
            .iter()
            .map(|m| Muscle {
                passive_scale: params.passive_scale,
                ..Muscle::new(m, params.all_rigid_tendons)
            })
            .collect();
        let mut n = 0;
        let fiber_state: Vec<Option<usize>> = muscles
            .iter()
            .map(|m| {
                (!m.rigid).then(|| {
                    n += 1;
                    n - 1
                })
            })
            .collect();
        let mut spheres = [[[0.0; 3]; 3]; 2];
        let mut radii = [0.0; 3];
        for (k, s) in data.spheres.iter().enumerate() {
            spheres[0][k] = s.center;
            spheres[1][k] = [s.center[0], s.center[1], -s.center[2]];
            radii[k] = s.radius;
        }
        let segments = segments(&data);
        let energetics = data
            .muscles
            .iter()
            .map(|m| Energetics::new(m.max_force, m.optimal_fiber_length, m.slow_twitch))
            .collect();
        Ok(BodyModel {
            data,
            paths,
            fitted,
            muscles,
            energetics,
            fiber_states: fiber_state.iter().flatten().count(),
            fiber_state,
            params,
            spheres,
            radii,
            segments,
        })
    }

    pub fn nz(&self) -> usize {
        self.bristle_start() + if self.has_bristles() { 6 } else { 0 }
    }

    fn bristle_start(&self) -> usize {
        NMUSCLES + self.fiber_states
    }

    fn has_bristles(&self) -> bool {
        self.params.contact_enabled && matches!(self.params.contact.friction, FrictionModel::Bristle { .. })
    }

    pub fn pose(&self, q: &[f64; NQ]) -> Pose {
        self.paths.geometry.pose(q)
    }

    /// Muscle `m`'s path at q: its fitted function, or the exact path (with the knee maps of
    /// [`PathModel::knee_maps`] at q, when given).
    pub fn path(&self, m: usize, pose: &Pose, q: &[f64; NQ], maps: Option<&[Option<KneeMap>; 2]>) -> PathState {
        match (&self.fitted, maps) {
            (Some(f), _) => f.evaluate(m, q),
            (None, Some(maps)) => self.paths.evaluate_with(m, pose, q, maps),
            (None, None) => self.paths.evaluate(m, pose, q),
        }
    }

    fn muscle_state(&self, m: usize, a: f64, length: f64, speed: f64, z: &[f64]) -> MuscleState {
        let a = a.clamp(MIN_ACTIVATION, 1.0);
        match self.fiber_state[m] {
            None => self.muscles[m].rigid_state(a, length, speed),
            Some(k) => self.muscles[m].compliant_state(a, length, z[NMUSCLES + k]),
        }
    }

    /// Generalized forces (added to `gen`) and muscle state derivatives at (q, u, z).
    pub fn dynamics(
        &self,
        q: &[f64; NQ],
        u: &[f64; NQ],
        z: &[f64],
        excitation: &[f64],
        gen: &mut [f64; NQ],
        zdot: &mut [f64],
    ) {
        self.dynamics_recorded(q, u, z, excitation, gen, zdot, None, None)
    }

    /// The activation rates (the first [`NMUSCLES`] entries of `zdot`): the only part of the
    /// dynamics that depends on the excitations, so an evaluation at an unchanged state with new
    /// excitations need redo only these.
    pub fn activation_rates(excitation: &[f64], z: &[f64], zdot: &mut [f64]) {
        for m in 0..NMUSCLES {
            zdot[m] = activation_derivative(excitation[m], z[m]);
        }
    }

    /// The activation rates and their slopes ∂żᵢ/∂aᵢ (the first [`NMUSCLES`] entries of each).
    pub fn activation_rates_and_slopes(excitation: &[f64], z: &[f64], rate: &mut [f64], slope: &mut [f64]) {
        for m in 0..NMUSCLES {
            (rate[m], slope[m]) = activation_derivative_and_slope(excitation[m], z[m]);
        }
    }

    /// [`BodyModel::dynamics`], also recording each muscle's state and MTU length (when the
    /// muscles are on) so that a report at the same state need not evaluate the paths again.
    #[allow(clippy::too_many_arguments)]
    pub fn dynamics_recorded(
        &self,
        q: &[f64; NQ],
        u: &[f64; NQ],
        z: &[f64],
        excitation: &[f64],
        gen: &mut [f64; NQ],
        zdot: &mut [f64],
        mut record: Option<&mut Vec<RecordedMuscle>>,
        mut lin: Option<&mut Linearization>,
    ) {
        let pose = self.pose(q);
        match lin.as_deref_mut() {
            Some(l) => {
                l.reset(zdot.len());
                if l.activations_by_caller {
                    zdot[..NMUSCLES].fill(0.0);
                } else {
                    Self::activation_rates_and_slopes(excitation, z, zdot, &mut l.rate_slope);
                }
            }
            None => Self::activation_rates(excitation, z, zdot),
        }
        if let Some(r) = record.as_deref_mut() {
            r.clear();
        }
        if self.params.muscles {
            let maps = self.fitted.is_none().then(|| self.paths.knee_maps(q));
            for m in 0..NMUSCLES {
                let path = self.path(m, &pose, q, maps.as_ref());
                let speed: f64 = path.gradient.iter().zip(u).map(|(g, v)| g * v).sum();
                // a compliant muscle's fiber slopes for the linearization come with its state
                let (s, slopes) = match self.fiber_state[m] {
                    Some(k) if lin.is_some() => {
                        let a = z[m].clamp(MIN_ACTIVATION, 1.0);
                        let (s, slopes) = self.muscles[m].compliant_state_and_slopes(a, path.length, z[NMUSCLES + k]);
                        (s, Some(slopes))
                    }
                    _ => (self.muscle_state(m, z[m], path.length, speed, z), None),
                };
                if let Some(r) = record.as_deref_mut() {
                    r.push(RecordedMuscle {
                        state: s,
                        length: path.length,
                        joint_moment: joint_moments(s.force, &path.gradient),
                    });
                }
                for (g, d) in gen.iter_mut().zip(&path.gradient) {
                    *g -= s.force * d;
                }
                if let Some(k) = self.fiber_state[m] {
                    zdot[NMUSCLES + k] = s.fiber_velocity;
                }
                if let Some(l) = lin.as_deref_mut() {
                    let a = z[m].clamp(MIN_ACTIVATION, 1.0);
                    match self.fiber_state[m] {
                        // rigid tendon: the force-velocity slope damps the path's coordinates
                        None => {
                            let faster = self.muscles[m].rigid_state_at_speed(a, path.length, speed + FD_SPEED, &s);
                            let slope = ((faster.force - s.force) / FD_SPEED).max(0.0);
                            l.add_damping(&path.gradient, -slope);
                        }
                        // compliant tendon: the fiber velocity's slope in the fiber length
                        Some(k) => {
                            let (in_fiber, along) = slopes.expect("computed with the state");
                            l.rate_slope[NMUSCLES + k] = in_fiber;
                            for (r, g) in l.rate_position[NMUSCLES + k].iter_mut().zip(&path.gradient) {
                                *r = along * g;
                            }
                        }
                    }
                }
            }
        } else {
            for k in self.fiber_state.iter().flatten() {
                zdot[NMUSCLES + k] = 0.0;
            }
        }
        self.external(&pose, q, u, z, gen, Some(zdot), None, lin);
    }

    /// Contact, harness and limits (and the bristle rates into `zdot`); with `report`, their
    /// values are recorded.
    #[allow(clippy::too_many_arguments)]
    fn external(
        &self,
        pose: &Pose,
        q: &[f64; NQ],
        u: &[f64; NQ],
        z: &[f64],
        gen: &mut [f64; NQ],
        mut zdot: Option<&mut [f64]>,
        mut report: Option<&mut Report>,
        mut lin: Option<&mut Linearization>,
    ) {
        let apply = |gen: &mut [f64; NQ], seg: usize, p: [f64; 2], f: [f64; 2]| pose.add_point_force(seg, p, f, gen);
        let velocity = |seg: usize, p: [f64; 2]| {
            let j = pose.jacobian(seg, p);
            let mut v = [0.0; 2];
            for (c, ui) in j.iter().zip(u) {
                v[0] += c[0] * ui;
                v[1] += c[1] * ui;
            }
            v
        };
        if self.params.contact_enabled {
            let bristles = self.has_bristles().then(|| self.bristle_start());
            for side in 0..2 {
                for k in 0..3 {
                    let c = self.spheres[side][k];
                    let centre = pose.point(foot(side), [c[0], c[1]]);
                    let r = self.radii[k];
                    let s = bristles.map_or(0.0, |b| z[b + 3 * side + k]);
                    // the surface frame under the sphere: tangent t, normal n (the level ground's
                    // own arithmetic when level, so that a level run is bit-identical)
                    let ground = &self.params.ground;
                    let level = ground.is_level();
                    let (sin, cos) = ground.slope.sin_cos();
                    let above = if level {
                        centre[1]
                    } else {
                        (centre[1] - ground.height(centre[0])) * cos
                    };
                    if above >= r {
                        if let (Some(b), Some(zd)) = (bristles, zdot.as_deref_mut()) {
                            zd[b + 3 * side + k] = -s / crate::contact::BRISTLE_RELAXATION;
                        }
                        if let (Some(b), Some(l)) = (bristles, lin.as_deref_mut()) {
                            l.rate_slope[b + 3 * side + k] = -1.0 / crate::contact::BRISTLE_RELAXATION;
                        }
                        continue;
                    }
                    let bottom = if level {
                        [centre[0], centre[1] - r]
                    } else {
                        [centre[0] + r * sin, centre[1] - r * cos]
                    };
                    let v = velocity(foot(side), bottom);
                    let contact = |vx: f64, vy: f64, s: f64| {
                        if level {
                            return sphere_contact(&self.params.contact, r, centre[1], vx, vy, s);
                        }
                        let (vt, vn) = (vx * cos + vy * sin, -vx * sin + vy * cos);
                        let ([ft, fn_], sdot) = sphere_contact(&self.params.contact, r, above, vt, vn, s);
                        ([ft * cos - fn_ * sin, ft * sin + fn_ * cos], sdot)
                    };
                    let (f, sdot) = contact(v[0], v[1], s);
                    if let (Some(b), Some(zd)) = (bristles, zdot.as_deref_mut()) {
                        zd[b + 3 * side + k] = sdot;
                    }
                    if let Some(l) = lin.as_deref_mut() {
                        // the force's slopes in the point's velocity (Hunt–Crossley and
                        // friction damping): the stiffest part of the contact
                        let (fx, _) = contact(v[0] + FD_SPEED, v[1], s);
                        let (fy, _) = contact(v[0], v[1] + FD_SPEED, s);
                        let slope = [
                            [(fx[0] - f[0]) / FD_SPEED, (fy[0] - f[0]) / FD_SPEED],
                            [(fx[1] - f[1]) / FD_SPEED, (fy[1] - f[1]) / FD_SPEED],
                        ];
                        let j = pose.jacobian(foot(side), bottom);
                        l.add_point_damping(&j, slope);
                        if let Some(b) = bristles {
                            let i = b + 3 * side + k;
                            l.rate_slope[i] = (contact(v[0], v[1], s + FD_STATE).1 - sdot) / FD_STATE;
                            let along = (contact(v[0] + FD_SPEED, v[1], s).1 - sdot) / FD_SPEED;
                            for (r, jk) in l.rate_speed[i].iter_mut().zip(&j) {
                                *r = along * jk[0];
                            }
                        }
                    }
                    apply(gen, foot(side), bottom, f);
                    if let Some(rep) = report.as_deref_mut() {
                        rep.spheres[side][k] = f;
                        rep.contact_vx[side][k] = v[0];
                    }
                }
            }
        }
        let h = &self.params.harness;
        if h.enabled {
            let p = pose.point(PELVIS, HARNESS_IN_PELVIS);
            let [vx, vy] = velocity(PELVIS, p);
            if p[1] < h.rest_height {
                let f = (h.stiffness * (h.rest_height - p[1]) - h.damping * vy).max(0.0);
                let brake = h.trolley_friction * f;
                let rolling = vx / TROLLEY_SPEED;
                let fx = -brake * rolling.tanh();
                apply(gen, PELVIS, p, [fx, f]);
                if let (Some(l), true) = (lin.as_deref_mut(), f > 0.0) {
                    let slope_x = -brake / TROLLEY_SPEED / rolling.cosh().powi(2);
                    l.add_point_damping(&pose.jacobian(PELVIS, p), [[slope_x, 0.0], [0.0, -h.damping]]);
                }
                if let Some(rep) = report.as_deref_mut() {
                    rep.harness_force = f;
                }
            }
        }
        if self.params.limits.enabled {
            for side in 0..2 {
                for (j, range) in JOINT_RANGES.iter().enumerate() {
                    let i = hip(side) + j;
                    let tau = limit_torque(&self.params.limits, q[i], u[i], *range);
                    gen[i] += tau;
                    if let Some(l) = lin.as_deref_mut() {
                        let faster = limit_torque(&self.params.limits, q[i], u[i] + FD_SPEED, *range);
                        l.damping[i][i] += ((faster - tau) / FD_SPEED).min(0.0);
                    }
                    if let Some(rep) = report.as_deref_mut() {
                        rep.limit_torque[3 * side + j] = tau;
                    }
                }
            }
        }
    }

    /// Everything the FMU reports at (q, u, z).
    pub fn report(&self, q: &[f64; NQ], u: &[f64; NQ], z: &[f64]) -> Report {
        self.report_with(q, u, z, None)
    }

    /// [`BodyModel::report`], reusing muscle states recorded by
    /// [`BodyModel::dynamics_recorded`] at exactly this state.
    pub fn report_with(&self, q: &[f64; NQ], u: &[f64; NQ], z: &[f64], recorded: Option<&[RecordedMuscle]>) -> Report {
        let pose = self.pose(q);
        let mut rep = Report::default();
        rep.activation.copy_from_slice(&z[..NMUSCLES]);
        let recorded = recorded.filter(|r| r.len() == NMUSCLES && self.params.muscles);
        if let Some(r) = recorded {
            for (m, one) in r.iter().enumerate() {
                rep.muscles[m] = one.state;
                rep.mtu_length[m] = one.length;
                for (total, moment) in rep.muscle_moment.iter_mut().zip(one.joint_moment) {
                    *total += moment;
                }
            }
        }
        for m in 0..NMUSCLES {
            if recorded.is_some() {
                break;
            }
            let path = self.path(m, &pose, q, None);
            let speed: f64 = path.gradient.iter().zip(u).map(|(g, v)| g * v).sum();
            let s = if self.params.muscles {
                self.muscle_state(m, z[m], path.length, speed, z)
            } else {
                MuscleState {
                    force: 0.0,
                    ..self.muscle_state(m, z[m], path.length, speed, z)
                }
            };
            for (total, one) in rep.muscle_moment.iter_mut().zip(joint_moments(s.force, &path.gradient)) {
                *total += one;
            }
            rep.muscles[m] = s;
            rep.mtu_length[m] = path.length;
        }
        let mut scratch = [0.0; NQ];
        self.external(&pose, q, u, z, &mut scratch, None, Some(&mut rep), None);
        let segs = &self.segments;
        let total: f64 = segs.iter().map(|s| s.mass).sum();
        for (k, s) in segs.iter().enumerate() {
            let p = pose.point(k, [s.com[0], s.com[1]]);
            let j = pose.jacobian(k, p);
            for c in 0..2 {
                rep.com[c] += s.mass * p[c] / total;
                rep.com_velocity[c] += s.mass * j.iter().zip(u).map(|(jc, ui)| jc[c] * ui).sum::<f64>() / total;
            }
        }
        let marker = |seg: usize, local: [f64; 2]| {
            let p = pose.point(seg, local);
            let j = pose.jacobian(seg, p);
            let vx: f64 = j.iter().zip(u).map(|(jc, ui)| jc[0] * ui).sum();
            [p[0], p[1], vx]
        };
        rep.markers[0].1 = marker(PELVIS, HEAD_IN_PELVIS);
        for side in 0..2 {
            let at_marker = &mut rep.markers[1 + 5 * side..6 + 5 * side];
            let g = &self.paths.geometry;
            let kf = g.knee_in_femur[side];
            let at = g.ankle_in_tibia[side];
            let heel = self.spheres[side][0];
            let toe = [
                0.5 * (self.spheres[side][1][0] + self.spheres[side][2][0]),
                self.spheres[side][1][1],
            ];
            at_marker[0].1 = marker(thigh(side), [0.0, 0.0]);
            at_marker[1].1 = marker(thigh(side), [kf[0], kf[1]]);
            at_marker[2].1 = marker(shank(side), [at[0], at[1]]);
            at_marker[3].1 = marker(foot(side), [heel[0], heel[1]]);
            at_marker[4].1 = marker(foot(side), toe);
        }
        rep
    }

    /// Muscle states at rest: activation `a` and, for compliant muscles, the static-equilibrium
    /// fiber length at this pose.
    pub fn initial_z(&self, q: &[f64; NQ], a: f64) -> Vec<f64> {
        let pose = self.pose(q);
        let mut z = vec![a; NMUSCLES];
        z.resize(self.bristle_start(), 1.0);
        z.resize(self.nz(), 0.0);
        for m in 0..NMUSCLES {
            if let Some(k) = self.fiber_state[m] {
                let length = self.path(m, &pose, q, None).length;
                z[NMUSCLES + k] = self.muscles[m].equilibrium_fiber_length(a.max(MIN_ACTIVATION), length);
            }
        }
        z
    }

    /// Height of the lowest point of the six contact spheres at q.
    pub fn lowest_foot_point(&self, q: &[f64; NQ]) -> f64 {
        self.sphere_bottoms(q)
            .iter()
            .flatten()
            .fold(f64::INFINITY, |a, &b| a.min(b))
    }

    /// The total mass of the segments Simbody is built from (kg).
    pub fn mass(&self) -> f64 {
        self.segments.iter().map(|s| s.mass).sum()
    }

    /// Add the generalized forces of a force `f` (N; x forward, y up) pushing at the pelvis
    /// origin (nothing for no force, so a run without pushes is bit-identical).
    pub fn add_pelvis_push(&self, q: &[f64; NQ], f: [f64; 2], gen: &mut [f64; NQ]) {
        if f != [0.0, 0.0] {
            self.pose(q).add_point_force(PELVIS, [0.0, 0.0], f, gen);
        }
    }

    /// Each muscle's metabolic energy rate (W) in the state `rep` reports, at `excitation`.
    pub fn metabolic_rates(&self, model: MetabolicModel, excitation: &[f64], rep: &Report) -> [f64; NMUSCLES] {
        std::array::from_fn(|m| {
            let s = self.muscles[m].metabolic_instant(
                excitation[m],
                rep.activation[m],
                &rep.muscles[m],
                self.params.muscles,
            );
            crate::metabolics::rate(model, &self.energetics[m], &s)
        })
    }

    /// The mass matrix at q (the same segments Simbody is built from).
    pub fn mass_matrix(&self, q: &[f64; NQ]) -> [[f64; NQ]; NQ] {
        self.pose(q).mass_matrix(&self.segments)
    }

    /// Height of each contact sphere's lowest point over the ground under its centre at q: per
    /// side (right, left), heel then the two toe spheres.
    pub fn sphere_bottoms(&self, q: &[f64; NQ]) -> [[f64; 3]; 2] {
        let pose = self.pose(q);
        let mut h = [[0.0; 3]; 2];
        for (side, row) in h.iter_mut().enumerate() {
            for (k, x) in row.iter_mut().enumerate() {
                let c = self.spheres[side][k];
                let centre = pose.point(foot(side), [c[0], c[1]]);
                let ground = &self.params.ground;
                let under = if ground.is_level() {
                    0.0
                } else {
                    ground.height(centre[0])
                };
                *x = centre[1] - self.radii[k] - under;
            }
        }
        h
    }

    /// q with the pelvis height set so the lowest sphere sinks `depth` into the floor.
    pub fn on_ground(&self, mut q: [f64; NQ], depth: f64) -> [f64; NQ] {
        q[TY] -= self.lowest_foot_point(&q) + depth;
        q
    }

    /// Height of the harness attachment at q.
    pub fn harness_point_height(&self, q: &[f64; NQ]) -> f64 {
        self.pose(q).point(PELVIS, HARNESS_IN_PELVIS)[1]
    }
}

/// Speed (m/s) over which the trolley's rolling resistance is regularized: smooth for the
/// linearly implicit step (its slope μ·T/0.05 goes into the damping), and a hanging body
/// creeps at most at a few mm/s.
const TROLLEY_SPEED: f64 = 0.05;

/// The harness pulls vertically at the upper trunk (shoulder height, pelvis frame), above the
/// trunk's centre of mass, so that a body hanging in it is held upright like a pendulum.
pub const HARNESS_IN_PELVIS: [f64; 2] = [-0.10, 0.45];

/// Head marker in the pelvis frame: top of the head of Rajagopal's torso, approximately.
const HEAD_IN_PELVIS: [f64; 2] = [-0.09, 0.78];
