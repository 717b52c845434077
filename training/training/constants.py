"""The simulator's constants that training reads (synthesis ranges, control rate, retina
counts, …), from the Rust crate itself: `homunculus_sim.shared_constants()`, keyed by the
Rust constants' names, arrays as lists. Python keeps no copy of them."""

import functools


@functools.cache
def _read() -> dict:
    import homunculus_sim

    return homunculus_sim.shared_constants()


def shared_constants() -> dict:
    """{Rust constant name: number or (nested) list of numbers}, a fresh copy per call."""
    return dict(_read())
