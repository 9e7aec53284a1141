//! PNG plots of a run, in the spirit of the seed's figures: the CPG layers and sensory signals,
//! muscle activations by group, joint angles against the human mean ± SD over a gait cycle,
//! pelvis height and speed, requested against walked speed, and a stick-figure filmstrip coloured by activation. They read the
//! run's signals (`signals.csv` or `signals.arrows`), so `gait plot <folder>` can redraw any run.

use crate::events::heel_strikes;
use crate::metrics::{SpeedTracking, SPEED_BAND};
use crate::signals::Signals;

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

const FONT_CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

/// plotters' pure-Rust text needs a TTF registered once per process.
fn register_font() -> Result<(), String> {
    static DONE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    DONE.get_or_init(|| {
        let bytes = FONT_CANDIDATES
            .iter()
            .find_map(|p| std::fs::read(p).ok())
            .ok_or("no DejaVu Sans font for the plots: install fonts-dejavu-core (tools/setup.sh does)")?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| "the DejaVu Sans font cannot be read".to_string())
    })
    .clone()
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("plotting: {e:?}")
}

fn range(values: &[&[f64]]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        for &x in v.iter().filter(|x| x.is_finite()) {
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-6);
    (lo - pad, hi + pad)
}

type Chart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A titled chart with its mesh drawn: the one layout every panel shares.
fn chart<'a, 'b>(
    area: &'a Area<'b>,
    title: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
) -> Result<Chart<'a, 'b>, String> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 15))
        .margin(6)
        .x_label_area_size(22)
        .y_label_area_size(48)
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_labels(6)
        .y_labels(5)
        .label_style(("sans-serif", 11))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// One panel: lines over time, optional shaded windows.
fn panel(
    area: &Area,
    title: &str,
    t: &[f64],
    lines: &[(String, &[f64], RGBColor)],
    shade: &[(f64, f64)],
) -> Result<(), String> {
    let xy: Vec<(String, &[f64], &[f64], RGBColor)> = lines.iter().map(|(n, v, c)| (n.clone(), t, *v, *c)).collect();
    panel_xy(area, title, &xy, shade)
}

