"""Shared fixtures: the repository root, the CLI binary the binding is compared with, and
running it."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Run `eompc ARGS...` (target/release/eompc, or $EOMPC_BIN); returns the CompletedProcess."""
    binary = pathlib.Path(os.environ.get("EOMPC_BIN", ROOT / "target" / "release" / "eompc"))
    if not binary.is_file():
        pytest.fail(f"{binary} is missing: build it first (cargo build --release)")

    def run(*args, check=True):
        out = subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True)
        if check and out.returncode != 0:
            raise AssertionError(f"eompc {' '.join(map(str, args))}: {out.stderr}")
        return out

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """`eompc ARGS... --json` parsed."""

    def run(*args):
        return json.loads(cli(*args, "--json").stdout)

    return run
