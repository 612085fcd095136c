"""What `esp serve` may show: the runs, folders and files it was given, and nothing else.

Each path given on the command line becomes a source with a stable id (`s0`, `s1`, ...):
a run folder (it holds run.db), a folder of genome and trace JSON files (its
sub-folders that are runs become sources too), or one JSON file. A request names a
source id and an item name from that source's current listing; any other name (e.g.
one with `..`) is refused, so no file outside the given paths can be read.
A sidecar `NAME.meta.json` beside `NAME.json` describes a creature (e.g. hand-designed).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from esp.errors import RunError
from esp.store.db import DB_NAME, RunStore

META_SUFFIX = ".meta.json"


@dataclass(frozen=True)
class Source:
    id: str
    kind: str  # "run", "folder" or "file"
    path: Path

    @property
    def label(self) -> str:
        return self.path.name or str(self.path)


def build_catalog(paths: list[Path]) -> list[Source]:
    """Sources for the given paths; RunError for a path that is missing or unusable."""
    sources: list[Source] = []

    def add(kind: str, path: Path) -> None:
        sources.append(Source(f"s{len(sources)}", kind, path.resolve()))

    for path in paths:
        if not path.exists():
            raise RunError(f"{path}: no such run folder, folder or file")
        if path.is_file():
            if path.suffix != ".json":
                raise RunError(f"{path}: not a JSON genome or trace file")
            add("file", path)
        elif (path / DB_NAME).is_file():
            add("run", path)
        else:
            runs = sorted(p for p in path.iterdir() if (p / DB_NAME).is_file())
            files = list_files(path)
            if files or not runs:
                add("folder", path)
            for run in runs:
                add("run", run)
    return sources


def list_files(folder: Path) -> list[str]:
    """Genome and trace files directly in a folder (sidecar meta files excluded)."""
    return sorted(p.name for p in folder.iterdir()
                  if p.is_file() and p.suffix == ".json" and not p.name.endswith(META_SUFFIX))


def item_path(source: Source, name: str) -> Path:
    """The file of item `name` of a folder or file source; KeyError if not listed."""
    if source.kind == "file":
        if name != source.path.name:
            raise KeyError(name)
        return source.path
    if source.kind != "folder" or name not in list_files(source.path):
        raise KeyError(name)
    return source.path / name


def item_meta(path: Path) -> dict:
    """The sidecar description of a creature file, or {}."""
    side = path.with_name(path.name[: -len(".json")] + META_SUFFIX)
    try:
        data = json.loads(side.read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def describe(source: Source) -> dict:
    """The listing of a source: items of a folder or file; stages of a run."""
    out = {"id": source.id, "kind": source.kind, "label": source.label}
    if source.kind == "run":
        out["run"] = run_summary(source.path)
        return out
    names = [source.path.name] if source.kind == "file" else list_files(source.path)
    folder = source.path.parent if source.kind == "file" else source.path
    items = []
    for name in names:
        kind = "genome"
        try:
            head = json.loads((folder / name).read_text())
            kind = "trace" if isinstance(head, dict) and "frames" in head else "genome"
        except (OSError, ValueError):
            kind = "unreadable"
        items.append({"name": name, "kind": kind, "meta": item_meta(folder / name)})
    out["items"] = items
    return out


def run_summary(folder: Path) -> dict:
    """Stages, fitness per generation and champions of a run, read now (runs may grow)."""
    with RunStore.open(folder, write=False) as store:
        settings = store.settings()
        stages = []
        for stage in store.stages():
            history = store.generations(stage["id"])
            champ = store.champion(stage["id"])
            stages.append({
                "id": stage["id"], "name": stage["name"], "position": stage["position"],
                "finished": stage["finished"], "settings": stage["settings"],
                "generations": [{"generation": h.generation, "best": h.best, "mean": h.mean}
                                for h in history],
                "champion": None if champ is None else {
                    "generation": champ[0], "index": champ[1].index,
                    "fitness": champ[1].fitness},
            })
        return {"kind": store.kind(), "settings": settings, "stages": stages}


def run_genome(folder: Path, stage_id: int, generation: int | None) -> tuple[dict, dict]:
    """(genome document, settings) of a stage's champion (generation None) or of the best
    individual of one generation; KeyError when there is no such stage or generation."""
    with RunStore.open(folder, write=False) as store:
        stage = next((s for s in store.stages() if s["id"] == stage_id), None)
        if stage is None:
            raise KeyError(f"stage {stage_id}")
        settings = {**store.settings(), **stage["settings"]}
        if generation is None:
            found = store.champion(stage_id)
            if found is None:
                raise KeyError("champion")
            return found[1].genome, settings
        rows = store.individuals(stage_id, generation)
        if not rows:
            raise KeyError(f"generation {generation}")
        best = max(rows, key=lambda r: r.fitness)
        return best.genome, settings
