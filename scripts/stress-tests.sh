#!/usr/bin/env bash
# Runs every Rust test binary of the workspace N times (default 20) with
# `--test-threads 8` under a parallel CPU load, to shake out tests that race
# (issue 21: shared global state, fixed temp paths, timing assumptions).
#
#   scripts/stress-tests.sh [--runs N] [--test-threads T] [--load L]
#
# 1. Builds the test binaries once: `cargo test --workspace --no-run --locked
#    --message-format=json`, keeping the executables of `profile.test`
#    artifacts (lib unit tests, integration tests, bin tests; doc tests are
#    not binaries and are not run here).
# 2. Starts the load: `stress-ng --cpu L` if installed, else L busy-loop
#    subshells; their process ids are recorded and exactly those are stopped
#    on exit (EXIT, INT, TERM).
# 3. Runs each binary from its package's directory (the current directory
#    `cargo test` gives it) with the variables `cargo test` sets at run time
#    (CARGO, CARGO_MANIFEST_DIR, CARGO_MANIFEST_PATH, CARGO_PKG_NAME,
#    CARGO_PKG_VERSION, CARGO_CRATE_NAME) and prints one pass/fail line per run,
#    the wall time of each run and of all, and `N passed, M failed` (runs).
#    Exits non-zero if any run failed; the logs of failing binaries are kept.
#
# CPU heavy and slow (every binary, N times, on a loaded machine): not part of
# .ci/run. See docs/ARCHITECTURE.md ("Testing").
set -euo pipefail
cd "$(dirname "$0")/.."

runs=20
threads=8
load=8

usage() {
    sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
}

while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="${2:?--runs needs a count}"; shift 2 ;;
        --runs=*) runs="${1#--runs=}"; shift ;;
        --test-threads) threads="${2:?--test-threads needs a count}"; shift 2 ;;
        --test-threads=*) threads="${1#--test-threads=}"; shift ;;
        --load) load="${2:?--load needs a count}"; shift 2 ;;
        --load=*) load="${1#--load=}"; shift ;;
        -h | --help) usage; exit 0 ;;
        *) echo "stress-tests: unknown argument: $1" >&2; usage >&2; exit 2 ;;
    esac
done
for v in "$runs" "$threads" "$load"; do
    case "$v" in
        '' | *[!0-9]*) echo "stress-tests: not a whole number: '$v'" >&2; exit 2 ;;
    esac
done
if [ "$runs" -lt 1 ] || [ "$threads" -lt 1 ]; then
    echo "stress-tests: --runs and --test-threads must be at least 1" >&2
    exit 2
fi

work="$(mktemp -d -t nb-stress.XXXXXX)"
load_pids=()
keep_logs=0

stop_load() {
    local pid
    for pid in "${load_pids[@]}"; do
        kill "$pid" 2>/dev/null || true
    done
    for pid in "${load_pids[@]}"; do
        wait "$pid" 2>/dev/null || true
    done
    load_pids=()
}

cleanup() {
    stop_load
    if [ "$keep_logs" -eq 0 ]; then
        rm -rf "$work"
    fi
}
trap cleanup EXIT
trap 'echo "stress-tests: interrupted" >&2; exit 130' INT
trap 'echo "stress-tests: terminated" >&2; exit 143' TERM

# --- 1. build once ------------------------------------------------------------
echo "== building the test binaries (cargo test --workspace --no-run --locked)"
cargo test --workspace --no-run --locked --message-format=json >"$work/build.json"

# One line per test binary: executable, manifest path, package name, version,
# target name (tab separated).
python3 - "$work/build.json" >"$work/binaries.tsv" <<'PY'
import json, sys
seen = set()
for line in open(sys.argv[1], encoding="utf-8"):
    line = line.strip()
    if not line.startswith("{"):
        continue
    m = json.loads(line)
    if m.get("reason") != "compiler-artifact" or not m.get("profile", {}).get("test"):
        continue
    exe = m.get("executable")
    if not exe or exe in seen:
        continue
    seen.add(exe)
    # package_id: "path+file:///dir/crates/sim#neurobarrier-sim@0.1.0", or
    # "...#0.1.0" when the name is the directory's; older cargo: "name ver (url)".
    pid = m["package_id"]
    if "#" in pid:
        url, frag = pid.rsplit("#", 1)
        name, _, ver = frag.rpartition("@")
        if not name:
            name = url.rstrip("/").rsplit("/", 1)[-1]
    else:
        name, ver = pid.split(" ")[:2]
    print("\t".join([exe, m["manifest_path"], name, ver, m["target"]["name"]]))
PY
count=$(wc -l <"$work/binaries.tsv")
if [ "$count" -eq 0 ]; then
    echo "stress-tests: cargo reported no test binaries" >&2
    exit 1
fi
echo "== $count test binaries"

# --- 2. the load --------------------------------------------------------------
if command -v stress-ng >/dev/null 2>&1; then
    stress-ng --cpu "$load" --quiet &
    load_pids+=("$!")
    echo "== load: stress-ng --cpu $load (pid ${load_pids[*]})"
else
    for _ in $(seq 1 "$load"); do
        (while :; do :; done) &
        load_pids+=("$!")
    done
    echo "== load: stress-ng is not installed; using $load busy-loop subshells (pids ${load_pids[*]})"
fi

# --- 3. the runs --------------------------------------------------------------
cargo_bin="$(command -v cargo)"
now() { date +%s.%N; }
secs() { python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$1" "$2"; }

passed=0
failed=0
t_all=$(now)
for run in $(seq 1 "$runs"); do
    t_run=$(now)
    bad=()
    while IFS=$'\t' read -r exe manifest name ver target; do
        dir="$(dirname "$manifest")"
        log="$work/run$run-$name-$target.log"
        if (cd "$dir" && env \
            CARGO="$cargo_bin" \
            CARGO_MANIFEST_DIR="$dir" \
            CARGO_MANIFEST_PATH="$manifest" \
            CARGO_PKG_NAME="$name" \
            CARGO_PKG_VERSION="$ver" \
            CARGO_CRATE_NAME="${target//-/_}" \
            "$exe" --test-threads "$threads") </dev/null >"$log" 2>&1; then
            rm -f "$log"
        else
            bad+=("$name/$target")
        fi
    done <"$work/binaries.tsv"
    t_end=$(now)
    if [ "${#bad[@]}" -eq 0 ]; then
        passed=$((passed + 1))
        echo "run $run/$runs: pass ($count binaries, $(secs "$t_run" "$t_end") s)"
    else
        failed=$((failed + 1))
        keep_logs=1
        echo "run $run/$runs: FAIL in ${bad[*]} ($(secs "$t_run" "$t_end") s; logs in $work)"
    fi
done
stop_load
echo "total wall time: $(secs "$t_all" "$(now)") s for $runs runs of $count binaries under load"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
