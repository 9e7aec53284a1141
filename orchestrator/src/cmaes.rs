//! CMA-ES, (μ/μ_w, λ) with rank-one and rank-μ updates and cumulative step-size adaptation
//! (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016), minimizing.
//!
//! Written here rather than taken from the `cmaes` crate because the search must checkpoint and
//! resume bit-exactly: the whole state — including the random generator — is plain serde data.
//! Linear algebra (the eigendecomposition of C) is nalgebra's.
#![allow(clippy::needless_range_loop)] // the update formulas index several vectors at once

use nalgebra::{DMatrix, SymmetricEigen};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Cmaes {
    n: usize,
    pub lambda: usize,
    mu: usize,
    weights: Vec<f64>,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chi_n: f64,
    pub mean: Vec<f64>,
    pub sigma: f64,
    /// covariance, row-major n×n
    c: Vec<f64>,
    pc: Vec<f64>,
    ps: Vec<f64>,
    /// eigenvectors (columns, row-major) and square roots of the eigenvalues of C
    b: Vec<f64>,
    d: Vec<f64>,
    pub generation: u64,
    pub evaluations: u64,
    rng: ChaCha8Rng,
    /// the standard normal samples of the last `ask`, needed by `tell`
    last_z: Vec<Vec<f64>>,
    pub best_x: Vec<f64>,
    /// +∞ until the first `tell`
    #[serde(with = "crate::json_float")]
    pub best_f: f64,
    /// fitness values of the last generations (for the stopping test)
    #[serde(with = "crate::json_float::vec")]
    history: Vec<f64>,
}

/// Why a search stops.
#[derive(Debug, Clone, PartialEq)]
pub enum Stop {
    /// the last generations' best values differ by less than this
    FunctionTolerance(f64),
    /// σ times the largest axis is below this
    StepTolerance(f64),
}

/// Hansen's default population for `n` dimensions: 4 + ⌊3 ln n⌋.
pub fn default_population(n: usize) -> usize {
    4 + (3.0 * (n.max(1) as f64).ln()).floor() as usize
}

