//! Hill-type muscle–tendon units with De Groote 2016 curves: rigid tendon (fiber length follows
//! the path) or compliant tendon (normalized fiber length l̃ is a state; its rate comes from the
//! damped force equilibrium a·fL·fV(ṽ) + β·ṽ = F_T/(Fmax·cos α) − fPE, solved for ṽ).
//! Pennation keeps the fiber thickness h = l_opt·sin α0 constant.

use crate::curves::*;
use crate::data::MuscleData;

/// v_max in optimal fiber lengths per second.
pub const MAX_CONTRACTION_VELOCITY: f64 = 10.0;
pub const MIN_ACTIVATION: f64 = 0.01;
pub const TAU_ACTIVATION: f64 = 0.01;
pub const TAU_DEACTIVATION: f64 = 0.04;

#[derive(Debug, Clone, PartialEq)]
pub struct Muscle {
    pub name: String,
    pub max_force: f64,
    pub optimal_length: f64,
    pub slack_length: f64,
    pub thickness: f64,
    pub damping: f64,
    pub rigid: bool,
    pub passive_curve: PassiveForceLength,
    /// Scale of the passive fiber force (1 = Rajagopal's muscles with De Groote's curve).
    pub passive_scale: f64,
}

/// A muscle's state of the moment.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MuscleState {
    /// Tendon force (N).
    pub force: f64,
    /// Fiber length (m).
    pub fiber_length: f64,
    /// Fiber velocity (l_opt/s, + = lengthening).
    pub fiber_velocity: f64,
    /// The active force–length multiplier fL and the passive multiplier fP at the fiber's
    /// length (kept for the metabolic rates, which need them again)
    pub force_length: f64,
    pub passive: f64,
}

/// See [`Muscle::equilibrium_terms`].
#[derive(Debug, Clone, Copy)]
struct Equilibrium {
    /// fiber length (m)
    lf: f64,
    /// cosine of the pennation angle
    cos: f64,
    /// normalized tendon force
    ft: f64,
    /// what the active fiber and its damping must carry: ft/cos α − fP
    target: f64,
    /// a·fL
    fl: f64,
    /// fL and fP
    force_length: f64,
    passive: f64,
}

impl Muscle {
    pub fn new(d: &MuscleData, all_rigid: bool) -> Muscle {
        Muscle {
            name: d.name.clone(),
            max_force: d.max_force,
            optimal_length: d.optimal_fiber_length,
            slack_length: d.tendon_slack_length,
            thickness: d.optimal_fiber_length * d.pennation.sin(),
            damping: d.damping,
            rigid: d.rigid_tendon || all_rigid,
            passive_curve: PassiveForceLength::new(d.passive_strain),
            passive_scale: 1.0,
        }
    }

    /// The passive fiber force multiplier at normalized length `l`.
    fn passive(&self, l: f64) -> f64 {
        self.passive_scale * self.passive_curve.at(l)
    }

    fn cos_pennation(&self, fiber_length: f64) -> f64 {
        let r = (self.thickness / fiber_length).min(0.999_999);
        (1.0 - r * r).sqrt()
    }

    /// Fiber force multiplier (force along the fiber / Fmax) at normalized length and velocity.
    pub fn fiber_multiplier(&self, a: f64, l: f64, v: f64) -> f64 {
        self.fiber_terms(a, l, v).0
    }

    /// [`Muscle::fiber_multiplier`] a·fL·fV + fP + β·ṽ, with its fL and fP.
    fn fiber_terms(&self, a: f64, l: f64, v: f64) -> (f64, f64, f64) {
        let (force_length, passive) = (active_force_length(l), self.passive(l));
        (self.fiber_force(a, force_length, passive, v), force_length, passive)
    }

    /// a·fL·fV(ṽ) + fP + β·ṽ from fL and fP.
    fn fiber_force(&self, a: f64, force_length: f64, passive: f64, v: f64) -> f64 {
        a * force_length * force_velocity(v.clamp(-1.0, 1.0)) + passive + self.damping * v
    }

