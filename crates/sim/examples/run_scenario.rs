//! Runs a scenario file and prints its metrics as JSON; with a second
//! argument, also writes the outputs into that directory.
//!
//! `cargo run -p sim --release --example run_scenario -- models/xia2019-2link/paper-dcrbf.toml [OUT_DIR]`

use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .ok_or("usage: run_scenario SCENARIO.toml [OUT_DIR]")?;
    let s = neurobarrier_sim::Scenario::from_file(Path::new(&path))?;
    let out = neurobarrier_sim::run(&s)?;
    if let Some(dir) = args.next() {
        neurobarrier_sim::write_outputs(Path::new(&dir), &s, &out)?;
    }
    println!("{}", serde_json::to_string_pretty(&out.metrics)?);
    Ok(())
}
