"""Commands of the ESP method (paper section 3): syllabus runs, picks, skill-level traces.

Adds `esp pick` and `esp syllabus show`, and extends three core commands:
- `esp evolve --syllabus FILE [--pick best|ask] [--candidates K] [--plugin MODULE]`
  runs a syllabus (esp.method.runner); `--plugin` also works with a plain `--task`;
- `esp resume RUN` continues a syllabus run as well as a plain one;
- `esp trace GENOME --drive SKILL=VALUE ... [--scene FILE]` holds skills' sigma nodes.
Also `esp assess`, `esp collect` and `esp forget` (esp.method.forget).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import fields
from pathlib import Path
from typing import Any

from esp.errors import InputError, RunError


def _drive(text: str) -> tuple[str, float]:
    name, sep, value = text.rpartition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"expected SKILL=VALUE, got {text!r}")
    try:
        v = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{name}: expected a number, got {value!r}") from None
    if not 0.0 <= v <= 1.0:
        raise argparse.ArgumentTypeError(f"{name}: a sigma value is in [0, 1], got {v}")
    return name, v


def _skill_task(text: str) -> tuple[str, str]:
    name, sep, task = text.rpartition("=")
    if not sep or not name or not task:
        raise argparse.ArgumentTypeError(f"expected NAME=TASK, got {text!r}")
    return name, task


def _param_value(text: str) -> tuple[str, float]:
    key, sep, value = text.partition("=")
    try:
        return key, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected KEY=NUMBER, got {text!r}") from None


def add_commands(sub, handlers: dict[str, Any]) -> None:
    p = sub.choices["evolve"]
    p.add_argument("--syllabus", help="run a syllabus: a built-in name (paper, the default "
                   "without --task; turns) or a TOML file")
    p.add_argument("--pick", choices=("best", "ask"), default="best",
                   help="after each stage take the champion (best) or pause for `esp pick`")
    p.add_argument("--candidates", type=int, default=5,
                   help="candidates offered per stage with --pick ask")
    p.add_argument("--start", type=Path, metavar="GENOME",
                   help="syllabus runs: the first stage evolves from this creature (paper "
                   "4.1: a chosen FORWARD LOCOMOTION result) instead of random ones; the "
                   "stages of skills it already has (e.g. zoo/turns.json) are skipped")
    p.add_argument("--plugin", action="append", default=[], metavar="MODULE",
                   help="import a module that registers tasks (repeatable)")
    p = sub.choices["trace"]
    p.add_argument("--drive", type=_drive, action="append", default=[], metavar="SKILL=VALUE",
                   help="hold a learned skill's sigma node at VALUE (repeatable)")
    p.add_argument("--scene", type=Path, help="scene file (JSON or TOML, docs/scene.md)")
    p.add_argument("--plugin", action="append", default=[], metavar="MODULE",
                   help="import a module that registers tasks (repeatable)")

    p = sub.add_parser("pick", help="choose the candidate a paused syllabus stage goes on with")
    p.add_argument("run", type=Path)
    p.add_argument("--stage", required=True, help="skill name of the paused stage")
    p.add_argument("--candidate", type=int, required=True, help="candidate number")

    p = sub.add_parser("syllabus", help="inspect syllabus files")
    ssub = p.add_subparsers(dest="syllabus_command", required=True,
                            parser_class=type(p))
    s = ssub.add_parser("show", help="print the skill graph (figure 5) and write an SVG")
    s.add_argument("file", help="built-in name or TOML file")
    s.add_argument("--svg", type=Path, help="SVG output (default: <name>.svg)")
    s.add_argument("--plugin", action="append", default=[], metavar="MODULE")

    p = sub.add_parser("assess", help="test each learned skill on held-out scenarios")
    p.add_argument("target", type=Path, help="a genome file or a finished syllabus run")
    p.add_argument("--stage", metavar="SKILL", help="with a syllabus run, finished or not: "
                   "the creature as it was once it learned SKILL (that stage's champion)")
    p.add_argument("--attempt", type=int, metavar="N", help="with --stage: the champion of "
                   "that stage's attempt N instead, whether or not it went on, "
                   "encapsulated as the runner does")
    p.add_argument("--generation", type=int, metavar="G", help="with --attempt: that "
                   "attempt's fittest individual of generation G instead, encapsulated the "
                   "same way (which generations carry over to held-out scenes)")
    p.add_argument("--only", action="append", default=[], metavar="SKILL",
                   help="assess only this learned skill (repeatable)")
    p.add_argument("--scenarios", action="store_true",
                   help="also print every scenario's score and the figures judged")
    p.add_argument("--json", type=Path, help="also write the report as JSON")
    p.add_argument("--seed", type=int, default=1, help="assessment seed (angle jitter)")
    p.add_argument("--sweep", action="store_true",
                   help="light and target skills: every 22.5 degrees at three distances "
                        "instead of the held-out set")
    p.add_argument("--workers", type=int, default=1,
                   help="assess this many skills at once (the report is the same)")
    p.add_argument("--skill", type=_skill_task, action="append", default=[],
                   metavar="NAME=TASK", help="assess skill NAME with TASK (repeatable)")
    p.add_argument("--param", dest="params", type=_param_value, action="append", default=[],
                   metavar="KEY=VALUE", help="task parameter for every skill, e.g. duration")
    p.add_argument("--plugin", action="append", default=[], metavar="MODULE")
    handlers["assess"] = cmd_assess
    p = sub.add_parser("collect", help="write a finished syllabus run's stage champions, "
                       "final creature and assessment to a folder (for zoo/; --so-far: "
                       "those learned so far)")
    p.add_argument("run", type=Path, help="a finished syllabus run (with --rescore: a "
                   "folder `esp collect` wrote)")
    p.add_argument("--out", type=Path, help="folder to write")
    p.add_argument("--seed", type=int, default=1, help="assessment seed (angle jitter)")
    p.add_argument("--earlier", type=Path, metavar="DIR", help="the folder `esp collect` "
                   "wrote for the run the start creature came from: the stages it came "
                   "with are taken from there")
    p.add_argument("--rescore", action="store_true", help="score and assess a collected "
                   "folder's creatures again with today's tasks, in place")
    p.add_argument("--sweep", action="store_true", help="also assess the final creature "
                   "on the sweep (esp assess --sweep)")
    p.add_argument("--workers", type=int, default=1,
                   help="assess the final creature's skills this many at once")
    p.add_argument("--so-far", action="store_true", help="a run that has not finished: "
                   "the stages learned so far, final.json the last of them")
    handlers["collect"] = cmd_collect

    p = sub.add_parser("forget", help="write the creature as it was before it learned a "
                       "skill, to run that stage and the later ones again")
    p.add_argument("genome", type=Path)
    p.add_argument("skill", help="the first skill to forget (it and every later one go)")
    p.add_argument("--out", type=Path, required=True, help="genome file to write")
    p.add_argument("--syllabus", default="paper", help="the syllabus the creature learned "
                   "(built-in name or TOML file): says which stage measured its gait peak")
    handlers["forget"] = cmd_forget

    core_evolve, core_resume, core_trace = (handlers["evolve"], handlers["resume"],
                                            handlers["trace"])
    handlers["evolve"] = lambda args: cmd_evolve(args, core_evolve)
    handlers["resume"] = lambda args: cmd_resume(args, core_resume)
    handlers["trace"] = lambda args: cmd_trace(args, core_trace)
    handlers["pick"] = cmd_pick
    handlers["syllabus"] = cmd_syllabus


# -- evolve / resume -------------------------------------------------------------------------
def _flag_overrides(args: argparse.Namespace) -> dict[str, Any]:
    from esp.evolve.settings import EvolutionSettings

    names = {f.name for f in fields(EvolutionSettings)}
    out: dict[str, Any] = {}
    mutation = {k.split(".", 1)[1]: v for k, v in vars(args).items()
                if k.startswith("mutation.")}
    for key, value in vars(args).items():
        if key in names:
            out[key] = value
    if mutation:
        out["mutation"] = mutation
    if args.params:
        out["task_params"] = dict(args.params)
    return out


# Flags that never change what is learned: `esp evolve` with only these runs the paper.
_PLACE_FLAGS = {"seed", "workers", "executor", "address"}


def runs_paper(args: argparse.Namespace) -> bool:
    """`esp evolve` with no task, settings file, syllabus or evolution setting (only
    --out, --seed, --workers, --executor, --address, --pick, --candidates, --plugin)
    runs the paper's full syllabus (figure 5); any evolution setting without --task
    keeps the plain single-task run of the default task, as before."""
    from esp.evolve.settings import EvolutionSettings

    names = {f.name for f in fields(EvolutionSettings)} - _PLACE_FLAGS
    given = {k for k in vars(args) if k in names or k.startswith("mutation.")}
    return not (given or args.settings or args.params or args.syllabus)


def cmd_evolve(args: argparse.Namespace, core) -> int:
    from esp.tasks.registry import load_plugins

    load_plugins(args.plugin)
    if not args.syllabus and not runs_paper(args):
        if args.start is not None:
            raise InputError("<argument>", "start", "only a syllabus run starts from a "
                             "creature; give --syllabus too")
        return core(args)
    args.syllabus = args.syllabus or "paper"
    from esp.evolve.settings import EvolutionSettings, load_settings, settings_to_dict
    from esp.method.runner import RunPlan, create_run
    from esp.method.syllabus import load_syllabus

    overrides = _flag_overrides(args)
    if "task" in overrides:
        raise InputError("<argument>", "task", "a syllabus names each stage's task; "
                         "give --task or --syllabus, not both")
    if args.candidates < 1:
        raise InputError("<argument>", "candidates", "must be at least 1")
    if "mutation" in overrides:
        base = load_settings(args.settings) if args.settings else EvolutionSettings()
        overrides["mutation"] = {**settings_to_dict(base)["mutation"], **overrides["mutation"]}
    syllabus = load_syllabus(args.syllabus, args.plugin)
    base = settings_to_dict(load_settings(args.settings)) if args.settings else {}
    start = None
    if args.start is not None:
        from esp.genome.codec import genome_to_dict, load_genome

        start = genome_to_dict(load_genome(args.start))
    plan = RunPlan(syllabus=syllabus, base=base, overrides=overrides, pick=args.pick,
                   candidates=args.candidates, plugins=tuple(args.plugin), start=start)
    import time

    out = args.out or Path("runs") / f"{syllabus.name}-{time.strftime('%Y%m%d-%H%M%S')}"
    store = create_run(out, plan)
    return _run(store, plan)


def cmd_resume(args: argparse.Namespace, core) -> int:
    from esp.method.runner import KIND, plan_from_dict
    from esp.store.db import RunStore

    with RunStore.open(args.run, write=False) as peek:
        kind = peek.kind()
    if kind != KIND:
        return core(args)
    store = RunStore.open(args.run, write=True)
    try:
        plan = plan_from_dict(store.settings(), str(args.run / "run.db"))
        if args.syllabus is not None:
            from esp.method.amend import amend_plan, write_amendment
            from esp.method.syllabus import load_syllabus

            amended = amend_plan(plan, load_syllabus(args.syllabus, plan.plugins), store)
            write_amendment(store, plan, amended)
            print(f"{args.run}: goes on with {amended.syllabus.source}",
                  file=sys.stderr)
            plan = amended
        if args.workers is not None:
            if args.workers < 1:
                raise InputError("<argument>", "workers", "must be at least 1")
            from dataclasses import replace

            plan = replace(plan, overrides={**plan.overrides, "workers": args.workers})
    except BaseException:
        store.close()
        raise
    return _run(store, plan)


def _run(store, plan) -> int:
    from esp.evolve.executors import make_executor
    from esp.method.runner import run_syllabus, stage_settings
    from esp.progress import Progress

    first = stage_settings(plan, 0, 1)
    folder = store.folder
    executor = None
    progress: list = [None]

    def on_stage(name: str, generations: int) -> None:
        if progress[0] is not None:
            progress[0].close()
        print(f"stage {name}", file=sys.stderr)
        progress[0] = Progress(generations)

    try:
        kind = getattr(first, "executor", "process")
        if kind == "process":
            executor = make_executor(first.workers)
        else:
            executor = make_executor(first.workers, kind, getattr(first, "address", None))
        outcome = run_syllabus(store, plan, executor=executor, on_stage=on_stage,
                               on_generation=lambda row: progress[0].update(row))
    except KeyboardInterrupt:
        print(f"esp: interrupted; the run keeps every finished generation. "
              f"Continue with: esp resume {folder}", file=sys.stderr)
        return 130
    finally:
        if progress[0] is not None:
            progress[0].close()
        if executor is not None:
            executor.close()
        store.close()
    for s in outcome.stages:
        print(f"{s['skill']}: encapsulated, fitness {s['fitness']:.6g} with its sigma at 1")
    if outcome.status == "paused":
        print(f"stage {outcome.waiting!r} finished; candidates are in "
              f"{folder}/picks/. Choose with: esp pick {folder} --stage "
              f"'{outcome.waiting}' --candidate N, then: esp resume {folder}")
        return 0
    print(f"syllabus finished; final creature written to {outcome.final}")
    return 0


# -- pick ------------------------------------------------------------------------------------
def cmd_pick(args: argparse.Namespace) -> int:
    from esp.method.runner import KIND, pick, plan_from_dict
    from esp.store.db import RunStore

    with RunStore.open(args.run, write=True) as store:
        if store.kind() != KIND:
            raise RunError(f"{args.run}: not a syllabus run")
        plan = plan_from_dict(store.settings(), str(args.run / "run.db"))
        entry = pick(store, plan, args.stage, args.candidate)
    print(f"picked candidate {args.candidate} (fitness {entry['fitness']:.6g}) for "
          f"{args.stage!r}; continue with: esp resume {args.run}")
    return 0


# -- syllabus show ---------------------------------------------------------------------------
def cmd_syllabus(args: argparse.Namespace) -> int:
    from esp.method.graph import syllabus_svg, syllabus_text
    from esp.method.syllabus import load_syllabus

    syllabus = load_syllabus(args.file, args.plugin)
    print(syllabus_text(syllabus))
    out = args.svg or Path(f"{syllabus.name}.svg")
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(syllabus_svg(syllabus), encoding="utf-8")
    tmp.replace(out)
    print(f"graph written to {out}")
    return 0


# -- trace -----------------------------------------------------------------------------------
def cmd_trace(args: argparse.Namespace, core) -> int:
    from esp.tasks.registry import load_plugins

    load_plugins(args.plugin)
    if not args.drive and args.scene is None:
        return core(args)
    import json

    from esp.genome.codec import load_genome
    from esp.method.control import drive_nodes, trace_document
    from esp.sim.scenefile import load_scene_file
    from esp.tasks.evaluate import EvalRequest

    genome = load_genome(args.genome)
    drive = dict(args.drive)
    drive_nodes(genome, drive)  # unknown skill names fail before anything runs
    scene = load_scene_file(args.scene) if args.scene is not None else None
    request = EvalRequest(task=args.task, params=dict(args.params))
    doc = trace_document(genome, request, drive, scene,
                         meta={"genome": str(args.genome),
                               "scene_file": str(args.scene) if args.scene else None})
    tmp = args.out.with_name(args.out.name + ".tmp")
    tmp.write_text(json.dumps(doc, allow_nan=False))
    tmp.replace(args.out)
    failure = doc["summary"]["failure"]
    held = ", ".join(f"{k}={v:g}" for k, v in drive.items()) or "no skill held"
    print(f"trace ({held}) written to {args.out}" + (f" (failed: {failure})" if failure else ""))
    return 0


# -- assess ----------------------------------------------------------------------------------
def cmd_assess(args: argparse.Namespace) -> int:
    import json

    from esp.genome.codec import load_genome
    from esp.method.assess import assess, paper_tasks, table, with_task
    from esp.tasks.registry import load_plugins

    load_plugins(args.plugin)
    if args.attempt is not None and args.stage is None:
        raise InputError(str(args.target), "--attempt", "names an attempt of the --stage "
                         "skill; give --stage too")
    if args.generation is not None and args.attempt is None:
        raise InputError(str(args.target), "--generation", "names a generation of the "
                         "--attempt attempt; give --attempt too")
    if args.target.is_dir():
        from esp.method.collect import finished_plan, run_plan, stage_creature

        if args.stage is not None:
            plan = run_plan(args.target)
            genome, what = stage_creature(args.target, args.stage, args.attempt,
                                          args.generation)
            print(f"{args.target}: {what}")
        else:
            plan = finished_plan(args.target)
            genome = load_genome(args.target / "final.json")
        known = {k.name: (k.task, dict(k.params)) for k in plan.syllabus.skills}
    elif args.stage is not None:
        raise InputError(str(args.target), "--stage", "a stage is read from a syllabus run's "
                         "folder, not from a genome file")
    else:
        genome = load_genome(args.target)
        known = paper_tasks()
    known = with_task(known, dict(args.skill))
    if args.workers < 1:
        raise InputError("<argument>", "workers", f"must be at least 1, got {args.workers}")
    from esp.evolve.executors import make_executor

    with make_executor(args.workers) as executor:
        report = assess(genome, known, seed=args.seed, overrides=dict(args.params),
                        only=tuple(args.only), sweep=args.sweep, executor=executor)
    report["target"] = str(args.target)
    if args.stage is not None:
        report["stage"], report["creature"] = args.stage, what
    print(table(report, scenarios=args.scenarios))
    if args.json:
        tmp = args.json.with_name(args.json.name + ".tmp")
        tmp.write_text(json.dumps(report, indent=1, allow_nan=False))
        tmp.replace(args.json)
        print(f"report written to {args.json}")
    return 0


def cmd_collect(args: argparse.Namespace) -> int:
    from esp.method.collect import collect, rescore

    if args.rescore:
        report = rescore(args.run)
        print(f"{len(report['stages'])} stage champions and the final creature scored "
              f"again; assess.json and README.md rewritten in {args.run}")
        return 0
    if args.out is None:
        raise InputError("<argument>", "out", "give the folder to write (--out DIR)")
    if args.workers < 1:
        raise InputError("<argument>", "workers", f"must be at least 1, got {args.workers}")
    from esp.evolve.executors import make_executor

    with make_executor(args.workers) as executor:
        report = collect(args.run, args.out, seed=args.seed, earlier=args.earlier,
                         sweep=args.sweep, executor=executor, so_far=args.so_far)
    print(f"{len(report['stages'])} stage champions, final.json, assess.json and README.md "
          f"written to {args.out}")
    return 0


def cmd_forget(args: argparse.Namespace) -> int:
    from esp.genome.codec import load_genome, save_genome
    from esp.method.forget import forget
    from esp.method.syllabus import load_syllabus

    if args.out.resolve() == args.genome.resolve():
        raise InputError("<argument>", "out", "give another file than the genome read")
    genome = load_genome(args.genome)
    syllabus = load_syllabus(args.syllabus)
    names = [k.name for k in genome.skills]
    gone = names[names.index(args.skill):] if args.skill in names else []
    strikes = {k.name for k in syllabus.skills if k.task == "strike"}
    before = forget(genome, args.skill, str(args.genome),
                    clear_gait_peak=any(n in strikes for n in gone))
    save_genome(before, args.out)
    print(f"{args.out}: {args.genome} before {args.skill} ({len(before.skills)} skills: "
          f"{', '.join(k.name for k in before.skills)})")
    return 0
