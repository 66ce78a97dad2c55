#!/usr/bin/env bash
# Regenerates the figures and tables of docs/comparison.md: runs the
# `cfacs compare` commands shown there on the shipped airfoil files,
# writes the comparison documents to OUT (default build/comparison), the
# SVG figures to docs/img/ (scripts/plot_compare.py) and prints the
# tables (scripts/compare_summary.py). Needs build/cfacs (make) and
# python3 (standard library only).
# Usage: scripts/comparison-figures.sh [BUILD] [OUT]
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/comparison}
cfacs=$build/cfacs
af=tests/data/airfoils
mkdir -p "$out" docs/img
run() { # NAME STEP [METHODS] FILE: one comparison document
    local name=$1 step=$2 methods=$3 file=$4 rc=0
    "$cfacs" compare --step "$step" ${methods:+--methods "$methods"} \
        -o "$out/$name.json" "$af/$file" || rc=$?
    # 1: a method did not reach epsilon (an outcome; the document is there)
    [ "$rc" -le 1 ] || exit "$rc"
}

# Fig. 5: the smoothing spline flattens the lower-surface TE curvature.
run te-bias '{"surface":"lower","epsilon":0.01}' "" sc20714.dat
# Fig. 3: knot reduction on the TE-clustered RAE 2822 lower surface.
run knots-auto '{"surface":"lower","epsilon":0.01,"knot_reduction":"auto"}' cfacs rae2822.dat
run knots-off '{"surface":"lower","epsilon":0.01,"knot_reduction":"off"}' cfacs rae2822.dat
# Fig. 11: segment-end bumps of local smoothing.
run segment-sc20714 '{"surface":"upper","epsilon":0.02,"segment":[0.04,0.5]}' cfacs,cdisc sc20714.dat
run segment-rae2822 '{"surface":"upper","epsilon":0.0005,"segment":[0.3,0.7]}' cfacs,cdisc rae2822.dat

plot=scripts/plot_compare.py
d=$out
python3 $plot -o docs/img/te-bias.svg --xmin 0.5 \
    --title "NASA SC(2)-0714 lower surface, full chord, epsilon 0.01" \
    "$d/te-bias.json:input:original" "$d/te-bias.json:cfacs:CFACS" \
    "$d/te-bias.json:smoothing_spline:smoothing spline"
python3 $plot -o docs/img/knot-reduction.svg --xmin 0.85 \
    --title "RAE 2822 lower surface near the TE, CFACS, epsilon 0.01" \
    "$d/knots-auto.json:input:original" \
    "$d/knots-auto.json:cfacs:knot reduction auto" \
    "$d/knots-off.json:cfacs:knot reduction off"
python3 $plot -o docs/img/segment-ends.svg --segment --xmin 0.15 --xmax 0.85 \
    --title "RAE 2822 upper surface, segment 0.3-0.7, epsilon 0.0005" \
    "$d/segment-rae2822.json:input:original" \
    "$d/segment-rae2822.json:cfacs:CFACS" \
    "$d/segment-rae2822.json:cdisc:CDISC"
python3 $plot -o docs/img/segment-start-sc20714.svg --segment --xmin 0 \
    --xmax 0.12 \
    --title "NASA SC(2)-0714 upper surface, segment 0.04-0.5, epsilon 0.02" \
    "$d/segment-sc20714.json:input:original" \
    "$d/segment-sc20714.json:cfacs:CFACS" \
    "$d/segment-sc20714.json:cdisc:CDISC"
python3 scripts/compare_summary.py "$d"/te-bias.json "$d"/knots-auto.json \
    "$d"/knots-off.json "$d"/segment-sc20714.json "$d"/segment-rae2822.json
