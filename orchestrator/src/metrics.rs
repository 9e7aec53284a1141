//! Gait metrics and the kinematic similarity score of `shared/design/objective.md`, computed from
//! a run's signals. One implementation, used by `gait run` summaries (and by the search).
//!
//! **S_kin** (documented definition):
//! 1. Reference r_j(φ), j ∈ {hip, knee, ankle}: one Winter stride, linear drift removed so that
//!    r(0) = r(1), resampled to N = 100 points; the left leg uses r_j(φ + 0.5).
//! 2. Simulation: only t ≥ the window start (2 s). Complete cycles are cut at right heel strikes
//!    ([`heel_strikes`]: heel force crossing 5 % of body weight upwards after a swing), each resampled to N points, averaged.
//! 3. One circular shift k*, shared by the six joints, maximizes Σ_j Pearson(x̄_j, roll(r_j, k)).
//! 4. S_kin = (1/6)·Σ_j max(0, ρ_j(k*))·exp(−½·(RMSE_j(k*)/R_j)²), R_j = peak-to-peak of r_j.
//!
//! Without a complete right cycle S_kin is 0.

use crate::plots::{brief_contacts, heel_strikes, Signals};
use serde::Serialize;
use std::path::Path;

pub const N: usize = 100;
/// g₀ (m/s²): a body's weight is its mass times this, whatever gravity a run simulates.
pub const STANDARD_GRAVITY: f64 = 9.80665;
const JOINTS: [&str; 3] = ["hip", "knee", "ankle"];

/// The human reference: per joint (hip, knee, ankle) the mean over one cycle, N points, degrees.
#[derive(Debug, Clone)]
pub struct Reference {
    pub mean: [Vec<f64>; 3],
}

impl Reference {
    /// Read a reference table (columns: percent of the cycle, then mean, SD, flag for hip, knee
    /// and ankle, as `data/gait/kinematics_winter_normal_cadence.csv`), remove its linear drift
    /// and resample it to N points.
    pub fn read(path: &Path) -> Result<Reference, String> {
        let mut r = csv::Reader::from_path(path).map_err(|e| format!("reference {}: {e}", path.display()))?;
        let mut pct = Vec::new();
        let mut cols: [Vec<f64>; 3] = Default::default();
        for rec in r.records() {
            let rec = rec.map_err(|e| format!("reference {}: {e}", path.display()))?;
            let f = |i: usize| rec.get(i).and_then(|x| x.parse::<f64>().ok()).ok_or("bad number");
            pct.push(f(0).map_err(|e| format!("{}: {e}", path.display()))? / 100.0);
            for (k, col) in cols.iter_mut().enumerate() {
                col.push(f(1 + 3 * k).map_err(|e| format!("{}: {e}", path.display()))?);
            }
        }
        let mean = cols.map(|c| resample_periodic(&pct, &detrend(&pct, &c)));
        Ok(Reference { mean })
    }
}

/// Remove the linear drift so the first and last samples agree.
fn detrend(x: &[f64], y: &[f64]) -> Vec<f64> {
    let (x0, x1) = (x[0], x[x.len() - 1]);
    let (y0, y1) = (y[0], y[y.len() - 1]);
    x.iter()
        .zip(y)
        .map(|(xi, yi)| yi - (y1 - y0) * (xi - x0) / (x1 - x0))
        .collect()
}

/// Linear resampling of y(x), x ∈ [0, 1], onto N points φ = k/N.
fn resample_periodic(x: &[f64], y: &[f64]) -> Vec<f64> {
    (0..N).map(|k| interp(x, y, k as f64 / N as f64)).collect()
}

fn interp(x: &[f64], y: &[f64], t: f64) -> f64 {
    let i = x.partition_point(|v| *v <= t).clamp(1, x.len() - 1);
    let (x0, x1) = (x[i - 1], x[i]);
    let w = if x1 > x0 {
        ((t - x0) / (x1 - x0)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    y[i - 1] + w * (y[i] - y[i - 1])
}

fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut cov, mut va, mut vb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        cov += (x - ma) * (y - mb);
        va += (x - ma).powi(2);
        vb += (y - mb).powi(2);
    }
    if va <= 0.0 || vb <= 0.0 {
        0.0
    } else {
        cov / (va * vb).sqrt()
    }
}

