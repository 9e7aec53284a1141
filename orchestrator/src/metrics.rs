//! Gait metrics and the kinematic similarity S_kin of `shared/design/objective.md`, computed from
//! a run's signals. One implementation, used by `gait run` summaries and by the search; the scores
//! built on them are in [`crate::scores`], the events they count in [`crate::events`].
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

use crate::events::{brief_contacts, first_fall, heel_strikes, mean_stride, stride_count, time_to_stop};
use crate::scenario::{Scenario, SpeedRequest};
use crate::scores::Score;
use crate::signals::{detrend, mean, mean_cycle, moving_average, pearson, resample_periodic, rmse, roll, Signals, N};
use serde::Serialize;
use std::path::Path;

const JOINTS: [&str; 3] = ["hip", "knee", "ankle"];

/// The human reference: per joint (hip, knee, ankle) the mean over one cycle, N points, degrees;
/// and the vertical ground force over the cycle from heel strike, N points, body weights.
#[derive(Debug, Clone)]
pub struct Reference {
    pub mean: [Vec<f64>; 3],
    pub grf_vertical: Vec<f64>,
}

/// The human reference of a kinematics table and Perry's EMG norms beside it ([`EMG_FILE`]): what
/// a gait's metrics are judged against.
pub fn read_reference_and_norms(kinematics: &Path) -> Result<(Reference, Vec<(String, String)>), String> {
    let reference = Reference::read(kinematics)?;
    let norms = read_emg_norms(&kinematics.with_file_name(EMG_FILE))?;
    Ok((reference, norms))
}

/// Winter's ground forces, beside the kinematics table a [`Reference`] is read from.
pub const GRF_FILE: &str = "grf_winter_normal_cadence.csv";
/// Perry's EMG timing ([`read_emg_norms`]), in the same folder.
pub const EMG_FILE: &str = "emg_onoff_timing_normative.csv";

impl Reference {
    /// Read a reference table (columns: percent of the cycle, then mean, SD, flag for hip, knee
    /// and ankle, as `data/gait/kinematics_winter_normal_cadence.csv`), remove its linear drift
    /// and resample it to N points; the ground forces from [`GRF_FILE`] in the same folder
    /// (percent of the cycle, then the vertical mean in body weights).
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
        let grf_path = path.with_file_name(GRF_FILE);
        let mut r = csv::Reader::from_path(&grf_path).map_err(|e| format!("reference {}: {e}", grf_path.display()))?;
        let (mut pct, mut fy) = (Vec::new(), Vec::new());
        for rec in r.records() {
            let rec = rec.map_err(|e| format!("reference {}: {e}", grf_path.display()))?;
            let f = |i: usize| {
                rec.get(i)
                    .and_then(|x| x.parse::<f64>().ok())
                    .ok_or_else(|| format!("{}: bad number in column {}", grf_path.display(), i + 1))
            };
            pct.push(f(0)? / 100.0);
            fy.push(f(1)?);
        }
        Ok(Reference {
            mean,
            grf_vertical: resample_periodic(&pct, &fy),
        })
    }
}

/// Normative EMG on/off timing (Perry 1992) of the seed's right-leg muscles.
#[derive(Debug, Clone, Serialize)]
pub struct EmgMatch {
    pub muscle: String,
    /// on intervals in % of the cycle, as in the table
    pub normative_on: String,
    /// share of the cycle where "activation ≥ 25 % of its in-cycle peak" agrees with the table
    pub agreement: f64,
    /// the balanced agreement: the mean of the hit rate on the table's "on" bins and the rest
    /// rate on its "off" bins, "on" meaning activation ≥ 25 % of the in-cycle peak and ≥
    /// [`EMG_ON_FLOOR`]: a silent or an always-on muscle scores 0.5
    pub balanced: f64,
    /// share of the mean cycle with activation above 1/2 (issue 22: at most 40 % for any group)
    pub above_half: f64,
}

/// Activation below this counts as off in [`EmgMatch::balanced`], whatever the muscle's peak: a
/// muscle idling at the model's floor (0.01) has no timing.
pub const EMG_ON_FLOOR: f64 = 0.02;

