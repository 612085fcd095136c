"""The `esp` command line: evolve, resume, show, trace, export, bench.

Every deliberate error (esp.errors.EspError) is printed as one line on stderr with exit
status 2; Ctrl-C stops a run cleanly between database writes and says how to resume.
The evolution flags are derived from EvolutionSettings, so each option is declared once.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
import time
from collections.abc import Sequence
from dataclasses import fields
from pathlib import Path
from typing import Any

from esp.errors import EspError, InputError, RunError

EXIT_ERROR = 2
EXIT_INTERRUPTED = 130


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, like every other esp error
        self.exit(EXIT_ERROR, f"{self.prog}: error: {message}\n")


def _number(text: str) -> int | float:
    try:
        return int(text)
    except ValueError:
        return float(text)


def _param(text: str) -> tuple[str, Any]:
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    try:
        return key, _number(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{key}: expected a number, got {value!r}") from None


def _add_setting_flags(p: argparse.ArgumentParser) -> None:
    from esp.evolve.settings import EXECUTORS, SELECTIONS, option_fields
    from esp.genome.mutate import MutationRates

    kinds = {"int": int, "float": float, "str": str}
    for f in option_fields():
        kind = kinds[f.type.replace(" | None", "")]
        extra = {"choices": {"selection": SELECTIONS, "executor": EXECUTORS}[f.name]} \
            if f.name in ("selection", "executor") else {}
        # SUPPRESS: only flags actually given override the settings file.
        p.add_argument(f"--{f.name.replace('_', '-')}", dest=f.name, type=kind,
                       default=argparse.SUPPRESS, help=f.metadata["help"], **extra)
    for f in fields(MutationRates):
        p.add_argument(f"--mutation-{f.name.replace('_', '-')}", dest=f"mutation.{f.name}",
                       type=float, default=argparse.SUPPRESS,
                       help=f"mutation rate '{f.name}' (default {f.default})")
    p.add_argument("--param", dest="params", type=_param, action="append", default=[],
                   metavar="KEY=VALUE", help="task parameter (repeatable)")


def build_parser() -> argparse.ArgumentParser:
    from esp.evolve.settings import EXECUTORS

    # The core handlers first: command modules may wrap them (e.g. evolve --syllabus).
    _COMMANDS.update({"evolve": cmd_evolve, "resume": cmd_resume, "show": cmd_show,
                      "trace": cmd_trace, "export": cmd_export, "bench": cmd_bench})
    parser = _Parser(prog="esp", description="Evolved virtual creatures in MuJoCo.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("evolve", help="evolve creatures for a task into a new run folder")
    p.add_argument("--out", type=Path, help="run folder (default: runs/<task>-<time>)")
    p.add_argument("--settings", type=Path, help="settings TOML file (flags override it)")
    _add_setting_flags(p)

    p = sub.add_parser("resume", help="continue an interrupted run")
    p.add_argument("run", type=Path)
    p.add_argument("--workers", type=int, help="worker processes (default: as the run)")
    p.add_argument("--executor", choices=EXECUTORS,
                   help="where evaluations run (default: as the run; results never change)")
    p.add_argument("--address", help="Ray cluster HOST:PORT (with --executor ray)")
    p.add_argument("--syllabus", help="syllabus runs: go on with this syllabus (built-in "
                   "name or TOML file) for the stages the run has not begun")

    p = sub.add_parser("show", help="summarise a run and write RUN/fitness.png")
    p.add_argument("run", type=Path)
    p.add_argument("--brief", action="store_true",
                   help="settings and the per-stage summary only, no per-generation rows")

    p = sub.add_parser("trace", help="record one evaluation of a genome as trace JSON")
    p.add_argument("genome", type=Path)
    p.add_argument("--task", default="forward")
    p.add_argument("--param", dest="params", type=_param, action="append", default=[],
                   metavar="KEY=VALUE", help="task parameter (repeatable)")
    p.add_argument("--out", type=Path, default=Path("trace.json"))

    p = sub.add_parser("export", help="write a genome's creature as MJCF")
    p.add_argument("genome", type=Path)
    p.add_argument("--mjcf", type=Path, required=True, help="output .xml file")

    p = sub.add_parser("bench", help="measure step cost and evaluations per second")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")

    for name in COMMAND_MODULES:
        module = importlib.import_module(name)
        module.add_commands(sub, _COMMANDS)
    return parser


# Further command groups live in their own modules: each has
# `add_commands(subparsers, handlers)` adding its parsers and handler functions.
COMMAND_MODULES: tuple[str, ...] = ("esp.commands.viewer", "esp.commands.method")

_COMMANDS: dict[str, Any] = {}


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    handler = _COMMANDS[args.command]
    try:
        return handler(args)
    except EspError as err:
        print(f"esp: error: {err}", file=sys.stderr)
        return EXIT_ERROR
    except BrokenPipeError:
        # Output piped into e.g. `head`, which stopped reading: not an error of ours.
        sys.stderr.close()
        return 0


# -- evolve / resume -----------------------------------------------------------------------
def resolve_settings(args: argparse.Namespace):
    """Settings from the file (if any) with command-line flags on top."""
    from esp.evolve.settings import EvolutionSettings, load_settings, with_overrides

    base = load_settings(args.settings) if args.settings else EvolutionSettings()
    overrides: dict[str, Any] = {}
    mutation: dict[str, Any] = {}
    for key, value in vars(args).items():
        if key.startswith("mutation."):
            mutation[key.split(".", 1)[1]] = value
        elif key in {f.name for f in fields(EvolutionSettings)}:
            overrides[key] = value
    if mutation:
        overrides["mutation"] = {**{f.name: getattr(base.mutation, f.name)
                                    for f in fields(base.mutation)}, **mutation}
    if args.params:
        overrides["task_params"] = {**base.task_params, **dict(args.params)}
    return with_overrides(base, overrides, "<argument>")


def cmd_evolve(args: argparse.Namespace) -> int:
    from esp.evolve.loop import check_task
    from esp.evolve.settings import settings_to_dict
    from esp.store.db import RunStore

    settings = resolve_settings(args)
    check_task(settings, str(args.settings or "<argument>"))
    out = args.out or Path("runs") / f"{settings.task}-{time.strftime('%Y%m%d-%H%M%S')}"
    store = RunStore.create(out, settings_to_dict(settings))
    return _run(store, settings)


def cmd_resume(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from esp.evolve.settings import settings_from_dict, with_overrides
    from esp.store.db import RunStore

    store = RunStore.open(args.run, write=True)
    try:
        if store.kind() != "evolve":
            raise RunError(f"{args.run}: a '{store.kind()}' run; `esp resume` continues "
                           "plain evolution runs")
        if args.syllabus is not None:
            raise InputError("<argument>", "--syllabus", f"{args.run} is a plain evolution "
                             "run, not a syllabus run")
        settings = settings_from_dict(store.settings(), str(args.run / "run.db"))
        if args.workers is not None:
            if args.workers < 1:
                raise InputError("<argument>", "workers", "must be at least 1")
            settings = replace(settings, workers=args.workers)
        if args.executor is not None or args.address is not None:
            # Another executor never changes results; the address belongs to Ray alone.
            kind = args.executor or ("ray" if args.address else settings.executor)
            settings = with_overrides(settings, {"executor": kind, "address": args.address},
                                      "<argument>")
    except BaseException:
        store.close()
        raise
    return _run(store, settings)


def _run(store, settings) -> int:
    from esp.evolve.executors import make_executor
    from esp.evolve.loop import evolve
    from esp.genome.codec import genome_from_dict, save_genome
    from esp.progress import Progress

    folder = store.folder
    executor = None
    progress = Progress(settings.generations)
    try:
        executor = make_executor(settings.workers, settings.executor, settings.address)
        result = evolve(settings, executor=executor, store=store,
                        on_generation=progress.update)
        progress.close()
        champion = folder / "champion.json"
        save_genome(genome_from_dict(result.champion.genome, str(champion)), champion)
    except KeyboardInterrupt:
        progress.close()
        print(f"esp: interrupted; the run keeps every finished generation. "
              f"Continue with: esp resume {folder}", file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        if executor is not None:
            executor.close()
        store.close()
    how = " (target reached)" if result.reached_target else ""
    print(f"champion fitness {result.champion.fitness:.6g} from generation "
          f"{result.champion_generation}{how}; genome written to {champion}")
    return 0


# -- show ------------------------------------------------------------------------------------
def cmd_show(args: argparse.Namespace) -> int:
    from esp.plot import write_fitness_png
    from esp.store.db import RunStore

    with RunStore.open(args.run, write=False) as store:
        settings = store.settings()
        print(f"run {args.run} ({store.kind()})")
        for key, value in settings.items():
            print(f"  {key} = {_setting_text(value)}")
        plotted, summary = None, []
        for stage in store.stages():
            history = store.generations(stage["id"])
            total = stage["settings"].get("generations", "?")
            state = "finished" if stage["finished"] else "open"
            champions = [(kind, store.champion(stage["id"], kind)) for kind in CHAMPION_KINDS]
            champions = [(kind, c) for kind, c in champions if c is not None]
            summary.append((stage["name"], f"{len(history)}/{total}", state,
                            f"{max(h.best for h in history):7.3f}" if history else "-",
                            sum(h.wall_time for h in history) / 60.0,
                            " ".join(_champion_text(kind, c) for kind, c in champions)))
            plotted = history or plotted
            if args.brief:
                continue
            print(f"stage {stage['name']}: {len(history)}/{total} generations ({state})")
            print("  gen        best        mean      median   diversity  failures")
            for h in history:
                print(f"  {h.generation:3d} {h.best:11.5g} {h.mean:11.5g} {h.median:11.5g} "
                      f"{h.diversity:11.4g} {h.failures:9d}")
            if champions:
                gen, champ = champions[0][1]
                print(f"  champion: fitness {champ.fitness:.6g}, generation {gen}, "
                      f"individual {champ.index}")
        if summary:
            print(f"{'stage':<32} {'generations':>11} {'state':>8} {'best':>7} {'minutes':>8}"
                  "  champions")
            for name, gens, state, best, minutes, kinds in summary:
                print(f"{name:<32} {gens:>11} {state:>8} {best:>7} {minutes:8.1f}  {kinds}")
    if not plotted:
        raise RunError(f"{args.run}: no generation recorded yet")
    png = args.run / "fitness.png"
    write_fitness_png(png, [h.best for h in plotted], [h.mean for h in plotted])
    print(f"fitness plot written to {png}")
    return 0


# A stage's champions as the store keeps them: the best of its last generation (validated
# where the stage validates), with a hall of fame the best of its last generations'
# bests ("fame", its share of trials passed), the one a syllabus run went on with, and
# that one with its skill encapsulated (scored with its sigma at 1), and where every
# attempt at a skill missed its target, the best scored again on the attempts' common
# scenes (esp.method.attempts), and there the share of trials it passed by the
# assessment's criterion ("checked", a fitness between 0 and 1).
CHAMPION_KINDS = ("best", "fame", "picked", "encapsulated", "compared", "checked")


def _champion_text(kind: str, champion) -> str:
    """One champion in a stage's summary line; a fame pick says which generation it is."""
    generation, row = champion
    where = f" (generation {generation})" if kind == "fame" else ""
    return f"{kind} {row.fitness:.3f}{where}"


