//! Natural cubic splines (value and derivative), for OpenSim's `SimmSpline` functions.
//!
//! OpenSim's SimmSpline uses its own end conditions; a natural spline through the same knots
//! differs only between the end knots by well under the data's resolution here (13 knots over
//! 0–120° of knee flexion).

#[derive(Debug, Clone, PartialEq)]
pub struct Spline {
    x: Vec<f64>,
    y: Vec<f64>,
    /// second derivatives at the knots
    m: Vec<f64>,
}

impl Spline {
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Spline, String> {
        let n = x.len();
        if n < 2 || y.len() != n {
            return Err(format!(
                "spline needs ≥ 2 knots and as many values ({} x, {} y)",
                n,
                y.len()
            ));
        }
        if x.windows(2).any(|w| w[1] <= w[0]) {
            return Err("spline knots must increase".into());
        }
        // tridiagonal system for natural end conditions (m0 = mn = 0)
        let mut m = vec![0.0; n];
        if n > 2 {
            let mut c = vec![0.0; n];
            let mut d = vec![0.0; n];
            for i in 1..n - 1 {
                let h0 = x[i] - x[i - 1];
                let h1 = x[i + 1] - x[i];
                let a = h0;
                let b = 2.0 * (h0 + h1);
                let r = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
                let denom = b - a * c[i - 1];
                c[i] = h1 / denom;
                d[i] = (r - a * d[i - 1]) / denom;
            }
            for i in (1..n - 1).rev() {
                m[i] = d[i] - c[i] * m[i + 1];
            }
        }
        Ok(Spline { x, y, m })
    }

    fn interval(&self, t: f64) -> usize {
        let n = self.x.len();
        match self
            .x
            .binary_search_by(|v| v.partial_cmp(&t).unwrap_or(std::cmp::Ordering::Less))
        {
            Ok(i) => i.min(n - 2),
            Err(i) => i.saturating_sub(1).min(n - 2),
        }
    }

    /// Value and first derivative at `t` (cubic extrapolation of the end intervals outside).
    pub fn eval(&self, t: f64) -> (f64, f64) {
        let i = self.interval(t);
        let h = self.x[i + 1] - self.x[i];
        let a = (self.x[i + 1] - t) / h;
        let b = (t - self.x[i]) / h;
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let v = a * self.y[i] + b * self.y[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
        let dv = (self.y[i + 1] - self.y[i]) / h + (-(3.0 * a * a - 1.0) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
        (v, dv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_knots_and_derivative_matches_differences() {
        let x: Vec<f64> = (0..8).map(|i| i as f64 * 0.3).collect();
        let y: Vec<f64> = x.iter().map(|t| t.sin()).collect();
        let s = Spline::new(x.clone(), y.clone()).unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert!((s.eval(*xi).0 - yi).abs() < 1e-14);
        }
        for t in [0.4, 0.7, 1.33, 1.7] {
            let e = 1e-6;
            let fd = (s.eval(t + e).0 - s.eval(t - e).0) / (2.0 * e);
            assert!((s.eval(t).1 - fd).abs() < 1e-8);
            assert!((s.eval(t).0 - t.sin()).abs() < 2e-3);
        }
    }
}
