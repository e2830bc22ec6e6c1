"""Fuzz the command line: thousands of hostile invocations, counted by how they ended.

The cases come from the seeded generator of ``tests/fuzzing.py`` (the suite runs a few hundred
of them in ``tests/test_fuzz.py``).  Each runs in a fresh working folder, in-process in one of
``--jobs`` worker processes with a time limit (60 s by default), or for a ``--subprocess-share``
of them through ``python -m tireshell.cli``.  Prints the count of each outcome class, the
throughput, the slowest cases and examples of each bad class; exits with status 1 if any case
ended in a bad class (a traceback, a timeout, an impossible output, a file left after an
error, a wrong exit status or a message naming no option or file).

    PYTHONPATH=src python benchmarks/fuzz_cli.py --cases 10000 --seed 1 --jobs 2
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from fuzzing import BAD_CLASSES, TIMEOUT, Outcome, generate, run_cases, summarize


def _arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=2000, help="number of cases (2000)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the generator (1)")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (2)")
    parser.add_argument(
        "--subprocess-share",
        type=float,
        default=0.05,
        help="share of the cases run through the console script (0.05)",
    )
    parser.add_argument(
        "--timeout", type=float, default=TIMEOUT, help=f"limit per case [s] ({TIMEOUT:g})"
    )
    parser.add_argument("--examples", type=int, default=5, help="examples per bad class (5)")
    parser.add_argument("--slowest", type=int, default=10, help="slowest cases listed (10)")
    return parser.parse_args()


def main() -> int:
    """Run the cases and print the summary; 1 if any ended in a bad class."""
    args = _arguments()
    cases = generate(args.seed, args.cases)
    pick = random.Random(args.seed + 1)
    through_script = [i for i in range(len(cases)) if pick.random() < args.subprocess_share]
    done: list[Outcome] = []
    start = time.perf_counter()

    def progress(outcome: Outcome) -> None:
        done.append(outcome)
        if len(done) % 100 == 0:
            rate = len(done) / (time.perf_counter() - start)
            bad = sum(o.outcome in BAD_CLASSES for o in done)
            print(f"  {len(done)}/{len(cases)} cases, {bad} bad, {rate:.1f}/s", file=sys.stderr)

    print(
        f"{len(cases)} cases (seed {args.seed}), {len(through_script)} through the console "
        f"script, {args.jobs} workers, {args.timeout:g} s limit",
        file=sys.stderr,
    )
    outcomes = run_cases(
        cases,
        jobs=args.jobs,
        timeout=args.timeout,
        subprocess_cases=through_script,
        progress=progress,
    )
    seconds = time.perf_counter() - start
    print(summarize(outcomes, examples=args.examples, slowest=args.slowest))
    print(f"throughput: {len(outcomes) / seconds:.2f} cases/s ({seconds:.0f} s, {args.jobs} jobs)")
    return 1 if any(o.outcome in BAD_CLASSES for o in outcomes) else 0


if __name__ == "__main__":
    sys.exit(main())
