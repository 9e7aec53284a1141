//! RG layer: one Rowat–Selverston pair (flexor, extensor) with mutual inhibition and Hebbian
//! frequency learning.
//!
//! ```text
//! τm dV/dt = −( V − Af·tanh(σf·V/Af) + q − i )
//! τs dq/dt = −q + σs·V
//! i_X      = −w_inh·σ(k·V_X̄) ± ε·R(t)        k = 8/Af; + for flex, − for ext
//! ```
//! Hebbian learning (Righetti et al. 2006 adaptive frequency, as in Jouaiti et al. 2018): with
//! ω = √((1+σs−σf)/(τm·τs)) the cell's small-signal angular frequency, the cell's
//! phase-plane coordinates x = V, y = V̇/ω and its input sign s_X = ±1,
//! `dω/dt = ε·s_X·R·y/√(x²+y²)`, i.e. `dσs/dt = 2·τm·τs·ω·dω/dt`.
//! (`cpg.md` writes y = V̇; dividing by ω makes the factor the sine of the cell's phase, as in
//! Righetti's oscillator. Measured with ε = 0.5: the free frequency after learning 0.7 Hz is
//! 1.3 % low with y = V̇/ω, 2.2 % low with y = V̇.) 1+σs−σf stays > 0.

use crate::params::RgParams;
use crate::sigmoid;
use serde::{Deserialize, Serialize};

/// State of one flexor/extensor pair; index 0 = flex, 1 = ext.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PairState {
    pub v: [f64; 2],
    pub q: [f64; 2],
    pub sigma_s: [f64; 2],
}

impl PairState {
    pub fn new(v: [f64; 2], q: [f64; 2], sigma_s: f64) -> Self {
        PairState {
            v,
            q,
            sigma_s: [sigma_s; 2],
        }
    }

    fn axpy(&self, a: f64, d: &PairState) -> PairState {
        PairState {
            v: [self.v[0] + a * d.v[0], self.v[1] + a * d.v[1]],
            q: [self.q[0] + a * d.q[0], self.q[1] + a * d.q[1]],
            sigma_s: [self.sigma_s[0] + a * d.sigma_s[0], self.sigma_s[1] + a * d.sigma_s[1]],
        }
    }
}

/// Lowest 1+σs−σf the learning may reach (keeps ω real and positive).
const MIN_STIFFNESS: f64 = 1e-6;

/// Time derivative of a pair under the rhythm input `r`.
#[inline]
pub fn derivative(p: &RgParams, s: &PairState, r: f64) -> PairState {
    let k = 8.0 / p.amplitude;
    let mut d = PairState {
        v: [0.0; 2],
        q: [0.0; 2],
        sigma_s: [0.0; 2],
    };
    for x in 0..2 {
        let sign = if x == 0 { 1.0 } else { -1.0 };
        let v = s.v[x];
        let i = -p.w_inh * sigmoid(k * s.v[1 - x]) + sign * p.epsilon * r;
        let dv = -(v - p.amplitude * (p.sigma_f * v / p.amplitude).tanh() + s.q[x] - i) / p.tau_m;
        d.v[x] = dv;
        d.q[x] = (-s.q[x] + s.sigma_s[x] * v) / p.tau_s;
        if p.epsilon != 0.0 && r != 0.0 {
            let tt = p.tau_m * p.tau_s;
            let omega = ((1.0 + s.sigma_s[x] - p.sigma_f).max(MIN_STIFFNESS) / tt).sqrt();
            let y = dv / omega;
            let norm = (v * v + y * y).sqrt();
            if norm > 1e-12 {
                d.sigma_s[x] = 2.0 * tt * omega * p.epsilon * sign * r * y / norm;
            }
        }
    }
    d
}

/// One classical Runge–Kutta step of size `h` with the rhythm input held at `r`.
#[inline]
pub fn rk4_step(p: &RgParams, s: &PairState, r: f64, h: f64) -> PairState {
    let k1 = derivative(p, s, r);
    let k2 = derivative(p, &s.axpy(0.5 * h, &k1), r);
    let k3 = derivative(p, &s.axpy(0.5 * h, &k2), r);
    let k4 = derivative(p, &s.axpy(h, &k3), r);
    let mut n = *s;
    for x in 0..2 {
        n.v[x] += h / 6.0 * (k1.v[x] + 2.0 * k2.v[x] + 2.0 * k3.v[x] + k4.v[x]);
        n.q[x] += h / 6.0 * (k1.q[x] + 2.0 * k2.q[x] + 2.0 * k3.q[x] + k4.q[x]);
        n.sigma_s[x] += h / 6.0 * (k1.sigma_s[x] + 2.0 * k2.sigma_s[x] + 2.0 * k3.sigma_s[x] + k4.sigma_s[x]);
        if p.epsilon != 0.0 {
            // learning must not cross 1+σs−σf = 0 (ω would be imaginary)
            n.sigma_s[x] = n.sigma_s[x].max(p.sigma_f - 1.0 + MIN_STIFFNESS);
        }
    }
    n
}

/// Advance by `duration` ≥ 0 in steps of `p.step` and a last shorter one, without rhythm input.
pub fn advance(p: &RgParams, s: &PairState, duration: f64) -> PairState {
    let mut s = *s;
    let mut left = duration;
    while left > 1e-15 {
        let h = left.min(p.step);
        s = rk4_step(p, &s, 0.0, h);
        left -= h;
    }
    s
}

/// The pair's limit cycle, found from an antiphase start.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimitCycle {
    /// Period (s), between two upward zero crossings of the flexor potential.
    pub period: f64,
    /// The state at an upward zero crossing of the flexor potential: phase 0.
    pub phase_zero: PairState,
}

/// Settle the pair onto its limit cycle and measure it; `None` when it does not oscillate
/// (damped regime: no zero crossing of V_flex within the search window).
pub fn limit_cycle(p: &RgParams, sigma_s: f64) -> Option<LimitCycle> {
    let mut s = PairState::new([0.5, -0.5], [0.0, 0.0], sigma_s);
    // measured: after 20 s the default cycle's period is settled to 1e-7
    let settle = (8.0 * p.tau_s).max(15.0 / p.frequency).min(300.0);
    s = advance(p, &s, settle);
    // upward zero crossings of V_flex: time and state just before, by linear interpolation
    let h = p.step;
    let max_steps = ((10.0 / p.frequency) / h).ceil() as usize + 10;
    let mut crossings: Vec<(f64, PairState, f64)> = Vec::new();
    let mut t = 0.0;
    for _ in 0..max_steps {
        let n = rk4_step(p, &s, 0.0, h);
        if s.v[0] < 0.0 && n.v[0] >= 0.0 {
            let frac = -s.v[0] / (n.v[0] - s.v[0]);
            crossings.push((t + frac * h, s, frac * h));
            if crossings.len() == 3 {
                break;
            }
        }
        s = n;
        t += h;
    }
    if crossings.len() < 3 {
        return None;
    }
    let period = crossings[2].0 - crossings[1].0;
    let (_, before, dt) = crossings[2];
    let phase_zero = rk4_step(p, &before, 0.0, dt);
    let amplitude_ok = phase_zero.v.iter().all(|v| v.is_finite());
    (amplitude_ok && period > 0.0).then_some(LimitCycle { period, phase_zero })
}

/// The pair's state at `phase` ∈ [0, 1) of its limit cycle.
pub fn state_at_phase(p: &RgParams, cycle: &LimitCycle, phase: f64) -> PairState {
    advance(p, &cycle.phase_zero, phase.rem_euclid(1.0) * cycle.period)
}
