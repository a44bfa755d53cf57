#!/usr/bin/env python3
"""Candidates for a network's default style: the training lines Tesseract reads best.

    python3 bench/humanlike/pick_priming_lines.py [--corpus out/unipen-corpus] [--count 300]

Draws --count random training lines (seeded) of 28 to 60 printable ASCII characters, mostly
letters, with at least 14 different lowercase letters (a priming line should show most of a
hand), renders each as plain black strokes (rsvg-convert), reads it with Tesseract (--psm 13, one line) and prints the 15 with the lowest character error
rate: writer, line number in train.jsonl, text and what Tesseract read. The candidates are then
compared on tuning data with humanlike_bench --split valid and rnn_bench (docs/benchmarks.md,
"The default style for the network trained on people"); models/styles/unipen-12.json was the
first of them. A line is turned into a style file with its "text" and strokes in ink JSON.
"""
import argparse
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path

SCALE = 40 / 7.5  # pixels per mm: a 2.5 mm x-height is about 13 px, what Tesseract reads well


def usable(line):
    text = line["text"]
    if not 28 <= len(text) <= 60 or not all(32 <= ord(c) < 127 for c in text):
        return False
    lowercase = {c for c in text if c.islower()}
    return len(lowercase) >= 14 and sum(c.isalpha() for c in text) >= 0.75 * len(text)


def strokes_of(points):
    strokes, current = [], []
    for x, y, end in points:
        current.append((x, y))
        if end:
            strokes.append(current)
            current = []
    if current:
        strokes.append(current)
    return strokes


def write_svg(points, path):
    strokes = strokes_of(points)
    xs = [x for s in strokes for x, _ in s]
    ys = [y for s in strokes for _, y in s]
    x0, y0 = min(xs) - 2, min(ys) - 2
    width, height = (max(xs) - x0 + 2) * SCALE, (max(ys) - y0 + 2) * SCALE
    paths = "".join(
        '<path d="M%s"/>' % " L".join("%.2f %.2f" % ((x - x0) * SCALE, (y - y0) * SCALE) for x, y in s)
        for s in strokes)
    path.write_text(
        '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d"><g fill="none" '
        'stroke="black" stroke-width="2" stroke-linecap="round" stroke-linejoin="round">%s</g></svg>'
        % (width, height, paths))


def edit_distance(a, b):
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--corpus", default="out/unipen-corpus")
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    train = Path(args.corpus) / "train.jsonl"
    if not train.exists():
        sys.exit(f"{train} is missing: make the corpus with `penscript corpus --unipen DIR -o {args.corpus}`")
    lines = [json.loads(row) for row in train.open()]
    candidates = [(i, line) for i, line in enumerate(lines) if usable(line)]
    random.seed(args.seed)
    random.shuffle(candidates)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        svg, png = Path(tmp) / "line.svg", Path(tmp) / "line.png"
        for index, line in candidates[: args.count]:
            write_svg(line["points"], svg)
            subprocess.run(["rsvg-convert", "-b", "white", "-o", str(png), str(svg)], check=True)
            read = subprocess.run(["tesseract", str(png), "-", "--psm", "13"], capture_output=True,
                                  text=True, check=True).stdout.strip()
            cer = edit_distance(line["text"], read) / len(line["text"])
            results.append((cer, line["writer"], index, line["text"], read))
    results.sort()
    print(f"{len(candidates)} usable lines, {len(results)} read")
    for cer, writer, index, text, read in results[:15]:
        print(f"{cer:.3f}  writer {writer}  line {index}  {text!r} -> {read!r}")


if __name__ == "__main__":
    main()
