//! Planar kinematics of the 7-segment body: poses, point positions and point Jacobians.
//!
//! Coordinates (OpenSim names and signs): `q = [pelvis_tilt, pelvis_tx, pelvis_ty, hip_r, knee_r,
//! ankle_r, hip_l, knee_l, ankle_l]`; knee flexion + is a rotation about −z. Every rotation is
//! about z, so a point keeps its z: muscle paths are 3-D polylines whose points move in x, y.

use crate::data::{ModelData, SegmentData};

pub const NQ: usize = 9;
pub const TILT: usize = 0;
pub const TX: usize = 1;
pub const TY: usize = 2;
/// Index of the hip coordinate of a side (0 = right, 1 = left); knee = +1, ankle = +2.
pub const fn hip(side: usize) -> usize {
    3 + 3 * side
}

/// The segments: 0 = pelvis (HAT), then thigh, shank, foot of the right and of the left leg.
pub const NSEG: usize = 7;
pub const PELVIS: usize = 0;
pub const fn thigh(side: usize) -> usize {
    1 + 3 * side
}
pub const fn shank(side: usize) -> usize {
    2 + 3 * side
}
pub const fn foot(side: usize) -> usize {
    3 + 3 * side
}

/// Side of a segment (pelvis: none).
pub fn side_of(seg: usize) -> Option<usize> {
    (seg > 0).then(|| (seg - 1) / 3)
}

/// Joint offsets, per side (left = right with z mirrored).
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub hip_in_pelvis: [[f64; 3]; 2],
    pub knee_in_femur: [[f64; 3]; 2],
    pub knee_in_tibia: [[f64; 3]; 2],
    pub ankle_in_tibia: [[f64; 3]; 2],
    /// Frame z of each segment in ground (constant: all rotations are about z).
    pub segment_z: [f64; NSEG],
}

fn mirror(v: [f64; 3], side: usize) -> [f64; 3] {
    if side == 0 {
        v
    } else {
        [v[0], v[1], -v[2]]
    }
}

/// A 2-D rotation by `a` applied to (x, y).
#[inline]
pub fn rotate(a: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// Poses of all segments for one q.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub origin: [[f64; 2]; NSEG],
    pub angle: [f64; NSEG],
    /// (sin, cos) of each angle: computed once, used for every point
    pub sin_cos: [(f64, f64); NSEG],
    /// Hip, knee, ankle centres in ground, per side.
    pub joints: [[[f64; 2]; 3]; 2],
}

impl Geometry {
    pub fn new(d: &ModelData) -> Geometry {
        let per_side = |v: [f64; 3]| [mirror(v, 0), mirror(v, 1)];
        let hip = per_side(d.hip_in_pelvis);
        let kf = per_side(d.knee_in_femur);
        let kt = per_side(d.knee_in_tibia);
        let at = per_side(d.ankle_in_tibia);
        let mut z = [0.0; NSEG];
        for s in 0..2 {
            z[thigh(s)] = hip[s][2];
            z[shank(s)] = z[thigh(s)] + kf[s][2] - kt[s][2];
            z[foot(s)] = z[shank(s)] + at[s][2];
        }
        Geometry {
            hip_in_pelvis: hip,
            knee_in_femur: kf,
            knee_in_tibia: kt,
            ankle_in_tibia: at,
            segment_z: z,
        }
    }

    pub fn pose(&self, q: &[f64; NQ]) -> Pose {
        let mut origin = [[0.0; 2]; NSEG];
        let mut angle = [0.0; NSEG];
        let mut joints = [[[0.0; 2]; 3]; 2];
        origin[PELVIS] = [q[TX], q[TY]];
        angle[PELVIS] = q[TILT];
        let add = |a: [f64; 2], b: [f64; 2]| [a[0] + b[0], a[1] + b[1]];
        let xy = |v: [f64; 3]| [v[0], v[1]];
        for s in 0..2 {
            let h = hip(s);
            let hip_c = add(origin[PELVIS], rotate(angle[PELVIS], xy(self.hip_in_pelvis[s])));
            angle[thigh(s)] = angle[PELVIS] + q[h];
            origin[thigh(s)] = hip_c;
            let knee_c = add(hip_c, rotate(angle[thigh(s)], xy(self.knee_in_femur[s])));
            angle[shank(s)] = angle[thigh(s)] - q[h + 1];
            let kt = rotate(angle[shank(s)], xy(self.knee_in_tibia[s]));
            origin[shank(s)] = [knee_c[0] - kt[0], knee_c[1] - kt[1]];
            let ankle_c = add(origin[shank(s)], rotate(angle[shank(s)], xy(self.ankle_in_tibia[s])));
            angle[foot(s)] = angle[shank(s)] + q[h + 2];
            origin[foot(s)] = ankle_c;
            joints[s] = [hip_c, knee_c, ankle_c];
        }
        Pose {
            origin,
            angle,
            sin_cos: angle.map(f64::sin_cos),
            joints,
        }
    }
}

impl Pose {
    /// Ground (x, y) of a point given in a segment's frame.
    #[inline]
    pub fn point(&self, seg: usize, local: [f64; 2]) -> [f64; 2] {
        let r = self.rotate(seg, local);
        [self.origin[seg][0] + r[0], self.origin[seg][1] + r[1]]
    }

    /// A vector in a segment's frame, in ground axes.
    #[inline]
    pub fn rotate(&self, seg: usize, v: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.sin_cos[seg];
        [c * v[0] - s * v[1], s * v[0] + c * v[1]]
    }

