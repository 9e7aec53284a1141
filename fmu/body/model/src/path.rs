//! Muscle paths: via points on segments, knee-angle-driven patella points, cylinder wraps; the
//! MTU length L(q) and its gradient ∂L/∂q (the generalized force of a tension T is −T·∂L/∂q).
//!
//! Gradient: by the envelope theorem a wrap's tangent points act as via points fixed to the wrap
//! segment, so ∂L/∂q = Σ over straight parts of ê·(J_b − J_a). Patella points p(θ) in the femur
//! frame (patellofemoral splines of the knee angle θ) add R·∂p/∂θ to the knee column.

use crate::data::{ModelData, MuscleData, WrapData};
use crate::kinematics::{foot, hip, rotate, shank, thigh, Geometry, Pose, NQ, PELVIS};
use crate::spline::Spline;
use crate::wrap::{wrap, Quadrant};
use smallvec::SmallVec;

#[derive(Debug, Clone, PartialEq)]
enum Anchor {
    /// fixed to a segment, in its frame (z relative to the segment frame)
    Fixed { seg: usize, local: [f64; 3] },
    /// on a patella: moves in the femur frame with the knee angle
    Patella { side: usize, local: [f64; 3] },
    /// on the shank or foot of a muscle that crosses the knee, with the Walker knee on: moves in
    /// the shank frame with the knee angle (see [`WalkerKnee`])
    BelowKnee { side: usize, seg: usize, local: [f64; 3] },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Cylinder {
    pub name: String,
    seg: usize,
    /// cylinder origin in the segment frame
    origin: [f64; 3],
    /// columns: cylinder axes in the segment frame
    axes: [[f64; 3]; 3],
    radius: f64,
    quadrant: Quadrant,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MusclePath {
    anchors: Vec<Anchor>,
    /// the side whose knee it crosses, when the Walker knee moves its distal points
    below_knee: Option<usize>,
    /// (cylinder, range of path points 0-based inclusive)
    wraps: Vec<(usize, Option<(usize, usize)>)>,
}

/// Patellofemoral kinematics, shared by all patella points.
#[derive(Debug, Clone, PartialEq)]
pub struct Patella {
    origin_in_femur: [[f64; 3]; 2],
    rotation: Spline,
    tx: Spline,
    ty: Spline,
}

impl Patella {
    /// A patella point in the femur frame (x, y) and its derivative by the knee angle.
    fn in_femur(&self, side: usize, local: [f64; 3], knee: f64) -> ([f64; 2], [f64; 2]) {
        let (r, dr) = self.rotation.eval(knee);
        let (tx, dtx) = self.tx.eval(knee);
        let (ty, dty) = self.ty.eval(knee);
        let o = self.origin_in_femur[side];
        let rl = rotate(r, [local[0], local[1]]);
        let p = [o[0] + tx + rl[0], o[1] + ty + rl[1]];
        // d/dθ of R(r)·l = r'·ẑ × (R·l)
        let dp = [dtx - dr * rl[1], dty + dr * rl[0]];
        (p, dp)
    }
}

/// Row-major 3×3 matrix. The few products the knee map needs are written out here rather than
/// pulling a linear-algebra crate into the force model for them.
type M3 = [[f64; 3]; 3];

fn mul(a: &M3, b: &M3) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}

// The 3-vector products are written element by element: `[0, 1, 2].map(..)` was not inlined
// (core's array map goes through try_map) and cost 3.5 % of a body step.
#[inline]
fn apply(a: &M3, v: [f64; 3]) -> [f64; 3] {
    let row = |i: usize| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
    [row(0), row(1), row(2)]
}

/// aᵀ·v without forming aᵀ.
#[inline]
fn apply_transposed(a: &M3, v: [f64; 3]) -> [f64; 3] {
    let column = |i: usize| a[0][i] * v[0] + a[1][i] * v[1] + a[2][i] * v[2];
    [column(0), column(1), column(2)]
}

fn transpose(a: &M3) -> M3 {
    [0, 1, 2].map(|i| [a[0][i], a[1][i], a[2][i]])
}

fn add3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Rotation by `a` about the coordinate axis `k` (row-major) and its derivative by `a`.
fn axis_rotation(k: usize, a: f64) -> (M3, M3) {
    let (s, c) = a.sin_cos();
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let mut r = [[0.0; 3]; 3];
    let mut d = [[0.0; 3]; 3];
    r[k][k] = 1.0;
    (r[i][i], r[i][j], r[j][i], r[j][j]) = (c, -s, s, c);
    (d[i][i], d[i][j], d[j][i], d[j][j]) = (-s, -c, c, -s);
    (r, d)
}

/// Rajagopal's Walker knee, as it moves the points below the knee for the muscle paths.
///
/// The planar skeleton turns the shank about a pin at the knee centre. OpenSim's Walker knee
/// (Walker et al. 1988, in Rajagopal et al. 2016) also translates the tibia (≤ 7 mm) and turns
/// it about the other two axes (≤ 0.26 rad of axial rotation), as splines of the knee angle θ;
/// a tibia point 3 cm off the long axis thus moves up to 8 mm. For the paths of the muscles
/// that cross the knee, each shank or foot point is replaced by the shank-frame point that the
/// pin carries to where the Walker knee puts the real one (OpenSim's point in the femur frame,
/// exactly): an affine map p ↦ m(θ)·p + b(θ) of the tibia frame. The skeleton itself stays on
/// the pin (the segments' positions differ by at most 7 mm).
#[derive(Debug, Clone, PartialEq)]
pub struct WalkerKnee {
    /// the joint frame's orientation in the femur and the tibia (row-major, right side)
    frame: M3,
    /// the knee centre in the tibia frame (its place in the femur cancels out of the map)
    knee_in_tibia: [f64; 3],
    rotation_z: Spline,
    rotation_y: Spline,
    translation_y: Spline,
    translation_z: Spline,
}

/// The affine map of [`WalkerKnee`] at one knee angle and its derivative by the angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KneeMap {
    m: M3,
    b: [f64; 3],
    dm: M3,
    db: [f64; 3],
}

