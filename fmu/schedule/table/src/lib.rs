//! Piecewise schedules: a table of (time, value) points, constant before the first and after
//! the last, piecewise constant or linear between. The master applies a scenario's schedules
//! with it, and `schedule.fmu` (which carries them in a packed SSP) computes the same values.

/// A time this close to a point has reached it (relative to max(1 s, |t|)): a grid time
/// t0 + n·h and a sum of n steps fall on either side of a point such as 3 s by an ulp, and two
/// masters must switch at the same step.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The schedule's value at `t`; `points` in increasing time (an empty table is 0).
pub fn value(points: &[(f64, f64)], linear: bool, t: f64) -> f64 {
    let reached = t + TIME_TOLERANCE * t.abs().max(1.0);
    let i = points.partition_point(|&(ti, _)| ti <= reached);
    if i == 0 {
        return points.first().map_or(0.0, |p| p.1);
    }
    if i == points.len() || !linear {
        return points[i - 1].1;
    }
    let ((t0, v0), (t1, v1)) = (points[i - 1], points[i]);
    v0 + (v1 - v0) * (t - t0) / (t1 - t0)
}

/// Why a table cannot be a schedule (no points, a value that is not finite, times that do not
/// increase), or `None`.
pub fn problem(points: &[(f64, f64)]) -> Option<String> {
    if points.is_empty() {
        return Some("no points".into());
    }
    if let Some((t, v)) = points.iter().find(|(t, v)| !t.is_finite() || !v.is_finite()) {
        return Some(format!("point ({t}, {v}) is not finite"));
    }
    if points.windows(2).any(|w| w[1].0 <= w[0].0) {
        return Some("times must increase".into());
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_and_linear_pieces_hold_outside_the_table() {
        let p = [(1.0, 2.0), (3.0, 6.0)];
        assert_eq!(value(&p, false, 0.0), 2.0);
        assert_eq!(value(&p, false, 2.9), 2.0);
        assert_eq!(value(&p, false, 3.0), 6.0);
        assert_eq!(value(&p, true, 2.0), 4.0);
        assert_eq!(value(&p, true, 9.0), 6.0);
        assert_eq!(value(&[], true, 1.0), 0.0);
    }

    #[test]
    fn a_grid_time_an_ulp_short_of_a_point_has_reached_it() {
        let p = [(0.0, 0.0), (3.0, 5.0)];
        // 3000 steps of 1 ms summed, and the grid's 3000·h: either side of 3 s
        let summed = (0..3000).fold(0.0, |t, _| t + 0.001);
        assert_ne!(summed, 3000.0 * 0.001);
        assert_eq!(value(&p, false, summed), 5.0);
        assert_eq!(value(&p, false, 3000.0 * 0.001), 5.0);
        assert_eq!(value(&p, false, 2.999), 0.0);
    }

    #[test]
    fn bad_tables_are_named() {
        assert!(problem(&[]).unwrap().contains("no points"));
        assert!(problem(&[(1.0, 0.0), (1.0, 1.0)]).unwrap().contains("increase"));
        assert!(problem(&[(f64::NAN, 0.0)]).unwrap().contains("not finite"));
        assert!(problem(&[(0.0, 1.0)]).is_none());
    }
}
