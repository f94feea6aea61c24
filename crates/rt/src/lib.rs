#![doc = include_str!("../README.md")]

pub mod error;
pub mod exchange;
pub mod load;
pub mod rehearsal;
pub mod report;
pub mod stats;
pub mod sys;

use std::path::{Path, PathBuf};

pub use error::RtError;
pub use rehearsal::{PlantResult, RtOptions, RunResult, run_once};
pub use report::{LabelledRun, Provenance, Report};
pub use stats::{LogHistogram, Summary, percentile};

/// Most load threads a rehearsal starts.
pub const MAX_LOAD: usize = 64;

/// A rehearsal: a scenario, the timing settings, the load levels to run
/// (one run each, in order; `[0, N]` is "without and with load") and the
/// output folder.
#[derive(Debug, Clone)]
pub struct Rehearsal {
    /// The scenario TOML (sim's format, docs/scenario-format.md).
    pub scenario: PathBuf,
    /// The timing settings.
    pub options: RtOptions,
    /// Busy threads per run, e.g. `[0]`, `[2]` or `[0, 2]`; at least one run.
    pub loads: Vec<usize>,
    /// The output folder (replaced as a whole).
    pub out: PathBuf,
}

/// The label of a run with `load` busy threads.
pub fn load_label(load: usize) -> String {
    if load == 0 {
        "no load".to_owned()
    } else {
        format!("load {load}")
    }
}

/// Runs the rehearsal: loads the scenario, locks memory (if asked), runs
/// one timed run per load level, unlocks memory, writes the output folder,
/// and checks the runs. `progress` is told what starts.
///
/// # Errors
/// [`RtError::NoCountingAllocator`] if the binary's global allocator is not
/// `neurobarrier-alloc-count`'s (checked first); [`RtError::Option`] for
/// bad settings; the scenario's and the output's errors; and, after the
/// folder is written, [`RtError::Failed`] when a run allocated in a timed
/// loop, was refused by the controller or had its plant diverge.
pub fn rehearse(r: &Rehearsal, progress: &dyn Fn(&str)) -> Result<Report, RtError> {
    if !alloc_count::is_installed() {
        return Err(RtError::NoCountingAllocator);
    }
    r.options.cycles()?;
    if r.loads.is_empty() {
        return Err(RtError::Option {
            what: "load",
            value: "none".into(),
            reason: "at least one run is needed",
        });
    }
    if let Some(&l) = r.loads.iter().find(|&&l| l > MAX_LOAD) {
        return Err(RtError::Option {
            what: "load",
            value: l.to_string(),
            reason: "at most 64 busy threads",
        });
    }
    let s = sim::Scenario::from_file(&r.scenario)?;
    let mlockall = if r.options.lock_memory {
        match sys::lock_memory() {
            Ok(()) => "locked (MCL_CURRENT | MCL_FUTURE)".to_owned(),
            Err(e) => e,
        }
    } else {
        "not requested".to_owned()
    };
    progress(&format!("mlockall: {mlockall}"));
    let mut runs = Vec::with_capacity(r.loads.len());
    let mut result = Ok(());
    for &load in &r.loads {
        progress(&format!(
            "{}: {} s at {:.0} Hz, {}",
            s.name(),
            r.options.duration_s,
            1.0 / r.options.period_s,
            load_label(load)
        ));
        match run_once(&s, &r.options, load) {
            Ok(x) => runs.push(LabelledRun {
                label: load_label(load),
                result: x,
            }),
            Err(e) => {
                result = Err(e);
                break;
            }
        }
    }
    if r.options.lock_memory {
        sys::unlock_memory();
    }
    result?;
    let report = Report {
        provenance: provenance(&s, &r.scenario, mlockall),
        options: r.options.clone(),
        runs,
    };
    report::write(&r.out, &report)?;
    let reasons = report.failures();
    if reasons.is_empty() {
        Ok(report)
    } else {
        Err(RtError::Failed {
            out: r.out.clone(),
            reasons,
        })
    }
}

fn provenance(s: &sim::Scenario, path: &Path, mlockall: String) -> Provenance {
    let (host, kernel, cpu, cpus) = sys::host();
    let dir = s.base_dir();
    Provenance {
        scenario: s.name().to_owned(),
        scenario_path: path.to_path_buf(),
        dof: s.dof(),
        plant_dt_s: s.dt(),
        scenario_controller_period_s: s.controller_period(),
        version: env!("CARGO_PKG_VERSION").to_owned(),
        git_commit: fileio::provenance::git_commit(dir),
        git_dirty: fileio::provenance::git_dirty(dir),
        host,
        kernel,
        cpu,
        cpus,
        optimised_build: cfg!(not(debug_assertions)),
        mlockall,
        written_utc: fileio::provenance::utc_now(),
    }
}
