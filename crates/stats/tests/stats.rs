//! The statistics against scipy (values committed in `golden/scipy.json`,
//! made by `golden/make_golden.py`; no Python runs here) and closed forms.
//!
//! Tolerances: closed forms and deterministic formulas 1e-12 relative; the
//! normal CDF and quantile 1e-13 (libm's erfc), the Student-t CDF and
//! quantile 1e-10 against scipy (statrs' incomplete beta);
//! p-values 1e-8 relative (or 1e-14 absolute); bootstrap endpoints, whose
//! resampling streams differ from scipy's, within Monte Carlo error:
//! 0.06 bootstrap standard errors at B = 100 000 (about 5 standard
//! deviations of the difference of two endpoint estimates).

use serde_json::Value;
use stats::StatsError;
use stats::ci::{
    Bootstrap, Method, bootstrap_mean, bootstrap_paired_difference, jackknife_acceleration,
};
use stats::dist::{normal_cdf, normal_quantile, normal_sf, t_cdf, t_quantile, t_sf};
use stats::tests::{WilcoxonMethod, holm, paired_t, tost_paired, wilcoxon};

fn golden() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/scipy.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

fn vec(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

#[track_caller]
fn close(got: f64, want: f64, rel: f64, abs: f64, what: &str) {
    let err = (got - want).abs();
    assert!(
        err <= abs || err <= rel * want.abs(),
        "{what}: got {got:e}, want {want:e} (error {err:e})"
    );
}

#[test]
fn paired_t_matches_scipy_ttest_rel() {
    let g = golden();
    for (name, e) in g["paired"].as_object().unwrap() {
        let (x, y) = (vec(&e["x"]), vec(&e["y"]));
        let t = paired_t(&x, &y).unwrap();
        close(t.t, num(&e["ttest_rel"]["statistic"]), 1e-12, 0.0, name);
        close(t.p, num(&e["ttest_rel"]["pvalue"]), 1e-8, 1e-14, name);
        assert_eq!(t.df, num(&e["ttest_rel"]["df"]));
    }
}

#[test]
fn wilcoxon_matches_scipy() {
    let g = golden();
    let mut exact_seen = 0;
    for (name, e) in g["paired"].as_object().unwrap() {
        let (x, y) = (vec(&e["x"]), vec(&e["y"]));
        let w = &e["wilcoxon"];
        if let Some(ex) = w.get("exact") {
            let r = wilcoxon(&x, &y, WilcoxonMethod::Exact, false).unwrap();
            assert!(r.exact);
            assert_eq!(r.statistic, num(&ex["statistic"]), "{name}");
            close(r.p, num(&ex["pvalue"]), 1e-12, 1e-15, name);
            exact_seen += 1;
            if x.len() <= stats::tests::WILCOXON_EXACT_MAX {
                assert!(wilcoxon(&x, &y, WilcoxonMethod::Auto, false).unwrap().exact);
            }
        } else {
            // Ties or zeros: Auto falls back on the normal approximation.
            assert!(!wilcoxon(&x, &y, WilcoxonMethod::Auto, false).unwrap().exact);
        }
        for (key, corr) in [("asymptotic", false), ("asymptotic_correction", true)] {
            let r = wilcoxon(&x, &y, WilcoxonMethod::Normal, corr).unwrap();
            assert_eq!(r.statistic, num(&w[key]["statistic"]), "{name} {key}");
            close(
                r.p,
                num(&w[key]["pvalue"]),
                1e-8,
                1e-14,
                &format!("{name} {key}"),
            );
        }
    }
    assert_eq!(exact_seen, 2);
}

#[test]
fn tost_matches_two_one_sided_scipy_t_tests() {
    let g = golden();
    let mut decisions = [0, 0];
    for (name, e) in g["paired"].as_object().unwrap() {
        let (x, y) = (vec(&e["x"]), vec(&e["y"]));
        for t in e["tost"].as_array().unwrap() {
            let r = tost_paired(&x, &y, num(&t["margin"]), num(&t["alpha"])).unwrap();
            close(r.t_lower, num(&t["t_lower"]), 1e-12, 0.0, name);
            close(r.t_upper, num(&t["t_upper"]), 1e-12, 0.0, name);
            close(r.p_lower, num(&t["p_lower"]), 1e-8, 1e-14, name);
            close(r.p_upper, num(&t["p_upper"]), 1e-8, 1e-14, name);
            close(r.p, num(&t["p"]), 1e-8, 1e-14, name);
            assert_eq!(r.equivalent, t["equivalent"].as_bool().unwrap(), "{name}");
            let ci = vec(&t["ci"]);
            close(r.ci.0, ci[0], 1e-10, 1e-15, name);
            close(r.ci.1, ci[1], 1e-10, 1e-15, name);
            // The interval reading gives the same decision.
            let inside = -r.margin < r.ci.0 && r.ci.1 < r.margin;
            assert_eq!(inside, r.equivalent, "{name}");
            decisions[usize::from(r.equivalent)] += 1;
        }
    }
    // The datasets exercise both decisions.
    assert!(decisions[0] > 0 && decisions[1] > 0, "{decisions:?}");
}

#[test]
fn holm_matches_the_closed_form() {
    let g = golden();
    for fam in g["holm"].as_array().unwrap() {
        let adj = holm(&vec(&fam["p"])).unwrap();
        let want = vec(&fam["adjusted"]);
        assert_eq!(adj.len(), want.len());
        for (a, w) in adj.iter().zip(&want) {
            close(*a, *w, 1e-15, 0.0, "holm");
        }
    }
    // Monotone in the order of the raw p-values, never below them, ≤ 1.
    let p = [0.04, 0.001, 0.2, 0.03, 0.03, 0.9];
    let adj = holm(&p).unwrap();
    for i in 0..p.len() {
        assert!(adj[i] >= p[i] && adj[i] <= 1.0);
        for j in 0..p.len() {
            if p[i] <= p[j] {
                assert!(adj[i] <= adj[j]);
            }
        }
    }
    assert_eq!(holm(&[]).unwrap(), Vec::<f64>::new());
    assert!(matches!(
        holm(&[0.1, 1.5]),
        Err(StatsError::InvalidParameter { .. })
    ));
}

#[test]
fn distributions_match_scipy() {
    let g = golden();
    for e in g["dist"]["t"].as_array().unwrap() {
        let (t, df) = (num(&e["t"]), num(&e["df"]));
        close(
            t_cdf(t, df).unwrap(),
            num(&e["cdf"]),
            1e-10,
            1e-300,
            &format!("t.cdf({t}, {df})"),
        );
        close(
            t_sf(t, df).unwrap(),
            num(&e["sf"]),
            1e-10,
            1e-300,
            &format!("t.sf({t}, {df})"),
        );
    }
    for e in g["dist"]["t_ppf"].as_array().unwrap() {
        let (p, df) = (num(&e["p"]), num(&e["df"]));
        close(
            t_quantile(p, df).unwrap(),
            num(&e["ppf"]),
            1e-10,
            1e-14,
            &format!("t.ppf({p}, {df})"),
        );
    }
    for e in g["dist"]["norm_ppf"].as_array().unwrap() {
        let p = num(&e["p"]);
        close(
            normal_quantile(p).unwrap(),
            num(&e["ppf"]),
            1e-13,
            1e-15,
            &format!("norm.ppf({p})"),
        );
    }
    for e in g["dist"]["norm_cdf"].as_array().unwrap() {
        let x = num(&e["x"]);
        close(
            normal_cdf(x),
            num(&e["cdf"]),
            1e-13,
            1e-300,
            &format!("norm.cdf({x})"),
        );
        close(
            normal_sf(x),
            num(&e["sf"]),
            1e-13,
            1e-300,
            &format!("norm.sf({x})"),
        );
    }
}

#[test]
fn distributions_match_closed_forms() {
    use std::f64::consts::PI;
    for t in [-20.0, -2.0, -0.3, 0.0, 0.9, 4.0, 50.0] {
        // df = 1: Cauchy, F = 1/2 + atan(t)/π.
        close(
            t_cdf(t, 1.0).unwrap(),
            0.5 + t.atan() / PI,
            1e-12,
            1e-16,
            "cauchy",
        );
        // df = 2: F = 1/2 + t / (2 √(2 + t²)).
        close(
            t_cdf(t, 2.0).unwrap(),
            0.5 + t / (2.0 * (2.0 + t * t).sqrt()),
            1e-12,
            1e-16,
            "df 2",
        );
    }
    for p in [0.001, 0.05, 0.3, 0.5, 0.8, 0.975] {
        // df = 1: t = tan(π (p − 1/2)); df = 2: t = (2p − 1) / √(2 p (1 − p)).
        close(
            t_quantile(p, 1.0).unwrap(),
            (PI * (p - 0.5)).tan(),
            1e-12,
            1e-14,
            "cauchy q",
        );
        close(
            t_quantile(p, 2.0).unwrap(),
            (2.0 * p - 1.0) / (2.0 * p * (1.0 - p)).sqrt(),
            1e-12,
            1e-14,
            "df 2 q",
        );
        // The quantile inverts the CDF.
        for df in [3.0, 7.5, 40.0] {
            close(
                t_cdf(t_quantile(p, df).unwrap(), df).unwrap(),
                p,
                1e-13,
                1e-16,
                "t inverse",
            );
        }
        close(
            normal_cdf(normal_quantile(p).unwrap()),
            p,
            1e-13,
            1e-16,
            "normal inverse",
        );
    }
    // Φ(1.959963984540054) = 0.975 and Φ(x) = erfc(−x/√2)/2 at x = 1: 0.8413447460685429.
    close(
        normal_quantile(0.975).unwrap(),
        1.959963984540054,
        1e-13,
        0.0,
        "z 0.975",
    );
    close(normal_cdf(1.0), 0.841_344_746_068_542_9, 1e-14, 0.0, "Φ(1)");
    assert!(matches!(
        normal_quantile(1.0),
        Err(StatsError::InvalidParameter { name: "p", .. })
    ));
    assert!(matches!(
        t_cdf(0.0, 0.0),
        Err(StatsError::InvalidParameter { name: "df", .. })
    ));
    assert!(matches!(
        t_quantile(f64::NAN, 3.0),
        Err(StatsError::InvalidParameter { .. })
    ));
}

#[test]
fn bootstrap_matches_scipy_within_monte_carlo_error() {
    let g = golden();
    for e in g["bootstrap"].as_array().unwrap() {
        let data = vec(&e["data"]);
        let method = match e["method"].as_str().unwrap() {
            "percentile" => Method::Percentile,
            "BCa" => Method::Bca,
            m => panic!("{m}"),
        };
        let settings = Bootstrap {
            resamples: e["resamples"].as_u64().unwrap() as usize,
            level: num(&e["level"]),
            seed: 11,
            method,
        };
        let r = bootstrap_mean(&data, &settings).unwrap();
        let se = num(&e["standard_error"]);
        let what = format!("{} {:?}", e["name"], method);
        close(r.standard_error, se, 0.02, 0.0, &what);
        assert!(
            (r.lo - num(&e["lo"])).abs() < 0.06 * se,
            "{what}: lo {} vs {}",
            r.lo,
            num(&e["lo"])
        );
        assert!(
            (r.hi - num(&e["hi"])).abs() < 0.06 * se,
            "{what}: hi {} vs {}",
            r.hi,
            num(&e["hi"])
        );
        assert!(r.lo < r.estimate && r.estimate < r.hi);
        assert_eq!(r.z0.is_some(), method == Method::Bca);
    }
}

#[test]
fn bca_acceleration_and_bias_correction_match_their_formulas() {
    let g = golden();
    for e in g["acceleration"].as_array().unwrap() {
        let a = jackknife_acceleration(&vec(&e["data"])).unwrap();
        close(a, num(&e["a"]), 1e-10, 1e-15, "acceleration");
    }
    // z0 against the exact bootstrap distribution (all 6⁶ resamples): with
    // B = 200 000 the estimated proportion has sd ≈ 1.1e-3, z0's ≈ 2.8e-3.
    let z = &g["exact_z0"];
    let data = vec(&z["data"]);
    let r = bootstrap_mean(
        &data,
        &Bootstrap {
            resamples: 200_000,
            level: 0.9,
            seed: 3,
            method: Method::Bca,
        },
    )
    .unwrap();
    let z0 = r.z0.unwrap();
    assert!(
        (z0 - num(&z["z0"])).abs() < 0.015,
        "z0 {z0} vs exact {}",
        num(&z["z0"])
    );
    assert_eq!(r.acceleration, Some(jackknife_acceleration(&data).unwrap()));
    // A symmetric sample has a = 0, and BCa's interval then differs from the
    // percentile one only through z0.
    let sym = [-3.0, -1.0, -0.5, 0.0, 0.5, 1.0, 3.0];
    assert!(jackknife_acceleration(&sym).unwrap().abs() < 1e-15);
}

#[test]
fn percentile_interval_of_a_large_sample_is_the_normal_interval() {
    // n = 400 points of a smooth symmetric sample: the bootstrap distribution
    // of the mean is close to N(x̄, σ̂²/n) (plug-in σ̂, divisor n), so the 95 %
    // percentile interval is x̄ ± 1.96 σ̂/√n to within a few % of its width.
    let n = 400;
    let data: Vec<f64> = (0..n)
        .map(|i| normal_quantile((i as f64 + 0.5) / n as f64).unwrap())
        .collect();
    let m = data.iter().sum::<f64>() / n as f64;
    let s = (data.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n as f64).sqrt();
    let half = 1.959963984540054 * s / (n as f64).sqrt();
    for method in [Method::Percentile, Method::Bca] {
        let r = bootstrap_mean(
            &data,
            &Bootstrap {
                resamples: 20_000,
                level: 0.95,
                seed: 5,
                method,
            },
        )
        .unwrap();
        assert!(
            (r.lo - (m - half)).abs() < 0.04 * half,
            "{method:?} lo {} vs {}",
            r.lo,
            m - half
        );
        assert!(
            (r.hi - (m + half)).abs() < 0.04 * half,
            "{method:?} hi {} vs {}",
            r.hi,
            m + half
        );
        close(r.standard_error, s / (n as f64).sqrt(), 0.03, 0.0, "se");
    }
}

#[test]
fn bootstrap_is_deterministic_and_paired_resamples_pairs() {
    let x = [1.0, 2.5, 3.1, 0.4, 2.2, 1.9, 3.3, 0.8];
    let y = [0.7, 2.6, 2.5, 0.1, 2.0, 1.1, 3.0, 0.9];
    let s = Bootstrap {
        resamples: 2000,
        level: 0.95,
        seed: 42,
        method: Method::Bca,
    };
    let a = bootstrap_paired_difference(&x, &y, &s).unwrap();
    let b = bootstrap_paired_difference(&x, &y, &s).unwrap();
    assert_eq!(a, b);
    let d: Vec<f64> = x.iter().zip(&y).map(|(a, b)| a - b).collect();
    assert_eq!(a, bootstrap_mean(&d, &s).unwrap());
    let other = bootstrap_mean(&d, &Bootstrap { seed: 43, ..s }).unwrap();
    assert_ne!(a.lo, other.lo);
    // A wider level gives a wider interval.
    let wide = bootstrap_mean(&d, &Bootstrap { level: 0.99, ..s }).unwrap();
    assert!(wide.lo <= a.lo && wide.hi >= a.hi);
}

#[test]
fn bad_input_gets_typed_errors() {
    let s = Bootstrap {
        resamples: 1000,
        level: 0.95,
        seed: 1,
        method: Method::Percentile,
    };
    assert!(matches!(
        bootstrap_mean(&[1.0], &s),
        Err(StatsError::TooFew { .. })
    ));
    assert!(matches!(
        bootstrap_mean(&[1.0, f64::NAN], &s),
        Err(StatsError::NonFinite { index: 1, .. })
    ));
    assert!(matches!(
        bootstrap_mean(&[1.0, 2.0], &Bootstrap { level: 1.0, ..s }),
        Err(StatsError::InvalidParameter { name: "level", .. })
    ));
    assert!(matches!(
        bootstrap_mean(&[1.0, 2.0], &Bootstrap { resamples: 10, ..s }),
        Err(StatsError::InvalidParameter {
            name: "resamples",
            ..
        })
    ));
    assert!(matches!(
        bootstrap_mean(
            &[2.0, 2.0, 2.0],
            &Bootstrap {
                method: Method::Bca,
                ..s
            }
        ),
        Err(StatsError::DegenerateBootstrap { .. })
    ));
    assert!(matches!(
        paired_t(&[1.0, 2.0], &[1.0]),
        Err(StatsError::LengthMismatch { x: 2, y: 1 })
    ));
    assert!(matches!(
        paired_t(&[1.0, 2.0, 3.0], &[0.0, 1.0, 2.0]),
        Err(StatsError::ZeroVariance { .. })
    ));
    assert!(matches!(
        wilcoxon(&[1.0, 2.0], &[1.0, 2.0], WilcoxonMethod::Auto, true),
        Err(StatsError::AllZero)
    ));
    let big: Vec<f64> = (0..1200).map(|k| f64::from(k) + 0.5).collect();
    let zero = vec![0.0; 1200];
    assert!(matches!(
        wilcoxon(&big, &zero, WilcoxonMethod::Exact, false),
        Err(StatsError::InvalidParameter { .. })
    ));
    // The same data by the normal approximation: every difference positive.
    let w = wilcoxon(&big, &zero, WilcoxonMethod::Auto, false).unwrap();
    assert!(!w.exact && w.statistic == 0.0 && w.p < 1e-100);
    assert!(matches!(
        tost_paired(&[1.0, 2.0, 4.0], &[0.0, 1.0, 2.0], -0.1, 0.05),
        Err(StatsError::InvalidParameter { name: "margin", .. })
    ));
    assert!(matches!(
        tost_paired(&[1.0, 2.0, 4.0], &[0.0, 1.0, 2.0], 0.1, 0.5),
        Err(StatsError::InvalidParameter { name: "alpha", .. })
    ));
}
