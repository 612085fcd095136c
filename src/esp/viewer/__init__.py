"""Seeing creatures: offscreen videos (render.py) and the local web viewer (server.py).

The viewer reads traces (docs/trace.md), genome files and run databases (esp.store); it
simulates genomes with esp.sim but imports nothing from evolution. Its third-party
dependencies are the optional extra `esp-creatures[viewer]`.
"""
