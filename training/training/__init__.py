"""Homunculus training pipeline: data synthesis through `homunculus_sim`, training of the 15
networks, ONNX export with a manifest (`python -m training --help`; `npm run train -- ...`
inside the project's environment). Files: config.py (tiny / full), networks.py (the 15
specs), synth.py, model.py, train.py, export.py, report.py, sweep.py (thesis 5.2)."""
