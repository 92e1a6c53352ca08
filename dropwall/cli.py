"""The ``dropwall`` command: ``run`` a case, ``validate`` against references."""
import argparse
import json
import sys

from .case import CaseError, load_case
from .fluids import PropertyError
from .run import ResumeError, run_case
from .sph.state import SimulationUnstable

EXIT_INPUT = 2      # the case or the command line is wrong
EXIT_UNSTABLE = 3   # the simulation stopped itself with a diagnosis


def _parser():
    parser = argparse.ArgumentParser(prog="dropwall", description="SPH simulation of drops hitting walls.")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a case file")
    run.add_argument("case", help="YAML case file")
    run.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                     help="override a case key, e.g. --set wall.temperature=180degC (repeatable)")
    run.add_argument("--out", default=None, help="run directory (default runs/<case name>)")
    run.add_argument("--resume", action="store_true", help="continue from the run directory's checkpoint")
    val = sub.add_parser("validate", help="run a named validation against its reference")
    val.add_argument("name", nargs="?", help="validation name (see --list)")
    val.add_argument("--list", action="store_true", help="list the validations")
    val.add_argument("--quick", action="store_true", help="reduced resolution (minutes, for a smoke check)")
    return parser


def _fail(message, code):
    print(f"dropwall: {message}", file=sys.stderr)
    return code


def main(argv=None):
    args = _parser().parse_args(argv)
    if args.command == "run":
        return _run(args)
    return _validate(args)


def _run(args):
    try:
        case = load_case(args.case, args.overrides)
        out = args.out or f"runs/{case.name}"
        summary = run_case(case, out, resume=args.resume)
    except (CaseError, PropertyError, ResumeError) as err:
        return _fail(str(err), EXIT_INPUT)
    except SimulationUnstable as err:
        return _fail(f"{err}\nthe last good state is in {out}/last_good.vtu and the last checkpoint in "
                     f"{out}/checkpoint.npz", EXIT_UNSTABLE)
    print(json.dumps({k: summary[k] for k in ("case", "beta_max", "t_beta_max_s", "regime", "particles",
                                              "steps", "wall_time_s")}, indent=2))
    for note in summary["notes"]:
        print(f"note: {note}")
    print(f"results in {out}/")
    return 0


def _validate(args):
    from .validations import REGISTRY
    if args.list or not args.name:
        for name, module in REGISTRY.items():
            print(f"{name:24s} {module.SUMMARY}")
        return 0
    if args.name not in REGISTRY:
        return _fail(f"validate {args.name!r}: unknown; allowed: {', '.join(REGISTRY)}", EXIT_INPUT)
    result = REGISTRY[args.name].run(quick=args.quick)
    print(json.dumps({k: result[k] for k in ("name", "metric", "value", "reference", "error", "error_kind",
                                             "passed", "wall_time_s")}, indent=2))
    return 1 if result["passed"] is False else 0    # None: no criterion set for this validation yet


if __name__ == "__main__":
    sys.exit(main())
