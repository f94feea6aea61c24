"""Shared fixtures of the neurobarrier pytest suite.

ROOT is the workspace root (the env var NEUROBARRIER_ROOT, which `cargo xtask
test` sets, or three levels above this file). `cargo_xtask` runs the Rust
runner for the tests that compare with it; they are skipped, saying so, when
cargo is not on PATH (e.g. after a bare `pip install ./crates/python`).
"""

import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(os.environ.get("NEUROBARRIER_ROOT", pathlib.Path(__file__).resolve().parents[3]))
MODELS = ROOT / "models"
GOLDEN = ROOT / "crates" / "robot-model" / "tests" / "data"
PAPER = MODELS / "xia2019-2link" / "paper-dcrbf.toml"
PANDA = MODELS / "panda" / "panda-iblf-dcrbf.toml"


@pytest.fixture(scope="session")
def cargo_xtask():
    """A function running `cargo xtask ARGS...` at ROOT, returning the CompletedProcess."""
    if shutil.which("cargo") is None or not (ROOT / "Cargo.toml").is_file():
        pytest.skip("cargo or the workspace is not available: cannot run `cargo xtask` to compare with")

    def run(*args):
        return subprocess.run(
            ["cargo", "xtask", *map(str, args)], cwd=ROOT, capture_output=True, text=True, check=False
        )

    return run


def _chain(e):
    """`e` and the exceptions it was raised from or during."""
    seen = []
    while e is not None and e not in seen:
        seen.append(e)
        e = e.__cause__ or e.__context__
    return seen


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Fails any test through which a pyo3 PanicException (a Rust panic that
    reached Python) passed: raised, or kept as the cause or context of
    another exception. A panic is a bug at the Python boundary whatever the
    test expected (issue 29), so the report says so first."""
    outcome = yield
    report = outcome.get_result()
    if call.excinfo is None:
        return
    panics = [e for e in _chain(call.excinfo.value) if type(e).__name__ == "PanicException"]
    if panics:
        report.outcome = "failed"
        report.longrepr = f"a Rust panic reached Python (PanicException: {panics[0]})\n\n{report.longrepr}"
