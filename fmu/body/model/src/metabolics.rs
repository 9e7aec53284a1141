//! Metabolic energy rate of a muscle (W), as OpenSim 4.6's metabolic probes compute it with their
//! default settings, so that a cost of transport here means what it means in OpenSim and SCONE:
//! - [`umberger2010`]: Umberger (2010, J R Soc Interface 7:1329), with Bhargava's orderly
//!   recruitment of slow fibers first, the aerobic factor 1.5, negative work counted (and the
//!   lengthening heat coefficient 4 that goes with it), a total never below 0 and a heat rate
//!   never below 1 W/kg;
//! - [`bhargava2004`]: Bhargava, Pandy & Anderson (2004, J Biomech 37:81), with the same clamps.
//!
//! Muscle mass is Fmax/σ·ρ·l_opt (σ = 0.25 MPa, ρ = 1059.7 kg/m³, both OpenSim's defaults); the
//! slow-twitch fractions are Uchida et al.'s (`data/muscle_energetics.csv`). A test holds both to
//! OpenSim's probes on 1 584 muscle states (`tests/metabolics.rs`). Written here, not bound to
//! OpenSim: the FMU must not carry OpenSim, and the rates are a few lines of arithmetic.

use crate::muscle::MAX_CONTRACTION_VELOCITY;

/// Specific tension σ (Pa).
pub const SPECIFIC_TENSION: f64 = 0.25e6;
/// Muscle density ρ (kg/m³).
pub const DENSITY: f64 = 1059.7;
/// Umberger's scaling of the heat rates for aerobic work.
pub const AEROBIC_FACTOR: f64 = 1.5;
/// The least heat rate a muscle gives off (W/kg, Umberger et al. 2003).
pub const MIN_HEAT_RATE: f64 = 1.0;
/// Bhargava's activation heat coefficients (W/kg) for slow and fast fibers.
pub const ACTIVATION_HEAT: (f64, f64) = (40.0, 133.0);
/// Bhargava's maintenance heat coefficients (W/kg) for slow and fast fibers.
pub const MAINTENANCE_HEAT: (f64, f64) = (74.0, 111.0);

/// Which model the body reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Model {
    #[default]
    Umberger2010,
    Bhargava2004,
}

/// What a muscle's energetics need of it besides its state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energetics {
    /// kg
    pub mass: f64,
    /// fraction of slow-twitch fibers
    pub slow_twitch: f64,
    /// optimal fiber length (m)
    pub optimal_length: f64,
    /// maximum contraction velocity (optimal fiber lengths per second)
    pub max_velocity: f64,
}

impl Energetics {
    pub fn new(max_force: f64, optimal_length: f64, slow_twitch: f64) -> Energetics {
        Energetics {
            mass: max_force / SPECIFIC_TENSION * DENSITY * optimal_length,
            slow_twitch,
            optimal_length,
            max_velocity: MAX_CONTRACTION_VELOCITY,
        }
    }
}

/// A muscle's state of the moment, as the heat rates see it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Instant {
    pub excitation: f64,
    pub activation: f64,
    /// fiber length over the optimal fiber length
    pub normalized_length: f64,
    /// fiber velocity (m/s, + = lengthening)
    pub velocity: f64,
    /// active fiber force along the fiber (N)
    pub active_force: f64,
    /// passive fiber force along the fiber (N)
    pub passive_force: f64,
    /// the active force-length multiplier at the fiber's length
    pub force_length: f64,
}

/// The share of slow fibers among those an excitation recruits, and the excitation of each kind
/// (Bhargava et al. 2004: slow fibers first, sin/cos recruitment curves).
fn recruitment(slow_twitch: f64, u: f64) -> (f64, f64, f64) {
    let angle = 0.5 * std::f64::consts::PI * u;
    let slow = slow_twitch * angle.sin();
    let fast = (1.0 - slow_twitch) * (1.0 - angle.cos());
    let share = if u == 0.0 { 1.0 } else { slow / (slow + fast) };
    (share, slow, fast)
}

/// The heat and work rates summed as the probes do: the shortening heat raised so that the total
/// is not negative, the heat held at [`MIN_HEAT_RATE`] per kg or more. All in W.
fn total(mass: f64, activation_maintenance: f64, mut shortening: f64, work: f64) -> f64 {
    let before = activation_maintenance + shortening + work;
    if before < 0.0 {
        shortening -= before;
    }
    let heat = (activation_maintenance + shortening).max(MIN_HEAT_RATE * mass);
    heat + work
}

