//! The driver side of a sweep: [`SweepSession`] holds the output folder
//! (a [`sim::output::StagedDir`], so the folder is locked for the whole
//! sweep and replaced as a whole at the end), the journal of finished runs,
//! and the records gathered so far, in any order; [`SweepSession::finish`]
//! writes every output in canonical order.
//!
//! **Journal.** `journal.jsonl` in the output folder: a header line naming
//! the plan (`{"neurobarrier_sweep_journal": 1, "plan_hash": …, "runs": …}`)
//! and then one line per finished run (the [`RunRecord`] as JSON), appended
//! with one `write` each as the runs finish, so a killed or interrupted
//! driver leaves every finished run on disk (a torn last line is dropped
//! when the journal is read). A resumed session ([`SweepSession::begin`]
//! with `resume`) reads it back and runs only what is missing; a journal
//! written by another plan (another [`SweepPlan::hash`]) is refused. Without
//! `resume`, a new journal replaces any old one. The finished folder keeps
//! the journal, so resuming a finished sweep reruns nothing.
//!
//! Until the sweep finishes, the output folder holds the previous output
//! set (if any) untouched, plus the journal; no output file is ever half
//! written.

use anyhow::{Context as _, bail};
use std::collections::BTreeMap;
use std::io::{BufRead as _, Read as _, Write as _};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::sweep::plan::SweepPlan;
use crate::sweep::types::{RunInfo, RunRecord, SweepResult};

/// File name of the journal inside the output folder.
pub const JOURNAL: &str = "journal.jsonl";

/// Version of the journal format (its header's `neurobarrier_sweep_journal`).
pub const JOURNAL_FORMAT: u64 = 1;

/// A sweep stopped before every run finished (cancelled, or Ctrl-C): the
/// finished runs are in the journal; resuming runs the rest.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "sweep interrupted after {done} of {total} runs; the finished runs are in {}; run it again with --resume (Python: resume=True) to finish it",
    journal.display()
)]
pub struct Interrupted {
    /// Runs finished (journaled), including those of earlier sessions.
    pub done: u64,
    /// Runs of the plan.
    pub total: u64,
    /// The journal.
    pub journal: PathBuf,
}

/// An open sweep: the locked output folder, its journal and the records.
#[derive(Debug)]
pub struct SweepSession {
    plan: Arc<SweepPlan>,
    out: PathBuf,
    stage: sim::output::StagedDir,
    journal_path: PathBuf,
    journal: std::fs::File,
    records: BTreeMap<u64, RunRecord>,
    resumed: u64,
}

