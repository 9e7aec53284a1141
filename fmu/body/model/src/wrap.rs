//! Cylinder wrapping of a path segment (OpenSim's `WrapCylinder`, infinite cylinder).
//!
//! In the cylinder frame (axis = z) the problem is a circle in x, y: the path goes from P to a
//! tangent point T1, along the arc to T2, and on to Q; z varies linearly with the unrolled
//! length (the geodesic on the developed cylinder). A segment wraps when its x-y projection
//! crosses the circle; the side is the shorter one (`all`) or the one whose arc middle lies in
//! the wrap's quadrant (`+x`, `-x`, `+y`, `-y`).

use std::f64::consts::TAU;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Quadrant {
    All,
    /// axis 0 = x, 1 = y; sign ±1
    Half {
        axis: usize,
        sign: f64,
    },
}

impl Quadrant {
    pub fn parse(s: &str) -> Result<Quadrant, String> {
        let (sign, axis) = match s.trim() {
            "all" => return Ok(Quadrant::All),
            "x" | "+x" => (1.0, 0),
            "-x" => (-1.0, 0),
            "y" | "+y" => (1.0, 1),
            "-y" => (-1.0, 1),
            other => return Err(format!("unsupported wrap quadrant {other:?}")),
        };
        Ok(Quadrant::Half { axis, sign })
    }
}

/// The wrapped path in the cylinder frame: tangent points and the length between P and Q.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrapped {
    pub t1: [f64; 3],
    pub t2: [f64; 3],
    pub length: f64,
}

/// Wrap the segment P→Q (cylinder frame) around the cylinder of radius `r`; `None` if the path
/// does not touch it (or an end point lies inside).
// (x² + y²).sqrt() rather than hypot: glibc's careful hypot was 8 % of a body step, and these
// magnitudes (centimetres) cannot overflow
pub fn wrap(p: [f64; 3], q: [f64; 3], r: f64, quadrant: Quadrant) -> Option<Wrapped> {
    let dp = (p[0] * p[0] + p[1] * p[1]).sqrt();
    let dq = (q[0] * q[0] + q[1] * q[1]).sqrt();
    if dp <= r || dq <= r {
        return None;
    }
    // does the x-y segment cross the circle?
    let d = [q[0] - p[0], q[1] - p[1]];
    let dd = d[0] * d[0] + d[1] * d[1];
    let t = if dd > 0.0 {
        (-(p[0] * d[0] + p[1] * d[1]) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let closest = [p[0] + t * d[0], p[1] + t * d[1]];
    if closest[0] * closest[0] + closest[1] * closest[1] >= r * r {
        return None;
    }
    let phi_p = p[1].atan2(p[0]);
    let phi_q = q[1].atan2(q[0]);
    let (bp, bq) = ((r / dp).acos(), (r / dq).acos());
    let (lp, lq) = ((dp * dp - r * r).sqrt(), (dq * dq - r * r).sqrt());
    // counter-clockwise (dir = +1) and clockwise (dir = −1) ways around
    let candidate = |dir: f64| {
        let a1 = phi_p + dir * bp;
        let a2 = phi_q - dir * bq;
        let arc = (dir * (a2 - a1)).rem_euclid(TAU);
        let mid = a1 + dir * arc / 2.0;
        (a1, a2, arc, mid)
    };
    let ccw = candidate(1.0);
    let cw = candidate(-1.0);
    let planar = |c: &(f64, f64, f64, f64)| lp + r * c.2 + lq;
    let chosen = match quadrant {
        Quadrant::All => {
            if planar(&ccw) <= planar(&cw) {
                ccw
            } else {
                cw
            }
        }
        Quadrant::Half { axis, sign } => {
            let depth = |c: &(f64, f64, f64, f64)| sign * if axis == 0 { c.3.cos() } else { c.3.sin() };
            if depth(&ccw) >= depth(&cw) {
                ccw
            } else {
                cw
            }
        }
    };
    let s = planar(&chosen);
    let dz = q[2] - p[2];
    let z1 = p[2] + dz * lp / s;
    let z2 = p[2] + dz * (lp + r * chosen.2) / s;
    Some(Wrapped {
        t1: [r * chosen.0.cos(), r * chosen.0.sin(), z1],
        t2: [r * chosen.1.cos(), r * chosen.1.sin(), z2],
        length: (s * s + dz * dz).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_wrap_around_a_unit_circle() {
        // P and Q far on either side of the circle, path blocked: the wrap goes over the top
        let w = wrap(
            [-2.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            1.0,
            Quadrant::Half { axis: 1, sign: 1.0 },
        )
        .unwrap();
        let l = 3f64.sqrt();
        let arc = std::f64::consts::PI - 2.0 * (0.5f64).acos();
        assert!((w.length - (2.0 * l + arc)).abs() < 1e-12);
        assert!(w.t1[1] > 0.0 && w.t2[1] > 0.0);
        let under = wrap(
            [-2.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            1.0,
            Quadrant::Half { axis: 1, sign: -1.0 },
        )
        .unwrap();
        assert!(under.t1[1] < 0.0);
    }

    #[test]
    fn clear_segments_do_not_wrap_and_z_is_a_helix() {
        assert!(wrap([-2.0, 1.5, 0.0], [2.0, 1.5, 0.0], 1.0, Quadrant::All).is_none());
        let w = wrap([-2.0, 0.1, 0.0], [2.0, 0.1, 1.0], 1.0, Quadrant::All).unwrap();
        let flat = wrap([-2.0, 0.1, 0.0], [2.0, 0.1, 0.0], 1.0, Quadrant::All).unwrap();
        assert!((w.length - (flat.length.powi(2) + 1.0).sqrt()).abs() < 1e-12);
        assert!(w.t1[2] > 0.0 && w.t2[2] > w.t1[2] && w.t2[2] < 1.0);
    }
}
