//! SN layer: sensory neurons with outputs in [0, 1].
//!
//! | neuron | formula |
//! |---|---|
//! | Ia (own group) | σ(α_Ia·(max(0, v) − θ_Ia)), v = fiber velocity of the representative muscle |
//! | GB / GF (per side) | σ(α_G·(F̃/BW − θ_G)), F̃ = first-order low-pass (τ_G) of max(0, F) |
//! | FB (leaning back) | σ(α_T·(p − θ_B)) |
//! | FF (leaning forward) | σ(α_T·(θ_F − p)) |

use crate::params::SensorParams;
use crate::sigmoid;

#[inline]
pub fn ia(s: &SensorParams, theta: f64, fiber_velocity: f64) -> f64 {
    sigmoid(s.ia_alpha * (fiber_velocity.max(0.0) - theta))
}

/// Ground-contact neuron from the filtered normalized load F̃/BW.
#[inline]
pub fn ground(s: &SensorParams, load: f64) -> f64 {
    sigmoid(s.ground_alpha * (load - s.ground_theta))
}

/// Normalized load F/BW of a (non-negative part of a) vertical force.
#[inline]
pub fn load(s: &SensorParams, force: f64) -> f64 {
    force.max(0.0) / s.body_weight
}

/// One exact step of the first-order low-pass with the input held over `h`.
#[inline]
pub fn low_pass(s: &SensorParams, filtered: f64, input: f64, h: f64) -> f64 {
    if s.ground_tau <= 0.0 {
        input
    } else {
        filtered + (1.0 - (-h / s.ground_tau).exp()) * (input - filtered)
    }
}

#[inline]
pub fn lean_back(s: &SensorParams, pitch: f64) -> f64 {
    sigmoid(s.trunk_alpha * (pitch - s.trunk_theta_back))
}

#[inline]
pub fn lean_forward(s: &SensorParams, pitch: f64) -> f64 {
    sigmoid(s.trunk_alpha * (s.trunk_theta_front - pitch))
}
