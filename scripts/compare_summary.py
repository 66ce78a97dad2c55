#!/usr/bin/env python3
"""Prints the measures of `cfacs compare` documents as a Markdown table.

Python 3 standard library only. One row per method of each FILE given
(a comparison document): outcome, achieved epsilon, max |change|, the
curvature bias (mean signed change of the analytic curvature) over the
LE, midchord and TE regions, curvature extrema of the surface after,
blending after (total variation over the four points at each segment
end; "-" where the step has no such end), change of the maximum
thickness, and the step's time. Used for docs/comparison.md.
"""

import json
import sys


def g(v, spec="%.3g"):
    return "-" if v is None else spec % v


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: compare_summary.py FILE.json...")
    print("| run | method | outcome | E | max change | bias LE | "
          "bias mid | bias TE | extrema | blend start | blend end | "
          "max t change | ms |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
        for m in doc["methods"]:
            st = m["step"]
            bias = {b["region"]: b["mean_change"] for b in m["curvature_bias"]}
            blend = {b["end"]: b["after"] for b in m["blending"]}
            ext = m["curvature_extrema"]
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %d -> %d | %s | "
                  "%s | %s | %s |"
                  % (name, m["method"], st["outcome"],
                     g(st["epsilon_achieved"], "%.4g"),
                     g(m["geometry"]["max_abs_change"], "%.2e"),
                     g(bias.get("le")), g(bias.get("midchord")),
                     g(bias.get("te")), ext["surface_before"],
                     ext["surface_after"], g(blend.get("start")),
                     g(blend.get("end")),
                     g(m["max_thickness"]["change"], "%.1e"),
                     g(m["elapsed_ms"], "%.2f")))


if __name__ == "__main__":
    main()