impl KneeMap {
    fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        add3(apply(&self.m, p), self.b)
    }
    fn derivative(&self, p: [f64; 3]) -> [f64; 3] {
        add3(apply(&self.dm, p), self.db)
    }
    fn inverse(&self, l: [f64; 3]) -> [f64; 3] {
        apply_transposed(&self.m, sub3(l, self.b))
    }
}

impl WalkerKnee {
    fn new(d: &ModelData) -> Result<WalkerKnee, String> {
        let s = |(x, y): &(Vec<f64>, Vec<f64>)| Spline::new(x.clone(), y.clone());
        Ok(WalkerKnee {
            frame: transpose(&rotation_xyz(d.knee_frame_rotation)),
            knee_in_tibia: d.knee_in_tibia,
            rotation_z: s(&d.knee_rotation_z)?,
            rotation_y: s(&d.knee_rotation_y)?,
            translation_y: s(&d.knee_translation_y)?,
            translation_z: s(&d.knee_translation_z)?,
        })
    }

    /// The map at knee angle θ for a side (the left mirrors z: m ↦ S·m·S, b ↦ S·b).
    ///
    /// Real point in the femur frame: o_f + F·(t(θ) + Rx(θ)·Rz(f_z(θ))·Ry(f_y(θ))·Fᵀ·(p − o_t));
    /// the pin puts a shank point p' at o_f + Rz(−θ)·(p' − o_t); equal for
    /// p' = o_t + Rz(θ)·F·(t + R·Fᵀ·(p − o_t)).
    fn map(&self, side: usize, theta: f64) -> KneeMap {
        let (fz, dfz) = self.rotation_z.eval(theta);
        let (fy, dfy) = self.rotation_y.eval(theta);
        let (ty, dty) = self.translation_y.eval(theta);
        let (tz, dtz) = self.translation_z.eval(theta);
        let (r1, d1) = axis_rotation(0, theta);
        let (r2, d2) = axis_rotation(2, fz);
        let (r3, d3) = axis_rotation(1, fy);
        let (pin, dpin) = axis_rotation(2, theta);
        let f = &self.frame;
        let ft = transpose(f);
        let r = mul(&mul(&r1, &r2), &r3);
        let dr = {
            let a = mul(&mul(&d1, &r2), &r3);
            let b = mul(&mul(&r1, &d2), &r3);
            let c = mul(&mul(&r1, &r2), &d3);
            let mut s = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    s[i][j] = a[i][j] + dfz * b[i][j] + dfy * c[i][j];
                }
            }
            s
        };
        let t = [0.0, ty, tz];
        let dt = [0.0, dty, dtz];
        // p' = pin·F·R·Fᵀ·p + [o_t + pin·F·(t − R·Fᵀ·o_t)]
        let core = mul(&mul(f, &r), &ft);
        let dcore = mul(&mul(f, &dr), &ft);
        let m = mul(&pin, &core);
        let dm = {
            let a = mul(&dpin, &core);
            let b = mul(&pin, &dcore);
            [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[i][j] + b[i][j]))
        };
        let o = self.knee_in_tibia;
        let u = sub3(apply(f, t), apply(&core, o));
        let du = sub3(apply(f, dt), apply(&dcore, o));
        let b = add3(o, apply(&pin, u));
        let db = add3(apply(&dpin, u), apply(&pin, du));
        let map = KneeMap { m, b, dm, db };
        if side == 0 {
            return map;
        }
        let flip_m =
            |a: M3| [0, 1, 2].map(|i| [0, 1, 2].map(|j| if (i == 2) != (j == 2) { -a[i][j] } else { a[i][j] }));
        let flip_v = |v: [f64; 3]| [v[0], v[1], -v[2]];
        KneeMap {
            m: flip_m(map.m),
            b: flip_v(map.b),
            dm: flip_m(map.dm),
            db: flip_v(map.db),
        }
    }
}

