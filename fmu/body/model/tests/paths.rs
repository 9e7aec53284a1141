//! Muscle paths: the gradient is −(generalized force of unit tension) and must equal the central
//! difference of L(q); lengths and moment arms against OpenSim 4.6 on Rajagopal2016.

use body_model::data::{ModelData, OPENSIM_GEOMETRY};
use body_model::kinematics::{hip, NQ};
use body_model::path::PathModel;

fn model_with(walker_knee: bool) -> (ModelData, PathModel) {
    let d = ModelData::load();
    let p = PathModel::new(&d, walker_knee).unwrap();
    (d, p)
}

fn model() -> (ModelData, PathModel) {
    model_with(true)
}

fn length(p: &PathModel, m: usize, q: &[f64; NQ]) -> f64 {
    p.evaluate(m, &p.geometry.pose(q), q).length
}

#[test]
fn gradient_equals_central_differences_for_all_muscles_and_coordinates() {
    gradient_check(model());
}

#[test]
fn gradient_equals_central_differences_on_the_pin_knee_too() {
    gradient_check(model_with(false));
}

fn gradient_check((d, p): (ModelData, PathModel)) {
    let poses = [
        [0.0, 0.0, 0.94, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.1, 0.2, 0.9, 0.5, 1.0, 0.3, -0.3, 0.2, -0.4],
        [-0.2, -0.1, 1.0, 1.2, 1.6, -0.5, 0.8, 0.6, 0.2],
        [0.05, 0.0, 0.95, -0.4, 0.1, 0.45, 1.7, 2.0, -0.6],
    ];
    let h = 1e-6;
    let mut worst = (0.0f64, String::new());
    for q in &poses {
        let pose = p.geometry.pose(q);
        for m in 0..d.muscles.len() {
            let g = p.evaluate(m, &pose, q).gradient;
            for j in 0..NQ {
                let (mut qp, mut qm) = (*q, *q);
                qp[j] += h;
                qm[j] -= h;
                let fd = (length(&p, m, &qp) - length(&p, m, &qm)) / (2.0 * h);
                let err = (g[j] - fd).abs();
                if err > worst.0 {
                    worst = (err, format!("{} q{j} at {q:?}: {} vs {fd}", d.muscles[m].name, g[j]));
                }
            }
        }
    }
    assert!(worst.0 < 1e-7, "worst gradient error {:.2e}: {}", worst.0, worst.1);
}

#[derive(Debug, serde::Deserialize)]
struct OracleRow {
    hip_flexion_deg: f64,
    knee_angle_deg: f64,
    ankle_angle_deg: f64,
    muscle: String,
    /// the length of the path OpenSim holds at the pose (its points and wrap arcs): what its
    /// forces and moment arms act along
    path_length_m: f64,
    moment_arm_hip_m: f64,
    moment_arm_knee_m: f64,
    moment_arm_ankle_m: f64,
}

/// Muscles whose OpenSim geometry the model does not reproduce within 2 mm / 3 mm with the
/// Walker knee's motion in the paths (the default): none, at the 67 oracle poses.
///
/// The lengths are held to the length of OpenSim's own path (`path_length_m`), not to
/// `GeometryPath.getLength`: for the gastrocnemii, the only paths with two wraps, OpenSim's
/// reported length is up to 6.2 mm (medial) and 2.6 mm (lateral) shorter than the path it
/// holds and applies its forces along (`tools/geometry_oracle.py` writes both); for every
/// other muscle the two agree to 1 µm.
const KNOWN_MISSES: &[&str] = &[];
/// On the pin alone (`walker_knee` off) every muscle that crosses the knee at the back or over
/// the patella misses: OpenSim's Walker knee translates the tibia up to 6.8 mm and rotates it up
/// to 15° about its long axis as the knee flexes.
const KNOWN_MISSES_PIN: &[&str] = &[
    "bflh_r",
    "bfsh_r",
    "gaslat_r",
    "gasmed_r",
    "recfem_r",
    "semimem_r",
    "semiten_r",
    "vasint_r",
    "vaslat_r",
    "vasmed_r",
];
const MISS_BOUNDS: (f64, f64) = (7e-3, 11e-3);

