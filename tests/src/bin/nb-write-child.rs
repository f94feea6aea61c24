//! Test helper for `tests/tests/output_kill.rs`: runs a scenario and writes
//! its output set into a folder through `sim::output::StagedDir`, pausing at
//! a named point so that the test can SIGKILL it there.
//!
//! `nb-write-child SCENARIO.toml TARGET POINT`, `POINT` one of `none`,
//! `staged` (stage created, empty), `file:<name>` (after writing that file),
//! `written` (all files written, before the commit), `backup` (old set
//! renamed to the backup, target absent), `in-place` (new set in place,
//! backup not yet removed). At the point it prints `paused <POINT>` on
//! stdout and blocks reading stdin; the test kills it there.

use std::io::{BufRead, Write};
use std::path::Path;

use sim::output::{CommitPhase, StagedDir, output_files};

fn pause(point: &str, at: &str) {
    if point == at {
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "paused {at}");
        let _ = out.flush();
        let mut line = String::new();
        let _ = std::io::stdin().lock().read_line(&mut line);
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scenario, target, point] = args.as_slice() else {
        return Err("usage: nb-write-child SCENARIO.toml TARGET POINT".into());
    };
    let s = sim::Scenario::from_file(Path::new(scenario))?;
    let stage = StagedDir::begin(Path::new(target))?;
    pause(point, "staged");
    let out = sim::run(&s)?;
    for (name, bytes) in output_files(&s, &out)? {
        stage.write_file(name, &bytes)?;
        pause(point, &format!("file:{name}"));
    }
    pause(point, "written");
    stage.commit_observed(|phase| match phase {
        CommitPhase::TargetMovedToBackup => pause(point, "backup"),
        CommitPhase::StageInPlace => pause(point, "in-place"),
    })?;
    println!("done");
    Ok(())
}
