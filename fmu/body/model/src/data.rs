//! The model's numbers, read from the project's copies of the Rajagopal 2016 tables
//! (`fmu/body/data/`, see its README), compiled into the crate.

use serde::Deserialize;

const MUSCLES: &str = include_str!("../../data/muscles.csv");
const SELECTION: &str = include_str!("../../data/seed_muscle_selection.csv");
const PATH_POINTS: &str = include_str!("../../data/path_points.csv");
const PATH_WRAPS: &str = include_str!("../../data/path_wraps.csv");
const WRAP_OBJECTS: &str = include_str!("../../data/wrap_objects.csv");
const SEGMENTS: &str = include_str!("../../data/planar_segments.csv");
const SPHERES: &str = include_str!("../../data/foot_contact_spheres.csv");
const JOINT_AXES: &str = include_str!("../../data/custom_joint_axes.csv");
const JOINTS: &str = include_str!("../../data/joints.csv");
const ENERGETICS: &str = include_str!("../../data/muscle_energetics.csv");
/// OpenSim 4.6 MTU lengths and moment arms of the right-leg muscles at four poses (test oracle).
pub const OPENSIM_GEOMETRY: &str = include_str!("../../data/opensim_muscle_geometry.csv");

fn rows<T: for<'de> Deserialize<'de>>(name: &str, text: &str) -> Vec<T> {
    csv::Reader::from_reader(text.as_bytes())
        .deserialize()
        .collect::<Result<Vec<T>, _>>()
        .unwrap_or_else(|e| panic!("data/{name}: {e}"))
}

fn vec3(s: &str) -> [f64; 3] {
    let v: Vec<f64> = s.split_whitespace().map(|x| x.parse().expect("a number")).collect();
    [v[0], v[1], v[2]]
}

#[derive(Debug, Deserialize)]
struct MuscleRow {
    muscle: String,
    #[serde(rename = "max_isometric_force_N")]
    max_isometric_force: f64,
    optimal_fiber_length_m: f64,
    tendon_slack_length_m: f64,
    pennation_angle_at_optimal_rad: f64,
    fiber_damping: f64,
    ignore_tendon_compliance: bool,
    passive_strain_at_one_norm_force: f64,
}

/// A row of `muscle_energetics.csv`.
#[derive(Debug, Deserialize)]
struct EnergeticsRow {
    muscle: String,
    slow_twitch_ratio: f64,
}

#[derive(Debug, Deserialize)]
struct SelectionRow {
    muscle: String,
    cpg_group: String,
    in_default_22_set: String,
}

#[derive(Debug, Deserialize)]
struct PointRow {
    muscle: String,
    index: usize,
    body: String,
    location_xyz_m: String,
}

#[derive(Debug, Deserialize)]
struct WrapUseRow {
    muscle: String,
    wrap_object: String,
    range: String,
}

#[derive(Debug, Deserialize)]
struct WrapObjectRow {
    wrap_object: String,
    r#type: String,
    body: String,
    translation_xyz: String,
    xyz_body_rotation_rad: String,
    quadrant: String,
    radius: f64,
}

#[derive(Debug, Deserialize)]
struct SegmentRow {
    segment: String,
    mass_kg: f64,
    com_x: f64,
    com_y: f64,
    com_z: f64,
    #[serde(rename = "Izz_com")]
    izz_com: f64,
}

#[derive(Debug, Deserialize)]
struct SphereRow {
    sphere: String,
    x: String,
    y: String,
    #[serde(rename = "z(right leg; negate for left)")]
    z: String,
    radius_m: String,
}

#[derive(Debug, Deserialize)]
struct AxisRow {
    joint: String,
    transform_axis: String,
    axis: String,
    function_type: String,
    function_data: String,
}

#[derive(Debug, Deserialize)]
struct JointRow {
    joint: String,
    parent_offset_translation: String,
    parent_offset_orientation_xyz_rad: String,
    child_offset_translation: String,
    child_offset_orientation_xyz_rad: String,
}

/// One muscle's parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct MuscleData {
    /// Rajagopal name with side, e.g. `soleus_r`.
    pub name: String,
    /// The seed's CPG group code (H1F, H1E, H2F, H2E, KF, KE, AF, AE).
    pub group: String,
    pub max_force: f64,
    pub optimal_fiber_length: f64,
    pub tendon_slack_length: f64,
    pub pennation: f64,
    pub damping: f64,
    pub rigid_tendon: bool,
    pub passive_strain: f64,
    /// fraction of slow-twitch fibers (`muscle_energetics.csv`), for the metabolic rates
    pub slow_twitch: f64,
    pub points: Vec<(String, [f64; 3])>,
    /// (wrap object, first and last path point of its range, 1-based; None = whole path)
    pub wraps: Vec<(String, Option<(usize, usize)>)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct WrapData {
    pub name: String,
    pub body: String,
    pub translation: [f64; 3],
    pub rotation: [f64; 3],
    pub quadrant: String,
    pub radius: f64,
}