impl Cmaes {
    /// Start at `x0` with step size `sigma0`; λ defaults to [`default_population`].
    pub fn new(x0: Vec<f64>, sigma0: f64, seed: u64, lambda: Option<usize>) -> Cmaes {
        let n = x0.len();
        let nf = n as f64;
        let lambda = lambda.unwrap_or_else(|| default_population(n)).max(2);
        let mu = lambda / 2;
        let raw: Vec<f64> = (0..mu)
            .map(|i| (mu as f64 + 0.5).ln() - ((i + 1) as f64).ln())
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0).powi(2) + mueff));
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let mut c = vec![0.0; n * n];
        let mut b = vec![0.0; n * n];
        for i in 0..n {
            c[i * n + i] = 1.0;
            b[i * n + i] = 1.0;
        }
        Cmaes {
            n,
            lambda,
            mu,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
            mean: x0.clone(),
            sigma: sigma0,
            c,
            pc: vec![0.0; n],
            ps: vec![0.0; n],
            b,
            d: vec![1.0; n],
            generation: 0,
            evaluations: 0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            last_z: Vec::new(),
            best_x: x0,
            best_f: f64::INFINITY,
            history: Vec::new(),
        }
    }

    fn bd(&self, z: &[f64]) -> Vec<f64> {
        let n = self.n;
        (0..n)
            .map(|i| (0..n).map(|j| self.b[i * n + j] * self.d[j] * z[j]).sum())
            .collect()
    }

    /// λ new candidates.
    pub fn ask(&mut self) -> Vec<Vec<f64>> {
        let n = self.n;
        self.last_z = (0..self.lambda)
            .map(|_| (0..n).map(|_| StandardNormal.sample(&mut self.rng)).collect())
            .collect();
        self.last_z
            .clone()
            .iter()
            .map(|z| {
                self.bd(z)
                    .iter()
                    .zip(&self.mean)
                    .map(|(y, m)| m + self.sigma * y)
                    .collect()
            })
            .collect()
    }

    /// The candidates' values (lower is better), in the order `ask` gave them.
    pub fn tell(&mut self, fitness: &[f64]) {
        let n = self.n;
        assert_eq!(
            fitness.len(),
            self.last_z.len(),
            "one value per candidate of the last ask"
        );
        let mut order: Vec<usize> = (0..fitness.len()).collect();
        // NaN sorts last: a failed evaluation is the worst
        order.sort_by(|&a, &b| {
            fitness[a]
                .partial_cmp(&fitness[b])
                .unwrap_or_else(|| fitness[a].is_nan().cmp(&fitness[b].is_nan()))
        });
        self.evaluations += fitness.len() as u64;
        let best = order[0];
        if fitness[best] < self.best_f {
            self.best_f = fitness[best];
            self.best_x = self
                .bd(&self.last_z[best])
                .iter()
                .zip(&self.mean)
                .map(|(y, m)| m + self.sigma * y)
                .collect();
        }
        self.history.push(fitness[best]);
        // weighted means of the selected steps, in z and y = B·D·z
        let mut zw = vec![0.0; n];
        for (k, &i) in order.iter().take(self.mu).enumerate() {
            for j in 0..n {
                zw[j] += self.weights[k] * self.last_z[i][j];
            }
        }
        let yw = self.bd(&zw);
        for j in 0..n {
            self.mean[j] += self.sigma * yw[j];
        }
        // step-size path: ps ← (1−cs)·ps + √(cs(2−cs)μeff)·B·z_w
        let bz: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| self.b[i * n + j] * zw[j]).sum())
            .collect();
        let k_s = (self.cs * (2.0 - self.cs) * self.mueff).sqrt();
        for j in 0..n {
            self.ps[j] = (1.0 - self.cs) * self.ps[j] + k_s * bz[j];
        }
        let ps_norm = self.ps.iter().map(|x| x * x).sum::<f64>().sqrt();
        let g = (self.generation + 1) as f64;
        let hsig = ps_norm / (1.0 - (1.0 - self.cs).powf(2.0 * g)).sqrt() / self.chi_n < 1.4 + 2.0 / (n as f64 + 1.0);
        let k_c = (self.cc * (2.0 - self.cc) * self.mueff).sqrt();
        for j in 0..n {
            self.pc[j] = (1.0 - self.cc) * self.pc[j] + if hsig { k_c * yw[j] } else { 0.0 };
        }
        // covariance: rank one + rank μ
        let ys: Vec<Vec<f64>> = order.iter().take(self.mu).map(|&i| self.bd(&self.last_z[i])).collect();
        let delta = if hsig { 0.0 } else { self.cc * (2.0 - self.cc) };
        for r in 0..n {
            for col in 0..n {
                let mut rank_mu = 0.0;
                for (k, y) in ys.iter().enumerate() {
                    rank_mu += self.weights[k] * y[r] * y[col];
                }
                let idx = r * n + col;
                self.c[idx] = (1.0 - self.c1 - self.cmu) * self.c[idx]
                    + self.c1 * (self.pc[r] * self.pc[col] + delta * self.c[idx])
                    + self.cmu * rank_mu;
            }
        }
        self.sigma *= ((self.cs / self.damps) * (ps_norm / self.chi_n - 1.0)).exp();
        self.generation += 1;
        self.update_eigen();
    }

    fn update_eigen(&mut self) {
        let n = self.n;
        // keep C exactly symmetric, then decompose
        let m = DMatrix::from_fn(n, n, |i, j| 0.5 * (self.c[i * n + j] + self.c[j * n + i]));
        let e = SymmetricEigen::new(m);
        for i in 0..n {
            self.d[i] = e.eigenvalues[i].max(1e-300).sqrt();
            for j in 0..n {
                self.b[i * n + j] = e.eigenvectors[(i, j)];
            }
        }
    }

    /// A reason to stop, if any.
    pub fn should_stop(&self, tol_fun: f64, tol_x: f64) -> Option<Stop> {
        let window = 10 + (30.0 * self.n as f64 / self.lambda as f64).ceil() as usize;
        if self.history.len() >= window {
            let recent = &self.history[self.history.len() - window..];
            let (lo, hi) = recent
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x)));
            if hi - lo < tol_fun {
                return Some(Stop::FunctionTolerance(hi - lo));
            }
        }
        let axis = self.sigma * self.d.iter().cloned().fold(0.0, f64::max);
        (axis < tol_x).then_some(Stop::StepTolerance(axis))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn minimize(f: impl Fn(&[f64]) -> f64, x0: Vec<f64>, sigma: f64, seed: u64, max_gen: u64) -> Cmaes {
        let mut es = Cmaes::new(x0, sigma, seed, None);
        while es.generation < max_gen && es.should_stop(1e-12, 1e-12).is_none() {
            let xs = es.ask();
            let fs: Vec<f64> = xs.iter().map(|x| f(x)).collect();
            es.tell(&fs);
        }
        es
    }

    fn sphere(x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }

    fn rosenbrock(x: &[f64]) -> f64 {
        x.windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum()
    }

    #[test]
    fn sphere_and_rosenbrock_in_10_d_reach_their_tolerance() {
        let s = minimize(sphere, vec![3.0; 10], 1.0, 1, 2000);
        assert!(s.best_f < 1e-10, "sphere {}", s.best_f);
        let r = minimize(rosenbrock, vec![0.0; 10], 0.5, 2, 5000);
        assert!(r.best_f < 1e-8, "rosenbrock {}", r.best_f);
        assert!(r.best_x.iter().all(|x| (x - 1.0).abs() < 1e-3), "{:?}", r.best_x);
    }

    #[test]
    fn the_same_seed_gives_the_same_search_and_a_resumed_one_the_same_result() {
        let a = minimize(rosenbrock, vec![0.0; 6], 0.5, 7, 300);
        let b = minimize(rosenbrock, vec![0.0; 6], 0.5, 7, 300);
        assert_eq!(a, b);
        // stop after 100 generations, checkpoint through JSON, resume
        let mut first = minimize(rosenbrock, vec![0.0; 6], 0.5, 7, 100);
        let json = serde_json::to_string(&first).unwrap();
        first = serde_json::from_str(&json).unwrap();
        while first.generation < 300 && first.should_stop(1e-12, 1e-12).is_none() {
            let xs = first.ask();
            let fs: Vec<f64> = xs.iter().map(|x| rosenbrock(x)).collect();
            first.tell(&fs);
        }
        assert_eq!(first.best_f.to_bits(), a.best_f.to_bits());
        assert_eq!(first.mean, a.mean);
    }
}