/// Umberger 2010's rate (W) of a muscle.
pub fn umberger2010(m: &Energetics, s: &Instant) -> f64 {
    let (u, a) = (s.excitation, s.activation);
    // the activation that sets the heat: the excitation while it leads, else their mean
    let drive = if u > a { u } else { 0.5 * (u + a) };
    let (slow, _, _) = recruitment(m.slow_twitch, u);
    let long = s.normalized_length > 1.0;
    // activation and maintenance (W/kg): less past the optimal length, with the overlap
    let base = 128.0 * (1.0 - slow) + 25.0;
    let length_share = if long { 0.4 + 0.6 * s.force_length } else { 1.0 };
    let activation_maintenance = AEROBIC_FACTOR * drive.powf(0.6) * base * length_share;
    // shortening and lengthening (W/kg), on the velocity in optimal lengths per second
    let v = s.velocity / m.optimal_length;
    let fast_coefficient = 153.0 / m.max_velocity;
    let slow_coefficient = 100.0 / (m.max_velocity / 2.5);
    let mut shortening = if v <= 0.0 {
        let slow_heat = (-slow_coefficient * v).min(100.0);
        AEROBIC_FACTOR * drive * drive * (slow_heat * slow - fast_coefficient * v * (1.0 - slow))
    } else {
        // with negative work counted, lengthening heat is 4 × the slow-fiber coefficient
        AEROBIC_FACTOR * drive * 4.0 * slow_coefficient * v
    };
    if long {
        shortening *= s.force_length;
    }
    // the contractile element's work rate (W/kg), negative while it lengthens
    let work = -s.active_force.max(0.0) * s.velocity / m.mass;
    total(
        m.mass,
        activation_maintenance * m.mass,
        shortening * m.mass,
        work * m.mass,
    )
}

/// Bhargava's maintenance heat over the normalized fiber length: ½ up to 0.5, 1 at the optimum,
/// 0 from 1.5 on (OpenSim's default curve).
fn maintenance_length_dependence(l: f64) -> f64 {
    const POINTS: [(f64, f64); 5] = [(0.0, 0.5), (0.5, 0.5), (1.0, 1.0), (1.5, 0.0), (2.0, 0.0)];
    let i = POINTS.partition_point(|p| p.0 <= l).clamp(1, POINTS.len() - 1);
    let ((x0, y0), (x1, y1)) = (POINTS[i - 1], POINTS[i]);
    y0 + (y1 - y0) * (l - x0) / (x1 - x0)
}

/// Bhargava 2004's rate (W) of a muscle.
pub fn bhargava2004(m: &Energetics, s: &Instant) -> f64 {
    let (_, slow, fast) = recruitment(m.slow_twitch, s.excitation);
    let activation = m.mass * (ACTIVATION_HEAT.0 * slow + ACTIVATION_HEAT.1 * fast);
    let maintenance = m.mass
        * maintenance_length_dependence(s.normalized_length)
        * (MAINTENANCE_HEAT.0 * slow + MAINTENANCE_HEAT.1 * fast);
    // shortening heat ∝ the fiber force while shortening, none while lengthening
    let fiber_force = s.active_force + s.passive_force;
    let shortening = if s.velocity <= 0.0 {
        -0.25 * fiber_force * s.velocity
    } else {
        0.0
    };
    let work = -s.active_force * s.velocity;
    total(m.mass, activation + maintenance, shortening, work)
}

/// The rate of `model`.
pub fn rate(model: Model, m: &Energetics, s: &Instant) -> f64 {
    match model {
        Model::Umberger2010 => umberger2010(m, s),
        Model::Bhargava2004 => bhargava2004(m, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn muscle() -> Energetics {
        Energetics::new(1000.0, 0.1, 0.5)
    }

    #[test]
    fn mass_follows_force_and_length() {
        // 1000 N / 0.25 MPa = 40 cm², × 10 cm × 1059.7 kg/m³
        assert!((muscle().mass - 0.42388).abs() < 1e-12);
    }

    #[test]
    fn a_silent_isometric_muscle_gives_off_its_least_heat_and_work_costs_more() {
        let m = muscle();
        let quiet = Instant {
            normalized_length: 1.0,
            force_length: 1.0,
            ..Default::default()
        };
        assert!((umberger2010(&m, &quiet) - m.mass).abs() < 1e-12);
        let working = Instant {
            excitation: 0.5,
            activation: 0.5,
            velocity: -0.2,
            active_force: 400.0,
            ..quiet
        };
        let isometric = Instant {
            velocity: 0.0,
            ..working
        };
        let (w, i) = (umberger2010(&m, &working), umberger2010(&m, &isometric));
        // shortening adds heat and the work done (400 N × 0.2 m/s)
        assert!(w > i + 80.0, "{w} vs {i}");
        assert!(bhargava2004(&m, &working) > bhargava2004(&m, &isometric) + 80.0);
    }

    #[test]
    fn lengthening_never_makes_energy() {
        let m = muscle();
        let braking = Instant {
            excitation: 0.1,
            activation: 0.1,
            normalized_length: 1.0,
            force_length: 1.0,
            velocity: 1.0,
            active_force: 900.0,
            ..Default::default()
        };
        for model in [Model::Umberger2010, Model::Bhargava2004] {
            let r = rate(model, &m, &braking);
            assert!(r >= 0.0, "{model:?}: {r}");
        }
    }
}