fn rmse(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

fn roll(v: &[f64], k: usize) -> Vec<f64> {
    (0..v.len()).map(|i| v[(i + k) % v.len()]).collect()
}

/// The mean over the cycles between consecutive `strikes` of a signal, on N points.
pub fn mean_cycle(t: &[f64], v: &[f64], strikes: &[f64]) -> Vec<f64> {
    let mut acc = vec![0.0; N];
    let cycles = strikes.len().saturating_sub(1).max(1) as f64;
    for w in strikes.windows(2) {
        for (k, a) in acc.iter_mut().enumerate() {
            *a += interp(t, v, w[0] + (w[1] - w[0]) * k as f64 / N as f64) / cycles;
        }
    }
    acc
}

/// Normative EMG on/off timing (Perry 1992) of the seed's right-leg muscles.
#[derive(Debug, Clone, Serialize)]
pub struct EmgMatch {
    pub muscle: String,
    /// on intervals in % of the cycle, as in the table
    pub normative_on: String,
    /// share of the cycle where "activation ≥ 25 % of its in-cycle peak" agrees with the table
    pub agreement: f64,
}

/// (our muscle, Perry's name in `emg_onoff_timing_normative.csv`)
const EMG_MAP: [(&str, &str); 18] = [
    ("bfsh", "BFSH"),
    ("gasmed", "GAS"),
    ("gaslat", "GAS"),
    ("glmax1", "GMAX upper"),
    ("glmax2", "GMAX upper"),
    ("glmax3", "GMAX lower"),
    ("glmed1", "GMED"),
    ("glmed2", "GMED"),
    ("glmed3", "GMED"),
    ("bflh", "BFLH"),
    ("semimem", "SM"),
    ("semiten", "ST"),
    ("iliacus", "IL"),
    ("recfem", "RF"),
    ("soleus", "SOL"),
    ("tibant", "TA"),
    ("vasint", "VASint"),
    ("vaslat", "VASlat"),
];

/// Perry's on intervals by muscle name, from the normative table.
pub fn read_emg_norms(path: &Path) -> Result<Vec<(String, String)>, String> {
    let mut r = csv::Reader::from_path(path).map_err(|e| format!("EMG norms {}: {e}", path.display()))?;
    let mut out = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| format!("EMG norms {}: {e}", path.display()))?;
        if rec.get(2).is_some_and(|s| s.starts_with("Perry1992")) {
            out.push((
                rec.get(1).unwrap_or("").to_string(),
                rec.get(3).unwrap_or("").to_string(),
            ));
        }
    }
    Ok(out)
}

/// The on mask (N points) of intervals like "0-24;94-100" (a "90-13" interval wraps around).
fn on_mask(intervals: &str) -> Option<Vec<bool>> {
    let mut mask = vec![false; N];
    for part in intervals.split(';').filter(|p| !p.trim().is_empty()) {
        let (a, b) = part.trim().split_once('-')?;
        let (a, b): (usize, usize) = (a.trim().parse().ok()?, b.trim().parse().ok()?);
        for (k, m) in mask.iter_mut().enumerate() {
            let inside = if a <= b { k >= a && k <= b } else { k >= a || k <= b };
            *m |= inside;
        }
    }
    Some(mask)
}

fn emg_timing(s: &Signals, strikes: &[f64], norms: &[(String, String)]) -> Vec<EmgMatch> {
    let mut out = Vec::new();
    for (ours, perry) in EMG_MAP {
        let (Some(a), Some((_, on))) = (
            s.get(&format!("body.muscle.{ours}_r.activation")),
            norms.iter().find(|(n, _)| n == perry),
        ) else {
            continue;
        };
        let Some(norm) = on_mask(on) else { continue };
        let cycle = mean_cycle(&s.time, a, strikes);
        let peak = cycle.iter().cloned().fold(0.0, f64::max);
        let agree = cycle
            .iter()
            .zip(&norm)
            .filter(|(x, n)| (**x >= 0.25 * peak) == **n)
            .count();
        out.push(EmgMatch {
            muscle: format!("{ours}_r"),
            normative_on: on.clone(),
            agreement: agree as f64 / N as f64,
        });
    }
    out
}

/// Per joint of one leg: correlation, RMSE (deg) and offset-free RMSE at the chosen shift.
#[derive(Debug, Clone, Serialize)]
pub struct JointMatch {
    pub joint: String,
    pub range_of_motion_deg: f64,
    pub pearson_r: f64,
    pub rmse_deg: f64,
    pub rmse_offset_removed_deg: f64,
}

/// The similarity of mean cycles (6 joints: right hip, knee, ankle, then left) to the reference.
pub fn similarity(cycles: &[Vec<f64>; 6], reference: &Reference) -> (f64, usize, Vec<JointMatch>) {
    let refs: Vec<Vec<f64>> = (0..6)
        .map(|j| {
            let r = &reference.mean[j % 3];
            if j < 3 {
                r.clone()
            } else {
                roll(r, N / 2)
            }
        })
        .collect();
    let best = (0..N)
        .max_by(|&a, &b| {
            let score = |k: usize| (0..6).map(|j| pearson(&cycles[j], &roll(&refs[j], k))).sum::<f64>();
            score(a).total_cmp(&score(b))
        })
        .unwrap_or(0);
    let mut s = 0.0;
    let mut matches = Vec::new();
    for j in 0..6 {
        let r = roll(&refs[j], best);
        let rho = pearson(&cycles[j], &r);
        let e = rmse(&cycles[j], &r);
        let ptp = r.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - r.iter().cloned().fold(f64::INFINITY, f64::min);
        s += rho.max(0.0) * (-0.5 * (e / ptp).powi(2)).exp() / 6.0;
        let mean_diff = cycles[j].iter().zip(&r).map(|(a, b)| a - b).sum::<f64>() / N as f64;
        let shifted: Vec<f64> = cycles[j].iter().map(|a| a - mean_diff).collect();
        let c = &cycles[j];
        matches.push(JointMatch {
            joint: format!("{}_{}", JOINTS[j % 3], if j < 3 { "r" } else { "l" }),
            range_of_motion_deg: c.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                - c.iter().cloned().fold(f64::INFINITY, f64::min),
            pearson_r: rho,
            rmse_deg: e,
            rmse_offset_removed_deg: rmse(&shifted, &r),
        });
    }
    (s, best, matches)
}