#[test]
fn lengths_and_moment_arms_match_opensim() {
    check_against_opensim(model(), KNOWN_MISSES);
}

#[test]
fn on_the_pin_knee_the_knee_muscles_miss_opensim() {
    check_against_opensim(model_with(false), KNOWN_MISSES_PIN);
}

fn check_against_opensim((d, p): (ModelData, PathModel), known_misses: &[&str]) {
    let rows: Vec<OracleRow> = csv::Reader::from_reader(OPENSIM_GEOMETRY.as_bytes())
        .deserialize()
        .collect::<Result<_, _>>()
        .unwrap();
    let mut report = Vec::new();
    let mut misses = std::collections::BTreeSet::new();
    let mut worst = (0.0f64, 0.0f64);
    for r in &rows {
        let m = d
            .muscles
            .iter()
            .position(|x| x.name == r.muscle)
            .unwrap_or_else(|| panic!("{}", r.muscle));
        let mut q = [0.0; NQ];
        q[2] = 0.94;
        let deg = std::f64::consts::PI / 180.0;
        q[hip(0)] = r.hip_flexion_deg * deg;
        q[hip(0) + 1] = r.knee_angle_deg * deg;
        q[hip(0) + 2] = r.ankle_angle_deg * deg;
        let s = p.evaluate(m, &p.geometry.pose(&q), &q);
        // OpenSim's moment arm is −∂L/∂q
        let arms = [-s.gradient[hip(0)], -s.gradient[hip(0) + 1], -s.gradient[hip(0) + 2]];
        let want = [r.moment_arm_hip_m, r.moment_arm_knee_m, r.moment_arm_ankle_m];
        let dl = s.length - r.path_length_m;
        let da: Vec<f64> = arms.iter().zip(&want).map(|(a, b)| a - b).collect();
        let bad = dl.abs() > 2e-3 || da.iter().any(|x| x.abs() > 3e-3);
        report.push(format!(
            "{:>10} at ({:>3},{:>3},{:>3}) ΔL {:+6.1} mm  Δr hip {:+5.1} knee {:+5.1} ankle {:+5.1} mm{}",
            r.muscle,
            r.hip_flexion_deg,
            r.knee_angle_deg,
            r.ankle_angle_deg,
            dl * 1e3,
            da[0] * 1e3,
            da[1] * 1e3,
            da[2] * 1e3,
            if bad { "  MISS" } else { "" }
        ));
        if bad {
            misses.insert(r.muscle.clone());
        }
        worst.0 = worst.0.max(dl.abs());
        worst.1 = da.iter().fold(worst.1, |w, x| w.max(x.abs()));
        assert!(
            dl.abs() < MISS_BOUNDS.0 && da.iter().all(|x| x.abs() < MISS_BOUNDS.1),
            "{} beyond even the known-miss bounds: {}",
            r.muscle,
            report.last().unwrap()
        );
    }
    println!(
        "{} rows: worst ΔL {:.2} mm, worst Δ moment arm {:.2} mm",
        rows.len(),
        worst.0 * 1e3,
        worst.1 * 1e3
    );
    let unexpected: Vec<&String> = misses.iter().filter(|m| !known_misses.contains(&m.as_str())).collect();
    assert!(
        unexpected.is_empty(),
        "outside 2 mm / 3 mm: {unexpected:?}\n{}",
        report.join("\n")
    );
    let fixed: Vec<&&str> = known_misses.iter().filter(|m| !misses.contains(**m)).collect();
    assert!(
        fixed.is_empty(),
        "now within tolerance, remove from KNOWN_MISSES: {fixed:?}"
    );
}