    /// What the metabolic rates need of this muscle in `state` at activation `a` and
    /// `excitation`: the fiber's active and passive forces and its force-length multiplier (no
    /// force at all when the muscles are off).
    pub fn metabolic_instant(
        &self,
        excitation: f64,
        a: f64,
        state: &MuscleState,
        forces_on: bool,
    ) -> crate::metabolics::Instant {
        let l = state.fiber_length / self.optimal_length;
        let fl = state.force_length;
        let on = if forces_on { 1.0 } else { 0.0 };
        crate::metabolics::Instant {
            excitation,
            activation: a,
            normalized_length: l,
            velocity: state.fiber_velocity * self.optimal_length,
            active_force: on
                * self.max_force
                * a
                * fl
                * force_velocity((state.fiber_velocity / MAX_CONTRACTION_VELOCITY).clamp(-1.0, 1.0)),
            passive_force: on * self.max_force * state.passive,
            force_length: fl,
        }
    }

    /// Rigid tendon: state from the MTU length and lengthening speed.
    pub fn rigid_state(&self, a: f64, mtu_length: f64, mtu_speed: f64) -> MuscleState {
        self.rigid_state_with(a, mtu_length, mtu_speed, None)
    }

    /// [`Muscle::rigid_state`] at another MTU speed than `like`'s at the same length and
    /// activation: its force-length and passive multipliers are reused (the linearization's
    /// force-velocity slope needs a second state).
    pub fn rigid_state_at_speed(&self, a: f64, mtu_length: f64, mtu_speed: f64, like: &MuscleState) -> MuscleState {
        self.rigid_state_with(a, mtu_length, mtu_speed, Some((like.force_length, like.passive)))
    }

    fn rigid_state_with(&self, a: f64, mtu_length: f64, mtu_speed: f64, curves: Option<(f64, f64)>) -> MuscleState {
        let x = (mtu_length - self.slack_length).max(1e-4 * self.optimal_length);
        let lf = (x * x + self.thickness * self.thickness).sqrt();
        let v = x * mtu_speed / lf / self.optimal_length; // l_opt/s
        let cos = x / lf;
        let (l, vn) = (lf / self.optimal_length, v / MAX_CONTRACTION_VELOCITY);
        let (f, force_length, passive) = match curves {
            Some((force_length, passive)) => (self.fiber_force(a, force_length, passive, vn), force_length, passive),
            None => self.fiber_terms(a, l, vn),
        };
        MuscleState {
            force: (self.max_force * f * cos).max(0.0),
            fiber_length: lf,
            fiber_velocity: v,
            force_length,
            passive,
        }
    }

    /// Compliant tendon: force and fiber velocity for the state l̃ (normalized fiber length).
    pub fn compliant_state(&self, a: f64, mtu_length: f64, norm_fiber_length: f64) -> MuscleState {
        self.compliant_state_of(self.equilibrium_terms(a, mtu_length, norm_fiber_length))
    }

    /// [`Muscle::compliant_state`] and the slopes of its fiber velocity (`compliant_slopes`) at
    /// the same point, the force balance's terms computed once (the linearly implicit step asks
    /// for both).
    pub fn compliant_state_and_slopes(
        &self,
        a: f64,
        mtu_length: f64,
        norm_fiber_length: f64,
    ) -> (MuscleState, (f64, f64)) {
        let here = self.equilibrium_terms(a, mtu_length, norm_fiber_length);
        let state = self.compliant_state_of(here);
        let slopes = self.compliant_slopes(here, a, mtu_length, norm_fiber_length, state.fiber_velocity);
        (state, slopes)
    }

    fn compliant_state_of(&self, terms: Equilibrium) -> MuscleState {
        let Equilibrium {
            lf,
            ft,
            target,
            fl,
            force_length,
            passive,
            ..
        } = terms;
        // g(ṽ) = fl·fV(ṽ) + β·ṽ − target is increasing: bracketed Newton on [−1, 1]
        let g = |fv: f64, v: f64| fl * fv + self.damping * v - target;
        let v = if g(force_velocity(-1.0), -1.0) >= 0.0 {
            -1.0
        } else if g(force_velocity(1.0), 1.0) <= 0.0 {
            1.0
        } else {
            // start from the undamped solution fV⁻¹(target/fl): Newton then needs 2–3 steps
            let undamped = force_velocity_inverse(target / fl);
            let start = if undamped.is_finite() {
                undamped.clamp(-0.999, 0.999)
            } else {
                0.0
            };
            let (mut lo, mut hi, mut v) = (-1.0, 1.0, start);
            for _ in 0..60 {
                let (fv, slope) = force_velocity_and_slope(v);
                let gv = g(fv, v);
                if gv.abs() < 1e-13 {
                    break;
                }
                if gv > 0.0 {
                    hi = v;
                } else {
                    lo = v;
                }
                let next = v - gv / (fl * slope + self.damping);
                v = if next > lo && next < hi { next } else { 0.5 * (lo + hi) };
            }
            v
        };
        MuscleState {
            force: self.max_force * ft,
            fiber_length: lf,
            fiber_velocity: v * MAX_CONTRACTION_VELOCITY,
            force_length,
            passive,
        }
    }

