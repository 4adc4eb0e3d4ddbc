#!/usr/bin/env bash
# Makes every committed study of planner/data (issue 22) and its plots, from the workspace root:
#   PYTHON=<a python with matplotlib> bash planner/scripts/studies.sh
# About 20 minutes on two shared cores (reference 2, convergence 3, sweep 5.5, readings 5, ablation 4.5 min). Each step writes the command that made it into its files.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -p planner
bin=target/release/planner
if [ -n "${CARGO_TARGET_DIR:-}" ]; then bin="$CARGO_TARGET_DIR/release/planner"; fi
run() { echo "+ planner $*"; "$bin" "$@"; }
run reference --starts 60
run convergence --seeds 30
run sweep --seeds 30
run readings --seeds 30 --budgets 200x50,40x15
run ablation --seeds 30 --budgets 200x50,40x15
"${PYTHON:-python3}" planner/scripts/plot_convergence.py