#[test]
fn the_left_leg_mirrors_the_right() {
    let (d, p) = model();
    // the same joint angles on both sides, then swapped: each left muscle matches its right twin
    let q = [0.1, 0.0, 0.94, 0.6, 1.3, -0.3, -0.2, 0.4, 0.25];
    let mut swapped = q;
    swapped[3..6].copy_from_slice(&q[6..9]);
    swapped[6..9].copy_from_slice(&q[3..6]);
    for m in 0..22 {
        let twin = d
            .muscles
            .iter()
            .position(|x| x.name == d.muscles[m].name.replace("_r", "_l"))
            .unwrap();
        let (r, l) = (
            p.evaluate(m, &p.geometry.pose(&q), &q),
            p.evaluate(twin, &p.geometry.pose(&swapped), &swapped),
        );
        assert!(
            (r.length - l.length).abs() < 1e-12,
            "{}: {} vs {}",
            d.muscles[m].name,
            r.length,
            l.length
        );
        for j in 0..3 {
            assert!(
                (r.gradient[3 + j] - l.gradient[6 + j]).abs() < 1e-12,
                "{} q{j}",
                d.muscles[m].name
            );
        }
    }
}

/// Random joint angles over the joints' ranges (the pelvis where the fits were made): a fixed
/// xorshift draw, so the test sees the same poses every run.
fn random_poses(n: usize) -> Vec<[f64; NQ]> {
    use body_model::body::JOINT_RANGES;
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let mut q = [0.0; NQ];
            q[2] = 0.94;
            for side in 0..2 {
                for (j, (lo, hi)) in JOINT_RANGES.iter().enumerate() {
                    q[hip(side) + j] = lo + (hi - lo) * next();
                }
            }
            q
        })
        .collect()
}

#[test]
fn fitted_paths_follow_the_exact_ones_within_a_tenth_of_a_millimetre() {
    use body_model::path_fit::FittedPaths;
    for walker_knee in [true, false] {
        let (d, p) = model_with(walker_knee);
        let fitted = FittedPaths::fit(&p).unwrap();
        let (mut length, mut arm) = ((0.0f64, String::new()), (0.0f64, String::new()));
        for q in random_poses(2000) {
            let pose = p.geometry.pose(&q);
            for m in 0..d.muscles.len() {
                let (e, f) = (p.evaluate(m, &pose, &q), fitted.evaluate(m, &q));
                let dl = (e.length - f.length).abs();
                if dl > length.0 {
                    length = (dl, format!("{} at {q:?}", d.muscles[m].name));
                }
                for c in 0..NQ {
                    let dr = (e.gradient[c] - f.gradient[c]).abs();
                    if dr > arm.0 {
                        arm = (dr, format!("{} q{c} at {q:?}", d.muscles[m].name));
                    }
                }
            }
        }
        // the limits: 0.1 mm in length, 0.2 mm in moment arm
        assert!(
            length.0 < 1e-4,
            "Walker knee {walker_knee}: length off by {:.3} mm: {}",
            length.0 * 1e3,
            length.1
        );
        assert!(
            arm.0 < 2e-4,
            "Walker knee {walker_knee}: moment arm off by {:.3} mm: {}",
            arm.0 * 1e3,
            arm.1
        );
    }
}

#[test]
fn a_fitted_gradient_is_its_length_s_derivative_inside_and_past_the_fitted_box() {
    use body_model::path_fit::FittedPaths;
    let (d, p) = model();
    let fitted = FittedPaths::fit(&p).unwrap();
    let h = 1e-6;
    let mut poses = random_poses(50);
    // past every joint's box (the fit's margin is 10°): the length continues linearly
    poses.push([0.0, 0.0, 0.94, 2.6, 2.5, 0.9, -0.9, -0.5, -1.1]);
    let mut worst = 0.0f64;
    for q in &poses {
        for m in 0..d.muscles.len() {
            let g = fitted.evaluate(m, q).gradient;
            for j in 0..NQ {
                let (mut qp, mut qm) = (*q, *q);
                qp[j] += h;
                qm[j] -= h;
                let fd = (fitted.evaluate(m, &qp).length - fitted.evaluate(m, &qm).length) / (2.0 * h);
                worst = worst.max((g[j] - fd).abs());
            }
        }
    }
    assert!(worst < 1e-7, "fitted gradient vs central differences: {worst:.2e}");
}
