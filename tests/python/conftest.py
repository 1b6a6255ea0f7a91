"""Shared fixtures of the Python tests: the paper scenario, the CLI binary, a short run of it;
under ctest (run_pytest.sh), the exit status that reports skipped tests as skipped."""
import os
import subprocess

import pytest

SOURCE = os.environ.get("STRINGNET_SOURCE_DIR",
                        os.path.join(os.path.dirname(__file__), "..", ".."))
PAPER = os.path.join(SOURCE, "assets", "scenarios", "paper_18v18.json")
BIN = os.environ.get("STRINGNET_BIN", os.path.join(SOURCE, "build", "stringnet"))


@pytest.fixture(scope="session")
def paper():
    return PAPER


def cli_run(out_dir, *args, scenario=PAPER):
    """`stringnet run scenario --out out_dir --quiet args...` with the C++ CLI."""
    if not os.path.exists(BIN):
        pytest.skip(f"the CLI {BIN} is not built")
    subprocess.run([BIN, "run", scenario, "--out", str(out_dir), "--quiet", *args], check=True)
    return out_dir


def pytest_sessionfinish(session, exitstatus):
    """Under run_pytest.sh (STRINGNET_SKIP_RETURN_CODE set), a file whose tests passed but some
    were skipped (pytest.skip, skipif: no OSMesa, no matplotlib, no CLI) exits with that code, so
    that ctest reports it as skipped rather than passed (SKIP_RETURN_CODE, CMakeLists.txt)."""
    code = os.environ.get("STRINGNET_SKIP_RETURN_CODE")
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if code and exitstatus == 0 and reporter is not None and reporter.stats.get("skipped"):
        session.exitstatus = int(code)