fn rotation_xyz(a: [f64; 3]) -> [[f64; 3]; 3] {
    let (sx, cx) = a[0].sin_cos();
    let (sy, cy) = a[1].sin_cos();
    let (sz, cz) = a[2].sin_cos();
    // R = Rx·Ry·Rz (body-fixed x, y, z), stored as columns
    let r = [
        [cy * cz, -cy * sz, sy],
        [cx * sz + sx * sy * cz, cx * cz - sx * sy * sz, -sx * cy],
        [sx * sz - cx * sy * cz, sx * cz + cx * sy * sz, cx * cy],
    ];
    [
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ]
}

/// Where the data's body names sit in the planar model.
struct BodyMap<'a> {
    d: &'a ModelData,
}

impl BodyMap<'_> {
    /// (segment, offset of the data body's origin in the segment frame) for a body name.
    fn locate(&self, body: &str) -> Result<(usize, [f64; 3]), String> {
        let side = if body.ends_with("_l") { 1 } else { 0 };
        let m = |v: [f64; 3]| if side == 0 { v } else { [v[0], v[1], -v[2]] };
        let add = |a: [f64; 3], b: [f64; 3]| [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
        Ok(match body.trim_end_matches("_r").trim_end_matches("_l") {
            "pelvis" => (PELVIS, [0.0; 3]),
            "femur" => (thigh(side), [0.0; 3]),
            "tibia" => (shank(side), [0.0; 3]),
            "talus" => (foot(side), [0.0; 3]),
            "calcn" => (foot(side), m(self.d.calcn_in_talus)),
            "toes" => (foot(side), m(add(self.d.calcn_in_talus, self.d.toes_in_calcn))),
            other => return Err(format!("no segment for body {other:?}")),
        })
    }
}

/// All paths and what they need to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct PathModel {
    pub geometry: Geometry,
    pub patella: Patella,
    /// the Walker knee's motion of the points below the knee (`None`: the pin alone)
    pub walker: Option<WalkerKnee>,
    pub cylinders: Vec<Cylinder>,
    pub paths: Vec<MusclePath>,
}