/// The muscle groups whose Perry timing the physiological objective and issue 22's checks judge,
/// each the muscles of [`EMG_MAP`] it averages.
pub const EMG_GROUPS: [(&str, &[&str]); 7] = [
    ("soleus", &["soleus"]),
    ("gastrocnemii", &["gasmed", "gaslat"]),
    ("tibialis_anterior", &["tibant"]),
    ("vasti", &["vasint", "vaslat"]),
    ("glutei", &["glmax1", "glmax2", "glmax3", "glmed1", "glmed2", "glmed3"]),
    ("hamstrings", &["bflh", "semimem", "semiten"]),
    ("iliopsoas", &["iliacus"]),
];

/// A group's balanced agreement with Perry ([`EmgMatch::balanced`], averaged over its muscles).
#[derive(Debug, Clone, Serialize)]
pub struct GroupTiming {
    pub group: String,
    pub balanced: f64,
    /// the mean over its muscles of [`EmgMatch::above_half`]
    pub above_half: f64,
}

/// The groups of [`EMG_GROUPS`] from the per-muscle matches (a group without a match is left out).
pub fn group_timing(matches: &[EmgMatch]) -> Vec<GroupTiming> {
    EMG_GROUPS
        .iter()
        .filter_map(|(group, muscles)| {
            let of: Vec<&EmgMatch> = matches
                .iter()
                .filter(|e| muscles.iter().any(|m| e.muscle == format!("{m}_r")))
                .collect();
            let mean_of = |f: fn(&EmgMatch) -> f64| of.iter().map(|e| f(e)).sum::<f64>() / of.len() as f64;
            (!of.is_empty()).then(|| GroupTiming {
                group: group.to_string(),
                balanced: mean_of(|e| e.balanced),
                above_half: mean_of(|e| e.above_half),
            })
        })
        .collect()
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

/// [`EmgMatch::balanced`] of one mean cycle against an on mask.
fn balanced_agreement(cycle: &[f64], norm: &[bool]) -> f64 {
    let peak = cycle.iter().cloned().fold(0.0, f64::max);
    let threshold = (0.25 * peak).max(EMG_ON_FLOOR);
    let rate = |want: bool| {
        let bins: Vec<bool> = cycle
            .iter()
            .zip(norm)
            .filter(|(_, n)| **n == want)
            .map(|(x, _)| (*x >= threshold) == want)
            .collect();
        // a table without bins of this kind cannot be missed
        if bins.is_empty() {
            1.0
        } else {
            bins.iter().filter(|b| **b).count() as f64 / bins.len() as f64
        }
    };
    0.5 * (rate(true) + rate(false))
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
            balanced: balanced_agreement(&cycle, &norm),
            above_half: cycle.iter().filter(|x| **x > 0.5).count() as f64 / N as f64,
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
    /// pelvis forward travel from the start to the fall (or the end), m
    pub progress: f64,
    /// heel strikes from the start to the fall (or the end), the fewer of the two legs, and
    /// whether all of them alternate: what a search climbs before a gait reaches the window
    pub run_heel_strikes: usize,
    pub run_alternating: bool,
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
    /// the balanced agreement of each group of [`EMG_GROUPS`], and their mean (0 without timing)
    pub emg_groups: Vec<GroupTiming>,
    pub emg_balanced_agreement: f64,
    /// Pearson r of the right foot's mean vertical ground force over the cycle (from heel
    /// strike) with Winter's
    pub grf_shape: Option<f64>,
    /// mean of Σ Fmax·a³ over the window (N), when the body reports it
    pub mean_activation_cubed: Option<f64>,
    /// for each freeze window, how long after its start the body stopped ([`time_to_stop`]; the
    /// window's length if it did not), s: the score's g_stop
    pub freeze_stop_times: Vec<f64>,
    /// each freeze window's stop and restart (reported apart, as `gait run`'s `freezing`)
    #[serde(skip)]
    pub freezes: Vec<FreezeMetrics>,
    /// mean gross metabolic power over the window (W: the muscles' and the basal rate), when
    /// the body reports it
    pub metabolic_power: Option<f64>,
    /// gross metabolic cost of transport over the window (J/kg/m): the gross power over body
    /// mass × mean forward speed (none below 0.05 m/s)
    pub cost_of_transport: Option<f64>,
    /// the same for the muscles' power alone (the net cost: no basal share)
    pub net_cost_of_transport: Option<f64>,
    /// per joint (hip, knee, ankle of each leg): the muscles' positive and negative work per
    /// stride over the window, when the body reports joint powers and the leg has strides
    pub joint_work: Vec<JointWork>,
    /// the right foot's vertical ground force (body weights): its peak over the window, and on
    /// its mean stance from heel strike the two humps and the dip between them (human: humps
    /// ≈ 1.1–1.2, dip ≈ 0.7–0.8)
    pub vertical_grf: Option<VerticalGrf>,
    /// each speed the scenario requests ([`crate::scenario::Scenario::speed_requests`]) against
    /// the speed reached ([`speed_tracking`]); set by the caller, as the requests are the
    /// scenario's
    pub speed_tracking: Vec<SpeedTracking>,
    /// the gated score (see [`Score`])
    pub score: Score,
}

/// The right and left heel strikes alternate in time (R L R L …), at least two of them.
fn alternate(right: &[f64], left: &[f64]) -> bool {
    let mut all: Vec<(f64, bool)> = right
        .iter()
        .map(|&x| (x, true))
        .chain(left.iter().map(|&x| (x, false)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    all.len() >= 2 && all.windows(2).all(|w| w[0].1 != w[1].1)
}

/// The shape of a foot's vertical ground force over stance, in body weights.
#[derive(Debug, Clone, Default, Serialize)]
pub struct VerticalGrf {
    /// the highest value over the window (a heel-strike transient shows here)
    pub peak: f64,
    /// the mean cycle's highest value over 0–30 % of the cycle (loading)
    pub first_hump: f64,
    /// its lowest value between the humps
    pub mid_stance_dip: f64,
    /// its highest value over 30–65 % (push-off)
    pub second_hump: f64,
}

/// The muscles' work at one joint over a stride (J), from its power.
#[derive(Debug, Clone, Default, Serialize)]
pub struct JointWork {
    /// `hip_r`, `knee_r`, … `ankle_l`
    pub joint: String,
    pub positive: f64,
    pub negative: f64,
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
    // per foot: its heel strikes over the run, those in the window, and its brief contacts there
    let foot_events = |side: &str| -> Option<(Vec<f64>, Vec<f64>, usize)> {
        let (heel, toe) = foot_forces(side)?;
        let strikes = heel_strikes(t, heel, toe, body_weight);
        let in_window = strikes.iter().copied().filter(|x| *x >= window_start).collect();
        let load: Vec<f64> = heel.iter().zip(toe).map(|(h, t)| h + t).collect();
        Some((strikes, in_window, brief_contacts(t, &load, body_weight, window_start)))
    };
    let ((run_r, sr, brief_r), (run_l, sl, brief_l)) = (foot_events("r")?, foot_events("l")?);
    // from the start to the fall (or the end)
    let last = fall_at.unwrap_or(t.len() - 1);
    m.progress = tx[last] - tx[0];
    let until_fall = |strikes: &[f64]| -> Vec<f64> { strikes.iter().copied().filter(|x| *x <= t[last]).collect() };
    let (run_r, run_l) = (until_fall(&run_r), until_fall(&run_l));
    m.run_heel_strikes = run_r.len().min(run_l.len());
    m.run_alternating = alternate(&run_r, &run_l);
    m.brief_foot_contacts = brief_r + brief_l;
    m.heel_strikes_right = sr.len();
    m.heel_strikes_left = sl.len();
    let window = end - window_start;
    m.stride_count = stride_count(&sr, window).min(stride_count(&sl, window));
    m.alternating = alternate(&sr, &sl);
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
        m.emg_groups = group_timing(&m.emg_timing);
        if !m.emg_groups.is_empty() {
            m.emg_balanced_agreement = mean(m.emg_groups.iter().map(|g| g.balanced));
        }
    }
    if !holds.is_empty() {
        let speed = moving_average(t, g("pelvis.vx")?, 0.5);
        m.freeze_stop_times = holds
            .iter()
            .map(|&(on, off)| time_to_stop(t, &speed, on, off).unwrap_or(off - on))
            .collect();
        m.freezes = holds.iter().filter_map(|&w| freeze_metrics(s, w)).collect();
    }
    // the right foot's vertical ground force over its cycles
    if sr.len() >= 2 && !idx.is_empty() {
        let fy: Vec<f64> = lr.iter().map(|f| f / body_weight).collect();
        let cycle = mean_cycle(t, &fy, &sr);
        let over = |a: usize, b: usize| cycle[a..b].iter().cloned().enumerate().map(move |(i, v)| (a + i, v));
        let best = |it: &mut dyn Iterator<Item = (usize, f64)>| {
            it.fold((0, f64::NEG_INFINITY), |m, x| if x.1 > m.1 { x } else { m })
        };
        let (i1, first) = best(&mut over(0, N * 30 / 100));
        let (i2, second) = best(&mut over(N * 30 / 100, N * 65 / 100));
        let dip = cycle[i1..=i2.max(i1)].iter().cloned().fold(f64::INFINITY, f64::min);
        m.grf_shape = Some(pearson(&cycle, &reference.grf_vertical));
        m.vertical_grf = Some(VerticalGrf {
            peak: idx.iter().map(|&i| fy[i]).fold(f64::NEG_INFINITY, f64::max),
            first_hump: first,
            mid_stance_dip: dip,
            second_hump: second,
        });
    }
    // joint work per stride of each leg, from the window's mean stride
    let strides = [mean_stride(&sr), mean_stride(&sl)];
    for (side, stride) in ["r", "l"].iter().zip(strides) {
        let (Some(stride), Some((&a, &b))) = (stride, idx.first().zip(idx.last())) else {
            continue;
        };
        if t[b] <= t[a] {
            continue;
        }
        for joint in JOINTS {
            let Some(p) = g(&format!("joint.{joint}_{side}.power")) else {
                continue;
            };
            let (mut positive, mut negative) = (0.0, 0.0);
            for w in idx.windows(2) {
                let e = p[w[1]] * (t[w[1]] - t[w[0]]);
                if e > 0.0 {
                    positive += e;
                } else {
                    negative += e;
                }
            }
            let per_stride = stride / (t[b] - t[a]);
            m.joint_work.push(JointWork {
                joint: format!("{joint}_{side}"),
                positive: positive * per_stride,
                negative: negative * per_stride,
            });
        }
    }
    // energetics, per kg of the body that ran and per metre it went
    let mass = body_weight / crate::signals::STANDARD_GRAVITY;
    let window_mean = |c: &[f64]| mean(idx.iter().map(|&i| c[i]));
    if let (Some(cubed), false) = (g("effort.activation_cubed"), idx.is_empty()) {
        m.mean_activation_cubed = Some(window_mean(cubed));
    }
    if let (Some(gross), Some(net)) = (g("metabolics.power"), g("metabolics.muscle_power")) {
        if !idx.is_empty() {
            m.metabolic_power = Some(window_mean(gross));
            if m.mean_forward_speed > 0.05 {
                let per = mass * m.mean_forward_speed;
                m.cost_of_transport = Some(window_mean(gross) / per);
                m.net_cost_of_transport = Some(window_mean(net) / per);
            }
        }
    }
    m.score = Score::of(&m, end - t[0]);
    Some(m)
}

/// [`metrics`] of a run of `scenario`: from its scoring window, with its freeze windows and
/// speed requests.
pub fn scenario_metrics(
    s: &Signals,
    reference: &Reference,
    emg_norms: &[(String, String)],
    scenario: &Scenario,
) -> Option<GaitMetrics> {
    let mut m = metrics(
        s,
        reference,
        emg_norms,
        scenario.scoring_window_start(),
        &scenario.freeze_windows(),
    )?;
    m.speed_tracking = speed_tracking(s, &scenario.speed_requests());
    Some(m)
}

/// A requested walking speed against the speed reached.
#[derive(Debug, Clone, Default, Serialize, serde::Deserialize)]
pub struct SpeedTracking {
    pub from: f64,
    pub to: f64,
    pub requested: f64,
    /// the mean forward speed of the pelvis over the request's last half, at most its last
    /// [`SPEED_JUDGED_OVER`] s (none when the run ended before the request did)
    pub reached: Option<f64>,
    /// from `from` until the 1-s moving-average speed stays within [`SPEED_BAND`] of the request
    /// to [`SPEED_BAND_END`] s before its end (none when it does not, or the run ended first)
    pub time_to_reach: Option<f64>,
}

/// [`SpeedTracking::reached`] averages over at most this long (s; issue 23: the last 10 s).
pub const SPEED_JUDGED_OVER: f64 = 10.0;
/// A requested speed is reached within this much (m/s; issue 23: ±0.1).
pub const SPEED_BAND: f64 = 0.1;
/// The band is not checked over a request's last half second: the centred 1-s average there
/// already sees the next request.
pub const SPEED_BAND_END: f64 = 0.5;

/// Each request against the pelvis speed of a run's signals.
pub fn speed_tracking(s: &Signals, requests: &[SpeedRequest]) -> Vec<SpeedTracking> {
    let t = &s.time;
    let (Some(tx), Some(vx), Some(&end)) = (s.get("body.pelvis.tx"), s.get("body.pelvis.vx"), t.last()) else {
        return Vec::new();
    };
    let average = moving_average(t, vx, 1.0);
    let dt = if t.len() > 1 { t[1] - t[0] } else { 0.0 };
    requests
        .iter()
        .map(|r| {
            let ran = end >= r.to - dt - 1e-9;
            let from = r.from.max(r.to - SPEED_JUDGED_OVER).max(0.5 * (r.from + r.to));
            let judged: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= from && t[i] < r.to).collect();
            let reached = match (ran, judged.first(), judged.last()) {
                (true, Some(&a), Some(&b)) if t[b] > t[a] => Some((tx[b] - tx[a]) / (t[b] - t[a])),
                _ => None,
            };
            let band: Vec<usize> = (0..t.len())
                .filter(|&i| t[i] >= r.from && t[i] < r.to - SPEED_BAND_END)
                .collect();
            let time_to_reach = match band.iter().rposition(|&i| (average[i] - r.speed).abs() > SPEED_BAND) {
                _ if !ran || band.is_empty() => None,
                None => Some(0.0),
                Some(k) => band.get(k + 1).map(|&i| t[i] - r.from),
            };
            SpeedTracking {
                from: r.from,
                to: r.to,
                requested: r.speed,
                reached,
                time_to_reach,
            }
        })
        .collect()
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
    /// standing, from [`STANDING_AFTER`] s after `on` to `off`: the harness' mean share of the
    /// body weight, and how far any heel or toe marker moved forward or back (m; the largest
    /// range of the four)
    pub standing_harness_share: Option<f64>,
    pub standing_feet_motion: Option<f64>,
    /// standing, over the same span: the mean lift of the higher heel (m), each heel marker's
    /// height above the lowest it had in the run (its height on the ground: every run that
    /// walks into a freeze strikes the floor with both heels)
    pub standing_heel_lift: Option<f64>,
    /// the pelvis' forward travel from `off` to the run's end or fall (m; 0 for a run that ends
    /// before `off`): how far a restart walked, also when it fell
    pub travel_after: f64,
    /// from `off` to the first heel strike of either foot after it (s; None without one, or
    /// without the feet's forces)
    pub first_heel_strike_after: Option<f64>,
}

/// A frozen body is judged standing from this long after the command (s): the stop takes a step.
pub const STANDING_AFTER: f64 = 1.0;

/// The mean forward speed over a run's last 3 s (m/s, from the pelvis' travel; 0 for a run
/// shorter than a step), None without the pelvis signal.
pub fn final_speed(s: &Signals) -> Option<f64> {
    let t = &s.time;
    let tx = s.get("body.pelvis.tx")?;
    let (b, end) = (t.len().checked_sub(1)?, *t.last()?);
    // the time stamps rise: the last 3 s are a suffix
    let a = t.partition_point(|x| *x < end - 3.0);
    Some(if t[b] > t[a] {
        (tx[b] - tx[a]) / (t[b] - t[a])
    } else {
        0.0
    })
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
    let standing: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] >= on + STANDING_AFTER && t[i] < off)
        .collect();
    let standing_harness_share = match (s.get("body.harness.force"), s.body_weight) {
        (Some(h), Some(w)) if !standing.is_empty() => Some(mean(standing.iter().map(|&i| h[i])) / w),
        _ => None,
    };
    let standing_feet_motion = ["heel_r", "toe_r", "heel_l", "toe_l"]
        .iter()
        .map(|m| {
            let x = s.get(&format!("body.marker.{m}.x"))?;
            let (lo, hi) = standing
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &i| {
                    (lo.min(x[i]), hi.max(x[i]))
                });
            (!standing.is_empty()).then_some(hi - lo)
        })
        .collect::<Option<Vec<f64>>>()
        .map(|r| r.into_iter().fold(0.0, f64::max));
    let standing_heel_lift = match (s.get("body.marker.heel_r.y"), s.get("body.marker.heel_l.y")) {
        (Some(r), Some(l)) if !standing.is_empty() => {
            let ground = |y: &[f64]| y.iter().copied().fold(f64::INFINITY, f64::min);
            let (gr, gl) = (ground(r), ground(l));
            Some(mean(standing.iter().map(|&i| (r[i] - gr).max(l[i] - gl))))
        }
        _ => None,
    };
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
        final_speed: final_speed(s)?,
        standing_harness_share,
        standing_feet_motion,
        standing_heel_lift,
        travel_after: travel_after(t, s.get("body.pelvis.tx")?, off),
        first_heel_strike_after: first_heel_strike_after(s, off),
    })
}