/// One panel of lines, each with its own time axis.
fn panel_xy(
    area: &Area,
    title: &str,
    lines: &[(String, &[f64], &[f64], RGBColor)],
    shade: &[(f64, f64)],
) -> Result<(), String> {
    let (y0, y1) = range(&lines.iter().map(|l| l.2).collect::<Vec<_>>());
    let t0 = lines
        .iter()
        .filter_map(|l| l.1.first().copied())
        .fold(f64::INFINITY, f64::min);
    let t1 = lines
        .iter()
        .filter_map(|l| l.1.last().copied())
        .fold(f64::NEG_INFINITY, f64::max);
    let (t0, t1) = if t0.is_finite() && t1 > t0 {
        (t0, t1)
    } else {
        (0.0, 1.0)
    };
    let mut chart = chart(area, title, t0..t1, y0..y1)?;
    for &(a, b) in shade {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(a, y0), (b, y1)],
                RGBColor(225, 225, 225).filled(),
            )))
            .map_err(err)?;
    }
    for (name, t, v, color) in lines {
        let c = *color;
        chart
            .draw_series(LineSeries::new(
                t.iter().zip(v.iter()).map(|(a, b)| (*a, *b)),
                c.stroke_width(1),
            ))
            .map_err(err)?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], c));
    }
    if lines.len() > 1 {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(("sans-serif", 10))
            .background_style(WHITE.mix(0.7))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

const RED: RGBColor = RGBColor(214, 39, 40);
const BLUE: RGBColor = RGBColor(31, 119, 180);
const GREEN: RGBColor = RGBColor(44, 160, 44);
const ORANGE: RGBColor = RGBColor(255, 127, 14);
const PURPLE: RGBColor = RGBColor(148, 103, 189);
const GREY: RGBColor = RGBColor(90, 90, 90);
const PALETTE: [RGBColor; 6] = [RED, BLUE, GREEN, ORANGE, PURPLE, GREY];

const CPGS: [&str; 4] = ["hip1", "hip2", "knee", "ankle"];

/// Muscle groups of one leg, as the contract wires them.
pub const GROUPS: [(&str, &[&str]); 8] = [
    ("hip1 flex (hip flexors)", &["iliacus", "psoas"]),
    (
        "hip1 ext (glutei)",
        &["glmax1", "glmax2", "glmax3", "glmed1", "glmed2", "glmed3"],
    ),
    ("hip2 flex (rectus femoris)", &["recfem"]),
    ("hip2 ext (hamstrings)", &["bflh", "semimem", "semiten"]),
    ("knee flex (gastrocnemii, bfsh)", &["gasmed", "gaslat", "bfsh"]),
    ("knee ext (vasti)", &["vasint", "vaslat", "vasmed"]),
    ("ankle flex (dorsiflexors)", &["tibant", "edl", "ehl"]),
    ("ankle ext (soleus)", &["soleus"]),
];

fn save(path: &Path, w: u32, h: u32, draw: impl FnOnce(&Area) -> Result<(), String>) -> Result<PathBuf, String> {
    let root = BitMapBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    draw(&root)?;
    root.present()
        .map_err(|e| format!("writing {}: {e:?}", path.display()))?;
    Ok(path.to_path_buf())
}

/// Horizontal bars of fractions (0–1), one per (label, fraction, note), top to bottom: the
/// robustness report's share of trials that walked, per kind.
pub fn fraction_bars(path: &Path, title: &str, bars: &[(String, f64, String)]) -> Result<PathBuf, String> {
    register_font()?;
    let n = bars.len().max(1);
    save(path, 760, 60 + 34 * n as u32, |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(24)
            .build_cartesian_2d(0.0..1.0, 0.0..n as f64)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_y_mesh()
            .disable_y_axis()
            .x_labels(6)
            .x_label_formatter(&|x| format!("{:.0} %", 100.0 * x))
            .label_style(("sans-serif", 11))
            .draw()
            .map_err(err)?;
        for (i, (label, fraction, note)) in bars.iter().enumerate() {
            // the first bar on top
            let y = (n - 1 - i) as f64;
            let colour = if *fraction >= 0.999 {
                RGBColor(120, 190, 120)
            } else if *fraction > 0.0 {
                RGBColor(240, 190, 100)
            } else {
                RGBColor(230, 120, 110)
            };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(0.0, y + 0.15), (fraction.clamp(0.0, 1.0).max(0.004), y + 0.85)],
                    colour.filled(),
                )))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{label}: {note}"),
                    (0.01, y + 0.68),
                    ("sans-serif", 13).into_font().color(&BLACK),
                )))
                .map_err(err)?;
        }
        Ok(())
    })
}

fn need<'a>(s: &'a Signals, name: &str) -> Result<&'a [f64], String> {
    s.get(name)
        .ok_or_else(|| format!("the run's signals have no column {name}"))
}

fn cpg_layers(s: &Signals, dir: &Path, shade: &[(f64, f64)]) -> Result<PathBuf, String> {
    save(&dir.join("cpg_layers.png"), 1500, 1000, |root| {
        let cells = root.split_evenly((4, 3));
        for (i, c) in CPGS.iter().enumerate() {
            for (j, layer) in ["rg", "pf", "mn"].iter().enumerate() {
                let f = need(s, &format!("cpg.r.{c}.flex.{layer}"))?;
                let e = need(s, &format!("cpg.r.{c}.ext.{layer}"))?;
                let title = format!("right {c}: {}", layer.to_uppercase());
                panel(
                    &cells[i * 3 + j],
                    &title,
                    &s.time,
                    &[("flex".into(), f, RED), ("ext".into(), e, BLUE)],
                    shade,
                )?;
            }
        }
        Ok(())
    })
}

fn sensors(s: &Signals, dir: &Path, shade: &[(f64, f64)]) -> Result<PathBuf, String> {
    save(&dir.join("sensors.png"), 1500, 700, |root| {
        let cells = root.split_evenly((2, 3));
        for (k, c) in CPGS.iter().enumerate() {
            let f = need(s, &format!("cpg.r.{c}.flex.ia"))?;
            let e = need(s, &format!("cpg.r.{c}.ext.ia"))?;
            panel(
                &cells[k],
                &format!("right {c}: Ia"),
                &s.time,
                &[("flex".into(), f, RED), ("ext".into(), e, BLUE)],
                shade,
            )?;
        }
        let ground: Vec<(String, &[f64], RGBColor)> = vec![
            ("GB right".into(), need(s, "cpg.r.gb")?, RED),
            ("GF right".into(), need(s, "cpg.r.gf")?, ORANGE),
            ("GB left".into(), need(s, "cpg.l.gb")?, BLUE),
            ("GF left".into(), need(s, "cpg.l.gf")?, PURPLE),
        ];
        panel(&cells[4], "ground contact (GB heel, GF toes)", &s.time, &ground, shade)?;
        panel(
            &cells[5],
            "trunk (FB back, FF forward)",
            &s.time,
            &[
                ("FB".into(), need(s, "cpg.fb")?, GREEN),
                ("FF".into(), need(s, "cpg.ff")?, GREY),
            ],
            shade,
        )
    })
}