def _setting_text(value) -> str:
    """A run setting as one readable line: a creature or a syllabus by what it holds, not
    its whole document."""
    if isinstance(value, dict) and "segments" in value and "brain" in value:
        skills = ", ".join(k.get("name", "?") for k in value.get("skills", [])) or "none"
        return (f"a creature: {len(value['segments'])} segments, {len(value['brain'])} brain "
                f"nodes, {len(value.get('photoreceptors', []))} photoreceptors; skills {skills}")
    if isinstance(value, dict) and isinstance(value.get("skill"), list):
        names = ", ".join(s.get("name", "?") for s in value["skill"])
        return f"syllabus {value.get('name', '?')!r}: {names}"
    return json.dumps(value)


# -- trace / export / bench -----------------------------------------------------------------
def cmd_trace(args: argparse.Namespace) -> int:
    from esp.genome.codec import load_genome
    from esp.sim.trace import save_trace
    from esp.tasks.evaluate import EvalRequest, prepare, run_scenario

    genome = load_genome(args.genome)
    request = EvalRequest(task=args.task, params=dict(args.params))
    task, params, scenarios, built, brain = prepare(genome, request)
    scenario = scenarios[0]
    result = run_scenario(built, brain, scenario)
    meta = {"task": args.task, "params": dict(args.params), "scenario": scenario.name,
            "failure": result.failure}
    if not result.failure:
        score, _ = task.score(params, scenario, result, built)
        meta["score"] = float(score)
    save_trace(result, built, genome, meta, args.out)
    print(f"trace of scenario '{scenario.name}' written to {args.out}"
          + (f" (failed: {result.failure})" if result.failure else ""))
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    from esp.body.express import express
    from esp.body.mjcf import export_mjcf
    from esp.genome.codec import load_genome
    from esp.sim.world import Scene

    genome = load_genome(args.genome)
    export_mjcf(express(genome), Scene(), args.mjcf)
    print(f"MJCF written to {args.mjcf}")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from esp.bench import run_bench
    from esp.bench_evals import run_eval_bench

    figures = run_bench()
    figures["evaluations"] = run_eval_bench()
    if args.json:
        print(json.dumps(figures, indent=2, sort_keys=True))
    else:
        for key, value in figures.items():
            print(f"{key}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