/// From `off` to the first heel strike of either foot at or after it ([`heel_strikes`]), s; None
/// without one, or without the feet's forces or the body weight.
pub fn first_heel_strike_after(s: &Signals, off: f64) -> Option<f64> {
    let weight = s.body_weight?;
    ["r", "l"]
        .iter()
        .filter_map(|side| {
            let heel = s.get(&format!("body.foot_{side}.heel.force"))?;
            let toe = s.get(&format!("body.foot_{side}.toe.force"))?;
            heel_strikes(&s.time, heel, toe, weight).into_iter().find(|&x| x >= off)
        })
        .reduce(f64::min)
        .map(|x| x - off)
}

/// The pelvis' forward travel from `off` to the last sample (m; 0 when the run ends before it).
fn travel_after(t: &[f64], tx: &[f64], off: f64) -> f64 {
    let from = t.partition_point(|x| *x < off);
    match (tx.get(from), tx.last()) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    }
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
    fn the_balanced_agreement_gives_silent_and_always_on_muscles_one_half() {
        let norm = on_mask("0-24;94-100").unwrap();
        let silent = vec![0.01; N];
        let always = vec![0.8; N];
        assert_eq!(balanced_agreement(&silent, &norm), 0.5);
        assert_eq!(balanced_agreement(&always, &norm), 0.5);
        let exact: Vec<f64> = norm.iter().map(|&on| if on { 0.6 } else { 0.05 }).collect();
        assert_eq!(balanced_agreement(&exact, &norm), 1.0);
        let inverse: Vec<f64> = norm.iter().map(|&on| if on { 0.05 } else { 0.6 }).collect();
        assert_eq!(balanced_agreement(&inverse, &norm), 0.0);
        // on for half its bins and off everywhere else: hit ½, rest 1
        let mut half = vec![0.01; N];
        let on_bins: Vec<usize> = (0..N).filter(|&k| norm[k]).collect();
        for &k in &on_bins[..on_bins.len() / 2] {
            half[k] = 0.5;
        }
        let b = balanced_agreement(&half, &norm);
        assert!((b - 0.75).abs() < 0.01, "{b}");
    }

    #[test]
    fn the_reference_carries_winters_vertical_ground_force() {
        let r = reference();
        assert_eq!(r.grf_vertical.len(), N);
        // two humps above one body weight around a mid-stance dip, nothing in swing
        let peak = r.grf_vertical.iter().cloned().fold(0.0, f64::max);
        assert!((1.0..1.3).contains(&peak), "peak {peak} BW");
        assert!(
            r.grf_vertical[30] < 0.9 && r.grf_vertical[80].abs() < 0.02,
            "{:?}",
            r.grf_vertical
        );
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
