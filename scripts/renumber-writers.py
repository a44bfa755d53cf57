#!/usr/bin/env python3
"""Renumbers a network's training writers from one corpus's numbering to another's, by name.

A corpus numbers its writers by their place among the kept writers' names (meta.json,
"writer_names"), so a change to the cleaning renumbers them. A network with style vectors names
the rows of its writers' table by those numbers ("style_writers" in its header); before warm-
starting it on the new corpus with `penscript train --init FILE --init-keeps-writers`, its
numbers must be the new corpus's. Only the header changes; the weights are copied as they are.

  python3 scripts/renumber-writers.py MODEL OLD_CORPUS NEW_CORPUS OUT

A writer of the network whose name the new corpus lacks is an error (its row would be lost).
"""
import ast
import json
import struct
import sys

MAGIC = b"PSRNN\n\x1a\0"  # src/synth/rnn/model_file.cpp


def writer_names(corpus_dir):
    names = json.load(open(corpus_dir + "/meta.json"))["writer_names"]
    return ast.literal_eval(names) if isinstance(names, str) else names


def main(model, old_corpus, new_corpus, out):
    data = open(model, "rb").read()
    if not data.startswith(MAGIC):
        sys.exit(f"{model}: not a penscript network file")
    size = struct.unpack("<Q", data[len(MAGIC):len(MAGIC) + 8])[0]
    start = len(MAGIC) + 8
    header = json.loads(data[start:start + size])
    writers = header.get("style_writers")
    if not writers:
        sys.exit(f"{model}: no training writers' style vectors to renumber")
    old, new = writer_names(old_corpus), writer_names(new_corpus)
    place = {name: i for i, name in enumerate(new)}
    missing = [old[w] for w in writers if old[w] not in place]
    if missing:
        sys.exit(f"{new_corpus} lacks writers of {model}: {', '.join(missing[:5])}")
    header["style_writers"] = [place[old[w]] for w in writers]
    text = json.dumps(header, sort_keys=True, separators=(",", ":")).encode()
    with open(out, "wb") as f:
        f.write(MAGIC + struct.pack("<Q", len(text)) + text + data[start + size:])
    moved = sum(a != b for a, b in zip(writers, header["style_writers"]))
    print(f"wrote {out}: {len(writers)} writers, {moved} renumbered")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