/// A node of an evaluated path.
#[derive(Debug, Clone, Copy)]
struct Node {
    p: [f64; 3],
    /// the segment it moves with
    seg: usize,
    /// a patella point (or, with the Walker knee, a point below it) also moves with the knee
    /// angle: (knee coordinate, ∂p/∂θ in ground)
    knee: Option<(usize, [f64; 3])>,
    /// a foot point carried by the Walker knee map moves with the ankle angle through it:
    /// (ankle coordinate, ∂p/∂φ in ground)
    ankle: Option<(usize, [f64; 3])>,
    /// position along the original path (anchor k = k; tangent points in between)
    rank: f64,
    /// the next part (to the following node) is an arc of this length on this cylinder
    arc: Option<(f64, usize)>,
}

/// Nodes of one path: anchors plus two tangent points per active wrap (at most 8 in Rajagopal's
/// paths; a longer one spills to the heap). Small on purpose: the nodes are moved around.
const INLINE_NODES: usize = 8;
type Nodes = SmallVec<[Node; INLINE_NODES]>;

/// MTU length and its gradient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathState {
    pub length: f64,
    pub gradient: [f64; NQ],
}

impl PathModel {
    /// The paths, with the shank on a pin (`walker_knee` false) or with the Walker knee's
    /// motion of the points below the knee (see [`WalkerKnee`]).
    pub fn new(d: &ModelData, walker_knee: bool) -> Result<PathModel, String> {
        let geometry = Geometry::new(d);
        let s = |(x, y): &(Vec<f64>, Vec<f64>)| Spline::new(x.clone(), y.clone());
        let o = d.patella_in_femur;
        let patella = Patella {
            origin_in_femur: [[o[0], o[1], o[2] + d.patella_tz], [o[0], o[1], -(o[2] + d.patella_tz)]],
            rotation: s(&d.patella_rotation)?,
            tx: s(&d.patella_tx)?,
            ty: s(&d.patella_ty)?,
        };
        let map = BodyMap { d };
        let cylinder = |w: &WrapData| -> Result<Cylinder, String> {
            let (seg, off) = map.locate(&w.body)?;
            let t = w.translation;
            Ok(Cylinder {
                name: w.name.clone(),
                seg,
                origin: [off[0] + t[0], off[1] + t[1], off[2] + t[2]],
                axes: rotation_xyz(w.rotation),
                radius: w.radius,
                quadrant: Quadrant::parse(&w.quadrant).map_err(|e| format!("{}: {e}", w.name))?,
            })
        };
        let mut cylinders: Vec<Cylinder> = Vec::new();
        let mut paths = Vec::new();
        for m in &d.muscles {
            let mut path = Self::path(&map, m, d, &mut cylinders, &cylinder).map_err(|e| format!("{}: {e}", m.name))?;
            if walker_knee {
                Self::move_below_knee(&mut path, &cylinders).map_err(|e| format!("{}: {e}", m.name))?;
            }
            paths.push(path);
        }
        let walker = if walker_knee { Some(WalkerKnee::new(d)?) } else { None };
        Ok(PathModel {
            geometry,
            patella,
            walker,
            cylinders,
            paths,
        })
    }

    /// For a muscle that crosses a knee (points above and below it), its shank and foot points
    /// follow the Walker knee.
    fn move_below_knee(path: &mut MusclePath, cylinders: &[Cylinder]) -> Result<(), String> {
        for side in 0..2 {
            let below = |seg: usize| seg == shank(side) || seg == foot(side);
            let above = path.anchors.iter().any(|a| match a {
                Anchor::Fixed { seg, .. } => *seg == PELVIS || *seg == thigh(side),
                Anchor::Patella { side: s, .. } => *s == side,
                Anchor::BelowKnee { .. } => false,
            });
            let distal = path
                .anchors
                .iter()
                .any(|a| matches!(a, Anchor::Fixed { seg, .. } if below(*seg)));
            if !(above && distal) {
                continue;
            }
            if let Some((ci, _)) = path.wraps.iter().find(|(ci, _)| cylinders[*ci].seg == foot(side)) {
                return Err(format!(
                    "wraps over {} on the foot: the Walker knee map covers shank wraps only",
                    cylinders[*ci].name
                ));
            }
            for a in path.anchors.iter_mut() {
                if let Anchor::Fixed { seg, local } = *a {
                    if below(seg) {
                        *a = Anchor::BelowKnee { side, seg, local };
                    }
                }
            }
            path.below_knee = Some(side);
        }
        Ok(())
    }

