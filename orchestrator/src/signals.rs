//! A run's signals by column name, and the signal maths the metrics and plots share
//! (resampling, cycles, correlations, moving averages).

use crate::signal_writer::SignalFormat;
use std::collections::HashMap;
use std::path::Path;

/// A run folder's `summary.json` (`Null` when it has none or it does not parse: a run killed
/// before writing it).
pub fn read_run_summary(folder: &Path) -> serde_json::Value {
    std::fs::read_to_string(folder.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or_default()
}

/// Points per gait cycle in every resampled cycle.
pub const N: usize = 100;

/// g₀ (m/s²): a body's weight is its mass times this, whatever gravity a run simulates.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// A run's signals by column name.
pub struct Signals {
    pub time: Vec<f64>,
    columns: HashMap<String, Vec<f64>>,
    /// the weight of the body that made them (N), where known: the metrics need it
    pub body_weight: Option<f64>,
}

impl Signals {
    /// Read a run's signals: `signals.csv` (a last row without its line end, a run killed while
    /// writing, is left out: every row read is whole) or an Arrow IPC stream (`.arrows`,
    /// [`crate::signal_writer`]; a stream cut short keeps its whole batches).
    pub fn read(path: &Path) -> Result<Signals, String> {
        if path.extension().is_some_and(|e| e == "arrows") {
            return Self::read_arrow(path);
        }
        let mut bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        if let Some(end) = bytes.iter().rposition(|&b| b == b'\n') {
            bytes.truncate(end + 1);
        }
        let mut r = csv::Reader::from_reader(bytes.as_slice());
        let names: Vec<String> = r
            .headers()
            .map_err(|e| e.to_string())?
            .iter()
            .map(String::from)
            .collect();
        let mut cols = vec![Vec::new(); names.len()];
        for rec in r.records() {
            let rec = rec.map_err(|e| format!("{}: {e}", path.display()))?;
            for (c, f) in cols.iter_mut().zip(rec.iter()) {
                c.push(f.parse::<f64>().unwrap_or(f64::NAN));
            }
        }
        let time = cols.first().cloned().unwrap_or_default();
        Ok(Signals {
            time,
            columns: names.into_iter().zip(cols).collect(),
            body_weight: None,
        })
    }

    fn read_arrow(path: &Path) -> Result<Signals, String> {
        use arrow_array::Float64Array;
        let bad = |e: &dyn std::fmt::Display| format!("{}: not a stream of signals: {e}", path.display());
        let file = std::fs::File::open(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let reader =
            arrow_ipc::reader::StreamReader::try_new(std::io::BufReader::new(file), None).map_err(|e| bad(&e))?;
        let names: Vec<String> = reader.schema().fields().iter().map(|f| f.name().clone()).collect();
        let mut cols = vec![Vec::new(); names.len()];
        for batch in reader {
            // a stream cut short (a killed run) ends in a partial batch: the whole ones are kept
            let Ok(batch) = batch else { break };
            for (c, column) in cols.iter_mut().zip(batch.columns()) {
                let values = column
                    .as_any()
                    .downcast_ref::<Float64Array>()
                    .ok_or_else(|| bad(&"a column is not Float64"))?;
                c.extend_from_slice(values.values());
            }
        }
        Ok(Signals {
            time: cols.first().cloned().unwrap_or_default(),
            columns: names.into_iter().zip(cols).collect(),
            body_weight: None,
        })
    }

    /// A run folder's signals (the file its `summary.json` names, else `signals.csv` or
    /// `signals.arrows`, whichever it holds), with the body weight the summary records.
    pub fn read_run(folder: &Path) -> Result<Signals, String> {
        Self::read_run_with(folder, &read_run_summary(folder))
    }

    /// The same with the folder's summary already read ([`read_run_summary`]).
    pub fn read_run_with(folder: &Path, summary: &serde_json::Value) -> Result<Signals, String> {
        let named = summary["signals"]
            .as_str()
            .map(|n| folder.join(n))
            .filter(|p| p.is_file());
        let file = named.unwrap_or_else(|| {
            let arrow = folder.join(SignalFormat::Arrow.file_name());
            if arrow.is_file() && !folder.join(SignalFormat::Csv.file_name()).is_file() {
                arrow
            } else {
                folder.join(SignalFormat::Csv.file_name())
            }
        });
        Ok(Signals::read(&file)?.with_body_weight(summary["body_weight"].as_f64()))
    }

    /// Signals made in memory (tests, synthetic trajectories).
    pub fn from_columns(time: Vec<f64>, columns: Vec<(String, Vec<f64>)>) -> Signals {
        Signals {
            time,
            columns: columns.into_iter().collect(),
            body_weight: None,
        }
    }

    /// The same signals with one more column (or one replaced).
    pub fn with_column(mut self, name: &str, values: Vec<f64>) -> Signals {
        self.columns.insert(name.to_string(), values);
        self
    }

    /// The same signals, made by a body of this weight (N).
    pub fn with_body_weight(self, body_weight: Option<f64>) -> Signals {
        Signals { body_weight, ..self }
    }

    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.columns.get(name).map(|v| v.as_slice())
    }

    /// Every signal by name, in no particular order.
    pub fn columns(&self) -> impl Iterator<Item = (&str, &[f64])> {
        self.columns.iter().map(|(n, v)| (n.as_str(), v.as_slice()))
    }

    /// The samples at times ≤ `end`.
    pub fn until(&self, end: f64) -> Signals {
        let n = self.time.iter().take_while(|t| **t <= end + 1e-9).count();
        Signals {
            time: self.time[..n].to_vec(),
            columns: self.columns.iter().map(|(k, v)| (k.clone(), v[..n].to_vec())).collect(),
            body_weight: self.body_weight,
        }
    }
}

/// Remove the linear drift so the first and last samples agree.
pub(crate) fn detrend(x: &[f64], y: &[f64]) -> Vec<f64> {
    let (x0, x1) = (x[0], x[x.len() - 1]);
    let (y0, y1) = (y[0], y[y.len() - 1]);
    x.iter()
        .zip(y)
        .map(|(xi, yi)| yi - (y1 - y0) * (xi - x0) / (x1 - x0))
        .collect()
}

/// Linear resampling of y(x), x ∈ [0, 1], onto N points φ = k/N.
pub(crate) fn resample_periodic(x: &[f64], y: &[f64]) -> Vec<f64> {
    (0..N).map(|k| interp(x, y, k as f64 / N as f64)).collect()
}

pub(crate) fn interp(x: &[f64], y: &[f64], t: f64) -> f64 {
    let i = x.partition_point(|v| *v <= t).clamp(1, x.len() - 1);
    let (x0, x1) = (x[i - 1], x[i]);
    let w = if x1 > x0 {
        ((t - x0) / (x1 - x0)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    y[i - 1] + w * (y[i] - y[i - 1])
}

pub(crate) fn pearson(a: &[f64], b: &[f64]) -> f64 {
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

pub(crate) fn rmse(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

pub(crate) fn roll(v: &[f64], k: usize) -> Vec<f64> {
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

pub(crate) fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        0.0
    } else {
        s / n as f64
    }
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
