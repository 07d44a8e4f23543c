#!/usr/bin/env python3
"""Prints the README's re-parameterization and correction tables (markdown)
from hexcmap's JSON.

Runs `hexcmap remesh --json` and `hexcmap align --json` (both removals) on
the meshes of Li et al. 2012 under HEXCMAP_DATASETS (or --datasets) and
keeps each JSON in --cache (a run whose JSON is there already is not run
again); --only remesh|align|search|correction|shape|domains prints one table:

  scripts/reparam_tables.py --hexcmap build/hexcmap --cache /tmp/reparam-json
"""
import argparse
import json
import os
import subprocess
import sys

LI2012 = "2012 - All-Hex Meshing using Singularity-Restricted Field"
REMESH = ["bone", "double torus", "ellipsoid", "fandisk", "fertility", "hanger", "impeller", "joint",
          "rockerarm", "rod", "sculpture", "sculpture/sculpture-B.mesh"]
ALIGN = ["fandisk", "bone", "rod", "hanger", "joint", "sculpture", "rockerarm", "fertility"]
CORRECTION = ["fandisk", "bone", "rod", "hanger", "joint", "sculpture", "rockerarm", "fertility"]
SEARCH = ["fandisk", "bone", "rod", "hanger", "joint", "sculpture"]


def mesh_file(datasets, name):
    """The mesh of a folder (its first), or a file named by its path in LI2012."""
    if name.endswith(".mesh"):
        return os.path.join(datasets, LI2012, name)
    folder = os.path.join(datasets, LI2012, name)
    for f in sorted(os.listdir(folder)):
        if f.endswith(".mesh") or f.endswith(".vtk"):
            return os.path.join(folder, f)
    raise SystemExit(f"no mesh in {folder}")


def run(args, cache, key, command):
    path = os.path.join(cache, key + ".json")
    if not os.path.exists(path):
        out = os.path.join(cache, key + ".vtk")
        r = subprocess.run([args.hexcmap] + command + ["-o", out, "--json", "--force"], capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"{' '.join(command)}: exit {r.returncode}: {r.stderr}")
        with open(path, "w") as f:
            f.write(r.stdout)
    with open(path) as f:
        return json.load(f)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hexcmap", default="build/hexcmap")
    p.add_argument("--datasets", default=os.environ.get("HEXCMAP_DATASETS"))
    p.add_argument("--cache", required=True)
    p.add_argument("--only", choices=["remesh", "align", "search", "correction", "shape", "domains"])
    args = p.parse_args()
    if not args.datasets:
        sys.exit("set HEXCMAP_DATASETS or give --datasets")
    os.makedirs(args.cache, exist_ok=True)
    if args.only in (None, "remesh"):
        remesh_table(args)
    if args.only in (None, "align"):
        align_table(args)
    if args.only in (None, "search"):
        search_table(args)
    if args.only in (None, "correction"):
        correction_table(args)
    if args.only in (None, "shape"):
        shape_table(args)
    if args.only in (None, "domains"):
        domains_table(args)


def remesh_run(args, name):
    """`hexcmap remesh MESH --json` on the mesh `name`, cached as remesh-NAME."""
    return run(args, args.cache, "remesh-" + name.replace(" ", "_").replace("/", "-"),
               ["remesh", mesh_file(args.datasets, name)])


