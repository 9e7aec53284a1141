//! Descending speed control (`speed.enabled`): the walking speed the brain stem requests,
//! `mlr.speed` (m/s), reached by modulating the reflex layer's speed levers, as Koseki, Hayashibe
//! & Owaki (2024) modulate a reflex model's parameters with the target speed, plus a slow
//! feedback on the speed actually walked.
//!
//! The seed's drive signals do not set a reflex walker's speed: its rhythm follows the legs'
//! touchdowns and its speed follows its posture. What does is where the body's weight is held
//! and where the swing foot lands. With Δv = v* − v_ref (v* the requested speed through a
//! first-order low-pass of time constant `speed.request_tau`, so that a step of the request
//! reaches the legs as a ramp; v_ref `speed.reference`, the speed the set's own values walk at)
//! and e = v* − v̄ (v̄ the pelvis' forward speed through a first-order low-pass of time constant
//! `speed.tau`, about a stride):
//!
//! | lever | modulated value |
//! |---|---|
//! | trunk lean (the stance hip's PD reference) | λ_ref + clamp(k_ff·Δv + k_p·e + I, ±Λ), İ = k_i·e, \|I\| ≤ Λ |
//! | swing-leg placement (target thigh angle) | α₀ + c_ff·Δv + c_p·e |
//! | push-off (SOL and GAS force feedback) | G·max(0, 1 + g_ff·Δv) |
//! | swing (the placement PD's gains) | K·max(0, 1 + s_ff·Δv) |
//! | swing drive (the hip flexors' length feedback) | G_HFL·max(0, 1 + h_ff·Δv) |
//! | stance support (the vasti's force feedback) | G_VAS·max(0, 1 + k_ff·Δv) |
//!
//! A forward lean carries the centre of mass ahead of the feet (the body falls forward faster), a
//! placement nearer the vertical brakes less, a stronger push-off adds energy each step, a
//! stiffer and harder-driven swing shortens it (cadence), firmer knees carry the larger loads. The
//! integral I pauses while the tonic layer's block is up (a frozen body is not behind its
//! speed); it starts at 0, v̄ at the pelvis' speed and v* at the request at construction.
//!
//! With the layer off (the default) the network is the one without it, bit for bit.

use crate::lag::first_order;
use crate::params::ParamError;
use crate::reflex::ReflexParams;
use serde::{Deserialize, Serialize};

/// The speed layer's parameters (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedParams {
    pub enabled: bool,
    /// v_ref (m/s): the speed at which the reflex layer's own values apply.
    pub reference: f64,
    /// Time constant (s) of the measured speed v̄.
    pub tau: f64,
    /// Trunk lean: k_ff (rad·s/m), k_p (rad·s/m), k_i (rad/m) and the bound Λ (rad).
    pub lean_ff: f64,
    pub lean_kp: f64,
    pub lean_ki: f64,
    pub lean_max: f64,
    /// Swing-leg placement: c_ff and c_p (rad·s/m).
    pub swing_ff: f64,
    pub swing_kp: f64,
    /// Push-off: g_ff (s/m), the plantarflexors' force feedback per requested m/s.
    pub push_ff: f64,
    /// Swing: s_ff (s/m), the placement PD's gains per requested m/s.
    pub swing_gain_ff: f64,
    /// Swing drive: h_ff (s/m), the hip flexors' length feedback per requested m/s.
    pub hfl_ff: f64,
    /// Stance support: k_ff (s/m), the vasti's force feedback per requested m/s.
    pub vas_ff: f64,
    /// Time constant (s) of the request v* following `mlr.speed` (0: at once).
    pub request_tau: f64,
}

/// What the layer carries from step to step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SpeedState {
    /// v* (m/s).
    pub request: f64,
    /// v̄ (m/s).
    pub measured: f64,
    /// I (rad).
    pub integral: f64,
}

impl SpeedState {
    /// At the request `requested` and the pelvis speed `forward_speed`.
    pub fn new(requested: f64, forward_speed: f64) -> SpeedState {
        SpeedState {
            request: requested,
            measured: forward_speed,
            integral: 0.0,
        }
    }

    /// After a step of `dt` s at the pelvis speed `forward_speed` and the request `requested`;
    /// `hold` in [0, 1] is the share of the step the integral pauses (the tonic block).
    pub fn step(self, p: &SpeedParams, requested: f64, forward_speed: f64, hold: f64, dt: f64) -> SpeedState {
        let request = first_order(self.request, requested, p.request_tau, dt);
        let measured = first_order(self.measured, forward_speed, p.tau, dt);
        let e = request - measured;
        let integral = (self.integral + (1.0 - hold) * p.lean_ki * e * dt).clamp(-p.lean_max, p.lean_max);
        SpeedState {
            request,
            measured,
            integral,
        }
    }
}

/// The reflex layer's values at the layer's state (its request v*, measured speed and integral).
pub fn modulate(p: &SpeedParams, reflex: &ReflexParams, state: &SpeedState) -> ReflexParams {
    let dv = state.request - p.reference;
    let e = state.request - state.measured;
    let lean = (p.lean_ff * dv + p.lean_kp * e + state.integral).clamp(-p.lean_max, p.lean_max);
    let scale = |k: f64| (1.0 + k * dv).max(0.0);
    let (push, swing) = (scale(p.push_ff), scale(p.swing_gain_ff));
    ReflexParams {
        trunk_ref: reflex.trunk_ref + lean,
        swing_angle: reflex.swing_angle + p.swing_ff * dv + p.swing_kp * e,
        sol_force: reflex.sol_force * push,
        gas_force: reflex.gas_force * push,
        swing_kp: reflex.swing_kp * swing,
        swing_kd: reflex.swing_kd * swing,
        hfl_length: reflex.hfl_length * scale(p.hfl_ff),
        vas_force: reflex.vas_force * scale(p.vas_ff),
        ..*reflex
    }
}

