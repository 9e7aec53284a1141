//! Foot–ground contact: spheres against the floor y = 0, Hunt–Crossley normal force
//! f = (4/3)·E·√R·x^{3/2}·(1 + 1.5·c·ẋ) and Simbody's regularized Coulomb–Stribeck friction
//! μ(v) = min(v/vt, 1)·(μd + 2(μs − μd)/(1 + (v/vt)²)) + μv·v.

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactParams {
    pub stiffness: f64,
    pub dissipation: f64,
    pub static_friction: f64,
    pub dynamic_friction: f64,
    pub viscous_friction: f64,
    pub transition_velocity: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams {
            stiffness: 1e7,
            dissipation: 1.0,
            static_friction: 0.9,
            dynamic_friction: 0.8,
            viscous_friction: 0.6,
            transition_velocity: 0.1,
        }
    }
}

/// Ground force (fx, fy) on a sphere of radius `r` whose centre is at height `y` with velocity
/// (vx, vy) at its lowest point.
pub fn sphere_force(p: &ContactParams, r: f64, y: f64, vx: f64, vy: f64) -> [f64; 2] {
    let x = r - y;
    if x <= 0.0 {
        return [0.0, 0.0];
    }
    let k = 4.0 / 3.0 * p.stiffness * r.sqrt();
    let fn_ = (k * x.powf(1.5) * (1.0 + 1.5 * p.dissipation * (-vy))).max(0.0);
    let v = vx.abs();
    let slip = v / p.transition_velocity;
    let mu = slip.min(1.0)
        * (p.dynamic_friction + 2.0 * (p.static_friction - p.dynamic_friction) / (1.0 + slip * slip))
        + p.viscous_friction * v;
    let ft = if v > 0.0 { -fn_ * mu * vx.signum() } else { 0.0 };
    [ft, fn_]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_force_follows_hertz_and_friction_opposes_sliding() {
        let p = ContactParams::default();
        let f = sphere_force(&p, 0.02, 0.019, 0.0, 0.0);
        assert!((f[1] - 4.0 / 3.0 * 1e7 * 0.02f64.sqrt() * 1e-3f64.powf(1.5)).abs() < 1e-9);
        assert_eq!(f[0], 0.0);
        assert!(sphere_force(&p, 0.02, 0.019, 0.5, 0.0)[0] < 0.0);
        assert_eq!(sphere_force(&p, 0.02, 0.021, 0.5, 0.0), [0.0, 0.0]);
    }
}