def remesh_table(args):
    print("| mesh | hexes | sheet groups | SJ min input / sampled / final | SJ mean input / final | inverted | Hausdorff | structure | folds | seconds (param + sampling) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in REMESH:
        j = remesh_run(args, name)
        r = j["reparameterization"]
        print(f"| {os.path.basename(name).removesuffix('.mesh')} | {j['hexes_before']} → {j['hexes_after']} | {r['sheet_groups']} | "
              f"{j['sj_before']['min']:.3f} / {j['sj_sampled']['min']:.3f} / {j['sj_after']['min']:.3f} | "
              f"{j['sj_before']['mean']:.3f} / {j['sj_after']['mean']:.3f} | {j['inverted_after']} | "
              f"{j['hausdorff_ratio']:.4f} | {'kept' if j['structure_kept'] else 'CHANGED'} | "
              f"{r['folded_tets_mean_value']} tets, {r['clamped_points']} clamped | {j['seconds']:.1f} "
              f"({r['seconds']['parameterization'] + r['seconds']['sampling']:.2f}) |")
    print()


def align_run(args, name, kind, options):
    """`hexcmap align MESH OPTIONS --json` on the mesh `name`, cached as align-KIND-NAME."""
    return run(args, args.cache, f"align-{kind}-" + name.replace(" ", "_"),
               ["align", mesh_file(args.datasets, name)] + options)


def align_table(args):
    print("| mesh | components | geometry kept | hexes (collapse → re-param.) | SJ min/mean collapse | SJ min/mean re-param. | Hausdorff collapse / re-param. | inverted | seconds (re-param.) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in ALIGN:
        j = align_run(args, name, "collapse", ["--removal", "collapse"])
        c = j["collapse_geometry"]
        print(f"| {name} | {j['components_before']} → {j['components_after']} | {j['geometry']} | "
              f"{j['hexes_before']}: {c['hexes']} → {j['hexes_after']} | {c['sj']['min']:.3f} / {c['sj']['mean']:.3f} | "
              f"{j['sj_after']['min']:.3f} / {j['sj_after']['mean']:.3f} | {c['hausdorff_ratio']:.4f} / "
              f"{j['hausdorff_ratio']:.4f} | {j['inverted_after']} | {j['seconds']:.0f} "
              f"({j['stage_seconds']['reparameterization']:.1f}) |")
    print()


def search_table(args):
    """`align --order search` (the collapse removal over a beam of removal orders)."""
    print("| mesh | components | collapse geometry: hexes; SJ min / mean; inverted; Hausdorff | output: hexes; SJ min / mean; Hausdorff | seconds | stopped |")
    print("|---|---|---|---|---|---|")
    for name in SEARCH:
        j = align_run(args, name, "search", ["--order", "search"])
        c = j["collapse_geometry"]
        print(f"| {name} | {j['components_before']} → {j['components_after']} | {c['hexes']}; {c['sj']['min']:.3f} / "
              f"{c['sj']['mean']:.3f}; {c['inverted']}; {c['hausdorff_ratio']:.4f} | {j['hexes_after']}; "
              f"{j['sj_after']['min']:.3f} / {j['sj_after']['mean']:.3f}; {j['hausdorff_ratio']:.4f} | "
              f"{j['seconds']:.0f} | {j['stopped']} |")
    print()


def correction_table(args):
    print("| mesh | removal | components | removed (skipped) | patches original / diagonal / trigonal | hexes | SJ min / mean | Hausdorff | inverted | seconds | stopped |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name in CORRECTION:
        for removal in ("collapse", "correction"):
            j = align_run(args, name, removal, ["--removal", removal])
            c = j.get("correction")
            patches = "-"
            skipped = ""
            if c:
                steps = c["steps"][: j["candidates_removed"]]
                patches = " / ".join(str(sum(s["configurations"][t] for s in steps)) for t in ("original", "diagonal", "trigonal"))
                skipped = f" ({len(c['skipped'])})"
            print(f"| {name} | {removal} | {j['components_before']} → {j['components_after']} | "
                  f"{j['candidates_removed']}{skipped} | {patches} | {j['hexes_before']} → {j['hexes_after']} | "
                  f"{j['sj_after']['min']:.3f} / {j['sj_after']['mean']:.3f} | {j['hausdorff_ratio']:.4f} | "
                  f"{j['inverted_after']} | {j['seconds']:.0f} | {j['stopped']} |")
    print()


def reparameterized_runs(args):
    """(name, kind, JSON) of each remesh run and each correction align run that re-meshed (a removal kept)."""
    runs = [(name, "remesh", lambda name=name: remesh_run(args, name)) for name in REMESH]
    runs += [(name, "align", lambda name=name: align_run(args, name, "correction", ["--removal", "correction"]))
             for name in CORRECTION]
    for name, kind, json_of in runs:
        j = json_of()
        if j.get("structure_optimization") is None or j.get("candidates_removed", 1) == 0:
            continue
        yield os.path.basename(name).removesuffix(".mesh"), kind, j


def shape_table(args):
    """The shape optimization (geometry/shape.h) of each remesh and correction align run."""
    print("| mesh | run | kept | SJ min before → after | SJ mean before → after | vertices put back | seconds (energy + guard + mean) |")
    print("|---|---|---|---|---|---|---|")
    for name, kind, j in reparameterized_runs(args):
        d = j["shape_optimization"]
        t = d["seconds"]
        kept = ("yes" if d["kept"] else "no (Hausdorff)") if d["ran"] else "not run (inverted)"
        print(f"| {name} | {kind} | {kept} | {d['sj_before']['min']:.3f} → {d['sj_after']['min']:.3f} | "
              f"{d['sj_before']['mean']:.4f} → {d['sj_after']['mean']:.4f} | {d['reverted_vertices']} | "
              f"{t['energy'] + t['guard'] + t['mean']:.1f} ({t['energy']:.1f} + {t['guard']:.1f} + {t['mean']:.1f}) |")
    print()


def domains_table(args):
    """The structure optimization (§5.3) of each remesh and correction align run."""
    print("| mesh | run | edge + face domains | passes | taken / refused (folded, outside, no better) | SJ min before → after | SJ mean before → after | seconds |")
    print("|---|---|---|---|---|---|---|---|")
    for name, kind, j in reparameterized_runs(args):
        d = j["structure_optimization"]
        f = d["refused"]
        print(f"| {name} | {kind} | {d['edge_domains']} + {d['face_domains']} | {d['passes']} | "
              f"{d['taken']} / {f['folded'] + f['clamped'] + f['no_better']} ({f['folded']}, {f['clamped']}, {f['no_better']}) | "
              f"{d['sj_before']['min']:.3f} → {d['sj_after']['min']:.3f} | {d['sj_before']['mean']:.4f} → {d['sj_after']['mean']:.4f} | "
              f"{d['seconds']:.1f} |")
    print()


if __name__ == "__main__":
    main()