fn activations(s: &Signals, dir: &Path, shade: &[(f64, f64)]) -> Result<PathBuf, String> {
    save(&dir.join("activations.png"), 1500, 900, |root| {
        let cells = root.split_evenly((4, 2));
        for (k, (title, muscles)) in GROUPS.iter().enumerate() {
            let mut lines = Vec::new();
            for (i, m) in muscles.iter().enumerate() {
                lines.push((
                    m.to_string(),
                    need(s, &format!("body.muscle.{m}_r.activation"))?,
                    PALETTE[i % PALETTE.len()],
                ));
            }
            panel(
                &cells[k],
                &format!("right {title}: activation (one excitation per group)"),
                &s.time,
                &lines,
                shade,
            )?;
        }
        Ok(())
    })
}

fn pelvis(s: &Signals, dir: &Path, shade: &[(f64, f64)]) -> Result<PathBuf, String> {
    let vx = need(s, "body.pelvis.vx")?;
    let avg = crate::signals::moving_average(&s.time, vx, 0.5);
    save(&dir.join("pelvis.png"), 1200, 700, |root| {
        let cells = root.split_evenly((2, 1));
        panel(
            &cells[0],
            "pelvis height (m)",
            &s.time,
            &[("pelvis.ty".into(), need(s, "body.pelvis.ty")?, GREY)],
            shade,
        )?;
        panel(
            &cells[1],
            "pelvis forward speed (m/s)",
            &s.time,
            &[
                ("pelvis.vx".into(), vx, BLUE),
                ("0.5 s moving average".into(), &avg, RED),
            ],
            shade,
        )
    })
}

/// The requested speeds against the pelvis' speed over time, and each request's reached speed
/// against it (the ±[`SPEED_BAND`] band shaded).
fn speed(s: &Signals, dir: &Path, tracking: &[SpeedTracking], shade: &[(f64, f64)]) -> Result<PathBuf, String> {
    let vx = need(s, "body.pelvis.vx")?;
    let avg = crate::signals::moving_average(&s.time, vx, 1.0);
    let (t, v): (Vec<f64>, Vec<f64>) = tracking
        .iter()
        .flat_map(|r| [(r.from, r.requested), (r.to, r.requested)])
        .unzip();
    save(&dir.join("speed.png"), 1200, 500, |root| {
        let cells = root.split_evenly((1, 2));
        panel_xy(
            &cells[0],
            "requested and walked speed (m/s)",
            &[
                ("requested".into(), &t, &v, RED),
                ("pelvis, 1 s moving average".into(), &s.time, &avg, BLUE),
            ],
            shade,
        )?;
        let reached: Vec<(f64, f64)> = tracking
            .iter()
            .filter_map(|r| r.reached.map(|x| (r.requested, x)))
            .collect();
        let all: Vec<f64> = tracking
            .iter()
            .flat_map(|r| [r.requested, r.reached.unwrap_or(r.requested)])
            .collect();
        let (lo, hi) = range(&[&all]);
        let (lo, hi) = (lo.min(0.0), hi + SPEED_BAND);
        let mut chart = chart(&cells[1], "reached against requested speed (m/s)", lo..hi, lo..hi)?;
        chart
            .draw_series(std::iter::once(Polygon::new(
                vec![
                    (lo, lo - SPEED_BAND),
                    (hi, hi - SPEED_BAND),
                    (hi, hi + SPEED_BAND),
                    (lo, lo + SPEED_BAND),
                ],
                RGBColor(225, 225, 225).filled(),
            )))
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new([(lo, lo), (hi, hi)], GREY.stroke_width(1)))
            .map_err(err)?;
        chart
            .draw_series(reached.iter().map(|&p| Circle::new(p, 4, BLUE.filled())))
            .map_err(err)?;
        Ok(())
    })
}