/// A requested speed is a finite number ≥ 0.
pub fn check_request(requested: f64) -> Result<(), ParamError> {
    if requested.is_finite() && requested >= 0.0 {
        Ok(())
    } else {
        Err(ParamError(format!(
            "mlr.speed = {requested}: the requested speed must be a finite number ≥ 0 m/s"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layer() -> SpeedParams {
        SpeedParams {
            enabled: true,
            reference: 1.2,
            tau: 1.0,
            lean_ff: 0.1,
            lean_kp: 0.05,
            lean_ki: 0.02,
            lean_max: 0.15,
            swing_ff: -0.2,
            swing_kp: -0.1,
            push_ff: 0.5,
            swing_gain_ff: 0.25,
            hfl_ff: -0.5,
            vas_ff: 1.0,
            request_tau: 0.0,
        }
    }

    fn reflex() -> ReflexParams {
        ReflexParams {
            trunk_ref: 0.05,
            swing_angle: 0.3,
            sol_force: 1.2,
            gas_force: 1.1,
            swing_kp: 2.0,
            swing_kd: 0.4,
            hfl_length: 1.5,
            vas_force: 1.3,
            ..ReflexParams::default()
        }
    }

    #[test]
    fn at_the_reference_speed_walked_the_reflex_values_are_the_sets_own() {
        let s = SpeedState::new(1.2, 1.2);
        assert_eq!(modulate(&layer(), &reflex(), &s), reflex());
    }

    #[test]
    fn a_faster_request_leans_further_forward_places_the_foot_nearer_and_pushes_off_harder() {
        let (p, r) = (layer(), reflex());
        // requested 1.6 m/s, walking 1.2: Δv = e = 0.4
        let m = modulate(&p, &r, &SpeedState::new(1.6, 1.2));
        assert!((m.trunk_ref - (0.05 + 0.1 * 0.4 + 0.05 * 0.4)).abs() < 1e-12);
        assert!((m.swing_angle - (0.3 - 0.2 * 0.4 - 0.1 * 0.4)).abs() < 1e-12);
        assert!((m.sol_force - 1.2 * 1.2).abs() < 1e-12);
        assert!((m.gas_force - 1.1 * 1.2).abs() < 1e-12);
        assert!((m.swing_kp - 2.0 * 1.1).abs() < 1e-12);
        assert!((m.swing_kd - 0.4 * 1.1).abs() < 1e-12);
        assert!((m.hfl_length - 1.5 * 0.8).abs() < 1e-12);
        assert!((m.vas_force - 1.3 * 1.4).abs() < 1e-12);
        // the untouched values stay
        assert_eq!(m.swing_offset_gain, r.swing_offset_gain);
        assert_eq!(m.trunk_kp, r.trunk_kp);
        // the lean is bounded; a push-off gain never turns negative
        let far = modulate(&p, &r, &SpeedState::new(4.0, 0.0));
        assert!((far.trunk_ref - (0.05 + 0.15)).abs() < 1e-12);
        assert_eq!(modulate(&p, &r, &SpeedState::new(0.0, 0.0)).sol_force, 1.2 * 0.4);
        let slow = SpeedParams { push_ff: 2.0, ..p };
        assert_eq!(modulate(&slow, &r, &SpeedState::new(0.0, 0.0)).sol_force, 0.0);
    }

    #[test]
    fn the_integral_winds_up_behind_the_request_pauses_when_held_and_is_bounded() {
        let p = layer();
        let mut s = SpeedState::new(1.2, 1.0);
        for _ in 0..1000 {
            s = s.step(&p, 1.2, 1.0, 0.0, 0.001);
        }
        // v̄ stays at the walked 1.0: I = k_i·0.2·1 s
        assert!((s.measured - 1.0).abs() < 1e-12);
        assert!((s.integral - 0.02 * 0.2).abs() < 1e-9, "{}", s.integral);
        let held = s.step(&p, 1.2, 1.0, 1.0, 0.001);
        assert_eq!(held.integral, s.integral);
        for _ in 0..100_000 {
            s = s.step(&p, 1.2, 0.0, 0.0, 0.01);
        }
        assert_eq!(s.integral, p.lean_max);
    }

    #[test]
    fn the_measured_speed_and_the_request_are_first_order_low_passes() {
        let p = SpeedParams {
            request_tau: 0.5,
            ..layer()
        };
        let mut s = SpeedState::new(0.0, 0.0);
        for _ in 0..1000 {
            s = s.step(&p, 1.0, 1.0, 0.0, 0.001);
        }
        assert!((s.measured - (1.0 - (-1.0f64).exp())).abs() < 1e-9);
        assert!((s.request - (1.0 - (-2.0f64).exp())).abs() < 1e-9);
        let instant = SpeedParams {
            tau: 0.0,
            request_tau: 0.0,
            ..p
        };
        let s = SpeedState::new(0.0, 0.0).step(&instant, 1.3, 0.7, 0.0, 0.001);
        assert_eq!((s.request, s.measured), (1.3, 0.7));
    }

    #[test]
    fn a_request_must_be_a_finite_speed_of_at_least_zero() {
        assert!(check_request(0.0).is_ok());
        for bad in [-0.1, f64::NAN, f64::INFINITY] {
            let e = check_request(bad).unwrap_err().0;
            assert!(e.contains("mlr.speed") && e.contains("≥ 0"), "{e}");
        }
    }
}