impl SweepSession {
    /// Locks and checks the output folder `out` (before any run), then
    /// opens its journal: with `resume`, the finished runs of an earlier
    /// session of the same plan are read back; otherwise a fresh journal
    /// replaces any old one.
    ///
    /// # Errors
    /// An output folder that cannot be replaced (not a neurobarrier output
    /// folder, locked by another writer), an unreadable or corrupt journal,
    /// a journal of another plan, or a failed write.
    pub fn begin(plan: Arc<SweepPlan>, out: &Path, resume: bool) -> anyhow::Result<Self> {
        let stage = sim::output::StagedDir::begin(out).map_err(|e| anyhow::anyhow!("{e}"))?;
        std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
        let marker = out.join(sim::output::OUTPUT_MARKER);
        if !marker.exists() {
            // The journal makes the folder non-empty: mark it as ours first.
            sim::output::write_atomic(&marker, crate::harness::output::MARKER_TEXT)
                .map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        let journal_path = out.join(JOURNAL);
        let records = if resume && journal_path.exists() {
            read_journal(&plan, &journal_path)?
        } else {
            let header = serde_json::json!({
                "neurobarrier_sweep_journal": JOURNAL_FORMAT,
                "plan_hash": plan.hash(),
                "runs": plan.total(),
                "scenario": plan.spec().source,
                "name": plan.name(),
            });
            sim::output::write_atomic(&journal_path, format!("{header}\n").as_bytes())
                .map_err(|e| anyhow::anyhow!("{e}"))?;
            BTreeMap::new()
        };
        let journal = std::fs::OpenOptions::new()
            .append(true)
            .open(&journal_path)
            .with_context(|| format!("opening {} to append", journal_path.display()))?;
        Ok(Self {
            resumed: records.len() as u64,
            plan,
            out: out.to_path_buf(),
            stage,
            journal_path,
            journal,
            records,
        })
    }

    /// The plan.
    pub fn plan(&self) -> &Arc<SweepPlan> {
        &self.plan
    }

    /// The journal's path.
    pub fn journal_path(&self) -> &Path {
        &self.journal_path
    }

    /// Runs finished (this session and, when resumed, earlier ones).
    pub fn done(&self) -> u64 {
        self.records.len() as u64
    }

    /// Runs read back from the journal when the session began.
    pub fn resumed(&self) -> u64 {
        self.resumed
    }

    /// The indices of the runs not finished yet, in canonical order.
    pub fn pending(&self) -> Vec<u64> {
        (0..self.plan.total())
            .filter(|i| !self.records.contains_key(i))
            .collect()
    }

    /// Journals and keeps a finished run (in any order). A run already
    /// recorded is ignored (its result is the same, see [`SweepPlan`]).
    ///
    /// # Errors
    /// A record that is not a run of this plan, or a failed journal write.
    pub fn record(&mut self, r: RunRecord) -> anyhow::Result<()> {
        let index = self.plan.index_of(r.combo, r.seed).with_context(|| {
            format!(
                "a record (combination {}, seed {}) that is not a run of this sweep",
                r.combo, r.seed
            )
        })?;
        if self.records.contains_key(&index) {
            return Ok(());
        }
        let mut line = serde_json::to_string(&r)?;
        line.push('\n');
        // One write per line: an interrupted driver leaves whole lines.
        self.journal
            .write_all(line.as_bytes())
            .with_context(|| format!("appending to {}", self.journal_path.display()))?;
        self.records.insert(index, r);
        Ok(())
    }

    /// The [`Interrupted`] error of this session's state.
    pub fn interrupted(&self) -> Interrupted {
        Interrupted {
            done: self.done(),
            total: self.plan.total(),
            journal: self.journal_path.clone(),
        }
    }

    /// Writes `runs.csv`, `summary.json`, `summary.md`, the sweep figures
    /// and the journal into the staging folder and swaps it in.
    ///
    /// # Errors
    /// [`Interrupted`] if runs are missing; a failed write.
    pub fn finish(self, info: &RunInfo) -> anyhow::Result<SweepResult> {
        if self.done() < self.plan.total() {
            return Err(self.interrupted().into());
        }
        self.journal
            .sync_all()
            .with_context(|| format!("syncing {}", self.journal_path.display()))?;
        let records: Vec<RunRecord> = self.records.into_values().collect();
        let dir = self.stage.path();
        let (markdown, summaries) =
            crate::sweep::outputs::write_outputs(dir, &self.plan, &records, info)?;
        let kept = dir.join(JOURNAL);
        if std::fs::hard_link(&self.journal_path, &kept).is_err() {
            std::fs::copy(&self.journal_path, &kept)
                .with_context(|| format!("copying {}", self.journal_path.display()))?;
        }
        self.stage.commit().map_err(|e| anyhow::anyhow!("{e}"))?;
        Ok(SweepResult {
            out: self.out,
            markdown,
            summaries,
            records,
            wall_s: info.wall_s,
        })
    }
}

/// Reads a journal of `plan`: the header must name the plan's hash; every
/// complete line is a record of the plan; a last line without its newline
/// (a driver killed mid-write) is dropped and cut off the file.
/// Longest line a journal may hold: 1 MiB (a record of a 1024-joint run is
/// about 100 KiB).
const MAX_JOURNAL_LINE_BYTES: u64 = 1 << 20;

fn read_journal(plan: &SweepPlan, path: &Path) -> anyhow::Result<BTreeMap<u64, RunRecord>> {
    let shown = path.display();
    // a FIFO or a device (a symlink to /dev/zero) is refused unopened
    fileio::read::check_regular_file(path)?;
    let file = std::fs::File::open(path).with_context(|| format!("opening {shown}"))?;
    let mut reader = std::io::BufReader::new(file);
    let mut records = BTreeMap::new();
    let mut line = String::new();
    let mut good_len = 0u64;
    for n in 1.. {
        line.clear();
        // one line is bounded: a record is well under 1 MiB
        let k = (&mut reader)
            .take(MAX_JOURNAL_LINE_BYTES + 1)
            .read_line(&mut line)
            .with_context(|| format!("reading {shown}"))?;
        if k as u64 > MAX_JOURNAL_LINE_BYTES {
            bail!(
                "{shown}: line {n} is longer than {MAX_JOURNAL_LINE_BYTES} bytes: not a journal written by a sweep"
            );
        }
        if k == 0 || !line.ends_with('\n') {
            break;
        }
        if n == 1 {
            let h: serde_json::Value = serde_json::from_str(&line)
                .with_context(|| format!("{shown}: line 1 is not a journal header"))?;
            if h["neurobarrier_sweep_journal"] != JOURNAL_FORMAT {
                bail!(
                    "{shown} is not a neurobarrier sweep journal of format {JOURNAL_FORMAT} (header {})",
                    line.trim_end()
                );
            }
            if h["plan_hash"] != plan.hash() {
                bail!(
                    "{shown} was written by a different sweep (plan {}, this sweep {}): the scenario text, the varied values, the seeds, the first seed, the duration or the neurobarrier version differ; resume only the same sweep, or start afresh without --resume (resume=False), or use another output folder",
                    h["plan_hash"],
                    plan.hash()
                );
            }
        } else {
            let r: RunRecord = serde_json::from_str(&line)
                .with_context(|| format!("{shown}: line {n} is not a run record"))?;
            if let Some(field) = r.unexplained_null() {
                bail!(
                    "{shown}: line {n} (combination {}, seed {}) has a null {field} but no recorded reason (its message is empty): the journal was edited or is corrupt; remove the line to rerun that run, or start afresh without --resume (resume=False)",
                    r.combo,
                    r.seed
                );
            }
            let i = plan.index_of(r.combo, r.seed).with_context(|| {
                format!(
                    "{shown}: line {n} (combination {}, seed {}) is not a run of this sweep",
                    r.combo, r.seed
                )
            })?;
            records.entry(i).or_insert(r);
        }
        good_len += k as u64;
    }
    if good_len == 0 {
        bail!("{shown} has no header line");
    }
    let len = std::fs::metadata(path)
        .with_context(|| format!("reading {shown}"))?
        .len();
    if len > good_len {
        // A torn last line: cut it so that the next append starts a line.
        std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|f| f.set_len(good_len))
            .with_context(|| format!("cutting the torn last line of {shown}"))?;
    }
    Ok(records)
}