/// Lumped segment: mass, COM and Izz about the COM, in the segment frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentData {
    pub mass: f64,
    pub com: [f64; 3],
    pub izz: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SphereData {
    pub name: String,
    /// Right foot; the left mirrors z.
    pub center: [f64; 3],
    pub radius: f64,
}

/// Everything read from the tables.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelData {
    /// The 22 right-leg muscles of the seed's set, then the same 22 left.
    pub muscles: Vec<MuscleData>,
    pub wraps: Vec<WrapData>,
    pub hat: SegmentData,
    pub thigh: SegmentData,
    pub shank: SegmentData,
    pub foot: SegmentData,
    pub spheres: Vec<SphereData>,
    /// Right-side joint offsets (the left mirrors z).
    pub hip_in_pelvis: [f64; 3],
    pub knee_in_femur: [f64; 3],
    pub knee_in_tibia: [f64; 3],
    pub ankle_in_tibia: [f64; 3],
    pub calcn_in_talus: [f64; 3],
    pub toes_in_calcn: [f64; 3],
    pub patella_in_femur: [f64; 3],
    /// Patellofemoral splines of the knee angle: rotation about z, translation x, y; constant z.
    pub patella_rotation: (Vec<f64>, Vec<f64>),
    pub patella_tx: (Vec<f64>, Vec<f64>),
    pub patella_ty: (Vec<f64>, Vec<f64>),
    pub patella_tz: f64,
    /// Orientation (body-fixed x-y-z angles) of the Walker knee's parent and child offset frames
    /// (the same for both in Rajagopal's model).
    pub knee_frame_rotation: [f64; 3],
    /// Walker knee splines of the knee angle: rotation about the joint frame's z and y axes,
    /// translation along its y and z axes (its x axis is the flexion axis).
    pub knee_rotation_z: (Vec<f64>, Vec<f64>),
    pub knee_rotation_y: (Vec<f64>, Vec<f64>),
    pub knee_translation_y: (Vec<f64>, Vec<f64>),
    pub knee_translation_z: (Vec<f64>, Vec<f64>),
}

fn spline_data(s: &str) -> (Vec<f64>, Vec<f64>) {
    let mut x = Vec::new();
    let mut y = Vec::new();
    for part in s.split('|') {
        let (k, v) = part.split_once('=').expect("x=..|y=..");
        let vals: Vec<f64> = v.split(';').map(|t| t.parse().expect("number")).collect();
        if k == "x" {
            x = vals;
        } else {
            y = vals;
        }
    }
    (x, y)
}

