#!/usr/bin/env python3
"""Gathers the notebooks' claims (each folder's claims.json, notebooks_cpp/claim.h) into README.md.

Rewrites the table between the README's `<!-- claims -->` and `<!-- /claims -->` lines: a row per
claim of the paper, with scx's answer, the verdict, the runs, the commit that made them and the
commands. Refuses (exit 1, one line) where the folders' runs come from more than one commit, so
that the catalogue stands on one commit or says why not (--allow-mixed writes it anyway, with each
row's commit).
    python3 experiments/results/catalogue.py [--allow-mixed]
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
README = os.path.join(HERE, "README.md")
BEGIN, END = "<!-- claims -->", "<!-- /claims -->"
# The order of Sec. VI, then scx's own studies; a folder not listed comes last.
ORDER = ["fusion_strategies", "confidence_threshold", "map_types", "planning_on_maps", "information_gains",
         "full_systems", "full_systems_paper_scale", "ablation", "planner_budget"]


def cell(text):
    return text.replace("|", "\\|").replace("\n", " ")


def load():
    studies = []
    for folder in sorted(os.listdir(HERE), key=lambda f: (ORDER.index(f) if f in ORDER else len(ORDER), f)):
        path = os.path.join(HERE, folder, "claims.json")
        if not os.path.isfile(path):
            continue
        try:
            with open(path) as f:
                study = json.load(f)
            study["folder"] = folder
            for key in ("claims", "commits", "runs", "sweep_command", "notebook_command"):
                study[key]
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"catalogue.py: {path}: {e}")
        studies.append(study)
    return studies


def table(studies):
    rows = ["| | study | the paper | scx | verdict | runs | commit | commands |", "|---|---|---|---|---|---|---|---|"]
    k = 0
    for s in studies:
        commit = ", ".join(c[:7] for c in s["commits"])
        commands = f"`{s['sweep_command']}`, then `build/bin/{s['notebook_command']}`"
        for c in s["claims"]:
            k += 1
            rows.append(f"| {k} | [`{s['folder']}/`]({s['folder']}/notebook.md) | {cell(c['paper'])} | {cell(c['scx'])} "
                        f"| **{c['verdict']}** | {s['runs']} | {commit} | {cell(commands)} |")
    return "\n".join(rows)


def main():
    studies = load()
    commits = sorted({c for s in studies for c in s["commits"]})
    if len(commits) > 1 and "--allow-mixed" not in sys.argv[1:]:
        sys.exit("catalogue.py: the results come from " + str(len(commits)) + " commits (" +
                 ", ".join(c[:7] for c in commits) + "): rerun the studies at one, or pass --allow-mixed")
    with open(README) as f:
        text = f.read()
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        sys.exit(f"catalogue.py: {README}: expected one '{BEGIN}' line before one '{END}' line")
    head, rest = text.split(BEGIN)
    _, tail = rest.split(END)
    new = head + BEGIN + "\n" + table(studies) + "\n" + END + tail
    tmp = README + ".tmp"
    with open(tmp, "w") as f:
        f.write(new)
    os.replace(tmp, README)
    print(f"catalogue.py: {sum(len(s['claims']) for s in studies)} claims of {len(studies)} studies, commit(s) "
          + ", ".join(c[:7] for c in commits))


if __name__ == "__main__":
    main()