/// The metrics of `objective.md` for one run.
#[derive(Debug, Clone, Default, Serialize)]
pub struct GaitMetrics {
    pub window_start: f64,
    pub window_end: f64,
    pub mean_forward_speed: f64,
    pub heel_strikes_right: usize,
    pub heel_strikes_left: usize,
    /// the heel strikes the window holds at each leg's own stride rate, the fewer of the two
    /// (see [`stride_count`]); what the score's g_steps counts
    pub stride_count: f64,
    /// right and left strikes alternate (R L R L … in time order)
    pub alternating: bool,
    /// foot contacts (heel + toes over 5 % of body weight) that end within 0.1 s, both feet, in
    /// the window: toes scuffing the floor in swing, or a foot bouncing at touchdown
    pub brief_foot_contacts: usize,
    pub stride_time: Option<f64>,
    pub stride_frequency: Option<f64>,
    pub stride_length: Option<f64>,
    pub cadence_steps_per_min: Option<f64>,
    pub stance_percent: Option<f64>,
    pub double_support_percent: Option<f64>,
    pub pelvis_vertical_excursion: f64,
    /// mean forward lean of the trunk (the pelvis–trunk segment, −`pelvis.tilt`) over the window,
    /// degrees (none without the signal); human walking leans a few degrees
    pub mean_trunk_lean_deg: Option<f64>,
    pub fell: bool,
    pub time_survived: f64,
    pub peak_harness_force: f64,
    pub mean_harness_share_of_body_weight: f64,
    /// mean horizontal speed of the loaded feet's contact points (the heel sphere's while the heel
    /// is loaded, the toe spheres' while the toes are), m/s: their slip. The sphere centres (the
    /// heel and toe markers) also move as a foot rolls over its heel or toes without slipping, at
    /// ω·r, which is no slip.
    pub stance_foot_slip: f64,
    /// mean over the run (until a fall) of the summed absolute joint-limit torques, N·m
    pub mean_limit_torque: f64,
    pub similarity: f64,
    pub similarity_shift: usize,
    pub joints: Vec<JointMatch>,
    /// activation timing of the right leg against Perry 1992 (empty without complete cycles)
    pub emg_timing: Vec<EmgMatch>,
    pub emg_timing_agreement: f64,
    /// for each freeze window, how long after its start the body stopped ([`time_to_stop`]; the
    /// window's length if it did not), s: the score's g_stop
    pub freeze_stop_times: Vec<f64>,
    /// each freeze window's stop and restart (reported apart, as `gait run`'s `freezing`)
    #[serde(skip)]
    pub freezes: Vec<FreezeMetrics>,
    /// the gated score (see [`Score`])
    pub score: Score,
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        0.0
    } else {
        s / n as f64
    }
}

/// A fall: the pelvis below 70 % of its start height, or the harness carrying more than half the
/// body weight on average over the last 0.5 s, except within `holds` (and 1 s after each): the
/// windows where the descending command freezes the gait and the harness is meant to hold the
/// silent body (the seed's freezing of gait). Returns the sample index.
pub fn first_fall(
    t: &[f64],
    pelvis_height: &[f64],
    harness: &[f64],
    holds: &[(f64, f64)],
    body_weight: f64,
) -> Option<usize> {
    let mut watch = FallWatch::new(pelvis_height.first().copied()?, holds, body_weight);
    (0..t.len()).find(|&i| watch.push(t[i], pelvis_height[i], harness[i]))
}

/// The fall rule of [`first_fall`], fed one sample at a time (the search stops episodes with it).
pub struct FallWatch {
    start_height: f64,
    window: std::collections::VecDeque<(f64, f64)>,
    sum: f64,
    first: Option<f64>,
    holds: Vec<(f64, f64)>,
    /// N: more than half of it on the harness for 0.5 s is a fall
    body_weight: f64,
}

/// How long after a hold window the harness may still carry the body (getting up again).
pub const HOLD_RECOVERY: f64 = 1.0;