    fn path(
        map: &BodyMap,
        m: &MuscleData,
        d: &ModelData,
        cylinders: &mut Vec<Cylinder>,
        make: &dyn Fn(&WrapData) -> Result<Cylinder, String>,
    ) -> Result<MusclePath, String> {
        let anchors = m
            .points
            .iter()
            .map(|(body, local)| {
                if body.starts_with("patella") {
                    let side = if body.ends_with("_l") { 1 } else { 0 };
                    Ok(Anchor::Patella { side, local: *local })
                } else {
                    let (seg, off) = map.locate(body)?;
                    Ok(Anchor::Fixed {
                        seg,
                        local: [off[0] + local[0], off[1] + local[1], off[2] + local[2]],
                    })
                }
            })
            .collect::<Result<Vec<_>, String>>()?;
        let mut wraps = Vec::new();
        for (name, range) in &m.wraps {
            let w = d
                .wraps
                .iter()
                .find(|w| &w.name == name)
                .ok_or_else(|| format!("unknown wrap {name}"))?;
            let idx = match cylinders.iter().position(|c| &c.name == name) {
                Some(i) => i,
                None => {
                    cylinders.push(make(w)?);
                    cylinders.len() - 1
                }
            };
            wraps.push((idx, range.map(|(a, b)| (a - 1, b - 1))));
        }
        Ok(MusclePath {
            anchors,
            below_knee: None,
            wraps,
        })
    }

    /// A point given in a segment's frame (z relative to the segment's frame z), in ground.
    fn in_ground(&self, pose: &Pose, seg: usize, local: [f64; 3]) -> [f64; 3] {
        let xy = pose.point(seg, [local[0], local[1]]);
        [xy[0], xy[1], self.geometry.segment_z[seg] + local[2]]
    }

    fn node(
        &self,
        pose: &Pose,
        q: &[f64; NQ],
        anchor: &Anchor,
        rank: f64,
        knee_map: Option<&(usize, KneeMap)>,
    ) -> Node {
        let g = &self.geometry;
        match anchor {
            Anchor::Fixed { seg, local } => Node {
                p: self.in_ground(pose, *seg, *local),
                seg: *seg,
                knee: None,
                ankle: None,
                rank,
                arc: None,
            },
            Anchor::Patella { side, local } => {
                let knee = hip(*side) + 1;
                let seg = thigh(*side);
                let (pf, dpf) = self.patella.in_femur(*side, *local, q[knee]);
                let xy = pose.point(seg, pf);
                let d = pose.rotate(seg, dpf);
                let z = g.segment_z[seg] + self.patella.origin_in_femur[*side][2] + local[2];
                Node {
                    p: [xy[0], xy[1], z],
                    seg,
                    knee: Some((knee, [d[0], d[1], 0.0])),
                    ankle: None,
                    rank,
                    arc: None,
                }
            }
            Anchor::BelowKnee { side, seg, local } => {
                let (_, map) = knee_map.expect("a path with points below the knee comes with its knee map");
                let sh = shank(*side);
                // the point in the shank frame (a foot point at the current ankle angle)
                let (pt, dpt) = if *seg == sh {
                    (*local, None)
                } else {
                    let ankle = hip(*side) + 2;
                    let at = g.ankle_in_tibia[*side];
                    let r = rotate(q[ankle], [local[0], local[1]]);
                    (
                        [at[0] + r[0], at[1] + r[1], at[2] + local[2]],
                        Some((ankle, [-r[1], r[0], 0.0])),
                    )
                };
                Node {
                    p: self.in_ground(pose, sh, map.apply(pt)),
                    seg: sh,
                    knee: Some((hip(*side) + 1, rotate3(pose, sh, map.derivative(pt)))),
                    ankle: dpt.map(|(k, v)| (k, rotate3(pose, sh, apply(&map.m, v)))),
                    rank,
                    arc: None,
                }
            }
        }
    }

