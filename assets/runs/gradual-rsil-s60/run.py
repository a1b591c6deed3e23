#!/usr/bin/env python3
"""Gradual pruning of sil.json (72 links) to the five-run RSIL mask (55 links).

Each stage drops the smallest-|w| links still outside the mask, runs CMA-ES on the
remaining links under sil.json's own rules, and starts the next stage from its
tournament winner. Resumable: a stage whose winner exists is skipped.
Run from a copy in runs/gradual-rsil-s60/ (two levels below the repository, as the paths say),
with W naming a walklab binary.
"""
import json, os, subprocess, sys

W = "/tmp/walklab-copy"
HERE = os.path.dirname(os.path.abspath(__file__))
os.chdir(HERE)
START = "../../assets/controllers/sil.json"  # sil.json of session 17
TARGET = "../../assets/runs/cmaes-rsil55-work-flight-k3-s57/mask.json"
STAGES = [4, 3, 3, 3, 2, 2]
GENS = [40, 40, 40, 40, 40, 190]
RULES = ["--optimizer", "cmaes", "--work-budget", "--budget", "1500", "--flight-tolerance", "0.03",
         "--trials-per-individual", "3", "-p", "50", "--sigma", "0.01", "-j", "1", "-q"]

start = json.load(open(START))
target = json.load(open(TARGET))["networks"]
drop = sorted((abs(w), net["name"], k) for net in start["networks"]
              for k, w in net["walk"].items() if k not in target[net["name"]])
links = {net["name"]: list(net["walk"].keys()) for net in start["networks"]}

prev = START
dropped = 0
for i, (n, gens) in enumerate(zip(STAGES, GENS)):
    for _, net, k in drop[dropped:dropped + n]:
        links[net].remove(k)
    dropped += n
    name = f"stage{i + 1}-s{60 + i}"
    mask = f"{name}-mask.json"
    json.dump({"format": "walklab-mask", "version": 1, "networks": links}, open(mask, "w"), indent=2)
    winner = f"{name}-winner.json"
    if not os.path.exists(winner):
        if os.path.exists(os.path.join(name, "checkpoint.json")):
            cmd = [W, "evolve", "--resume", name, "-j", "1", "-q"]
        else:
            cmd = [W, "evolve", "--topology", "RSIL", "--mask", mask, "--from", prev,
                   "--generations", str(gens), "--seed", str(60 + i), "--out", name] + RULES
        print(" ".join(cmd), flush=True)
        subprocess.run(cmd, check=True)
        cmd = [W, "tournament", "--run", name, "--trials", "200", "-j", "1", "--json", "-q",
               "-o", winner]
        print(" ".join(cmd), flush=True)
        with open(f"{name}-tournament.json", "w") as out:
            subprocess.run(cmd, check=True, stdout=out)
        with open(f"{name}-eval.json", "w") as out:
            subprocess.run([W, "evaluate", "-c", winner, "--trials", "300", "--seed", "1", "-j", "1",
                            "--json", "-q"], check=True, stdout=out)
        e = json.load(open(f"{name}-eval.json"))
        print(name, sum(len(v) for v in links.values()), "links:",
              {k: e.get(k) for k in ("fall_percent", "falls_percent", "cmt", "mean_cmt")}, flush=True)
    prev = winner
