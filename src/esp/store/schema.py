"""The run database schema (one SQLite file per run folder, RUN/run.db).

A run has one or more stages (plain `esp evolve` has a single stage, "evolve"; the ESP
runner of paper section 3 adds one per syllabus skill). Each stage has generations; each
generation has its statistics row and one row per individual. Champions are kept per stage
and kind ("best" now; the ESP runner adds e.g. "encapsulated"). Genomes and settings are
stored as JSON text, the same documents as the files on disk.
"""

from __future__ import annotations

SCHEMA_VERSION = 1

TABLES = """
CREATE TABLE meta (
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE stages (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL UNIQUE,
    position INTEGER NOT NULL,
    settings TEXT NOT NULL,           -- resolved settings of this stage, JSON
    finished INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE generations (
    stage_id INTEGER NOT NULL REFERENCES stages(id),
    generation INTEGER NOT NULL,
    task_params TEXT NOT NULL,        -- parameters the fitness was evaluated with, JSON
    best REAL NOT NULL,
    mean REAL NOT NULL,
    median REAL NOT NULL,
    diversity REAL NOT NULL,
    failures INTEGER NOT NULL,
    evaluations INTEGER NOT NULL,     -- evaluations run (elites kept from before excluded)
    evals_per_second REAL NOT NULL,
    wall_time REAL NOT NULL,          -- seconds for this generation
    PRIMARY KEY (stage_id, generation)
);
CREATE TABLE individuals (
    stage_id INTEGER NOT NULL,
    generation INTEGER NOT NULL,
    idx INTEGER NOT NULL,
    genome TEXT NOT NULL,             -- genome JSON document
    fitness REAL NOT NULL,
    failure TEXT,                     -- reason, NULL when the evaluation succeeded
    origin TEXT NOT NULL,             -- random, seed, fresh, elite, mutation, crossover, graft
    parents TEXT NOT NULL,            -- JSON list of indices in the previous generation
    evaluated INTEGER NOT NULL,       -- 0 when an elite kept its earlier fitness
    PRIMARY KEY (stage_id, generation, idx),
    FOREIGN KEY (stage_id, generation) REFERENCES generations(stage_id, generation)
);
CREATE TABLE champions (
    stage_id INTEGER NOT NULL REFERENCES stages(id),
    kind TEXT NOT NULL,
    generation INTEGER NOT NULL,
    idx INTEGER NOT NULL,
    genome TEXT NOT NULL,
    fitness REAL NOT NULL,
    PRIMARY KEY (stage_id, kind)
);
"""
