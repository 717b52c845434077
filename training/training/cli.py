"""`python -m training {synth,train,export,all,sweep,card,parity} --config {tiny,full}`: the pipeline.

    python -m training all --config tiny                 # ≈ minutes; writes to a fresh temp dir
    python -m training all --config full --jobs 2        # the shipped controllers → public/models
    python -m training sweep --config cpu                # thesis 5.2 experiments on Ray → training/sweep
    python -m training sweep --config full --address auto  # the thesis-size sweep on a running Ray cluster
    python -m training card --out public/models          # rewrite the model card (README.md), no training
    python -m training parity --out public/models        # rewrite parity_fixture.json from torch, no training

Steps resume: datasets are written in pieces and checkpoints after every epoch under
--work; a finished dataset or network is kept unless --fresh. A step killed at any point
(kill -9 included) and run again ends as if it had not been (docs/training.md).
"""

import argparse
import dataclasses
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SHIPPED = REPO / "public" / "models"
CACHE = Path(os.environ.get("HOMUNCULUS_CACHE", Path.home() / ".cache" / "homunculus"))


def parse(argv):
    p = argparse.ArgumentParser(prog="python -m training", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("step", choices=["synth", "train", "export", "all", "sweep", "card", "parity"])
    p.add_argument("--config", default="tiny", help="tiny or full (default tiny); for sweep: tiny, cpu or full")
    p.add_argument("--out", type=Path, help="where the models, manifest and report go "
                   "(default: full → public/models; tiny → a new temporary directory)")
    p.add_argument("--work", type=Path, help="datasets and checkpoints (default: full → "
                   "~/.cache/homunculus/training/full; tiny → OUT/work)")
    p.add_argument("--jobs", type=int, default=0, help="threads for synthesis and training (0 = every core)")
    p.add_argument("--device", default="auto", help="where torch trains: auto (a CUDA GPU when torch sees one, else the CPU), "
                   "cpu, cuda or cuda:N (default auto); synthesis runs on the CPU, and the export traces its ONNX files there")
    p.add_argument("--seed", type=int, help="the datasets' seed (default: the config's)")
    p.add_argument("--fresh", action="store_true", help="discard this config's datasets and checkpoints first")
    p.add_argument("--networks", help="synthesise, train or export only these: comma-separated names or kinds (motor, foveation, "
                   "limb_perception), e.g. --networks motor; an export of some keeps the others as OUT ships them")
    p.add_argument("--warm-from", type=Path, metavar="DIR", help="train / export: the named motor nets start from their "
                   "files in DIR (a models directory, checked against its manifest; e.g. a copy of public/models) and are "
                   "fine-tuned, not trained from random weights (training/warm_start.py); give the same DIR to export")
    p.add_argument("--ship", action="store_true", help="allow a tiny run to write over public/models")
    p.add_argument("--address", help="sweep: the Ray cluster to run on (e.g. auto, or HOST:6379; default: a local cluster "
                   "of --jobs CPUs started for the run); synth, all: generate the datasets' pieces on that cluster (default: "
                   "in this process); every node needs this environment and WORK on a shared filesystem")
    return p.parse_args(argv)


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    from .config import get_config

    if args.address is not None and args.step not in ("sweep", "synth", "all"):
        sys.exit(f"error: --address is for the sweep, synth and all steps, got step {args.step}")
    try:
        config = get_config(args.config if args.step != "sweep" else "tiny")  # a sweep's config is its own (sweep.SWEEPS)
    except ValueError as e:
        sys.exit(f"error: {e}")
    if args.seed is not None:
        if args.seed < 0:
            sys.exit(f"error: --seed must be ≥ 0, got {args.seed}")
        config = dataclasses.replace(config, seed=args.seed)
    if args.jobs < 0:
        sys.exit(f"error: --jobs must be ≥ 0, got {args.jobs}")
    jobs = args.jobs or os.cpu_count() or 1
    if args.networks is not None and args.step not in ("synth", "train", "export"):
        sys.exit(f"error: --networks is for the synth, train and export steps (all makes the whole set of 15), got step {args.step}")
    if args.warm_from is not None and (args.step not in ("train", "export") or args.networks is None):
        sys.exit("error: --warm-from is for the train and export steps with --networks (the motor nets to start from DIR's files)")

    if args.step in ("train", "export", "all", "sweep"):  # export trains what is unfinished
        from .device import resolve

        try:
            device = resolve(args.device)
        except ValueError as e:
            sys.exit(f"error: {e}")
    else:
        device = "cpu"
    if args.step == "sweep":
        from .sweep import get_sweep, run_sweep

        try:
            get_sweep(args.config)
        except ValueError as e:
            sys.exit(f"error: {e}")
        # The cpu sweep's results are committed in training/sweep; the others go to their own folders.
        default_out = REPO / "training" / "sweep" if args.config == "cpu" else CACHE / "training" / f"sweep-{args.config}" / "out"
        try:
            run_sweep(jobs=jobs, work=args.work or CACHE / "training" / f"sweep-{args.config}", out=args.out or default_out,
                      device=device, sweep_name=args.config, address=args.address)
        except RuntimeError as e:
            sys.exit(f"error: {e}")
        return 0
    if args.step == "card":  # from OUT's manifest.json and closed_loop_*.json (training/card.py)
        from .card import write_model_card_from_dir
        try:
            print(f"model card: {write_model_card_from_dir(args.out or SHIPPED)}", flush=True)
        except (FileNotFoundError, ValueError) as e:
            sys.exit(f"error: {e}")
        return 0

    if args.step == "parity":  # torch's outputs on OUT's fixture rows, from OUT's ONNX files (export.torch_parity_fixture)
        import homunculus_sim as hs
        from .export import torch_parity_fixture
        from .networks import human_specs

        try:
            print(f"parity fixture: {torch_parity_fixture(human_specs(hs.Human(seed=0)), args.out or SHIPPED)}", flush=True)
        except (FileNotFoundError, ValueError, RuntimeError) as e:
            sys.exit(f"error: {e}")
        return 0

    if args.out is None:
        out = SHIPPED if config.name == "full" else Path(tempfile.mkdtemp(prefix=f"homunculus-{config.name}-"))
    else:
        out = args.out.resolve()
    if out == SHIPPED.resolve() and config.name != "full" and not args.ship:
        sys.exit(f"error: the {config.name} config would write over the shipped models in {SHIPPED}; pass --ship if you mean it")
    work = (args.work or (CACHE / "training" / config.name if config.name == "full" else out / "work")).resolve()
    if args.fresh and work.exists():
        shutil.rmtree(work)
    print(f"homunculus training: step {args.step}, config {config.name}, out {out}, work {work}, {jobs} jobs", flush=True)

    import torch
    import homunculus_sim as hs
    from .networks import human_specs
    from .synth import synthesise
    from .train import select_networks, train_all

    torch.set_num_threads(jobs)
    torch.manual_seed(config.seed)
    human = hs.Human(seed=0)
    specs = human_specs(human)
    try:
        chosen = select_networks(specs, args.networks)
    except ValueError as e:
        sys.exit(f"error: {e}")
    data_dir, checkpoint_dir = work / "data", work / "checkpoints"
    started = time.time()
    if args.step in ("synth", "all"):  # --networks: only their datasets
        ray = None
        if args.address is not None:
            from .cluster import connect

            try:
                ray = connect(args.address, jobs)
            except RuntimeError as e:
                sys.exit(f"error: {e}")
        synthesise(human, config, data_dir, jobs, names=None if args.networks is None else {s.dataset for s in chosen}, ray=ray)
    if args.step in ("train", "export", "all"):  # export alone: loads the finished checkpoints
        try:
            checkpoints = train_all(chosen, config, data_dir, checkpoint_dir, human=human, jobs=jobs, warm_from=args.warm_from,
                                    device=device)
        except (FileNotFoundError, ValueError) as e:
            sys.exit(f"error: {e}")
    if args.step in ("export", "all"):
        from .export import export_all  # onnx, onnxruntime and matplotlib: for this step alone

        try:
            export_all(specs, config, checkpoints, data_dir, out, only=None if args.networks is None else {s.name for s in chosen})
        except (FileNotFoundError, ValueError) as e:
            sys.exit(f"error: {e}")
    print(f"done in {time.time() - started:.0f} s: {out}", flush=True)
    return 0
