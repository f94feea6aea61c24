//! `metrics.json` and `report.md` of `cargo xtask reproduce-paper`: the
//! serialised shape other tools consume and the Markdown tables a reader
//! checks. Everything here is pure (data in, text out) and unit-tested.

use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};
use sim::Metrics;

use crate::harness::format::{markdown_table, num, outcome_text, per_joint};

/// One run's entry in `metrics.json` (`runs.<name>`). Per-joint lists are in
/// model joint order; errors in rad, torques in N·m, over the 5–30 s window
/// where the name says so.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// Regressor length (0 without a network).
    pub nodes: usize,
    /// Adaptive weights.
    pub weights: usize,
    /// RMS of `e_i` over 5–30 s (rad).
    pub rms_e_5_30: Vec<f64>,
    /// max `|e_i|` over 5–30 s (rad).
    pub max_abs_e_5_30: Vec<f64>,
    /// min over the run of `k_ai − |x_1i|` (rad).
    pub min_barrier_margin: Vec<f64>,
    /// Samples with `|x_1i| ≥ k_ai` for some joint.
    pub violations: u64,
    /// max `|τ_i|` (N·m).
    pub max_abs_tau: Vec<f64>,
}

impl RunSummary {
    /// The summary of a run's metrics (whose window must be 5–30 s).
    pub fn from_metrics(m: &Metrics) -> Self {
        Self {
            nodes: m.nodes,
            weights: m.weights,
            rms_e_5_30: m.rms_e_window.clone(),
            max_abs_e_5_30: window_max(m, &m.max_abs_e_window),
            min_barrier_margin: m.min_barrier_margin.clone(),
            violations: m.violations,
            max_abs_tau: m.max_abs_tau.clone(),
        }
    }
}

/// A window maximum, NaN (`null` in JSON, `—` in tables) when the run has no
/// sample in the window: sim starts window maxima at 0, which would read as
/// a perfect run.
pub fn window_max(m: &Metrics, v: &[f64]) -> Vec<f64> {
    if m.samples_window == 0 {
        vec![f64::NAN; v.len()]
    } else {
        v.to_vec()
    }
}

/// `metrics.json`'s `weight_analysis` (NOTES errata 3 and 4).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WeightAnalysisSummary {
    /// max `|ΔW|`, `ΔW = W* − AW_k* − ε` (Fig. 6): rounding only.
    pub max_abs_delta_w: f64,
    /// `‖ε‖_F/‖W*‖_F`, `ε = κW*`.
    pub eps_rel: f64,
    /// max over the samples and outputs of `|μ(Z)|`, `μ = εᵀS(Z)` (N·m).
    pub max_abs_mu: f64,
    /// `‖φA·A†W* − g‖_F`: the projected DCRBF fit (N·m).
    pub residual_projected: f64,
    /// `‖φA·(φA)†g − g‖_F`: the direct DCRBF fit (N·m).
    pub residual_direct: f64,
    /// Lemma 2.2's bounds and the regressor scale on the same samples (erratum 16).
    pub regressor: crate::paper::approx_samples::RegressorStats,
}

impl WeightAnalysisSummary {
    /// The summary of the approximation-samples analysis (Fig. 6).
    pub fn from_analysis(a: &crate::paper::approx_samples::Analysis) -> Self {
        let w = &a.analysis;
        Self {
            max_abs_delta_w: w.max_abs_delta_w,
            eps_rel: w.eps_rel,
            max_abs_mu: w.max_abs_mu,
            residual_projected: w.residual_projected,
            residual_direct: w.residual_direct,
            regressor: a.regressor,
        }
    }
}

/// The whole `metrics.json`: `{"runs": {name: RunSummary, …}, "weight_analysis": {…}}`.
/// Runs keep their insertion order (the order of the report).
#[derive(Debug, Clone, PartialEq)]
pub struct PaperMetrics {
    /// `(name, summary)` in report order.
    pub runs: Vec<(String, RunSummary)>,
    /// the approximation-samples analysis (Fig. 6).
    pub weight_analysis: WeightAnalysisSummary,
}

struct OrderedRuns<'a>(&'a [(String, RunSummary)]);

impl Serialize for OrderedRuns<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl Serialize for PaperMetrics {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(2))?;
        map.serialize_entry("runs", &OrderedRuns(&self.runs))?;
        map.serialize_entry("weight_analysis", &self.weight_analysis)?;
        map.end()
    }
}

/// What the report shows about one run.
#[derive(Debug, Clone)]
pub struct RunRow<'a> {
    /// Run name (`dcrbf`, …).
    pub name: &'a str,
    /// One-line description.
    pub description: &'a str,
    /// The run's metrics.
    pub metrics: &'a Metrics,
}

/// The report's main table: one row per run, per-joint values `j1 / j2`.
pub fn main_table(rows: &[RunRow<'_>]) -> String {
    let headers = [
        "run",
        "law",
        "network",
        "nodes",
        "weights",
        "outcome",
        "RMS e, 5–30 s (rad)",
        "max |e|, 5–30 s (rad)",
        "RMS z, 5–30 s (rad/s)",
        "max |z|, 5–30 s (rad/s)",
        "min k_a − |x1| (rad)",
        "violations",
        "max |τ| (N·m)",
        "median step (µs)",
        "wall (s)",
    ];
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            let m = r.metrics;
            vec![
                format!("`{}`", r.name),
                m.controller.clone(),
                m.network.clone(),
                m.nodes.to_string(),
                m.weights.to_string(),
                outcome_text(m),
                per_joint(&m.rms_e_window),
                per_joint(&window_max(m, &m.max_abs_e_window)),
                per_joint(&m.rms_z_window),
                per_joint(&window_max(m, &m.max_abs_z_window)),
                per_joint(&m.min_barrier_margin),
                m.violations.to_string(),
                per_joint(&m.max_abs_tau),
                num(m.step_time_ns_median / 1e3),
                num(m.wall_time_s),
            ]
        })
        .collect();
    markdown_table(&headers, &body)
}