impl FallWatch {
    pub fn new(start_height: f64, holds: &[(f64, f64)], body_weight: f64) -> FallWatch {
        FallWatch {
            start_height,
            window: std::collections::VecDeque::new(),
            sum: 0.0,
            first: None,
            holds: holds.to_vec(),
            body_weight,
        }
    }

    /// Add a sample; true once the body has fallen. The harness criterion needs a full 0.5 s
    /// of samples (a short transient at the start is not a fall).
    pub fn push(&mut self, t: f64, pelvis_height: f64, harness: f64) -> bool {
        let first = *self.first.get_or_insert(t);
        self.window.push_back((t, harness));
        self.sum += harness;
        while self.window.front().is_some_and(|(t0, _)| *t0 < t - 0.5) {
            self.sum -= self.window.pop_front().expect("non-empty").1;
        }
        let carried = self.sum / self.window.len() as f64;
        let full_window = t - first >= 0.5 - 1e-9;
        let held = self.holds.iter().any(|(a, b)| t >= *a && t < b + HOLD_RECOVERY);
        pelvis_height < 0.7 * self.start_height || (full_window && !held && carried > 0.5 * self.body_weight)
    }
}

/// Metrics of a run's signals; `None` when they have no body.
pub fn metrics(
    s: &Signals,
    reference: &Reference,
    emg_norms: &[(String, String)],
    window_start: f64,
    holds: &[(f64, f64)],
) -> Option<GaitMetrics> {
    let t = &s.time;
    let g = |n: &str| s.get(&format!("body.{n}"));
    let (tx, ty) = (g("pelvis.tx")?, g("pelvis.ty")?);
    // loads are judged against the weight of the body that ran (it follows a mass scale)
    let body_weight = s.body_weight?;
    let end = *t.last()?;
    let idx: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= window_start - 1e-12).collect();
    let mut m = GaitMetrics {
        window_start,
        window_end: end,
        ..Default::default()
    };
    // falls: pelvis below 70 % of its start height, or the harness carrying most of the weight
    let harness = g("harness.force")?;
    let fall_at = first_fall(t, ty, harness, holds, body_weight);
    m.fell = fall_at.is_some();
    m.time_survived = fall_at.map_or(end - t[0], |i| t[i] - t[0]);
    m.peak_harness_force = harness.iter().cloned().fold(0.0, f64::max);
    m.mean_harness_share_of_body_weight = mean(idx.iter().map(|&i| harness[i])) / body_weight;
    if let (Some(&a), Some(&b)) = (idx.first(), idx.last()) {
        if t[b] > t[a] {
            m.mean_forward_speed = (tx[b] - tx[a]) / (t[b] - t[a]);
        }
        let (lo, hi) = idx.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &i| {
            (l.min(ty[i]), h.max(ty[i]))
        });
        m.pelvis_vertical_excursion = hi - lo;
        m.mean_trunk_lean_deg = g("pelvis.tilt").map(|tilt| -mean(idx.iter().map(|&i| tilt[i])).to_degrees());
    }
    let foot_forces = |side: &str| -> Option<(&[f64], &[f64])> {
        Some((
            g(&format!("foot_{side}.heel.force"))?,
            g(&format!("foot_{side}.toe.force"))?,
        ))
    };
    // per foot: its heel strikes and its brief contacts in the window
    let foot_events = |side: &str| -> Option<(Vec<f64>, usize)> {
        let (heel, toe) = foot_forces(side)?;
        let strikes = heel_strikes(t, heel, toe, body_weight)
            .into_iter()
            .filter(|x| *x >= window_start)
            .collect();
        let load: Vec<f64> = heel.iter().zip(toe).map(|(h, t)| h + t).collect();
        Some((strikes, brief_contacts(t, &load, body_weight, window_start)))
    };
    let ((sr, brief_r), (sl, brief_l)) = (foot_events("r")?, foot_events("l")?);
    m.brief_foot_contacts = brief_r + brief_l;
    m.heel_strikes_right = sr.len();
    m.heel_strikes_left = sl.len();
    let window = end - window_start;
    m.stride_count = stride_count(&sr, window).min(stride_count(&sl, window));
    let mut all: Vec<(f64, bool)> = sr
        .iter()
        .map(|&x| (x, true))
        .chain(sl.iter().map(|&x| (x, false)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    m.alternating = all.len() >= 2 && all.windows(2).all(|w| w[0].1 != w[1].1);
    if let Some(stride) = mean_stride(&sr) {
        m.stride_time = Some(stride);
        m.stride_frequency = Some(1.0 / stride);
        m.stride_length = Some(m.mean_forward_speed * stride);
        m.cadence_steps_per_min = Some(120.0 / stride);
    }
    // stance and double support from the foot loads
    let load = |side: &str| g(&format!("foot_{side}.grf.y"));
    let (lr, ll) = (load("r")?, load("l")?);
    let on = 0.05 * body_weight;
    if !idx.is_empty() && m.stride_time.is_some() {
        m.stance_percent = Some(100.0 * mean(idx.iter().map(|&i| (lr[i] > on) as u8 as f64)));
        m.double_support_percent = Some(100.0 * mean(idx.iter().map(|&i| (lr[i] > on && ll[i] > on) as u8 as f64)));
    }
    // slip of the loaded contact points
    let mut slips = Vec::new();
    for side in ["r", "l"] {
        let (heel_f, toe_f) = foot_forces(side)?;
        let (heel_v, toe_v) = (
            g(&format!("foot_{side}.heel.contact_vx"))?,
            g(&format!("foot_{side}.toe.contact_vx"))?,
        );
        for &i in &idx {
            if heel_f[i] > on {
                slips.push(heel_v[i].abs());
            }
            if toe_f[i] > on {
                slips.push(toe_v[i].abs());
            }
        }
    }
    m.stance_foot_slip = mean(slips.into_iter());
    let limits: Vec<&[f64]> = ["hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"]
        .iter()
        .filter_map(|j| g(&format!("joint.{j}.limit_torque")))
        .collect();
    // over the whole run (until a fall): a body that falls before the window leaned on its stops too
    let until = fall_at.unwrap_or(t.len());
    m.mean_limit_torque = mean((0..until).map(|i| limits.iter().map(|c| c[i].abs()).sum::<f64>()));
    // kinematic similarity over the mean right cycle
    if sr.len() >= 2 {
        let deg = 180.0 / std::f64::consts::PI;
        let mut cycles: [Vec<f64>; 6] = Default::default();
        for (j, cycle) in cycles.iter_mut().enumerate() {
            let name = format!("joint.{}_{}.angle", JOINTS[j % 3], if j < 3 { "r" } else { "l" });
            *cycle = mean_cycle(t, g(&name)?, &sr).iter().map(|x| x * deg).collect();
        }
        let (score, shift, joints) = similarity(&cycles, reference);
        m.similarity = score;
        m.similarity_shift = shift;
        m.joints = joints;
        m.emg_timing = emg_timing(s, &sr, emg_norms);
        m.emg_timing_agreement = mean(m.emg_timing.iter().map(|e| e.agreement));
    }
    if !holds.is_empty() {
        let speed = moving_average(t, g("pelvis.vx")?, 0.5);
        m.freeze_stop_times = holds
            .iter()
            .map(|&(on, off)| time_to_stop(t, &speed, on, off).unwrap_or(off - on))
            .collect();
        m.freezes = holds.iter().filter_map(|&w| freeze_metrics(s, w)).collect();
    }
    m.score = Score::of(&m, end - t[0]);
    Some(m)
}

/// How long after `on` the forward `speed` (its 0.5 s moving average) first falls under
/// 0.1 m/s, if it does before `off`: the stop of a freeze.
pub fn time_to_stop(t: &[f64], speed: &[f64], on: f64, off: f64) -> Option<f64> {
    (0..t.len())
        .find(|&i| t[i] >= on && speed[i] < 0.1)
        .map(|i| t[i] - on)
        .filter(|d| on + d < off)
}

/// The seed's frozen body stops within this time of the freeze command (θMLR = 5 at 3 s, below
/// 0.1 m/s by 5 s): the score's g_stop is full up to it.
pub const STOP_WITHIN: f64 = 2.0;

/// The stride rate (strides per second and leg) at which g_steps is full: 3 per leg in 4 s.
pub const STRIDE_RATE: f64 = 0.75;

/// The heel strikes a window of `window` seconds holds at the leg's stride rate: the window over
/// the mean interval between `strikes`, at most half a strike more than counted (so that two
/// strikes close together are not worth a gait); the count itself with fewer than two. Unlike the
/// count it grows with the cadence, so a search sees a faster stride as better before it fits a
/// whole strike more into the window (with whole counts the searches sat at a 2-strike gait).
pub fn stride_count(strikes: &[f64], window: f64) -> f64 {
    let n = strikes.len() as f64;
    mean_stride(strikes).map_or(n, |stride| (window / stride).min(n + 0.5))
}

/// The mean interval between consecutive heel strikes of one leg (none with fewer than two).
fn mean_stride(strikes: &[f64]) -> Option<f64> {
    let n = strikes.len();
    (n >= 2).then(|| (strikes[n - 1] - strikes[0]) / (n - 1) as f64)
}

/// The score (documented definition), staged so that a search first learns to survive while
/// moving forward, then to step, then to walk like a human:
///
/// S = g_limits·(0.1·g_alive·g_move + 0.2·g_survive·g_speed·g_steps + 0.7·g_survive·g_speed·g_steps·g_slip·S_kin)
///
/// - g_alive = 1 without a fall anywhere in the run (which should extend ≥ 1 s past the scoring
///   window), else (t_survived/T)³; g_survive = g_alive without a fall, else 0.1·(t_survived/T)³:
///   any fall costs at least 90 % of the stepping stages, a late fall as much as an early one
///   would otherwise be worth it (a linear gate rewarded diving in a prototype);
/// - g_move = 0.1 + 0.45·g_speed·(1 + g_steps): standing still is worth little against moving
///   on, and steps count as far as they carry the body forward. With 0.4 + 0.3·g_speed +
///   0.3·g_steps (standing 0.04) every search from a mid-stride start ended standing on its
///   muscles: a shuffle at 0.4 m/s scored less once it leaned on its joint stops a little, and
///   nothing between standing and a stepping gait scored more without first falling; with steps
///   counted alone, a search stepped backwards. Some worth is kept, so a search from a falling
///   start still learns to stay up;
/// - g_speed = clamp(v̄/0.8 m/s, 0, 1) over the scoring window;
/// - g_steps = (min(1, n/(0.75 Hz·W)))² · (1 if the heel strikes alternate, else 0.3), n the fewer
///   of the two legs' [`stride_count`]s over the window of W seconds: a gait must step with both
///   legs, heels down, and often (3 heel strikes per leg in the 4 s of `normal`'s window, the
///   target; per second so that a longer window does not pay a slower gait);
/// - g_slip = 1/(1 + (slip/0.05 m/s)²): loaded feet must not creep;
/// - g_limits = 1/(1 + (τ̄/50 N·m)²), τ̄ the mean over the run (until a fall) of the summed
///   joint-limit torques:
///   a body must stand and walk on its muscles, not lean on its joint stops (the searches found
///   gaits propped on locked knees, hips and ankles at their limits, τ̄ ≈ 300 N·m; human gait
///   barely touches them);
/// - g_stop (a factor on the whole, 1 without a freeze window) = Π over the freeze windows of
///   min(1, ([`STOP_WITHIN`]/t_stop)⁴), t_stop the [`time_to_stop`] after the command (the
///   window's length if the body never stops): a frozen body must stop as the seed's did. The
///   rest of the score cannot pay for it: the silent body is the controller's only through the
///   state the gait leaves it in, and a slower stop only raises the mean speed.
///
/// Standing still scores 0.01, any gait without alternating heel strikes at most 0.1, a
/// human-like walk ≈ 1.
///
/// Under [`Objective::Similarity`] the score pays for S_kin alone within the normal gait's
/// must-hold limits: g_slip is 1 up to 0.05 m/s, and (in a run without a freeze window)
/// g_must = h(v̄; 1.4 m/s, 0.1 m/s) · h(excursion; 8 cm, 2 cm) multiplies the whole, h(x; a, s) = 1 for x ≤ a, else
/// 1/(1 + ((x − a)/s)²). Under the gait score a search trades S_kin for slip it need not lose
/// (from 0.70 to 0.65 for slip 0.023 → 0.017 m/s), and nothing keeps it under 1.4 m/s.
///
/// Under [`Objective::MustHold`] a run without a freeze window scores as under
/// [`Objective::Similarity`]; a run with one scores its freezing must-holds alone, each with a
/// margin ([`freeze_must_hold`]): 1 when all hold, so that walk × freeze (`--combine geometric`)
/// ranks candidates by the walk once the freeze holds. Under [`Objective::Checks`] a walk too
/// scores its must-holds alone ([`walk_must_hold`]).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Score {
    pub total: f64,
    pub similarity: f64,
    pub survive: f64,
    pub speed: f64,
    pub steps: f64,
    pub slip: f64,
    pub limits: f64,
    /// g_stop (1 without a freeze window)
    pub stop: f64,
    /// g_must (1 under the gait score)
    #[serde(skip)]
    pub must_hold: f64,
}

