//! Gait events in a run's signals: heel strikes and brief contacts of each foot, strides, falls
//! (also fed sample by sample, to stop a search's episode), and the stop of a freeze.

/// How long a foot must be off the ground (heel and toes below 5 % of body weight) before its
/// next heel contact counts as a heel strike: a swing, not a bounce or a heel that lifts and
/// falls again under a loaded forefoot (the freezing run's bouncing heel counted as 1 154 steps
/// per minute before). Human swing lasts ≈ 0.4 s; 0.1 s keeps any real step.
pub const MIN_SWING: f64 = 0.1;

/// Heel strikes of one foot: the heel force crossing 5 % of body weight upwards after the whole
/// foot has been unloaded for at least [`MIN_SWING`] since the previous strike (or the start).
pub fn heel_strikes(time: &[f64], heel: &[f64], toe: &[f64], body_weight: f64) -> Vec<f64> {
    let level = 0.05 * body_weight;
    let mut strikes = Vec::new();
    let (mut off_since, mut swung) = (None, false);
    for i in 0..time.len().min(heel.len()).min(toe.len()) {
        if heel[i] + toe[i] < level {
            let since = *off_since.get_or_insert(time[i]);
            swung |= time[i] - since >= MIN_SWING;
        } else {
            off_since = None;
        }
        if i > 0 && heel[i - 1] < level && heel[i] >= level && swung {
            strikes.push(time[i]);
            swung = false;
        }
    }
    strikes
}

/// Contacts of one foot (its `load` over 5 % of body weight) that begin at or after `from` and
/// end within [`MIN_SWING`]: shorter than any stance.
pub fn brief_contacts(t: &[f64], load: &[f64], body_weight: f64, from: f64) -> usize {
    let level = 0.05 * body_weight;
    let mut began = None;
    let mut count = 0;
    for (i, (&ti, &f)) in t.iter().zip(load).enumerate() {
        let on = f >= level;
        let was = i > 0 && load[i - 1] >= level;
        if on && !was {
            began = Some(ti);
        } else if !on && was {
            if let Some(b) = began.take() {
                count += (b >= from && ti - b < MIN_SWING) as usize;
            }
        }
    }
    count
}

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
pub fn mean_stride(strikes: &[f64]) -> Option<f64> {
    let n = strikes.len();
    (n >= 2).then(|| (strikes[n - 1] - strikes[0]) / (n - 1) as f64)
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

/// How long after `on` the forward `speed` (its 0.5 s moving average) first falls under
/// 0.1 m/s, if it does before `off`: the stop of a freeze.
pub fn time_to_stop(t: &[f64], speed: &[f64], on: f64, off: f64) -> Option<f64> {
    (0..t.len())
        .find(|&i| t[i] >= on && speed[i] < 0.1)
        .map(|i| t[i] - on)
        .filter(|d| on + d < off)
}
