#!/usr/bin/env python3
"""Runs gcparam over generated inputs, as a careless user or an attacker
would, and counts the outcomes (issue 23's rerun):

    python3 test/fuzz/generated_run.py GCPARAM OUTDIR [COUNT] [SEED]

The inputs are mutations of the small meshes of data/ and of the regression
corpus test/fuzz/corpus/ (truncations, bad or huge indices and counts,
NaN/inf/1e300 coordinates, repeated, flipped and zero-area faces, scaled
copies, byte flips), half of them run with extra options. Each run is
classified as: sanitizer (a sanitizer report on standard error), crash (a
status outside 0-3, or a signal), hang (over the timeout), nan_success
(status 0 with a null, i.e. NaN, in the report), success, or rejection
(status 1, 2 or 3). The counts go to OUTDIR/summary.json; the inputs that
are not a success or a rejection are kept in OUTDIR/findings/.
"""
import json
import os
import random
import re
import shutil
import subprocess
import sys

gcparam, outdir = sys.argv[1], sys.argv[2]
count = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 2023)
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
timeout = 120

sources = []
for folder in (os.path.join(root, "data"), os.path.join(root, "test", "fuzz", "corpus")):
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        if os.path.splitext(name)[1] in (".off", ".obj", ".ply", ".stl", ".ts") and os.path.getsize(path) < 250000:
            with open(path, "rb") as f:
                sources.append((name, f.read()))

number = re.compile(rb"-?\d+(\.\d+)?([eE][-+]?\d+)?")


def mutate(data):
    kind = rng.randrange(9)
    if kind == 0:  # truncation
        return data[: rng.randrange(len(data) + 1)], "truncated"
    if kind == 1:  # byte flips
        b = bytearray(data)
        for _ in range(rng.randrange(1, 20)):
            if b:
                b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b), "bytes"
    matches = list(number.finditer(data))
    if not matches:
        return data + bytes(rng.randrange(256) for _ in range(64)), "appended"
    if kind <= 5:  # replace some numbers (counts, indices or coordinates)
        values = [b"nan", b"inf", b"-inf", b"1e300", b"-1e300", b"1e-150", b"1e150", b"0", b"-1", b"999999999",
                  b"4294967296", b"18446744073709551616", b"1e400", b"3.5", b"-7"]
        out, last = [], 0
        chosen = sorted(rng.sample(range(len(matches)), min(len(matches), rng.randrange(1, 6))))
        for i in chosen:
            m = matches[i]
            out += [data[last:m.start()], rng.choice(values)]
            last = m.end()
        out.append(data[last:])
        return b"".join(out), "numbers"
    lines = data.split(b"\n")
    if kind == 6:  # repeated or dropped lines (faces, vertices)
        i = rng.randrange(len(lines))
        if rng.random() < 0.5:
            lines.insert(i, lines[rng.randrange(len(lines))])
        else:
            del lines[i]
        return b"\n".join(lines), "lines"
    if kind == 7:  # a face flipped or made zero-area (its indices reversed or repeated)
        faces = [i for i, l in enumerate(lines) if l.startswith(b"f ") or re.match(rb"^3 \d+ \d+ \d+", l)]
        if faces:
            i = rng.choice(faces)
            parts = lines[i].split()
            if rng.random() < 0.5:
                parts = parts[:1] + parts[1:][::-1]
            elif len(parts) >= 4:
                parts[-1] = parts[-2]
            lines[i] = b" ".join(parts)
        return b"\n".join(lines), "faces"
    # scale every number by a huge or tiny factor
    factor = rng.choice([1e-150, 1e150, 1e-300, 1e200])
    def scale(m):
        try:
            v = float(m.group(0))
        except ValueError:
            return m.group(0)
        return repr(v * factor).encode() if b"." in m.group(0) else m.group(0)
    return number.sub(scale, data), "scaled"


option_sets = [[], ["--repair"], ["--form", "optimal"], ["--atlas"], ["--form", "2"], ["--solver", "cg"],
               ["--solver", "ldlt"], ["--components", "all"], ["--merge-points", "0", "--repair"],
               ["--auto-holes", "2"], ["--angle-optimization", "always"], ["--exact-complex-structure"],
               ["--form", "nan,nan"], ["--form", "1,0,0,1"], ["--geometry-image", "16", "OUT/gi"]]

os.makedirs(os.path.join(outdir, "findings"), exist_ok=True)
counts = {k: 0 for k in ("sanitizer", "crash", "hang", "nan_success", "success_with_stderr", "success", "rejection")}
records = []
for n in range(count):
    name, data = rng.choice(sources)
    mutated, kind = mutate(data)
    ext = os.path.splitext(name)[1]
    path = os.path.join(outdir, f"input{ext}")
    with open(path, "wb") as f:
        f.write(mutated)
    options = rng.choice(option_sets[1:]) if rng.random() < 0.5 else []
    options = [o.replace("OUT", outdir) for o in options]
    report = os.path.join(outdir, "report.json")
    if os.path.exists(report):
        os.remove(report)
    command = [gcparam, path, "--report", report, "--uv", os.path.join(outdir, "uv.obj")] + options
    try:
        run = subprocess.run(command, capture_output=True, timeout=timeout)
        rc, err = run.returncode, run.stderr.decode("utf-8", "replace")
        if "Sanitizer" in err or "runtime error:" in err:
            outcome = "sanitizer"
        elif rc not in (0, 1, 2, 3):
            outcome = "crash"
        elif rc == 0:
            text = open(report).read() if os.path.exists(report) else ""
            outcome = "nan_success" if re.search(r": null", text) else ("success_with_stderr" if err.strip() else "success")
        else:
            outcome = "rejection"
    except subprocess.TimeoutExpired:
        rc, err, outcome = None, "", "hang"
    counts[outcome] += 1
    if outcome not in ("success", "rejection"):
        kept = os.path.join(outdir, "findings", f"{n:05d}_{outcome}{ext}")
        shutil.copyfile(path, kept)
        records.append({"input": kept, "source": name, "mutation": kind, "options": options, "rc": rc,
                        "outcome": outcome, "stderr": err[-2000:]})
    if (n + 1) % 100 == 0:
        print(n + 1, counts, flush=True)

summary = {"inputs": count, "counts": counts, "findings": records}
with open(os.path.join(outdir, "summary.json"), "w") as f:
    json.dump(summary, f, indent=1)
print(json.dumps(counts))
