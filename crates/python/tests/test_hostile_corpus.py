"""The hostile-call corpus of tests/bad-inputs/python (issue 29), each case in
its own interpreter.

A case once crashed the interpreter (SIGSEGV), raised pyo3's PanicException,
aborted on an allocation, hung, returned NaN without a word, changed state on
a refused call, left a null without a reason or gave a vague message. Each is
run with a time limit and an address-space cap (so an allocation the caller
sized fails as itself), and must now exit normally, raise the expected
exception class (or none) with a message matching its pattern, and print no
Rust panic.
"""

import json
import os
import re
import resource
import subprocess
import sys

import pytest

from conftest import ROOT

CORPUS = ROOT / "tests" / "bad-inputs" / "python"
sys.path.insert(0, str(CORPUS))
import cases  # noqa: E402

#: Seconds one case may take (the slowest runs two 0.05 s sweeps).
TIME_LIMIT_S = 120
#: Address space of a case's interpreter (NumPy, the extension and Rust's
#: threads reserve well under this; a 10^12-entry allocation does not fit).
ADDRESS_SPACE_BYTES = 8 << 30


def _limit():
    resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_BYTES, ADDRESS_SPACE_BYTES))


@pytest.mark.parametrize("name", sorted(cases.CASES))
def test_hostile_call(name, tmp_path):
    failure_class, expected, pattern, _ = cases.CASES[name]
    env = dict(os.environ, NEUROBARRIER_ROOT=str(ROOT), TMPDIR=str(tmp_path))
    try:
        p = subprocess.run(
            [sys.executable, str(CORPUS / "cases.py"), name],
            capture_output=True,
            text=True,
            timeout=TIME_LIMIT_S,
            env=env,
            preexec_fn=_limit,
            check=False,
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"{name} ({failure_class}): hung for more than {TIME_LIMIT_S} s")
    assert p.returncode == 0, f"{name} ({failure_class}): the interpreter exited with {p.returncode} (a signal if negative)\n{p.stderr[-3000:]}"
    assert "panicked at" not in p.stderr, f"{name}: a Rust panic reached stderr\n{p.stderr[-3000:]}"
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["raised"] != "PanicException", f"{name}: PanicException: {r['message']}"
    if expected is None:
        assert r["raised"] is None, f"{name}: raised {r['raised']}: {r['message']}"
        return
    assert r["raised"] is not None, f"{name}: returned, expected {expected}"
    assert expected in r["mro"], f"{name}: raised {r['raised']} ({r['mro']}), expected {expected}: {r['message']}"
    assert re.search(pattern, r["message"]), f"{name}: message {r['message']!r} does not match {pattern!r}"


def test_every_failure_class_has_a_case():
    classes = {c for c, *_ in cases.CASES.values()}
    assert classes >= {"segfault", "panic", "abort", "hang", "nan", "state", "null", "message"}, classes