    /// A ground vector in a segment's axes.
    #[inline]
    pub fn unrotate(&self, seg: usize, v: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.sin_cos[seg];
        [c * v[0] + s * v[1], -s * v[0] + c * v[1]]
    }

    /// The rotations that move a segment, along its chain: (coordinate, sign of the rotation
    /// about z per unit coordinate, centre in ground) for the pelvis tilt, then the hip, knee
    /// (−1: flexion turns the shank about −z) and ankle as far as the segment; `n` of them.
    #[inline]
    fn rotations(&self, seg: usize) -> ([(usize, f64, [f64; 2]); 4], usize) {
        let mut r = [(TILT, 1.0, self.origin[PELVIS]); 4];
        let Some(s) = side_of(seg) else {
            return (r, 1);
        };
        let h = hip(s);
        let level = seg - thigh(s); // 0 thigh, 1 shank, 2 foot
        r[1] = (h, 1.0, self.joints[s][0]);
        r[2] = (h + 1, -1.0, self.joints[s][1]);
        r[3] = (h + 2, 1.0, self.joints[s][2]);
        (r, 2 + level)
    }

    /// Add J(p)ᵀ·f to `gen`: the generalized force of a force `f` at the point `p` fixed to `seg`
    /// (what [`Pose::jacobian`] gives, without building the matrix).
    #[inline]
    pub fn add_point_force(&self, seg: usize, p: [f64; 2], f: [f64; 2], gen: &mut [f64; NQ]) {
        gen[TX] += f[0];
        gen[TY] += f[1];
        // a unit rotation about c moves p by ẑ × (p − c): its work is (p − c) × f
        let (rotations, n) = self.rotations(seg);
        for &(i, sign, c) in &rotations[..n] {
            gen[i] += sign * ((p[0] - c[0]) * f[1] - (p[1] - c[1]) * f[0]);
        }
    }

    /// ∂θ/∂q of a segment's angle (the signs of [`Pose::rotations`]).
    pub fn angular_jacobian(&self, seg: usize) -> [f64; NQ] {
        let mut w = [0.0; NQ];
        let (rotations, n) = self.rotations(seg);
        for &(i, sign, _) in &rotations[..n] {
            w[i] = sign;
        }
        w
    }

    /// The mass matrix M(q) = Σ m·J_cᵀJ_c + I·ωᵀω over the segments (mass, centre of mass in
    /// the segment frame, inertia about it), in the order of the kinematics.
    pub fn mass_matrix(&self, segments: &[SegmentData; NSEG]) -> [[f64; NQ]; NQ] {
        let mut m = [[0.0; NQ]; NQ];
        for (seg, s) in segments.iter().enumerate() {
            let j = self.jacobian(seg, self.point(seg, [s.com[0], s.com[1]]));
            let w = self.angular_jacobian(seg);
            for (a, row) in m.iter_mut().enumerate() {
                for (b, x) in row.iter_mut().enumerate() {
                    *x += s.mass * (j[a][0] * j[b][0] + j[a][1] * j[b][1]) + s.izz * w[a] * w[b];
                }
            }
        }
        m
    }

    /// ∂p/∂q of a point fixed to `seg` at ground position `p`: column j is ∂(x, y)/∂q_j.
    pub fn jacobian(&self, seg: usize, p: [f64; 2]) -> [[f64; 2]; NQ] {
        let mut j = [[0.0; 2]; NQ];
        j[TX] = [1.0, 0.0];
        j[TY] = [0.0, 1.0];
        // rotation by `sign` about centre c moves p by sign·ẑ × (p − c)
        let (rotations, n) = self.rotations(seg);
        for &(i, sign, c) in &rotations[..n] {
            j[i] = [-sign * (p[1] - c[1]), sign * (p[0] - c[0])];
        }
        j
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_forces_are_the_jacobian_transposed() {
        let g = Geometry::new(&ModelData::load());
        let q = [0.1, 0.3, 0.95, 0.4, 0.7, -0.2, -0.3, 0.2, 0.15];
        let pose = g.pose(&q);
        for seg in 0..NSEG {
            let p = pose.point(seg, [0.02, -0.1]);
            let f = [3.0, -7.0];
            let mut gen = [0.0; NQ];
            pose.add_point_force(seg, p, f, &mut gen);
            let j = pose.jacobian(seg, p);
            for k in 0..NQ {
                assert!((gen[k] - (j[k][0] * f[0] + j[k][1] * f[1])).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn jacobians_match_finite_differences() {
        let d = ModelData::load();
        let g = Geometry::new(&d);
        let q = [0.1, 0.3, 0.95, 0.4, 0.7, -0.2, -0.3, 0.2, 0.15];
        for seg in 0..NSEG {
            let local = [0.03, -0.12];
            let pose = g.pose(&q);
            let p = pose.point(seg, local);
            let jac = pose.jacobian(seg, p);
            for k in 0..NQ {
                let e = 1e-6;
                let (mut qp, mut qm) = (q, q);
                qp[k] += e;
                qm[k] -= e;
                let (a, b) = (g.pose(&qp).point(seg, local), g.pose(&qm).point(seg, local));
                for c in 0..2 {
                    let fd = (a[c] - b[c]) / (2.0 * e);
                    assert!(
                        (jac[k][c] - fd).abs() < 1e-8,
                        "segment {seg}, q{k}: {} vs {fd}",
                        jac[k][c]
                    );
                }
            }
        }
    }
}