    /// The terms of the compliant muscle's force balance fl·fV(ṽ) + β·ṽ = target at a
    /// normalized fiber length.
    fn equilibrium_terms(&self, a: f64, mtu_length: f64, norm_fiber_length: f64) -> Equilibrium {
        let lf = (norm_fiber_length * self.optimal_length).max(self.thickness * 1.001);
        let l = lf / self.optimal_length;
        let cos = self.cos_pennation(lf);
        let ft = tendon_force_length((mtu_length - lf * cos) / self.slack_length);
        let (force_length, passive) = (active_force_length(l), self.passive(l));
        Equilibrium {
            lf,
            cos,
            ft,
            target: ft / cos - passive,
            fl: a * force_length,
            force_length,
            passive,
        }
    }

    /// Slopes of a compliant muscle's fiber velocity (l_opt/s, as [`Muscle::compliant_state`]
    /// gives it) in its normalized fiber length and in the MTU length (m), by the implicit
    /// function theorem on the force balance r(ṽ, l̃, L) = fl·fV(ṽ) + β·ṽ − target = 0:
    /// ∂ṽ/∂x = −(∂r/∂x)/(∂r/∂ṽ), ∂r/∂ṽ analytic, ∂r/∂x by forward differences of the balance's
    /// terms in the fiber length and analytically in the MTU length (no second velocity solve).
    /// Zero where the velocity is saturated at ±1.
    /// `here` are the balance's terms at the point, as [`Muscle::compliant_state_and_slopes`]
    /// computed them for the state.
    fn compliant_slopes(
        &self,
        here: Equilibrium,
        a: f64,
        mtu_length: f64,
        norm_fiber_length: f64,
        fiber_velocity: f64,
    ) -> (f64, f64) {
        let v = fiber_velocity / MAX_CONTRACTION_VELOCITY;
        if v.abs() >= 1.0 {
            return (0.0, 0.0);
        }
        let fv = force_velocity(v);
        let r = |e: Equilibrium| e.fl * fv + self.damping * v - e.target;
        let dl = 1e-7;
        let r_l = (r(self.equilibrium_terms(a, mtu_length, norm_fiber_length + dl)) - r(here)) / dl;
        // only the tendon term depends on the MTU length: ∂f̃T/∂l̃T = kT·(f̃T + 0.25) where it
        // is not clamped at 0, and ∂l̃T/∂L = 1/l_s
        let r_mtu = if here.ft > 0.0 {
            -tendon_force_length_slope(here.ft) / (self.slack_length * here.cos)
        } else {
            0.0
        };
        let r_v = here.fl * force_velocity_slope(v) + self.damping;
        (
            -MAX_CONTRACTION_VELOCITY * r_l / r_v,
            -MAX_CONTRACTION_VELOCITY * r_mtu / r_v,
        )
    }

