"""Homunculus training pipeline: data synthesis through `homunculus_sim`, training, ONNX export.

Run inside the project's environment: `npm run train -- all --config tiny --out DIR`
(the pipeline lands in a later stage; this package holds its shared helpers).
"""