    /// Try the cylinder on the segment nodes[i] → nodes[i+1]; the two tangent nodes if it wraps.
    /// A cylinder on the shank of a path below the knee moves with the Walker knee map.
    fn try_wrap(
        &self,
        pose: &Pose,
        c: &Cylinder,
        a: &Node,
        b: &Node,
        knee_map: Option<&(usize, KneeMap)>,
    ) -> Option<(Node, Node, f64)> {
        let (pa, pb) = (
            self.in_cylinder(pose, c, a.p, knee_map),
            self.in_cylinder(pose, c, b.p, knee_map),
        );
        self.try_wrap_from(pose, c, a, b, pa, pb, knee_map)
    }

    /// A ground point in a cylinder's coordinates (along each of its axes from its origin).
    fn in_cylinder(&self, pose: &Pose, c: &Cylinder, p: [f64; 3], knee_map: Option<&(usize, KneeMap)>) -> [f64; 3] {
        let o = pose.origin[c.seg];
        let l = pose.unrotate(c.seg, [p[0] - o[0], p[1] - o[1]]);
        let l = [l[0], l[1], p[2] - self.geometry.segment_z[c.seg]];
        let l = match knee_map.filter(|(side, _)| c.seg == shank(*side)) {
            Some((_, map)) => map.inverse(l),
            None => l,
        };
        // axes are columns: coordinates along each axis
        apply(&c.axes, [l[0] - c.origin[0], l[1] - c.origin[1], l[2] - c.origin[2]])
    }

    /// [`PathModel::try_wrap`] with the end points already in the cylinder's coordinates.
    #[allow(clippy::too_many_arguments)]
    fn try_wrap_from(
        &self,
        pose: &Pose,
        c: &Cylinder,
        a: &Node,
        b: &Node,
        pa: [f64; 3],
        pb: [f64; 3],
        knee_map: Option<&(usize, KneeMap)>,
    ) -> Option<(Node, Node, f64)> {
        let moved = knee_map.filter(|(side, _)| c.seg == shank(*side));
        let w = wrap(pa, pb, c.radius, c.quadrant)?;
        let to_ground = |t: [f64; 3], rank: f64| {
            let v = apply_transposed(&c.axes, t);
            let local = add3(v, c.origin);
            // a tangent point stays fixed to its cylinder (envelope theorem): with the knee map
            // it moves in the shank frame as the map moves the cylinder
            let (local, knee) = match moved {
                Some((side, map)) => (
                    map.apply(local),
                    Some((hip(*side) + 1, rotate3(pose, c.seg, map.derivative(local)))),
                ),
                None => (local, None),
            };
            Node {
                p: self.in_ground(pose, c.seg, local),
                seg: c.seg,
                knee,
                ankle: None,
                rank,
                arc: None,
            }
        };
        let step = (b.rank - a.rank) / 3.0;
        let t1 = to_ground(w.t1, a.rank + step);
        let t2 = to_ground(w.t2, a.rank + 2.0 * step);
        let straight = dist(a.p, t1.p) + dist(t2.p, b.p);
        Some((t1, t2, (w.length - straight).max(0.0)))
    }

    /// The Walker knee maps of both sides at `q` (none on the pin alone): shared by all the
    /// paths of one evaluation.
    pub fn knee_maps(&self, q: &[f64; NQ]) -> [Option<KneeMap>; 2] {
        [0, 1].map(|side| self.knee_map(side, q))
    }

