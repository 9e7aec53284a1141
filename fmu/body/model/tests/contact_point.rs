//! The reported contact velocity of a loaded sphere is the velocity of its lowest material point,
//! not of its centre (the marker): a foot rolling over its heel moves the heel's centre at ω·r
//! without slipping.

use body_model::body::{BodyModel, BodyParams};
use body_model::kinematics::{hip, NQ, TX, TY};

#[test]
fn the_heel_contact_velocity_is_the_centres_plus_the_rolling() {
    let model = BodyModel::new(BodyParams::default()).unwrap();
    let mut q = [0.0; NQ];
    q[TY] = 0.95;
    q[hip(0) + 2] = 0.25; // right ankle dorsiflexed: the heel is the lowest point
    q[hip(1)] = 0.6; // left foot in the air
    q[hip(1) + 1] = 0.6;
    let q = model.on_ground(q, 0.002);
    assert!(
        model.sphere_bottoms(&q)[0][0] < 0.0,
        "the right heel touches: {:?}",
        model.sphere_bottoms(&q)
    );
    let mut u = [0.0; NQ];
    u[TX] = 0.2;
    u[hip(0) + 2] = -3.0; // the foot rotates towards the floor
    let z = model.initial_z(&q, 0.1);
    let rep = model.report(&q, &u, &z);
    let marker = |rep: &body_model::body::Report, name: &str| {
        rep.markers.iter().find(|(n, _)| *n == name).map(|(_, m)| *m).unwrap()
    };
    let (heel, toe) = (marker(&rep, "heel_r"), marker(&rep, "toe_r"));
    // the foot's angular velocity from its markers one small step later
    let h = 1e-7;
    let mut q2 = q;
    for (a, b) in q2.iter_mut().zip(&u) {
        *a += h * b;
    }
    let rep2 = model.report(&q2, &u, &z);
    let (heel2, toe2) = (marker(&rep2, "heel_r"), marker(&rep2, "toe_r"));
    let angle = |a: [f64; 3], b: [f64; 3]| (b[1] - a[1]).atan2(b[0] - a[0]);
    let omega = (angle(heel2, toe2) - angle(heel, toe)) / h;
    let radius = heel[1] - model.sphere_bottoms(&q)[0][0];
    let expected = heel[2] + omega * radius;
    assert!(omega.abs() > 1.0 && (heel[2] - expected).abs() > 0.03, "the case rolls");
    let got = rep.contact_vx[0][0];
    assert!(
        (got - expected).abs() < 1e-5,
        "contact vx {got}, centre {} + ω·r {expected}",
        heel[2]
    );
    // out of contact: 0
    assert_eq!(rep.contact_vx[1], [0.0; 3]);
}
