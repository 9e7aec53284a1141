//! The run's coordinates as an OpenSim motion file (`.mot`, Storage format, angles in degrees),
//! with the Rajagopal model's coordinate names, so the gait can be replayed in OpenSim's GUI.

use crate::signals::Signals;
use std::fmt::Write as _;
use std::path::Path;

/// (OpenSim coordinate, signal, is an angle)
const COORDINATES: [(&str, &str, bool); 9] = [
    ("pelvis_tilt", "body.pelvis.tilt", true),
    ("pelvis_tx", "body.pelvis.tx", false),
    ("pelvis_ty", "body.pelvis.ty", false),
    ("hip_flexion_r", "body.joint.hip_r.angle", true),
    ("knee_angle_r", "body.joint.knee_r.angle", true),
    ("ankle_angle_r", "body.joint.ankle_r.angle", true),
    ("hip_flexion_l", "body.joint.hip_l.angle", true),
    ("knee_angle_l", "body.joint.knee_l.angle", true),
    ("ankle_angle_l", "body.joint.ankle_l.angle", true),
];

/// The `.mot` text; `None` when the signals have no body.
pub fn mot(s: &Signals, name: &str) -> Option<String> {
    let cols: Vec<&[f64]> = COORDINATES
        .iter()
        .map(|(_, sig, _)| s.get(sig))
        .collect::<Option<_>>()?;
    let deg = 180.0 / std::f64::consts::PI;
    let mut out = String::new();
    let n = s.time.len();
    writeln!(
        out,
        "{name}\nversion=1\nnRows={n}\nnColumns={}\ninDegrees=yes\nendheader",
        COORDINATES.len() + 1
    )
    .unwrap();
    let header: Vec<&str> = std::iter::once("time").chain(COORDINATES.iter().map(|c| c.0)).collect();
    writeln!(out, "{}", header.join("\t")).unwrap();
    // numbers as in signals.csv: ryu's shortest form that reads back to the same value
    let mut number = ryu::Buffer::new();
    for i in 0..n {
        out.push_str(number.format(s.time[i]));
        for (c, (_, _, angle)) in cols.iter().zip(&COORDINATES) {
            let v = if *angle { c[i] * deg } else { c[i] };
            out.push('\t');
            out.push_str(number.format(v));
        }
        out.push('\n');
    }
    Some(out)
}

/// Write `<dir>/coordinates.mot` from the run's signals (nothing without a body).
pub fn write_mot(dir: &Path, s: &Signals, name: &str) -> Result<(), String> {
    if let Some(text) = mot(s, name) {
        std::fs::write(dir.join("coordinates.mot"), text).map_err(|e| format!("writing coordinates.mot: {e}"))?;
    }
    Ok(())
}