    /// One side's knee map at `q` (None without the Walker knee).
    fn knee_map(&self, side: usize, q: &[f64; NQ]) -> Option<KneeMap> {
        self.walker.as_ref().map(|w| w.map(side, q[hip(side) + 1]))
    }

    /// Length and gradient of muscle `m`'s path at `q`.
    pub fn evaluate(&self, m: usize, pose: &Pose, q: &[f64; NQ]) -> PathState {
        // only the map of the knee the path runs below (the fit evaluates paths one at a time)
        let mut maps = [None, None];
        if let Some(side) = self.paths[m].below_knee {
            maps[side] = self.knee_map(side, q);
        }
        self.evaluate_with(m, pose, q, &maps)
    }

    /// [`PathModel::evaluate`] with the knee maps of [`PathModel::knee_maps`] at this `q`.
    pub fn evaluate_with(&self, m: usize, pose: &Pose, q: &[f64; NQ], maps: &[Option<KneeMap>; 2]) -> PathState {
        let path = &self.paths[m];
        let knee_map = path.below_knee.and_then(|side| maps[side].map(|map| (side, map)));
        let knee_map = knee_map.as_ref();
        // on the stack: this runs 44 times per force evaluation
        let mut nodes = Nodes::new();
        nodes.extend(
            path.anchors
                .iter()
                .enumerate()
                .map(|(k, a)| self.node(pose, q, a, k as f64, knee_map)),
        );
        for (ci, range) in &path.wraps {
            let c = &self.cylinders[*ci];
            // each node goes into the cylinder's coordinates once: a part's end is the next start
            let mut start = None;
            for i in 0..nodes.len() - 1 {
                let skip = nodes[i].arc.is_some()
                    || range.is_some_and(|(lo, hi)| nodes[i].rank < lo as f64 || nodes[i + 1].rank > hi as f64);
                if skip {
                    start = None;
                    continue;
                }
                let pa = start
                    .take()
                    .unwrap_or_else(|| self.in_cylinder(pose, c, nodes[i].p, knee_map));
                let pb = self.in_cylinder(pose, c, nodes[i + 1].p, knee_map);
                if let Some((mut t1, t2, arc)) = self.try_wrap_from(pose, c, &nodes[i], &nodes[i + 1], pa, pb, knee_map)
                {
                    t1.arc = Some((arc, *ci));
                    nodes.insert(i + 1, t1);
                    nodes.insert(i + 2, t2);
                    break;
                }
                start = Some(pb);
            }
        }
        if path.wraps.len() > 1 {
            self.settle_wraps(pose, &mut nodes, knee_map);
        }
        // ∂L/∂q = Σ over straight parts a→b of ê·(J_b − J_a) = Σ_nodes J_nᵀ·(ê_in − ê_out)
        let mut length = 0.0;
        let mut gradient = [0.0; NQ];
        let mut pull: SmallVec<[[f64; 3]; INLINE_NODES]> = smallvec::smallvec![[0.0f64; 3]; nodes.len()];
        for (i, w) in nodes.windows(2).enumerate() {
            let (a, b) = (&w[0], &w[1]);
            if let Some((arc, _)) = a.arc {
                length += arc;
                continue;
            }
            let d = [b.p[0] - a.p[0], b.p[1] - a.p[1], b.p[2] - a.p[2]];
            let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            length += l;
            if l > 0.0 {
                for c in 0..3 {
                    pull[i][c] -= d[c] / l;
                    pull[i + 1][c] += d[c] / l;
                }
            }
        }
        let dot = |a: [f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        for (n, f) in nodes.iter().zip(&pull) {
            pose.add_point_force(n.seg, [n.p[0], n.p[1]], [f[0], f[1]], &mut gradient);
            for (k, d) in n.knee.iter().chain(&n.ankle) {
                gradient[*k] += dot(*d, f);
            }
        }
        PathState { length, gradient }
    }

    /// With several wraps in a row, each wrap's tangent points were found for its neighbours'
    /// first guess; re-solve each against the current neighbours until the path stops moving, so
    /// that it is a geodesic and the envelope-theorem gradient holds.
    fn settle_wraps(&self, pose: &Pose, nodes: &mut Nodes, knee_map: Option<&(usize, KneeMap)>) {
        // Gauss–Seidel sweeps over the wraps, accelerated with Anderson mixing of depth 1 on the
        // tangent points (plain sweeps converge linearly, ≈ 0.25 per sweep: 13–16 sweeps for the gastrocnemii, 5 with
        // the mixing)
        // on the stack: two wraps' tangent points, 12 numbers
        type Tangents = SmallVec<[f64; 12]>;
        let tangents = |nodes: &[Node]| -> Tangents {
            let mut v = Tangents::new();
            for (i, n) in nodes.iter().enumerate() {
                if n.arc.is_some() || (i > 0 && nodes[i - 1].arc.is_some()) {
                    v.extend_from_slice(&n.p);
                }
            }
            v
        };
        let mut previous: Option<(Tangents, Tangents)> = None; // (x, F(x)) of the last sweep
        for _ in 0..SETTLE_PASSES {
            let x = tangents(nodes);
            let mut moved = 0.0f64;
            let mut i = 1;
            let mut changed_shape = false;
            while i + 1 < nodes.len() {
                let Some((_, ci)) = nodes[i].arc else {
                    i += 1;
                    continue;
                };
                let (before, after) = (nodes[i - 1], nodes[i + 2]);
                match self.try_wrap(pose, &self.cylinders[ci], &before, &after, knee_map) {
                    Some((mut t1, mut t2, arc)) => {
                        moved = moved.max(dist(t1.p, nodes[i].p)).max(dist(t2.p, nodes[i + 1].p));
                        (t1.rank, t2.rank) = (nodes[i].rank, nodes[i + 1].rank);
                        t1.arc = Some((arc, ci));
                        nodes[i] = t1;
                        nodes[i + 1] = t2;
                        i += 2;
                    }
                    None => {
                        nodes.drain(i..i + 2);
                        moved = f64::INFINITY;
                        changed_shape = true;
                    }
                }
            }
            if moved < SETTLE_TOLERANCE {
                break;
            }
            let fx = tangents(nodes);
            if changed_shape || fx.len() != x.len() {
                previous = None;
                continue;
            }
            if let Some((px, pfx)) = &previous {
                // r = F(x) − x; mix the last two sweeps to cancel the dominant error mode
                let r: Tangents = fx.iter().zip(&x).map(|(a, b)| a - b).collect();
                let pr: Tangents = pfx.iter().zip(px).map(|(a, b)| a - b).collect();
                let dr: Tangents = r.iter().zip(&pr).map(|(a, b)| a - b).collect();
                let dd: f64 = dr.iter().map(|v| v * v).sum();
                if dd > 0.0 {
                    let gamma = r.iter().zip(&dr).map(|(a, b)| a * b).sum::<f64>() / dd;
                    let mixed: Tangents = fx.iter().zip(pfx).map(|(f, pf)| f - gamma * (f - pf)).collect();
                    let mut k = 0;
                    for j in 0..nodes.len() {
                        if nodes[j].arc.is_some() || (j > 0 && nodes[j - 1].arc.is_some()) {
                            nodes[j].p = [mixed[k], mixed[k + 1], mixed[k + 2]];
                            k += 3;
                        }
                    }
                }
            }
            previous = Some((x, fx));
        }
    }
}

/// Tangent points move less than this (m) in the last pass of [`PathModel::settle_wraps`]: the
/// envelope-theorem gradient is then exact to ~1e-8 (the tests ask 1e-7).
const SETTLE_TOLERANCE: f64 = 1e-9;
const SETTLE_PASSES: usize = 100;

/// A vector in a segment's frame, in ground (z is common to all frames).
fn rotate3(pose: &Pose, seg: usize, v: [f64; 3]) -> [f64; 3] {
    let r = pose.rotate(seg, [v[0], v[1]]);
    [r[0], r[1], v[2]]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
