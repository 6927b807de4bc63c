#!/usr/bin/env python3
"""Scaling plot of hvisim benchmark results.

Usage:
  plot_scaling.py RESULT.json [RESULT.json ...] -o scaling.png

Each input is the output of `hvisim bench --json`: one JSON object with the keys
particles, steps, threads, particle_steps_per_second, bytes_per_particle, phases
(phase name -> seconds) and scene. It may also be a JSON-lines file (one such
object per line) or a JSON array of them.

Writes a PNG with two panels:
  left   seconds per step vs particles (log-log), one series per thread count, with a
         dashed ideal-linear line (time proportional to N) through each series'
         smallest-N point;
  right  particle-steps per second vs particles (log x), one series per thread count.
Prints a markdown table of the results to stdout.

Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib); exits with 77
when one is missing.
"""
import argparse
import json
import sys

try:
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    print(f"plot_scaling: {error}: no plot")
    sys.exit(77)


def load(path):
    """All result objects in one file: a JSON object, a JSON array or JSON lines."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    try:
        data = json.loads(text)
        return data if isinstance(data, list) else [data]
    except json.JSONDecodeError:
        return [json.loads(line) for line in text.splitlines() if line.strip()]


def seconds_per_step(r):
    return r["particles"] / r["particle_steps_per_second"]


def markdown_table(results):
    lines = ["| particles | threads | steps | M particle-steps/s | bytes/particle | s/step |",
             "|---:|---:|---:|---:|---:|---:|"]
    for r in results:
        lines.append(f"| {r['particles']} | {r['threads']} | {r['steps']} "
                     f"| {r['particle_steps_per_second'] / 1e6:.2f} "
                     f"| {r.get('bytes_per_particle') or float('nan'):.0f} "
                     f"| {seconds_per_step(r):.4g} |")
    return "\n".join(lines)


def plot(results, out):
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for threads in sorted({r["threads"] for r in results}):
        series = sorted((r for r in results if r["threads"] == threads), key=lambda r: r["particles"])
        n = np.array([r["particles"] for r in series], dtype=float)
        t = np.array([seconds_per_step(r) for r in series])
        pss = np.array([r["particle_steps_per_second"] for r in series])
        label = f"{threads} thread" + ("s" if threads != 1 else "")
        (line,) = left.loglog(n, t, "o-", label=label)
        left.loglog(n, t[0] * n / n[0], "--", color=line.get_color(), alpha=0.6,
                    label=f"ideal linear ({label})")
        right.semilogx(n, pss / 1e6, "o-", color=line.get_color(), label=label)
    left.set(xlabel="particles", ylabel="seconds per step", title="Time per step")
    right.set(xlabel="particles", ylabel="million particle-steps per second", title="Throughput")
    right.set_ylim(bottom=0)
    for ax in (left, right):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small")
    scenes = sorted({str(r.get("scene", "?")) for r in results})
    fig.suptitle("hvisim bench: " + ", ".join(scenes))
    fig.tight_layout()
    fig.savefig(out, dpi=130)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="+", help="hvisim bench --json output files (JSON or JSON lines)")
    parser.add_argument("-o", "--output", default="scaling.png", help="PNG to write (default: scaling.png)")
    args = parser.parse_args()

    results = [r for path in args.inputs for r in load(path)]
    if not results:
        sys.exit("plot_scaling: no results in the inputs")
    results.sort(key=lambda r: (r["threads"], r["particles"]))
    print(markdown_table(results))
    plot(results, args.output)
    print(f"\nwrote {args.output}")


if __name__ == "__main__":
    main()