/// What a search maximizes (`gait optimize --objective`): the gait score [`Score`], or the same
/// with the slip, speed and excursion factors turned into the normal gait's must-hold limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// the gait score
    #[default]
    Score,
    /// the same, with slip, speed and pelvis excursion counted only past the normal gait's
    /// must-hold limits
    Similarity,
    /// the walk as under `similarity`; a freeze by its must-holds alone (1 when they hold with
    /// a margin)
    MustHold,
    /// every run by its must-holds alone, the walk's ([`walk_must_hold`]) as the freeze's: 1
    /// when a candidate passes every check with a margin (a search for one set that does both)
    Checks,
}

/// The normal gait's must-holds as a score in [0, 1] (see [`Objective::Checks`]): the product
/// of the score's `survive` and g_`steps` (strides and alternation),
/// h(v̄; 1.4, 0.1) · h(−v̄; −0.8, 0.1), h(slip; 0.045, 0.01), h(−S_kin; −0.76, 0.02),
/// h(excursion; 7.5 cm, 1 cm) and h(harness share; 0.25, 0.05), each limit a little inside the
/// must-hold's (S_kin ≥ 0.75, slip < 0.05 m/s, excursion ≤ 8 cm, harness < 30 %).
pub fn walk_must_hold(m: &GaitMetrics, survive: f64, steps: f64) -> f64 {
    let v = m.mean_forward_speed;
    survive
        * steps
        * hinge(v, 1.4, 0.1)
        * hinge(-v, -0.8, 0.1)
        * hinge(m.stance_foot_slip, 0.045, 0.01)
        * hinge(-m.similarity, -0.76, 0.02)
        * hinge(m.pelvis_vertical_excursion, 0.075, 0.01)
        * hinge(m.mean_harness_share_of_body_weight, 0.25, 0.05)
}