    /// Normalized fiber length in static equilibrium (ṽ = 0) at this MTU length and activation.
    pub fn equilibrium_fiber_length(&self, a: f64, mtu_length: f64) -> f64 {
        let h = |l: f64| {
            let lf = l * self.optimal_length;
            let cos = self.cos_pennation(lf);
            let ft = tendon_force_length((mtu_length - lf * cos) / self.slack_length);
            ft - self.fiber_multiplier(a, l, 0.0) * cos
        };
        // tendon force falls and fiber force rises with l near the solution: first sign change
        let (mut lo, mut hi) = (0.3, 0.3);
        let mut found = false;
        while hi < 2.0 {
            let next = hi + 0.01;
            if h(hi) > 0.0 && h(next) <= 0.0 {
                (lo, hi) = (hi, next);
                found = true;
                break;
            }
            hi = next;
        }
        if !found {
            // slack tendon: the fiber takes the whole length
            let x = (mtu_length - self.slack_length).max(1e-4);
            return (x * x + self.thickness * self.thickness).sqrt() / self.optimal_length;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if h(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// ȧ for excitation e (clamped to [0, 1]) and activation a.
pub fn activation_derivative(excitation: f64, a: f64) -> f64 {
    activation_rate(excitation.clamp(0.0, 1.0), a, TAU_ACTIVATION, TAU_DEACTIVATION)
}

/// [`activation_derivative`] and its slope ∂ȧ/∂a.
pub fn activation_derivative_and_slope(excitation: f64, a: f64) -> (f64, f64) {
    activation_rate_and_slope(excitation.clamp(0.0, 1.0), a, TAU_ACTIVATION, TAU_DEACTIVATION)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::ModelData;

    #[test]
    fn isometric_active_fiber_force_at_optimal_length_is_fmax() {
        let d = ModelData::load();
        for m in d.muscles.iter().map(|m| Muscle::new(m, false)) {
            let active = m.max_force * (m.fiber_multiplier(1.0, 1.0, 0.0) - m.passive_curve.at(1.0));
            assert!((active / m.max_force - 1.0).abs() < 0.01, "{}: {active}", m.name);
        }
    }

    #[test]
    fn a_rigid_state_at_another_speed_is_the_one_computed_afresh() {
        let d = ModelData::load();
        for m in d.muscles.iter().map(|m| Muscle::new(m, true)) {
            let length = m.slack_length + m.optimal_length * 1.05;
            let like = m.rigid_state(0.4, length, -0.2);
            for speed in [-0.5, 0.0, 0.3] {
                assert_eq!(
                    m.rigid_state_at_speed(0.4, length, speed, &like),
                    m.rigid_state(0.4, length, speed)
                );
            }
        }
    }

    #[test]
    fn tendon_force_is_zero_at_slack_and_equilibrium_balances() {
        let d = ModelData::load();
        let m = Muscle::new(d.muscles.iter().find(|m| m.name == "soleus_r").unwrap(), false);
        // fiber at optimal length along the line, tendon exactly slack
        let cos = m.cos_pennation(m.optimal_length);
        let mtu = m.slack_length + m.optimal_length * cos;
        assert_eq!(m.compliant_state(1.0, mtu, 1.0).force, 0.0);
        let l = m.equilibrium_fiber_length(0.5, mtu + 0.01);
        let s = m.compliant_state(0.5, mtu + 0.01, l);
        assert!(s.fiber_velocity.abs() < 1e-6, "{s:?}");
        assert!(s.force > 0.0);
    }

    #[test]
    fn activation_rises_in_10_to_20_ms_and_decays_with_the_deactivation_time() {
        let h = 1e-5;
        let (mut a, mut t) = (MIN_ACTIVATION, 0.0);
        while a < MIN_ACTIVATION + 0.63 * (1.0 - MIN_ACTIVATION) {
            a += h * activation_derivative(1.0, a);
            t += h;
        }
        assert!((0.010..=0.020).contains(&t), "63 % after {t} s");
        // 1 → 0: far from the excitation ȧ = −(0.5 + 1.5a)·a/τd, whose solution reaches
        // a = 0.37 after 2τd·ln((a/(0.5+1.5a)) at 1 / at 0.37) ≈ 0.71·τd
        let rate = activation_derivative(0.0, 0.8);
        let expected = -(0.5 + 1.5 * 0.8) * 0.8 / TAU_DEACTIVATION;
        assert!((rate / expected - 1.0).abs() < 1e-3, "{rate} vs {expected}");
        let (mut a, mut t) = (1.0, 0.0);
        while a > 0.37 {
            a += h * activation_derivative(0.0, a);
            t += h;
        }
        let k = |a: f64| (a / (0.5 + 1.5 * a)).ln();
        let closed = 2.0 * TAU_DEACTIVATION * (k(1.0) - k(0.37));
        assert!(
            (t / closed - 1.0).abs() < 0.05,
            "37 % after {t} s, pure deactivation {closed} s"
        );
    }
}
