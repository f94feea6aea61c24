//! Where an output came from: the git commit and state of the repository a
//! scenario lives in, and the UTC time of writing. Every study's
//! `metrics.json` carries these (with its scenario, seed and version, which
//! only the study knows).

use std::path::Path;

/// The workspace's one git describe: `git -C dir <args>` (`dir = "."` when
/// empty), its stdout if git ran and succeeded; `None` without git or outside
/// a repository. Stderr is discarded.
fn git_output(dir: &Path, args: &[&str]) -> Option<Vec<u8>> {
    let out = std::process::Command::new("git")
        .arg("-C")
        .arg(if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        })
        .args(args)
        .stderr(std::process::Stdio::null())
        .output()
        .ok()?;
    out.status.success().then_some(out.stdout)
}

/// `git rev-parse HEAD` in `dir`'s repository (a hex commit id of at least 7
/// digits); `None` outside a repository or without git.
pub fn git_commit(dir: &Path) -> Option<String> {
    let out = git_output(dir, &["rev-parse", "HEAD"])?;
    let s = String::from_utf8(out).ok()?.trim().to_owned();
    (s.len() >= 7 && s.bytes().all(|b| b.is_ascii_hexdigit())).then_some(s)
}

/// `Some(true)` if `git status --porcelain --untracked-files=no` in `dir`'s
/// repository lists changes to tracked files; `None` outside a repository or
/// without git.
pub fn git_dirty(dir: &Path) -> Option<bool> {
    git_output(dir, &["status", "--porcelain", "--untracked-files=no"]).map(|o| !o.is_empty())
}

/// `YYYY-MM-DDTHH:MM:SSZ` from the system clock (days-to-civil conversion
/// of H. Hinnant's algorithm).
pub fn utc_now() -> Option<String> {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .ok()?
        .as_secs() as i64;
    Some(utc_of_unix_seconds(secs))
}

/// `YYYY-MM-DDTHH:MM:SSZ` of `secs` seconds after 1970-01-01T00:00:00Z
/// (proleptic Gregorian calendar; negative values are before 1970).
pub fn utc_of_unix_seconds(secs: i64) -> String {
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn civil_dates_of_known_instants() {
        // Independent values: the Unix epoch, the leap day of 2000 (a
        // 400-year leap year), the day before 1970, and 2^31 − 1 (the 32-bit
        // time_t limit, 2038-01-19T03:14:07Z).
        assert_eq!(utc_of_unix_seconds(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc_of_unix_seconds(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(utc_of_unix_seconds(-1), "1969-12-31T23:59:59Z");
        assert_eq!(utc_of_unix_seconds(2_147_483_647), "2038-01-19T03:14:07Z");
        // 1900 is not a leap year: 1900-03-01 is 59 days after 1900-01-01.
        assert_eq!(utc_of_unix_seconds(-2_203_891_200), "1900-03-01T00:00:00Z");
    }
}
