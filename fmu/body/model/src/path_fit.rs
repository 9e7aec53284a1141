//! Function-based muscle paths: each MTU length a function of the joint angles its path
//! crosses, fitted to the exact paths of [`PathModel`] (via points, patella, Walker knee, wraps)
//! as OpenSim 4.5's `PolynomialPathFitter` fits them, selectable beside the exact paths. The
//! gradient is the function's own, so the generalized forces stay the exact virtual work of the
//! fitted length.
//!
//! The functions are piecewise cubic Hermite (C¹): per joint a uniform grid with the exact length
//! and gradient at its nodes (and, over two joints, the cross derivative from the neighbours'
//! gradients), over each joint's range widened by [`MARGIN`]; past that box a length continues
//! linearly. Global polynomials (the fitter's form) did not reach the accuracy asked of them
//! here: at total degree 15 in Chebyshev form they still missed moment arms by 0.7 mm
//! (gluteus maximus, rectus femoris, vasti), at the kinks where a wrap lifts off, which a
//! polynomial smears over the whole range and a spline confines to one cell. A fit is made
//! once per process and path geometry ([`FittedPaths::for_paths`]): a scaled body keeps its
//! geometry, a search's episodes share one fit.

use crate::body::JOINT_RANGES;
use crate::kinematics::{hip, NQ};
use crate::path::{PathModel, PathState};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The fit box: each joint's range widened by this much on both sides (rad, 10°): a joint
/// pressed past its stop stays inside it.
pub const MARGIN: f64 = 0.174_532_925_199_432_95;

/// Grid spacing (rad) by the number of joints a path crosses: 1° over one joint, 2° over two.
pub const SPACING: [f64; 2] = [0.034_906_585_039_886_59, 0.052_359_877_559_829_89];

/// One muscle's length as a function of the one or two joint coordinates it depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFunction {
    /// the coordinates (indices into q), their boxes' lower ends, cell sizes and cell counts
    coords: Vec<usize>,
    lo: Vec<f64>,
    h: Vec<f64>,
    cells: Vec<usize>,
    /// per node (the first coordinate fastest): L, ∂L/∂x, ∂L/∂y, ∂²L/∂x∂y
    nodes: Vec<[f64; 4]>,
}

/// The cubic Hermite basis at t ∈ [0, 1] (value at 0, slope at 0, value at 1, slope at 1) and
/// its derivative in t.
#[inline]
fn hermite(t: f64) -> ([f64; 4], [f64; 4]) {
    let (t2, t3) = (t * t, t * t * t);
    (
        [
            2.0 * t3 - 3.0 * t2 + 1.0,
            t3 - 2.0 * t2 + t,
            -2.0 * t3 + 3.0 * t2,
            t3 - t2,
        ],
        [
            6.0 * t2 - 6.0 * t,
            3.0 * t2 - 4.0 * t + 1.0,
            -6.0 * t2 + 6.0 * t,
            3.0 * t2 - 2.0 * t,
        ],
    )
}

impl PathFunction {
    /// The cell of coordinate c holding x, the position in it, and how far x lies past the box.
    #[inline]
    fn locate(&self, c: usize, x: f64) -> (usize, f64, f64) {
        let top = self.lo[c] + self.h[c] * self.cells[c] as f64;
        let inside = x.clamp(self.lo[c], top);
        let u = (inside - self.lo[c]) / self.h[c];
        let cell = (u.floor() as usize).min(self.cells[c] - 1);
        (cell, u - cell as f64, x - inside)
    }

