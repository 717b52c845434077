#!/usr/bin/env bash
# The fidelity report (docs/fidelity.md) from the committed fidelity records: figures.md and the
# plots in docs/fidelity/, made in the project's Python environment (matplotlib).
#   bash scripts/fidelity_report.sh [--check]
source "$(dirname "$0")/lib.sh"
ensure_venv
exec "$VENV/bin/python" scripts/fidelity_report.py "$@"