/// One row of the human reference: % of the cycle, mean and SD (degrees) of hip, knee, ankle.
type ReferenceRow = (f64, [f64; 3], [f64; 3]);

/// The human reference (Winter) on 0..100 % of the cycle, from its kinematics table.
fn reference_rows(path: &Path) -> Result<Vec<ReferenceRow>, String> {
    let mut r = csv::Reader::from_path(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut out = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| e.to_string())?;
        let f = |i: usize| rec.get(i).and_then(|x| x.parse::<f64>().ok()).unwrap_or(f64::NAN);
        out.push((f(0), [f(1), f(4), f(7)], [f(2), f(5), f(8)]));
    }
    Ok(out)
}

/// The right heel strikes from `from` on: the cycles the per-cycle plots average.
fn right_strikes(s: &Signals, from: f64) -> Result<Vec<f64>, String> {
    let weight = s
        .body_weight
        .ok_or("the run's summary records no body weight: no gait cycles to plot")?;
    Ok(heel_strikes(
        &s.time,
        need(s, "body.foot_r.heel.force")?,
        need(s, "body.foot_r.toe.force")?,
        weight,
    )
    .into_iter()
    .filter(|t| *t >= from)
    .collect())
}

/// A signal over each cycle between consecutive `strikes`, on 0, 2, …, 100 % of the cycle.
fn cycles(s: &Signals, v: &[f64], strikes: &[f64]) -> Vec<Vec<f64>> {
    strikes
        .windows(2)
        .map(|w| {
            (0..=50)
                .map(|p| {
                    let t = w[0] + (w[1] - w[0]) * p as f64 / 50.0;
                    v[s.time.partition_point(|x| *x < t).min(v.len() - 1)]
                })
                .collect()
        })
        .collect()
}

/// One panel of a signal's cycles (red) over a human mean (grey) ± SD (band), on 0..100 %.
fn cycle_panel(
    area: &Area,
    title: &str,
    pct: &[f64],
    human: (&[f64], &[f64]),
    cycles: &[Vec<f64>],
) -> Result<(), String> {
    let band_lo: Vec<f64> = human.0.iter().zip(human.1).map(|(m, sd)| m - sd).collect();
    let band_hi: Vec<f64> = human.0.iter().zip(human.1).map(|(m, sd)| m + sd).collect();
    let mut all: Vec<&[f64]> = vec![&band_lo, &band_hi];
    all.extend(cycles.iter().map(|c| c.as_slice()));
    let (y0, y1) = range(&all);
    let mut chart = chart(area, title, 0.0..100.0, y0..y1)?;
    let poly: Vec<(f64, f64)> = pct
        .iter()
        .zip(&band_hi)
        .map(|(a, b)| (*a, *b))
        .chain(pct.iter().zip(&band_lo).rev().map(|(a, b)| (*a, *b)))
        .collect();
    chart
        .draw_series(std::iter::once(Polygon::new(poly, RGBColor(200, 200, 200).filled())))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            pct.iter().zip(human.0).map(|(p, m)| (*p, *m)),
            GREY.stroke_width(2),
        ))
        .map_err(err)?;
    for c in cycles {
        chart
            .draw_series(LineSeries::new(
                c.iter().enumerate().map(|(i, v)| (i as f64 * 2.0, *v)),
                RED.stroke_width(1),
            ))
            .map_err(err)?;
    }
    Ok(())
}

fn joint_angles(s: &Signals, dir: &Path, reference: &Path, shade: &[(f64, f64)], from: f64) -> Result<PathBuf, String> {
    let deg = 180.0 / std::f64::consts::PI;
    let joints = ["hip", "knee", "ankle"];
    let angle = |j: &str, side: &str| -> Result<Vec<f64>, String> {
        Ok(need(s, &format!("body.joint.{j}_{side}.angle"))?
            .iter()
            .map(|x| x * deg)
            .collect())
    };
    let refs = reference_rows(reference)?;
    let strikes = right_strikes(s, from)?;
    save(&dir.join("joint_angles.png"), 1500, 800, |root| {
        let cells = root.split_evenly((2, 3));
        for (k, j) in joints.iter().enumerate() {
            let (r, l) = (angle(j, "r")?, angle(j, "l")?);
            panel(
                &cells[k],
                &format!("{j} angle (deg) over time"),
                &s.time,
                &[("right".into(), &r, RED), ("left".into(), &l, BLUE)],
                shade,
            )?;
            // one gait cycle: right heel strike to right heel strike, human mean ± SD behind
            let pct: Vec<f64> = refs.iter().map(|x| x.0).collect();
            let (mean, sd): (Vec<f64>, Vec<f64>) = refs.iter().map(|x| (x.1[k], x.2[k])).unzip();
            let cycles = cycles(s, &r, &strikes);
            let title = if cycles.is_empty() {
                format!("{j}: no complete gait cycle after {from} s (human mean ± SD)")
            } else {
                format!("{j}: {} right cycles after {from} s vs human mean ± SD", cycles.len())
            };
            cycle_panel(&cells[3 + k], &title, &pct, (&mean, &sd), &cycles)?;
        }
        Ok(())
    })
}