impl ModelData {
    pub fn load() -> ModelData {
        let params: Vec<MuscleRow> = rows("muscles.csv", MUSCLES);
        let selection: Vec<SelectionRow> = rows("seed_muscle_selection.csv", SELECTION);
        let points: Vec<PointRow> = rows("path_points.csv", PATH_POINTS);
        let uses: Vec<WrapUseRow> = rows("path_wraps.csv", PATH_WRAPS);
        let objects: Vec<WrapObjectRow> = rows("wrap_objects.csv", WRAP_OBJECTS);
        let energetics: Vec<EnergeticsRow> = rows("muscle_energetics.csv", ENERGETICS);
        let chosen: Vec<&SelectionRow> = selection.iter().filter(|s| s.in_default_22_set == "yes").collect();
        let mut muscles = Vec::new();
        for side in ["r", "l"] {
            for sel in &chosen {
                let base = sel.muscle.trim_end_matches("_r");
                let name = format!("{base}_{side}");
                let p = params
                    .iter()
                    .find(|m| m.muscle == name)
                    .unwrap_or_else(|| panic!("muscles.csv has no {name}"));
                let mut pts: Vec<&PointRow> = points.iter().filter(|r| r.muscle == name).collect();
                pts.sort_by_key(|r| r.index);
                let group = if sel.cpg_group.starts_with("none") {
                    "KF".to_string()
                } else {
                    sel.cpg_group.clone()
                };
                muscles.push(MuscleData {
                    name: name.clone(),
                    group,
                    max_force: p.max_isometric_force,
                    optimal_fiber_length: p.optimal_fiber_length_m,
                    tendon_slack_length: p.tendon_slack_length_m,
                    pennation: p.pennation_angle_at_optimal_rad,
                    damping: p.fiber_damping,
                    rigid_tendon: p.ignore_tendon_compliance,
                    passive_strain: p.passive_strain_at_one_norm_force,
                    slow_twitch: energetics
                        .iter()
                        .find(|e| e.muscle == base)
                        .unwrap_or_else(|| panic!("muscle_energetics.csv has no {base}"))
                        .slow_twitch_ratio,
                    points: pts.iter().map(|r| (r.body.clone(), vec3(&r.location_xyz_m))).collect(),
                    wraps: uses
                        .iter()
                        .filter(|u| u.muscle == name)
                        .map(|u| {
                            let r: Vec<i64> = u.range.split_whitespace().map(|t| t.parse().expect("int")).collect();
                            let range = (r[0] > 0 && r[1] > 0).then(|| (r[0] as usize, r[1] as usize));
                            (u.wrap_object.clone(), range)
                        })
                        .collect(),
                });
            }
        }
        let wraps = objects
            .iter()
            .filter(|o| o.r#type == "WrapCylinder")
            .map(|o| WrapData {
                name: o.wrap_object.clone(),
                body: o.body.clone(),
                translation: vec3(&o.translation_xyz),
                rotation: vec3(&o.xyz_body_rotation_rad),
                quadrant: o.quadrant.clone(),
                radius: o.radius,
            })
            .collect();
        let segments: Vec<SegmentRow> = rows("planar_segments.csv", SEGMENTS);
        let seg = |prefix: &str| {
            let s = segments
                .iter()
                .find(|s| s.segment.starts_with(prefix))
                .unwrap_or_else(|| panic!("no segment {prefix}"));
            SegmentData {
                mass: s.mass_kg,
                com: [s.com_x, s.com_y, s.com_z],
                izz: s.izz_com,
            }
        };
        let spheres: Vec<SphereRow> = rows("foot_contact_spheres.csv", SPHERES);
        let spheres = spheres
            .iter()
            .filter(|s| s.sphere != "ground")
            .map(|s| SphereData {
                name: s.sphere.clone(),
                center: [s.x.parse().unwrap(), s.y.parse().unwrap(), s.z.parse().unwrap()],
                radius: s.radius_m.parse().unwrap(),
            })
            .collect();
        let joints: Vec<JointRow> = rows("joints.csv", JOINTS);
        let joint = |name: &str| {
            joints
                .iter()
                .find(|j| j.joint == name)
                .unwrap_or_else(|| panic!("no joint {name}"))
        };
        let axes: Vec<AxisRow> = rows("custom_joint_axes.csv", JOINT_AXES);
        let axis_of = |joint: &str, ax: &str| {
            axes.iter()
                .find(|a| a.joint == joint && a.transform_axis == ax)
                .unwrap_or_else(|| panic!("no {joint} {ax}"))
        };
        let axis = |ax: &str| axis_of("patellofemoral_r", ax);
        // the Walker knee's coupled motions, checked against the axes they are read as
        let knee = |ax: &str, direction: &str| {
            let a = axis_of("walker_knee_r", ax);
            assert!(
                a.axis.split_whitespace().eq(direction.split_whitespace()),
                "walker_knee_r {ax} about {}",
                a.axis
            );
            spline_data(&a.function_data)
        };
        let walker = joint("walker_knee_r");
        assert_eq!(
            walker.parent_offset_orientation_xyz_rad, walker.child_offset_orientation_xyz_rad,
            "the Walker knee's frames share an orientation"
        );
        let tz = axis("translation3");
        assert_eq!(tz.function_type, "Constant");
        ModelData {
            muscles,
            wraps,
            hat: seg("HAT("),
            thigh: seg("thigh"),
            shank: seg("shank"),
            foot: seg("foot_r"),
            spheres,
            hip_in_pelvis: vec3(&joint("hip_r").parent_offset_translation),
            knee_in_femur: vec3(&joint("walker_knee_r").parent_offset_translation),
            knee_in_tibia: vec3(&joint("walker_knee_r").child_offset_translation),
            ankle_in_tibia: vec3(&joint("ankle_r").parent_offset_translation),
            calcn_in_talus: vec3(&joint("subtalar_r").parent_offset_translation),
            toes_in_calcn: vec3(&joint("mtp_r").parent_offset_translation),
            patella_in_femur: vec3(&joint("patellofemoral_r").parent_offset_translation),
            patella_rotation: spline_data(&axis("rotation1").function_data),
            patella_tx: spline_data(&axis("translation1").function_data),
            patella_ty: spline_data(&axis("translation2").function_data),
            patella_tz: tz.function_data.trim().parse().expect("constant"),
            knee_frame_rotation: vec3(&walker.parent_offset_orientation_xyz_rad),
            knee_rotation_z: knee("rotation2", "0 0 1"),
            knee_rotation_y: knee("rotation3", "0 1 0"),
            knee_translation_y: knee("translation1", "0 1 0"),
            knee_translation_z: knee("translation2", "0 0 1"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_give_44_muscles_and_a_75_kg_body() {
        let d = ModelData::load();
        assert_eq!(d.muscles.len(), 44);
        assert!(d.muscles.iter().all(|m| !m.points.is_empty()));
        let mass = d.hat.mass + 2.0 * (d.thigh.mass + d.shank.mass + d.foot.mass);
        assert!((mass - 75.337).abs() < 0.01, "{mass}");
        assert_eq!(d.spheres.len(), 3);
        let rigid = d.muscles.iter().filter(|m| m.rigid_tendon).count();
        assert_eq!(rigid, 2 * 9, "iliopsoas, glutei and bfsh are rigid");
    }
}
