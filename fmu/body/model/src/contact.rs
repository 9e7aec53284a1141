//! Foot–ground contact: spheres against the floor y = 0, Hunt–Crossley normal force
//! f = (4/3)·E·√R·x^{3/2}·(1 + 1.5·c·ẋ) and one of two friction laws:
//! - **regularized**: Simbody's Coulomb–Stribeck curve
//!   μ(v) = min(v/vt, 1)·(μd + 2(μs − μd)/(1 + (v/vt)²)) + μv·v. It has no true stiction: a
//!   loaded foot under a tangential load creeps at a speed of the order of vt.
//! - **bristle** (default): Dahl's elastic-bristle model (Dahl 1968; the single-state limit of
//!   LuGre, Canudas de Wit et al. 1995) with one deflection state s per sphere:
//!   ṡ = v − |v|·s/δ,  f_t = −N·(μs·s/δ + c_b·e^{−(v/vt)²}·ṡ + μv·v). Under a tangential load
//!   below μs·N the bristle just deflects (|s| < δ) and the sphere sticks: no creep; past it s saturates at δ
//!   and the sphere slides at μs·N. Out of contact s relaxes to 0 with τ = 10 ms, so every
//!   touchdown starts undeflected. δ (a few mm) sets the tangential stiffness μs·N/δ. The
//!   bristle damping c_b fades with the slip speed (vt = `transition_velocity`), as Olsson,
//!   Åström, Canudas de Wit et al. 1998 advise ("Friction models and friction compensation",
//!   Eur J Control 4), so that it stays dissipative: constant, it added c_b·v·N at a sliding
//!   touchdown (1.6·N at 1 m/s with μv, past the Coulomb limit μs·N).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactParams {
    pub stiffness: f64,
    pub dissipation: f64,
    pub static_friction: f64,
    pub dynamic_friction: f64,
    pub viscous_friction: f64,
    pub transition_velocity: f64,
    pub friction: FrictionModel,
}

/// The tangential law (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionModel {
    Regularized,
    /// `length` δ (m): deflection at which the bristle saturates; `damping` c_b (s/m).
    Bristle {
        length: f64,
        damping: f64,
    },
}

impl FrictionModel {
    /// The law a `contact.friction_model` value chooses (the contract's `FrictionModel`
    /// enumeration: 0 = the regularized Stribeck curve, 1 = the bristle).
    pub fn of_contract(model: i64, length: f64, damping: f64) -> FrictionModel {
        match model {
            0 => FrictionModel::Regularized,
            _ => FrictionModel::Bristle { length, damping },
        }
    }
}

/// Relaxation time (s) of a bristle out of contact.
pub const BRISTLE_RELAXATION: f64 = 0.01;

impl Default for ContactParams {
    fn default() -> Self {
        use crate::contract as c;
        ContactParams {
            stiffness: c::CONTACT_STIFFNESS,
            dissipation: c::CONTACT_DISSIPATION,
            static_friction: c::CONTACT_MU_STATIC,
            dynamic_friction: c::CONTACT_MU_DYNAMIC,
            viscous_friction: c::CONTACT_MU_VISCOUS,
            transition_velocity: c::CONTACT_TRANSITION_VELOCITY,
            friction: FrictionModel::of_contract(
                c::CONTACT_FRICTION_MODEL,
                c::CONTACT_BRISTLE_LENGTH,
                c::CONTACT_BRISTLE_DAMPING,
            ),
        }
    }
}

/// Hunt–Crossley normal force on a sphere of radius `r` whose centre is at height `y`, moving
/// down at −vy.
fn normal_force(p: &ContactParams, r: f64, y: f64, vy: f64) -> f64 {
    let x = r - y;
    if x <= 0.0 {
        return 0.0;
    }
    let k = 4.0 / 3.0 * p.stiffness * r.sqrt();
    (k * x.powf(1.5) * (1.0 + 1.5 * p.dissipation * (-vy))).max(0.0)
}