/// The right foot's ground force over its cycles (vertical and fore-aft, in body weights)
/// against Winter's mean ± SD (`data/gait/grf_winter_normal_cadence.csv`).
fn ground_forces(s: &Signals, dir: &Path, reference: &Path, from: f64) -> Result<PathBuf, String> {
    let path = reference.with_file_name(crate::metrics::GRF_FILE);
    let mut r = csv::Reader::from_path(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut human: Vec<[f64; 5]> = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| e.to_string())?;
        let f = |i: usize| rec.get(i).and_then(|x| x.parse::<f64>().ok()).unwrap_or(f64::NAN);
        human.push([f(0), f(1), f(2), f(4), f(5)]);
    }
    let weight = s.body_weight.ok_or("the run's summary records no body weight")?;
    let strikes = right_strikes(s, from)?;
    let pct: Vec<f64> = human.iter().map(|h| h[0]).collect();
    save(&dir.join("ground_forces.png"), 1200, 500, |root| {
        let cells = root.split_evenly((1, 2));
        for (k, (name, what, mean, sd)) in [("grf.y", "vertical", 1, 2), ("grf.x", "fore-aft", 3, 4)]
            .iter()
            .enumerate()
        {
            let v: Vec<f64> = need(s, &format!("body.foot_r.{name}"))?
                .iter()
                .map(|f| f / weight)
                .collect();
            let cycles = cycles(s, &v, &strikes);
            let (m, d): (Vec<f64>, Vec<f64>) = human.iter().map(|h| (h[*mean], h[*sd])).unzip();
            let title = format!(
                "right foot, {what} force (body weights): {} cycles after {from} s vs Winter",
                cycles.len()
            );
            cycle_panel(&cells[k], &title, &pct, (&m, &d), &cycles)?;
        }
        Ok(())
    })
}

/// The right leg's net muscle moment (N·m/kg) and power (W/kg) at hip, knee and ankle over its
/// cycles, signed as the joint's coordinate (hip and knee flexion, ankle dorsiflexion +). No
/// human band: Winter's moments and powers are not in `data/` (no machine-readable table under
/// a licence this project could use was found; see `data/README.md`).
fn joint_mechanics(s: &Signals, dir: &Path, from: f64) -> Result<PathBuf, String> {
    let weight = s.body_weight.ok_or("the run's summary records no body weight")?;
    let mass = weight / crate::signals::STANDARD_GRAVITY;
    let strikes = right_strikes(s, from)?;
    let pct: Vec<f64> = (0..=50).map(|p| 2.0 * p as f64).collect();
    save(&dir.join("joint_mechanics.png"), 1500, 800, |root| {
        let cells = root.split_evenly((2, 3));
        for (k, joint) in ["hip", "knee", "ankle"].iter().enumerate() {
            for (row, (what, unit)) in [("moment", "N·m/kg"), ("power", "W/kg")].iter().enumerate() {
                let v: Vec<f64> = need(s, &format!("body.joint.{joint}_r.{what}"))?
                    .iter()
                    .map(|x| x / mass)
                    .collect();
                let cycles = cycles(s, &v, &strikes);
                let title = format!(
                    "right {joint} muscle {what} ({unit}): {} cycles after {from} s",
                    cycles.len()
                );
                cycle_panel(&cells[3 * row + k], &title, &pct, (&[], &[]), &cycles)?;
            }
        }
        Ok(())
    })
}