    /// Length and gradient at q (the gradient is zero in every other coordinate).
    pub fn evaluate(&self, q: &[f64; NQ]) -> PathState {
        let mut gradient = [0.0; NQ];
        let length = if self.coords.len() == 1 {
            let (i, t, past) = self.locate(0, q[self.coords[0]]);
            let (b, db) = hermite(t);
            let (a, z, h) = (self.nodes[i], self.nodes[i + 1], self.h[0]);
            let l = b[0] * a[0] + b[1] * h * a[1] + b[2] * z[0] + b[3] * h * z[1];
            let g = (db[0] * a[0] + db[1] * h * a[1] + db[2] * z[0] + db[3] * h * z[1]) / h;
            gradient[self.coords[0]] = g;
            l + g * past
        } else {
            let (i, tx, past_x) = self.locate(0, q[self.coords[0]]);
            let (j, ty, past_y) = self.locate(1, q[self.coords[1]]);
            let (bx, dbx) = hermite(tx);
            let (by, dby) = hermite(ty);
            let (hx, hy) = (self.h[0], self.h[1]);
            let row = self.cells[0] + 1;
            let (mut l, mut gx, mut gy) = (0.0, 0.0, 0.0);
            for (cy, jy) in [(0usize, j), (1, j + 1)] {
                for (cx, ix) in [(0usize, i), (1, i + 1)] {
                    let n = self.nodes[jy * row + ix];
                    // the corner's value and x-slope ride on the x basis's value/slope pair
                    let (vx, sx) = (bx[2 * cx], hx * bx[2 * cx + 1]);
                    let (dvx, dsx) = (dbx[2 * cx] / hx, dbx[2 * cx + 1]);
                    let (vy, sy) = (by[2 * cy], hy * by[2 * cy + 1]);
                    let (dvy, dsy) = (dby[2 * cy] / hy, dby[2 * cy + 1]);
                    l += vx * vy * n[0] + sx * vy * n[1] + vx * sy * n[2] + sx * sy * n[3];
                    gx += dvx * vy * n[0] + dsx * vy * n[1] + dvx * sy * n[2] + dsx * sy * n[3];
                    gy += vx * dvy * n[0] + sx * dvy * n[1] + vx * dsy * n[2] + sx * dsy * n[3];
                }
            }
            gradient[self.coords[0]] = gx;
            gradient[self.coords[1]] = gy;
            l + gx * past_x + gy * past_y
        };
        PathState { length, gradient }
    }
}

/// The fitted paths of all muscles, in muscle order.
#[derive(Debug, Clone, PartialEq)]
pub struct FittedPaths {
    pub functions: Vec<PathFunction>,
}

/// A pose of the exact model with the given joint coordinates (pelvis at a neutral place: a
/// path's length does not depend on it).
fn pose_with(joints: &[(usize, f64)]) -> [f64; NQ] {
    let mut q = [0.0; NQ];
    q[2] = 0.94;
    for &(c, x) in joints {
        q[c] = x;
    }
    q
}

/// Spread poses at which the exact paths are probed: which joints a path crosses, whether a
/// left path mirrors its right twin, and the cache key of a geometry.
const PROBES: [[f64; NQ]; 3] = [
    [0.0, 0.0, 0.94, 0.3, 0.5, 0.1, -0.2, 0.8, -0.3],
    [0.0, 0.0, 0.94, 1.2, 1.5, -0.4, 0.6, 0.2, 0.3],
    [0.0, 0.0, 0.94, -0.3, 0.1, 0.4, 1.5, 1.9, -0.6],
];

/// The joints (coordinate indices) muscle `m`'s exact length depends on: its gradient is nonzero
/// there at some of a few spread poses.
fn crossed(paths: &PathModel, m: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for c in hip(0)..NQ {
        let moves = PROBES
            .iter()
            .any(|q| paths.evaluate(m, &paths.geometry.pose(q), q).gradient[c].abs() > 1e-9);
        if moves {
            out.push(c);
        }
    }
    out
}

impl FittedPaths {
    /// Fit every muscle's path of `paths`.
    /// A left muscle whose exact path mirrors the right one's of the same place in the first
    /// half (every muscle of Rajagopal's model) reuses its fit on the left coordinates.
    pub fn fit(paths: &PathModel) -> Result<FittedPaths, String> {
        let n = paths.paths.len();
        let first = if n.is_multiple_of(2) { n / 2 } else { n };
        let mut functions = fit_in_parallel(paths, first)?;
        for m in first..n {
            let mirrored = mirrors(paths, m - first, m).then(|| {
                let mut f = functions[m - first].clone();
                for c in &mut f.coords {
                    *c += hip(1) - hip(0);
                }
                f
            });
            functions.push(match mirrored {
                Some(f) => f,
                None => fit_one(paths, m)?,
            });
        }
        Ok(FittedPaths { functions })
    }

    /// The fit of `paths`, made once per process and path geometry: the key is the exact lengths
    /// and gradients at a few poses, which any change of geometry that matters changes.
    pub fn for_paths(paths: &PathModel) -> Result<Arc<FittedPaths>, String> {
        static CACHE: OnceLock<Mutex<HashMap<Vec<u64>, Arc<FittedPaths>>>> = OnceLock::new();
        let key = fingerprint(paths);
        let cache = CACHE.get_or_init(Default::default);
        if let Some(hit) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
            return Ok(hit.clone());
        }
        let fitted = Arc::new(FittedPaths::fit(paths)?);
        cache
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(key, fitted.clone());
        Ok(fitted)
    }

    pub fn evaluate(&self, m: usize, q: &[f64; NQ]) -> PathState {
        self.functions[m].evaluate(q)
    }
}

