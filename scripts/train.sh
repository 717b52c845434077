#!/usr/bin/env bash
# npm run train -- STEP [options]: the training pipeline (python -m training) inside the
# project's own Python environment, creating it and building homunculus_sim when missing.
#   npm run train -- all --config tiny --out /tmp/models
#   npm run train -- all --config full            # → public/models (resumes; hours)
#   npm run train -- sweep --config cpu           # thesis 5.2 experiments on Ray → training/sweep
#   npm run train -- all --config full --device cuda  # training on a GPU (default auto: one when torch sees it)
caller=${INIT_CWD:-$PWD}  # npm runs scripts from the package root and says where it was called
source "$(dirname "$0")/lib.sh"
build_python
# From the caller's directory, so relative --out / --work paths mean what they say.
cd "$caller"
PYTHONPATH="$ROOT/training${PYTHONPATH:+:$PYTHONPATH}" exec "$VENV/bin/python" -m training "$@"