/// A stick figure every 0.25 s, side by side, muscles coloured by activation (white → red).
fn filmstrip(s: &Signals, dir: &Path) -> Result<PathBuf, String> {
    let frames: Vec<usize> = {
        let dt = 0.25;
        let mut v = Vec::new();
        let mut next = s.time[0];
        for (i, t) in s.time.iter().enumerate() {
            if *t >= next - 1e-9 {
                v.push(i);
                next += dt;
            }
        }
        v
    };
    let m = |name: &str, i: usize| -> Result<(f64, f64), String> {
        Ok((
            need(s, &format!("body.marker.{name}.x"))?[i],
            need(s, &format!("body.marker.{name}.y"))?[i],
        ))
    };
    let spacing = 0.9;
    let width = (frames.len() as f64 * spacing).max(1.0);
    save(
        &dir.join("filmstrip.png"),
        (frames.len() as u32 * 90).clamp(400, 6000),
        420,
        |root| {
            let mut chart = ChartBuilder::on(root)
                .caption(
                    "stick figure every 0.25 s (pelvis centred; muscles white → red with activation)",
                    ("sans-serif", 15),
                )
                .margin(8)
                .build_cartesian_2d(-0.5..width, -0.05..1.9)
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(-0.5, 0.0), (width, 0.0)],
                    GREY.stroke_width(1),
                )))
                .map_err(err)?;
            for (k, &i) in frames.iter().enumerate() {
                let x0 = need(s, "body.pelvis.tx")?[i] - k as f64 * spacing;
                let p = |name: &str| -> Result<(f64, f64), String> { m(name, i).map(|(x, y)| (x - x0, y)) };
                let act = |muscles: &[&str], side: &str| -> Result<f64, String> {
                    let mut a: f64 = 0.0;
                    for mu in muscles {
                        a = a.max(need(s, &format!("body.muscle.{mu}_{side}.activation"))?[i]);
                    }
                    Ok(a)
                };
                let heat = |a: f64| {
                    RGBColor(
                        255,
                        (255.0 * (1.0 - a)).clamp(0.0, 255.0) as u8,
                        (255.0 * (1.0 - a)).clamp(0.0, 255.0) as u8,
                    )
                };
                let head = p("head")?;
                for (side, bone) in [("l", RGBColor(120, 120, 200)), ("r", RGBColor(40, 40, 40))] {
                    let (hip, knee, ankle, heel, toe) = (
                        p(&format!("hip_{side}"))?,
                        p(&format!("knee_{side}"))?,
                        p(&format!("ankle_{side}"))?,
                        p(&format!("heel_{side}"))?,
                        p(&format!("toe_{side}"))?,
                    );
                    let mid = |a: (f64, f64), b: (f64, f64), f: f64| (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f);
                    // muscle lines: front and back of the thigh and shank
                    let front = |a: (f64, f64), d: f64| (a.0 + d, a.1);
                    let lines = [
                        (
                            front(mid(head, hip, 0.8), 0.05),
                            front(mid(hip, knee, 0.4), 0.04),
                            GROUPS[0].1,
                        ),
                        (
                            front(mid(head, hip, 0.85), -0.08),
                            front(mid(hip, knee, 0.3), -0.05),
                            GROUPS[1].1,
                        ),
                        (front(mid(hip, knee, 0.2), 0.05), front(knee, 0.04), GROUPS[5].1),
                        (
                            front(mid(hip, knee, 0.1), -0.04),
                            front(mid(knee, ankle, 0.1), -0.03),
                            GROUPS[3].1,
                        ),
                        (front(knee, -0.03), front(heel, -0.01), GROUPS[4].1),
                        (front(mid(knee, ankle, 0.3), -0.02), front(heel, 0.0), GROUPS[7].1),
                        (
                            front(mid(knee, ankle, 0.2), 0.03),
                            front(mid(ankle, toe, 0.4), 0.0),
                            GROUPS[6].1,
                        ),
                    ];
                    for (a, b, group) in lines {
                        let c = heat(act(group, side)?);
                        chart
                            .draw_series(std::iter::once(PathElement::new(vec![a, b], c.stroke_width(4))))
                            .map_err(err)?;
                    }
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![hip, knee, ankle, heel, toe, ankle],
                            bone.stroke_width(2),
                        )))
                        .map_err(err)?;
                }
                let hips = mid2(p("hip_r")?, p("hip_l")?);
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![hips, head],
                        BLACK.stroke_width(3),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(Circle::new(head, 6, BLACK.filled())))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{:.2} s", s.time[i]),
                        (k as f64 * spacing - 0.15, 1.82),
                        ("sans-serif", 11),
                    )))
                    .map_err(err)?;
            }
            Ok(())
        },
    )
}

