//! The README's summary of the comparison study is the study's own
//! generated text: the block between `<!-- compare-summary:begin -->` and
//! `<!-- compare-summary:end -->` must be, line for line, the `readme`
//! lines of `docs/compare-summary.json` (the `summary.json` the full
//! `cargo xtask compare` wrote), and those lines must agree with the
//! summary's own counts. docs/compare.md's claims about the design are
//! checked against the code's constants.

use std::path::{Path, PathBuf};

use neurobarrier_experiments::compare::design::{CompareOptions, Law, Sizes};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn summary() -> serde_json::Value {
    let p = root().join("docs/compare-summary.json");
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

#[test]
fn the_readme_block_is_the_studys_generated_summary() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let (_, rest) = readme
        .split_once("<!-- compare-summary:begin -->")
        .expect("the README has the compare-summary block");
    let (block, _) = rest.split_once("<!-- compare-summary:end -->").unwrap();
    let got: Vec<&str> = block
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(|l| l.strip_prefix("- ").unwrap_or(l))
        .collect();
    let s = summary();
    let want: Vec<&str> = s["readme"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap())
        .collect();
    assert_eq!(
        got, want,
        "README block differs from docs/compare-summary.json"
    );
    // the first line's counts are the summary's
    let first = want[0];
    let edge = s["tuned_cells_on_edge"].as_u64().unwrap();
    let widenings = s["widenings"].as_u64().unwrap();
    assert!(
        first.contains(&format!("{edge} tuned cells on an edge")),
        "{first}"
    );
    assert!(first.contains(&format!("{widenings} widenings")), "{first}");
    assert!(first.contains(&format!("({} simulations", s["runs"].as_u64().unwrap())));
    // every claim line names its interval
    for l in &want[1..] {
        assert!(
            l.contains("95 % BCa"),
            "a README claim without its interval: {l}"
        );
    }
}

#[test]
fn the_summary_is_of_the_full_study_within_its_budget() {
    let s = summary();
    let full = serde_json::to_value(Sizes::full()).unwrap();
    assert_eq!(
        s["sizes"], full,
        "docs/compare-summary.json is not of the default (full) study"
    );
    assert!(s["sizes"]["training"].as_u64().unwrap() >= 10);
    assert!(s["sizes"]["held_out"].as_u64().unwrap() >= 30);
    // the full study's cost on the 2-core machine: ≤ 30 min
    assert!(s["wall_s"].as_f64().unwrap() <= 1800.0, "{}", s["wall_s"]);
    assert_eq!(
        s["tuned_cells"].as_u64().unwrap() as usize,
        Law::ALL.len() * 2 - 1,
        "every law on both robots (RBF on the 2-link arm only)"
    );
}

#[test]
fn compare_md_states_the_codes_design() {
    let doc = std::fs::read_to_string(root().join("docs/compare.md")).unwrap();
    let o = CompareOptions::default();
    let sz = &o.sizes;
    for claim in [
        format!("**{} training scenarios**", sz.training),
        format!("**{} held-out scenarios**", sz.held_out),
        format!("budget ({} distinct evaluations)", sz.budget),
        format!(
            "Runs last {} s (2-link) and {} s (Panda)",
            sz.duration_two_link, sz.duration_panda
        ),
        format!("±{} % of iBLF", 100.0 * o.tost_margin),
    ] {
        assert!(doc.contains(&claim), "docs/compare.md lacks {claim:?}");
    }
}