/// The freezing must-holds as a score in [0, 1] (see [`Objective::MustHold`]): the product of
/// - the score's `survive`: 1 without a fall, else 0.1 · (t_survived / duration)³;
/// - per window, the stop: h(t_stop; 1.9 s, 0.2 s), t_stop the window's length if the body never
///   stops (the seed stops within 2 s);
/// - per window, the silence: h(mean excitation; 0.04, 0.01) (must be ≤ 0.05);
/// - the restart: h(−v̄; −0.8 m/s, 0.2 m/s), v̄ the mean speed over the run's last 3 s (must be
///   ≥ 0.7 m/s over 9–12 s);
///
/// with h the one-sided hinge of [`Score`]. The margins (1.9 s, 0.04, 0.8 m/s) are there because a
/// set found at the limit itself stopped 20 ms inside it, which another start or machine can undo.
/// 0 for a freeze window without the CPG's signals.
pub fn freeze_must_hold(m: &GaitMetrics, survive: f64) -> f64 {
    if m.freezes.len() != m.freeze_stop_times.len() {
        return 0.0;
    }
    let windows: f64 = m
        .freezes
        .iter()
        .zip(&m.freeze_stop_times)
        .map(|(f, &t_stop)| hinge(t_stop, 1.9, 0.2) * hinge(f.mean_excitation_in_window, 0.04, 0.01))
        .product();
    let restart = m.freezes.last().map_or(0.0, |f| hinge(-f.final_speed, -0.8, 0.2));
    survive * windows * restart
}