fn mid2(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0)
}

/// Normal against freezing (or any two runs): mean CPG excitation, forward speed (0.5 s moving
/// average) and pelvis height, with `b`'s freezing window shaded.
pub fn compare(a: &Path, b: &Path, out: &Path, shade: &[(f64, f64)]) -> Result<PathBuf, String> {
    register_font()?;
    let runs = [Signals::read_run(a)?, Signals::read_run(b)?];
    let label = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let labels = [label(a), label(b)];
    let mean_excitation = |s: &Signals| -> Vec<f64> {
        let cols: Vec<&[f64]> = ["r", "l"]
            .iter()
            .flat_map(|side| CPGS.map(move |c| (side, c)))
            .flat_map(|(side, c)| ["flex", "ext"].map(move |h| format!("cpg.{side}.{c}.{h}.excitation")))
            .filter_map(|n| s.get(&n))
            .collect();
        (0..s.time.len())
            .map(|i| cols.iter().map(|c| c[i]).sum::<f64>() / cols.len().max(1) as f64)
            .collect()
    };
    let speed: Vec<Vec<f64>> = runs
        .iter()
        .map(|s| Ok(crate::signals::moving_average(&s.time, need(s, "body.pelvis.vx")?, 0.5)))
        .collect::<Result<_, String>>()?;
    let exc: Vec<Vec<f64>> = runs.iter().map(mean_excitation).collect();
    save(out, 1200, 900, |root| {
        let cells = root.split_evenly((3, 1));
        let (t0, t1) = (&runs[0].time[..], &runs[1].time[..]);
        let (h0, h1) = (need(&runs[0], "body.pelvis.ty")?, need(&runs[1], "body.pelvis.ty")?);
        let rows: [(&str, [&[f64]; 2]); 3] = [
            ("mean CPG excitation (16 outputs)", [&exc[0], &exc[1]]),
            (
                "forward pelvis speed, 0.5 s moving average (m/s)",
                [&speed[0], &speed[1]],
            ),
            ("pelvis height (m)", [h0, h1]),
        ];
        for (cell, (title, [v0, v1])) in cells.iter().zip(rows) {
            let lines = [(labels[0].clone(), t0, v0, BLUE), (labels[1].clone(), t1, v1, RED)];
            panel_xy(cell, title, &lines, shade)?;
        }
        Ok(())
    })
}

/// Draw every plot of a run folder; `shade` marks windows (e.g. θMLR = 5). `reference` is the
/// human kinematics table (Winter's ground forces beside it), needed only for a run with the
/// body's signals.
pub fn plot_run(dir: &Path, reference: Option<&Path>, shade: &[(f64, f64)]) -> Result<Vec<PathBuf>, String> {
    register_font()?;
    let summary = crate::signals::read_run_summary(dir);
    let s = Signals::read_run_with(dir, &summary)?;
    // the cycles from the run's scoring window on
    let from = summary["metrics"]["window_start"].as_f64().unwrap_or(2.0);
    let tracking: Vec<SpeedTracking> =
        serde_json::from_value(summary["metrics"]["speed_tracking"].clone()).unwrap_or_default();
    if s.time.len() < 2 {
        return Err(format!("{}: too few samples to plot", dir.display()));
    }
    let mut out = Vec::new();
    if s.get("cpg.r.hip1.flex.rg").is_some() {
        out.push(cpg_layers(&s, dir, shade)?);
        out.push(sensors(&s, dir, shade)?);
    }
    if s.get("body.pelvis.ty").is_some() {
        let reference =
            reference.ok_or("the joint-angle and ground-force plots need the human reference: give --reference")?;
        out.push(activations(&s, dir, shade)?);
        out.push(pelvis(&s, dir, shade)?);
        if !tracking.is_empty() {
            out.push(speed(&s, dir, &tracking, shade)?);
        }
        out.push(joint_angles(&s, dir, reference, shade, from)?);
        out.push(ground_forces(&s, dir, reference, from)?);
        if s.get("body.joint.hip_r.moment").is_some() {
            out.push(joint_mechanics(&s, dir, from)?);
        }
        out.push(filmstrip(&s, dir)?);
    }
    Ok(out)
}
