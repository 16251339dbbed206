"""Shared fixtures and helpers of the test suite."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pandas as pd
import pytest
from hypothesis import HealthCheck, settings
from mechrepro.book.claims import parse_printed

ROOT = Path(__file__).resolve().parents[1]

# property tests draw the same examples on every run, so CI is reproducible;
# HYPOTHESIS_PROFILE=random draws new ones (to hunt for counterexamples locally).
# No deadline and no too-slow check: on a loaded machine they fail for the machine's reasons.
_UNTIMED = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True)
settings.register_profile("repeatable", derandomize=True, **_UNTIMED)
settings.register_profile("random", derandomize=False, **_UNTIMED)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "repeatable"))
REFERENCE = ROOT / "tests" / "data" / "gage_rr"


def assert_printed(value: float, printed: str, what: str = "") -> None:
    """Assert that ``value`` rounds to the number as printed (printed-precision rule)."""
    p = parse_printed(printed)
    assert p.contains(float(value)), f"{what}: {value!r} does not round to printed {printed!r}"


def load_reference(name: str) -> tuple[pd.DataFrame, dict]:
    """A published gage R&R example: its data and its printed results."""
    data = pd.read_csv(REFERENCE / f"{name}.csv")
    meta = json.loads((REFERENCE / f"{name}.json").read_text(encoding="utf-8"))
    return data, meta


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


CHROMIUM = Path("/usr/bin/chromium")


def pytest_runtest_setup(item):
    """Skip the browser test, saying why, when Chromium is missing and we cannot install it
    (not root); as root (CI) `make test` installs it and the test runs.
    MECHREPRO_REQUIRE_BROWSER=1 turns the skip into a failure."""
    if item.get_closest_marker("browser") is None or CHROMIUM.is_file():
        return
    if os.geteuid() != 0 and not os.environ.get("MECHREPRO_REQUIRE_BROWSER"):
        pytest.skip(f"{CHROMIUM} is missing and installing it needs root: run `sudo apt-get install chromium` "
                    "once to run the browser test (CI runs as root and installs it)")