/// 1 up to `limit`, then 1/(1 + ((x − limit)/scale)²).
fn hinge(x: f64, limit: f64, scale: f64) -> f64 {
    if x <= limit {
        1.0
    } else {
        1.0 / (1.0 + ((x - limit) / scale).powi(2))
    }
}

impl Score {
    pub fn of(m: &GaitMetrics, run_duration: f64) -> Score {
        Score::under(Objective::Score, m, run_duration)
    }

    /// The score a search with this objective maximizes.
    pub fn under(objective: Objective, m: &GaitMetrics, run_duration: f64) -> Score {
        let alive = if m.fell {
            (m.time_survived / run_duration).clamp(0.0, 1.0).powi(3)
        } else {
            1.0
        };
        let survive = if m.fell { 0.1 * alive } else { 1.0 };
        let speed = (m.mean_forward_speed / 0.8).clamp(0.0, 1.0);
        let needed = (STRIDE_RATE * (m.window_end - m.window_start)).max(1.0);
        let steps = (m.stride_count / needed).min(1.0).powi(2) * if m.alternating { 1.0 } else { 0.3 };
        let slip = match objective {
            Objective::Score => 1.0 / (1.0 + (m.stance_foot_slip / 0.05).powi(2)),
            Objective::Similarity | Objective::MustHold | Objective::Checks => hinge(m.stance_foot_slip, 0.05, 0.05),
        };
        // the speed and excursion limits are the normal gait's: a freeze's window holds a stop
        // and the body hanging lower in the harness
        let must_hold = if objective != Objective::Score && m.freeze_stop_times.is_empty() {
            hinge(m.mean_forward_speed, 1.4, 0.1) * hinge(m.pelvis_vertical_excursion, 0.08, 0.02)
        } else {
            1.0
        };
        let stepping = survive * speed * steps;
        let moving = 0.1 + 0.45 * speed * (1.0 + steps);
        let limits = 1.0 / (1.0 + (m.mean_limit_torque / 50.0).powi(2));
        let stop: f64 = m
            .freeze_stop_times
            .iter()
            .map(|t_stop| (STOP_WITHIN / t_stop).min(1.0).powi(4))
            .product();
        let freezing = !m.freeze_stop_times.is_empty();
        let total = if freezing && matches!(objective, Objective::MustHold | Objective::Checks) {
            freeze_must_hold(m, survive)
        } else if objective == Objective::Checks {
            walk_must_hold(m, survive, steps)
        } else {
            must_hold * stop * limits * (0.1 * alive * moving + 0.2 * stepping + 0.7 * stepping * slip * m.similarity)
        };
        Score {
            total,
            similarity: m.similarity,
            survive,
            speed,
            steps,
            slip,
            limits,
            stop,
            must_hold,
        }
    }
}

