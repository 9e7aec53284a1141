//! Muscle curves of De Groote et al. 2016 (with OpenSim's DeGrooteFregly2016Muscle constants)
//! and first-order activation dynamics. Lengths normalized by l_opt (fiber) or the tendon slack
//! length (tendon); velocities by v_max (ṽ ∈ [−1, 1], + = lengthening).

/// Active force–length multiplier: the sum of three Gaussian-like terms.
pub fn active_force_length(l: f64) -> f64 {
    const B: [[f64; 4]; 3] = [
        [
            0.8150671134243542,
            1.055033428970575,
            0.162384573599574,
            0.063303448465465,
        ],
        [
            0.433004984392647,
            0.716775413397760,
            -0.029947116970696,
            0.200356847296188,
        ],
        [0.1, 1.0, 0.353_553_390_593_273_8, 0.0], // 0.5·√0.5
    ];
    B.iter()
        .map(|b| {
            let w = b[2] + b[3] * l;
            b[0] * (-0.5 * (l - b[1]).powi(2) / (w * w)).exp()
        })
        .sum()
}

const D1: f64 = -0.3211346127989808;
const D2: f64 = -8.149;
const D3: f64 = -0.374;
const D4: f64 = 0.8825327733249912;

/// Force–velocity multiplier fV(ṽ); fV(0) = 1, fV(−1) = 0.
pub fn force_velocity(v: f64) -> f64 {
    force_velocity_and_slope(v).0
}

/// d fV / d ṽ.
pub fn force_velocity_slope(v: f64) -> f64 {
    force_velocity_and_slope(v).1
}

/// fV(ṽ) and d fV / d ṽ from one square root (a Newton step on the fiber velocity needs both).
#[inline]
pub fn force_velocity_and_slope(v: f64) -> (f64, f64) {
    let x = D2 * v + D3;
    let root = (x * x + 1.0).sqrt();
    (D1 * (x + root).ln() + D4, D1 * D2 / root)
}

/// The inverse of [`force_velocity`].
pub fn force_velocity_inverse(f: f64) -> f64 {
    (((f - D4) / D1).sinh() - D3) / D2
}

const K_PE: f64 = 4.0;
const MIN_FIBER: f64 = 0.2;

/// Passive force–length multiplier, zero at l̃ = 0.2 and 1 at l̃ = 1 + e0.
pub fn passive_force_length(l: f64, e0: f64) -> f64 {
    PassiveForceLength::new(e0).at(l)
}

/// The passive force–length curve of one strain e0, its two constant exponentials computed
/// once (they were two of a compliant muscle's seven per evaluation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassiveForceLength {
    /// the strain at which the passive force is Fmax
    pub strain: f64,
    offset: f64,
    span: f64,
}

impl PassiveForceLength {
    pub fn new(strain: f64) -> Self {
        let offset = (K_PE * (MIN_FIBER - 1.0) / strain).exp();
        PassiveForceLength {
            strain,
            offset,
            span: K_PE.exp() - offset,
        }
    }

    /// The multiplier at normalized fiber length `l`.
    #[inline]
    pub fn at(&self, l: f64) -> f64 {
        (((K_PE * (l - 1.0) / self.strain).exp() - self.offset) / self.span).max(0.0)
    }
}

const K_T: f64 = 35.0;

/// Tendon force–length multiplier f̃T(l̃T) = 0.2·exp(kT(l̃T − 0.995)) − 0.25, clamped at 0.
pub fn tendon_force_length(l: f64) -> f64 {
    (0.2 * (K_T * (l - 0.995)).exp() - 0.25).max(0.0)
}

/// d f̃T / d l̃T from the tendon force f̃T itself (where f̃T > 0): kT·(f̃T + 0.25).
pub fn tendon_force_length_slope(force: f64) -> f64 {
    K_T * (force + 0.25)
}

/// Activation dynamics (Millard/Thelen with a smooth switch, b = 10):
/// ȧ = [(f+½)/(τa(0.5+1.5a)) + (0.5+1.5a)(½−f)/τd]·(e−a), f = ½·tanh(b(e−a)).
pub fn activation_rate(excitation: f64, a: f64, tau_act: f64, tau_deact: f64) -> f64 {
    activation_rate_and_slope(excitation, a, tau_act, tau_deact).0
}

/// [`activation_rate`] and its slope ∂ȧ/∂a, from one tanh.
pub fn activation_rate_and_slope(excitation: f64, a: f64, tau_act: f64, tau_deact: f64) -> (f64, f64) {
    let d = excitation - a;
    let f = 0.5 * (10.0 * d).tanh();
    let df = -5.0 * (1.0 - 4.0 * f * f); // ∂f/∂a = −½·b·sech²(b·d)
    let k = 0.5 + 1.5 * a;
    let g = (f + 0.5) / (tau_act * k) + k * (0.5 - f) / tau_deact;
    let dg = (df * k - 1.5 * (f + 0.5)) / (tau_act * k * k) + (1.5 * (0.5 - f) - k * df) / tau_deact;
    (g * d, dg * d - g)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_identities() {
        assert!(
            (active_force_length(1.0) - 1.0).abs() < 1e-3,
            "fL(1) = {}",
            active_force_length(1.0)
        );
        assert!((force_velocity(0.0) - 1.0).abs() < 1e-12);
        assert!(force_velocity(-1.0).abs() < 1e-12);
        for i in 0..=200 {
            let v = -1.0 + i as f64 * 0.01;
            assert!((force_velocity_inverse(force_velocity(v)) - v).abs() < 1e-10, "v = {v}");
            let e = 1e-6;
            let fd = (force_velocity(v + e) - force_velocity(v - e)) / (2.0 * e);
            assert!((force_velocity_slope(v) - fd).abs() < 1e-6);
        }
        for (e, a) in [(0.0, 0.3), (1.0, 0.2), (0.5, 0.45), (0.1, 0.9), (0.3, 0.3)] {
            let h = 1e-6;
            let (_, slope) = activation_rate_and_slope(e, a, 0.015, 0.06);
            let fd = (activation_rate(e, a + h, 0.015, 0.06) - activation_rate(e, a - h, 0.015, 0.06)) / (2.0 * h);
            assert!(
                (slope - fd).abs() < 1e-6 * fd.abs().max(1.0),
                "∂ȧ/∂a at e {e}, a {a}: {slope} vs {fd}"
            );
        }
        for l in [1.01, 1.03, 1.05] {
            let h = 1e-7;
            let fd = (tendon_force_length(l + h) - tendon_force_length(l - h)) / (2.0 * h);
            let slope = tendon_force_length_slope(tendon_force_length(l));
            assert!(
                (slope - fd).abs() < 1e-5 * fd.max(1.0),
                "tendon slope at {l}: {slope} vs {fd}"
            );
        }
        assert_eq!(tendon_force_length(1.0), 0.0);
        let at_fmax = 0.995 + (1.25f64 / 0.2).ln() / 35.0; // ≈ 4.7 % strain
        assert!((tendon_force_length(at_fmax) - 1.0).abs() < 1e-12);
        assert_eq!(passive_force_length(0.2, 0.6), 0.0);
        assert!((passive_force_length(1.6, 0.6) - 1.0).abs() < 1e-12);
    }
}