/// Ground force (fx, fy) on a sphere and the rate of its bristle deflection `s` (0 for the
/// regularized law), for a sphere of radius `r` whose centre is at height `y` with velocity
/// (vx, vy) at its lowest point.
pub fn sphere_contact(p: &ContactParams, r: f64, y: f64, vx: f64, vy: f64, s: f64) -> ([f64; 2], f64) {
    match p.friction {
        FrictionModel::Regularized => (sphere_force(p, r, y, vx, vy), 0.0),
        FrictionModel::Bristle { length, damping } => {
            let fn_ = normal_force(p, r, y, vy);
            if fn_ <= 0.0 {
                return ([0.0, 0.0], -s / BRISTLE_RELAXATION);
            }
            let sdot = vx - vx.abs() * s / length;
            // the damping acts on the pre-sliding oscillation and fades once sliding (module docs)
            let damping = damping * (-(vx / p.transition_velocity).powi(2)).exp();
            let ft = -fn_ * (p.static_friction * s / length + damping * sdot + p.viscous_friction * vx);
            ([ft, fn_], sdot)
        }
    }
}

/// Ground force (fx, fy) with the regularized law on a sphere of radius `r` whose centre is at
/// height `y` with velocity (vx, vy) at its lowest point.
pub fn sphere_force(p: &ContactParams, r: f64, y: f64, vx: f64, vy: f64) -> [f64; 2] {
    let fn_ = normal_force(p, r, y, vy);
    if fn_ <= 0.0 {
        return [0.0, 0.0];
    }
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
        let p = ContactParams {
            friction: FrictionModel::Regularized,
            ..ContactParams::default()
        };
        let f = sphere_force(&p, 0.02, 0.019, 0.0, 0.0);
        assert!((f[1] - 4.0 / 3.0 * 1e7 * 0.02f64.sqrt() * 1e-3f64.powf(1.5)).abs() < 1e-9);
        assert_eq!(f[0], 0.0);
        assert!(sphere_force(&p, 0.02, 0.019, 0.5, 0.0)[0] < 0.0);
        assert_eq!(sphere_force(&p, 0.02, 0.021, 0.5, 0.0), [0.0, 0.0]);
    }

    /// A bristle under a constant sub-Coulomb load reaches a static equilibrium (zero slip
    /// speed: true stiction), and a driven sphere saturates at μs·N.
    #[test]
    fn bristle_sticks_below_the_friction_limit_and_slides_at_it() {
        let p = ContactParams::default();
        let FrictionModel::Bristle { length, .. } = p.friction else {
            panic!("bristle is the default")
        };
        // 1 kg point on the sphere, pushed sideways by half the friction limit
        let (r, y) = (0.02, 0.0195);
        let fn_ = sphere_contact(&p, r, y, 0.0, 0.0, 0.0).0[1];
        let push = 0.5 * p.static_friction * fn_;
        let (mut x, mut v, mut s) = (0.0, 0.0, 0.0);
        let h = 1e-5;
        let mut x_at_1s = 0.0;
        for i in 0..200_000 {
            let (f, sdot) = sphere_contact(&p, r, y, v, 0.0, s);
            v += h * (push + f[0]);
            x += h * v;
            s += h * sdot;
            if i == 100_000 {
                x_at_1s = x;
            }
        }
        assert!(v.abs() < 1e-6, "still sliding at {v} m/s");
        assert!((s / length - 0.5).abs() < 1e-3, "deflection {s}");
        // pre-sliding displacement of the order of δ, then no creep at all
        assert!(x.abs() < 2.0 * length, "moved {x} m");
        assert!(
            (x - x_at_1s).abs() < 1e-6,
            "crept {} m in the second second",
            x - x_at_1s
        );
        // sliding fast: the bristle saturates and the force is μs·N plus the viscous part
        let (f, _) = sphere_contact(&p, r, y, 1.0, 0.0, length);
        assert!((f[0] + fn_ * (p.static_friction + p.viscous_friction)).abs() < 1e-9 * fn_);
        // touching down while sliding (undeflected bristle): the damping must not push the
        // force past the Coulomb limit (without its fade: (c_b + μv)·N = 1.6·N at 1 m/s)
        for v in [0.05, 0.1, 0.3, 1.0, 3.0] {
            let (f, _) = sphere_contact(&p, r, y, v, 0.0, 0.0);
            let coulomb = fn_ * (p.static_friction + p.viscous_friction * v);
            assert!(
                f[0] < 0.0 && -f[0] <= coulomb,
                "{} N at {v} m/s, limit {coulomb} N",
                -f[0]
            );
        }
        // out of contact the bristle relaxes
        assert_eq!(sphere_contact(&p, r, 0.03, 1.0, 0.0, 0.002), ([0.0, 0.0], -0.2));
    }
}
