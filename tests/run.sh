#!/usr/bin/env bash
# The project's test command: builds and packs the FMUs, runs every Rust test, then the
# interop tests with real FMI masters (fmpy, libcosimpy), the SSP consumers and the Python
# package (with Dask and the notebook) from a pinned virtualenv.
# Installs its own Python needs; the system needs cargo (with rustfmt and clippy), a C compiler
# and python3 (with venv). Formatting and clippy are checked first.
set -euo pipefail
cd "$(dirname "$0")/.."

# each phase says when it starts and how long the command has run (for CI logs)
started=$(date +%s)
phase() { echo "== $(( $(date +%s) - started )) s: $*"; }

phase "the Python requirements"
venv=.venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt

phase "format and lint"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --locked -- -D warnings
phase "build"
cargo build --release --workspace --locked
target/release/quadsim pack --out target/fmus
phase "the Python package"
# the Python package (maturin + PyO3; reuses target/ from the build above)
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps ./python
phase "the Rust tests"
cargo test --release --workspace --locked
phase "the Python tests"
FMU_DIR=target/fmus "$venv/bin/python" -m pytest -q tests/python
phase "done"
