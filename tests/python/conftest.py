"""Shared fixtures of the Python tests: the paper scenario, the CLI binary, a short run of it."""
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