/// One run's per-joint table (whole run and 5–30 s window).
pub fn joint_table(m: &Metrics) -> String {
    let headers = [
        "joint",
        "k_a (rad)",
        "RMS e, all (rad)",
        "max |e|, all (rad)",
        "RMS e, 5–30 s (rad)",
        "max |e|, 5–30 s (rad)",
        "RMS z, 5–30 s (rad/s)",
        "max |z|, 5–30 s (rad/s)",
        "min k_a − |x1| (rad)",
        "violations",
        "max |τ| (N·m)",
    ];
    let get = |v: &[f64], j: usize| v.get(j).copied().map_or_else(|| "—".to_owned(), num);
    let body: Vec<Vec<String>> = (0..m.joints.len())
        .map(|j| {
            vec![
                format!("{} `{}`", j + 1, m.joints[j]),
                get(&m.ka, j),
                get(&m.rms_e, j),
                get(&m.max_abs_e, j),
                get(&m.rms_e_window, j),
                get(&window_max(m, &m.max_abs_e_window), j),
                get(&m.rms_z_window, j),
                get(&window_max(m, &m.max_abs_z_window), j),
                get(&m.min_barrier_margin, j),
                m.violations_per_joint
                    .get(j)
                    .map_or_else(|| "—".into(), u64::to_string),
                get(&m.max_abs_tau, j),
            ]
        })
        .collect();
    markdown_table(&headers, &body)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn summary(nodes: usize) -> RunSummary {
        RunSummary {
            nodes,
            weights: 2 * nodes,
            rms_e_5_30: vec![0.005, 0.009],
            max_abs_e_5_30: vec![0.01, 0.02],
            min_barrier_margin: vec![0.1, 0.08],
            violations: 0,
            max_abs_tau: vec![40.0, 12.0],
        }
    }

    #[test]
    fn metrics_json_has_exactly_the_agreed_shape() {
        let names = ["dcrbf", "rbf", "no_nn", "log_blf", "dcrbf_smooth_tau2"];
        let m = PaperMetrics {
            runs: names.iter().map(|n| (n.to_string(), summary(32))).collect(),
            weight_analysis: WeightAnalysisSummary {
                max_abs_delta_w: 1e-16,
                eps_rel: 0.3,
                max_abs_mu: 2.0,
                residual_projected: 5.0,
                residual_direct: 4.0,
                regressor: crate::paper::approx_samples::RegressorStats {
                    samples: 10,
                    max_component_ratio: 2.5,
                    lemma_component_bound: 2f64.sqrt(),
                    tight_component_bound: 4.0,
                    max_norm_ratio: 4.5,
                    lemma_norm_bound: 8.0,
                    tight_norm_bound: 32f64.sqrt(),
                    mean_scale: 14.0,
                },
            },
        };
        let text = serde_json::to_string_pretty(&m).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let top: Vec<_> = v.as_object().unwrap().keys().cloned().collect();
        assert_eq!(top, ["runs", "weight_analysis"]);
        let runs = v["runs"].as_object().unwrap();
        assert_eq!(runs.len(), 5);
        // Insertion order is kept in the text (the report's order).
        let pos: Vec<usize> = names
            .iter()
            .map(|n| text.find(&format!("\"{n}\"")).unwrap())
            .collect();
        assert!(pos.windows(2).all(|w| w[0] < w[1]), "{pos:?}");
        for n in names {
            let r = runs[n].as_object().unwrap();
            let mut keys: Vec<_> = r.keys().cloned().collect();
            keys.sort();
            assert_eq!(
                keys,
                [
                    "max_abs_e_5_30",
                    "max_abs_tau",
                    "min_barrier_margin",
                    "nodes",
                    "rms_e_5_30",
                    "violations",
                    "weights"
                ]
            );
            assert!(r["nodes"].is_u64() && r["weights"].is_u64() && r["violations"].is_u64());
            for k in [
                "rms_e_5_30",
                "max_abs_e_5_30",
                "min_barrier_margin",
                "max_abs_tau",
            ] {
                assert!(r[k].as_array().unwrap().iter().all(|x| x.is_f64()), "{k}");
            }
        }
        let wa = v["weight_analysis"].as_object().unwrap();
        let mut keys: Vec<_> = wa.keys().cloned().collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "eps_rel",
                "max_abs_delta_w",
                "max_abs_mu",
                "regressor",
                "residual_direct",
                "residual_projected"
            ]
        );
        assert!(
            wa.iter()
                .filter(|(k, _)| *k != "regressor")
                .all(|(_, x)| x.is_f64())
        );
        let reg = wa["regressor"].as_object().unwrap();
        assert_eq!(reg.len(), 8);
        assert!(reg["samples"].is_u64());
    }
}