/// For a run with a freezing window [on, off): how the gait stops and restarts.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FreezeMetrics {
    pub window: (f64, f64),
    /// mean excitation of all 16 CPG outputs over the window (after 0.1 s)
    pub mean_excitation_in_window: f64,
    /// from `on` until the mean excitation is ≤ 0.05
    pub excitation_fall_time: Option<f64>,
    /// from `on` until the 0.5 s moving-average forward speed is < 0.1 m/s
    pub time_to_stop: Option<f64>,
    /// from `off` until the moving-average speed is ≥ 0.7 m/s again
    pub time_to_regain_speed: Option<f64>,
    /// mean forward speed over the last 3 s of the run
    pub final_speed: f64,
}

/// Centred moving average over `window` seconds.
pub fn moving_average(t: &[f64], v: &[f64], window: f64) -> Vec<f64> {
    let dt = if t.len() > 1 { (t[1] - t[0]).max(1e-12) } else { 1.0 };
    let half = ((window / dt) / 2.0).round() as usize;
    let mut prefix = vec![0.0; v.len() + 1];
    for (i, x) in v.iter().enumerate() {
        prefix[i + 1] = prefix[i] + x;
    }
    (0..v.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(v.len()));
            (prefix[b] - prefix[a]) / (b - a) as f64
        })
        .collect()
}

/// Freezing metrics of a run's signals for the window [on, off).
pub fn freeze_metrics(s: &Signals, (on, off): (f64, f64)) -> Option<FreezeMetrics> {
    let t = &s.time;
    let cols: Vec<&[f64]> = ["r", "l"]
        .iter()
        .flat_map(|side| ["hip1", "hip2", "knee", "ankle"].map(move |c| (side, c)))
        .flat_map(|(side, c)| ["flex", "ext"].map(move |h| format!("cpg.{side}.{c}.{h}.excitation")))
        .map(|n| s.get(&n))
        .collect::<Option<_>>()?;
    let excitation: Vec<f64> = (0..t.len())
        .map(|i| cols.iter().map(|c| c[i]).sum::<f64>() / cols.len() as f64)
        .collect();
    let speed = moving_average(t, s.get("body.pelvis.vx")?, 0.5);
    let first =
        |from: f64, ok: &dyn Fn(usize) -> bool| (0..t.len()).find(|&i| t[i] >= from && ok(i)).map(|i| t[i] - from);
    let end = *t.last()?;
    Some(FreezeMetrics {
        window: (on, off),
        mean_excitation_in_window: mean(
            (0..t.len())
                .filter(|&i| t[i] >= on + 0.1 && t[i] < off)
                .map(|i| excitation[i]),
        ),
        excitation_fall_time: first(on, &|i| excitation[i] <= 0.05).filter(|d| on + d < off),
        time_to_stop: time_to_stop(t, &speed, on, off),
        time_to_regain_speed: first(off, &|i| speed[i] >= 0.7),
        final_speed: {
            let idx: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= end - 3.0).collect();
            match (idx.first(), idx.last()) {
                (Some(&a), Some(&b)) if t[b] > t[a] => {
                    (s.get("body.pelvis.tx")?[b] - s.get("body.pelvis.tx")?[a]) / (t[b] - t[a])
                }
                _ => 0.0,
            }
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> Reference {
        Reference::read(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../data/gait/kinematics_winter_normal_cadence.csv"
        )))
        .unwrap()
    }

    fn human_cycles(r: &Reference, shift: usize, scale: f64) -> [Vec<f64>; 6] {
        std::array::from_fn(|j| {
            let base = if j < 3 {
                r.mean[j].clone()
            } else {
                roll(&r.mean[j % 3], N / 2)
            };
            roll(&base, shift).iter().map(|x| scale * x).collect()
        })
    }

    #[test]
    fn emg_masks_and_norms() {
        let m = on_mask("0-24;94-100").unwrap();
        assert!(m[0] && m[24] && !m[25] && !m[93] && m[94] && m[99]);
        let wrap = on_mask("90-13").unwrap();
        assert!(wrap[95] && wrap[5] && !wrap[50]);
        let norms = read_emg_norms(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../data/gait/emg_onoff_timing_normative.csv"
        )))
        .unwrap();
        for (_, perry) in EMG_MAP {
            assert!(norms.iter().any(|(n, _)| n == perry), "{perry} not in the table");
        }
    }

    #[test]
    fn similarity_is_calibrated_like_the_design_says() {
        let r = reference();
        let same = similarity(&human_cycles(&r, 0, 1.0), &r).0;
        assert!((same - 1.0).abs() < 1e-12, "identical {same}");
        let shifted = similarity(&human_cycles(&r, 30, 1.0), &r).0;
        assert!((shifted - 1.0).abs() < 1e-12, "30 % shift {shifted}");
        let double = similarity(&human_cycles(&r, 0, 2.0), &r).0;
        assert!((0.85..0.93).contains(&double), "2× amplitude {double} (design: 0.89)");
        let inverted = similarity(&human_cycles(&r, 0, -1.0), &r).0;
        assert!(inverted < 0.6, "inverted {inverted}");
    }
}
