#!/usr/bin/env python3
"""Adds seed inputs to a fuzz corpus: each seed as it is, a few truncations of it and a
few random edits (fixed random seed, so a rerun adds the same files). Files are named
by their SHA-1, as libFuzzer names what it finds. A seed argument "A+B" is a pair of
files joined by a NUL byte (the .ele/.node and .poly/.node targets read it so).
Usage: fuzz/make_corpus.py CORPUS_DIR [--edits N] [--max-bytes N] [--cuts F,F] SEED..."""
import argparse
import hashlib
import os
import random

ALPHABET = b"0123456789 .-+eE#\n\tx$9\"\0"
BIG = [b"99999999999999999999", b"4294967295", b"-1", b"1e308", b"nan", b"2147483648"]


def load(arg):
    return b"\0".join(open(p, "rb").read() for p in arg.split("+"))


def mutate(rng, b):
    b = bytearray(b)
    for _ in range(rng.randint(1, 4)):
        pos = rng.randrange(len(b) + 1)
        op = rng.randrange(6)
        if op == 0 and b and pos < len(b):
            b[pos] = rng.choice(ALPHABET)
        elif op == 1 and pos < len(b):
            del b[pos]
        elif op == 2:
            b[pos:pos] = bytes([rng.choice(ALPHABET)])
        elif op == 3:
            b[pos:pos] = rng.choice(BIG)
        elif op == 4:  # duplicate the line around pos
            s = b.rfind(b"\n", 0, pos) + 1
            e = b.find(b"\n", pos)
            e = len(b) if e < 0 else e + 1
            b[s:s] = b[s:e]
        else:  # delete the line around pos
            s = b.rfind(b"\n", 0, pos) + 1
            e = b.find(b"\n", pos)
            e = len(b) if e < 0 else e + 1
            del b[s:e]
    return bytes(b)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("corpus")
    ap.add_argument("--edits", type=int, default=4)
    ap.add_argument("--max-bytes", type=int, default=8192)
    ap.add_argument("--cuts", default="0.25,0.5,0.9", help="truncations, as fractions of the length")
    ap.add_argument("seeds", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.corpus, exist_ok=True)
    rng = random.Random(1)
    out = set()
    for arg in a.seeds:
        b = load(arg)[: a.max_bytes]
        out.add(b)
        for frac in [float(x) for x in a.cuts.split(",") if x]:
            out.add(b[: int(len(b) * frac)])
        for _ in range(a.edits):
            out.add(mutate(rng, b))
    for b in out:
        with open(os.path.join(a.corpus, hashlib.sha1(b).hexdigest()), "wb") as f:
            f.write(b)
    print(f"{a.corpus}: {len(os.listdir(a.corpus))} files")


if __name__ == "__main__":
    main()
