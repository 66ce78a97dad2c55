#!/usr/bin/env python3
"""Plots curvature profiles from `cfacs compare` documents as SVG.

Python 3 standard library only. Each SERIES is FILE:WHAT[:LABEL], where
FILE is a comparison document (the JSON `cfacs compare` writes), WHAT is
"input" (the surface before smoothing) or a method name of that document
(cfacs, smoothing_spline, cdisc), and LABEL the legend text (default:
WHAT). The curvature is the document's analytic curvature unless
--three-point is given. Example (docs/comparison.md):

    scripts/plot_compare.py -o docs/img/fig5.svg --xmin 0.6 \\
        --title "SC(2)-0714 lower surface, epsilon 0.01" \\
        fig5.json:input:original fig5.json:cfacs:CFACS \\
        fig5.json:smoothing_spline:"smoothing spline"
"""

import argparse
import json
import math
import sys

COLORS = {"input": "#888888", "cfacs": "#1f5fbf",
          "smoothing_spline": "#d9711c", "cdisc": "#2a9d3a"}
EXTRA = ["#b8262e", "#7b3fa8", "#2aa5b0", "#8c6d1f"]
W, H = 720, 420                 # canvas
L, R, T, B = 70, 20, 40, 50     # margins: left, right, top, bottom


def nice_ticks(lo, hi, n=6):
    """About n round tick values covering [lo, hi]."""
    span = hi - lo if hi > lo else 1.0
    raw = span / n
    mag = 10 ** math.floor(math.log10(raw))
    step = min((m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw),
               default=10 * mag)
    first = math.ceil(lo / step - 1e-9) * step
    ticks, v = [], first
    while v <= hi + 1e-9 * step:
        ticks.append(round(v, 12))
        v += step
    return ticks


def fmt(v):
    return ("%.4g" % v).replace("-", "\u2212")


def load_series(spec, three_point):
    parts = spec.split(":")
    if len(parts) < 2:
        sys.exit("plot_compare: series must be FILE:WHAT[:LABEL]: " + spec)
    path, what = parts[0], parts[1]
    label = ":".join(parts[2:]) if len(parts) > 2 else what
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    key = "curvature_three_point" if three_point else "curvature"
    x = doc["airfoil"]["x"]
    if what == "input":
        k = doc["airfoil"][key]
    else:
        found = [m for m in doc["methods"] if m["method"] == what]
        if not found:
            sys.exit("plot_compare: %s has no method %s" % (path, what))
        k = found[0][key]
    return {"doc": doc, "what": what, "label": label,
            "points": list(zip(x, k))}


def polyline(pts, sx, sy, color, width, dash):
    """SVG polylines through pts, broken at missing values."""
    out, run = [], []
    for x, k in pts + [(None, None)]:
        if x is None or k is None or not math.isfinite(k):
            if len(run) > 1:
                out.append('<polyline fill="none" stroke="%s" '
                           'stroke-width="%s"%s points="%s"/>'
                           % (color, width,
                              ' stroke-dasharray="%s"' % dash if dash else "",
                              " ".join("%.2f,%.2f" % p for p in run)))
            run = []
        else:
            run.append((sx(x), sy(k)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("series", nargs="+", help="FILE:WHAT[:LABEL]")
    ap.add_argument("-o", "--out", required=True, help="SVG file to write")
    ap.add_argument("--title", default="")
    ap.add_argument("--xmin", type=float, default=0.0)
    ap.add_argument("--xmax", type=float, default=1.0)
    ap.add_argument("--ymin", type=float)
    ap.add_argument("--ymax", type=float)
    ap.add_argument("--three-point", action="store_true",
                    help="plot the three-point curvature")
    ap.add_argument("--segment", action="store_true",
                    help="mark the step's segment ends")
    a = ap.parse_args()

    series = [load_series(s, a.three_point) for s in a.series]
    inside = [k for s in series for x, k in s["points"]
              if k is not None and a.xmin <= x <= a.xmax]
    if not inside:
        sys.exit("plot_compare: no point in the x range")
    ymin = a.ymin if a.ymin is not None else min(inside)
    ymax = a.ymax if a.ymax is not None else max(inside)
    if ymax <= ymin:
        ymax = ymin + 1.0
    pad = 0.04 * (ymax - ymin)
    if a.ymin is None:
        ymin -= pad
    if a.ymax is None:
        ymax += pad

    def sx(x):
        return L + (x - a.xmin) / (a.xmax - a.xmin) * (W - L - R)

    def sy(k):
        k = min(max(k, ymin), ymax)
        return H - B - (k - ymin) / (ymax - ymin) * (H - T - B)

    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'viewBox="0 0 %d %d" font-family="sans-serif" font-size="12">'
           % (W, H, W, H),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="22" font-size="14">%s</text>'
           % (L, a.title.replace("&", "&amp;").replace("<", "&lt;"))]
    for t in nice_ticks(a.xmin, a.xmax):
        svg.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" '
                   'stroke="#e4e4e4"/>' % (sx(t), T, sx(t), H - B))
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">%s</text>'
                   % (sx(t), H - B + 16, fmt(t)))
    for t in nice_ticks(ymin, ymax):
        svg.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" '
                   'stroke="#e4e4e4"/>' % (L, sy(t), W - R, sy(t)))
        svg.append('<text x="%d" y="%.1f" text-anchor="end">%s</text>'
                   % (L - 6, sy(t) + 4, fmt(t)))
    svg.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" '
               'stroke="black"/>' % (L, T, W - L - R, H - T - B))
    svg.append('<text x="%.1f" y="%d" text-anchor="middle">x/c</text>'
               % ((L + W - R) / 2, H - 12))
    svg.append('<text transform="translate(16,%.1f) rotate(-90)" '
               'text-anchor="middle">curvature (%s)</text>'
               % ((T + H - B) / 2,
                  "three-point" if a.three_point else "analytic"))
    if a.segment:
        seg = series[0]["doc"]["step"]["segment"]
        for xs in seg:
            if a.xmin < xs < a.xmax:
                svg.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" '
                           'stroke="black" stroke-dasharray="2,3"/>'
                           % (sx(xs), T, sx(xs), H - B))
    extra = iter(EXTRA)
    legend = []
    for i, s in enumerate(series):
        color = COLORS.get(s["what"]) if s["what"] not in \
            [t["what"] for t in series[:i]] else None
        color = color or next(extra, "#000000")
        pts = [(x, k) for x, k in s["points"] if a.xmin <= x <= a.xmax]
        if s["what"] == "input":
            svg += polyline(pts, sx, sy, color, 1, "3,2")
            for x, k in pts:
                if k is not None:
                    svg.append('<circle cx="%.2f" cy="%.2f" r="2" fill="%s"/>'
                               % (sx(x), sy(k), color))
        else:
            svg += polyline(pts, sx, sy, color, 2, None)
        legend.append((s["label"], color))
    for j, (label, color) in enumerate(legend):
        y = T + 16 + 18 * j
        svg.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" '
                   'stroke-width="2"/>' % (W - R - 190, y, W - R - 165, y,
                                            color))
        svg.append('<text x="%d" y="%d">%s</text>'
                   % (W - R - 158, y + 4,
                      label.replace("&", "&amp;").replace("<", "&lt;")))
    svg.append("</svg>")
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