/// Muscle `left`'s exact path is muscle `right`'s with the sides' joints swapped, to rounding,
/// at a few poses.
fn mirrors(paths: &PathModel, right: usize, left: usize) -> bool {
    let (r0, l0) = (hip(0), hip(1));
    PROBES.iter().all(|q| {
        let mut swapped = *q;
        for j in 0..3 {
            (swapped[r0 + j], swapped[l0 + j]) = (q[l0 + j], q[r0 + j]);
        }
        let a = paths.evaluate(right, &paths.geometry.pose(q), q);
        let b = paths.evaluate(left, &paths.geometry.pose(&swapped), &swapped);
        (a.length - b.length).abs() < 1e-12 && (0..3).all(|j| (a.gradient[r0 + j] - b.gradient[l0 + j]).abs() < 1e-12)
    })
}

fn fingerprint(paths: &PathModel) -> Vec<u64> {
    let mut key = Vec::new();
    for q in &PROBES {
        let pose = paths.geometry.pose(q);
        for m in 0..paths.paths.len() {
            let s = paths.evaluate(m, &pose, q);
            key.push(s.length.to_bits());
            key.extend(s.gradient.iter().map(|g| g.to_bits()));
        }
    }
    key
}

/// The fits of muscles 0..n, spread over the machine's cores (muscle m on thread m mod k): each
/// fit is independent of the others, so the result (and the first refusal, by muscle) does not
/// depend on the threads. The fit is most of a body.fmu's start-up.
fn fit_in_parallel(paths: &PathModel, n: usize) -> Result<Vec<PathFunction>, String> {
    let k = std::thread::available_parallelism()
        .map_or(1, |c| c.get())
        .clamp(1, n.max(1));
    let mut fits: Vec<(usize, Result<PathFunction, String>)> = std::thread::scope(|scope| {
        let threads: Vec<_> = (0..k)
            .map(|t| scope.spawn(move || (t..n).step_by(k).map(|m| (m, fit_one(paths, m))).collect::<Vec<_>>()))
            .collect();
        threads
            .into_iter()
            .flat_map(|thread| {
                thread
                    .join()
                    .unwrap_or_else(|_| vec![(0, Err("a muscle path's fit panicked".to_string()))])
            })
            .collect()
    });
    fits.sort_by_key(|(m, _)| *m);
    fits.into_iter().map(|(_, f)| f).collect()
}

fn fit_one(paths: &PathModel, m: usize) -> Result<PathFunction, String> {
    let coords = crossed(paths, m);
    let dims = coords.len();
    if dims == 0 || dims > 2 {
        return Err(format!(
            "muscle {m}'s path depends on {dims} joints: 1 or 2 can be fitted"
        ));
    }
    let mut f = PathFunction {
        coords: coords.clone(),
        lo: Vec::new(),
        h: Vec::new(),
        cells: Vec::new(),
        nodes: Vec::new(),
    };
    for &c in &coords {
        let (a, b) = JOINT_RANGES[(c - hip(0)) % 3];
        let (lo, hi) = (a - MARGIN, b + MARGIN);
        let cells = ((hi - lo) / SPACING[dims - 1]).ceil() as usize;
        f.lo.push(lo);
        f.h.push((hi - lo) / cells as f64);
        f.cells.push(cells);
    }
    let (nx, ny) = (f.cells[0] + 1, if dims == 2 { f.cells[1] + 1 } else { 1 });
    let mut grads = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            let mut joints = vec![(coords[0], f.lo[0] + f.h[0] * i as f64)];
            if dims == 2 {
                joints.push((coords[1], f.lo[1] + f.h[1] * j as f64));
            }
            let q = pose_with(&joints);
            let exact = paths.evaluate(m, &paths.geometry.pose(&q), &q);
            let gy = if dims == 2 { exact.gradient[coords[1]] } else { 0.0 };
            f.nodes.push([exact.length, exact.gradient[coords[0]], gy, 0.0]);
            grads.push(exact.gradient[coords[0]]);
        }
    }
    if dims == 2 {
        // ∂²L/∂x∂y: the y-difference of the exact x-slopes (one-sided at the edges)
        for j in 0..ny {
            let (a, b) = (j.saturating_sub(1), (j + 1).min(ny - 1));
            for i in 0..nx {
                f.nodes[j * nx + i][3] = (grads[b * nx + i] - grads[a * nx + i]) / (f.h[1] * (b - a) as f64);
            }
        }
    }
    if f.nodes.iter().flatten().any(|x| !x.is_finite()) {
        return Err(format!("muscle {m}'s exact path is not finite over its joints' range"));
    }
    Ok(f)
}
