#!/usr/bin/env python3
"""Runs gcparam on public meshes and prints what its input path did with each one,
as the rows of the table in the user manual (section "Reading Meshes").

    python3 scripts/input_table.py GCPARAM OUTDIR FOLDER... > table.txt

Each distinct file (by content; the name of its first occurrence) is run once
as is, and once more with --repair if the first run refused it for a reason
the repair addresses. The columns: the file, what the reader read (format,
points, faces, notes), the input preparation (triangulated faces, unused
points) and the validation's verdict without --repair, what --repair did
(its steps with counts), and the result of the run that went furthest (the
method and, for a map, its flipped faces as the report gives them).
"""
import hashlib
import json
import os
import subprocess
import sys

REPAIRABLE = {"An edge is shared by more than two faces", "A vertex is non-manifold (its faces form more than one fan)",
              "The faces are not consistently oriented", "A face is degenerate (collinear or repeated vertices)",
              "The mesh has more than one connected component", "The input has a face that is not a triangle"}


def run(gcparam, mesh, out, tag, extra):
    report = os.path.join(out, tag + ".json")
    if os.path.exists(report):
        os.remove(report)
    try:
        p = subprocess.run([gcparam, mesh, "--report", report] + extra, stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, timeout=600)
    except subprocess.TimeoutExpired:
        return "timeout", {}
    try:
        with open(report) as f:
            return p.returncode, json.load(f)
    except (OSError, ValueError):
        # No report (a crash): what the terminal said before it.
        lines = p.stdout.decode("utf-8", "replace").splitlines()
        return p.returncode, {"stdout": lines}


def read_cell(r):
    i = r.get("input", {})
    if "stdout" in r:
        return "(no report)"
    if "file_points" not in i:
        return i.get("format", "") or "-"
    text = "%s, %s points, %s faces" % (i.get("format"), i["file_points"], i["file_faces"])
    for note in i.get("notes", []):
        if "triangle strip" in note:
            text += "; triangle strips decoded"
        elif "span several lines" in note:
            text += "; faces over several lines"
        else:
            text += "; " + note
    return text


def preparation_cell(r):
    i = r.get("input", {})
    parts = []
    if i.get("triangulated_faces"):
        parts.append("%d polygons triangulated" % i["triangulated_faces"])
    if i.get("non_simple_faces"):
        parts.append("%d not simple" % i["non_simple_faces"])
    if i.get("unused_points"):
        parts.append("%d unused points ignored" % i["unused_points"])
    return ", ".join(parts) or "-"


def verdict(r):
    # The pipeline writes (and prints) the topology once the input is valid.
    if "stdout" in r:
        return "valid" if any(line.startswith("vertices ") for line in r["stdout"]) else "-"
    return "valid" if "vertices" in r.get("input", {}) else r.get("status", "-")


def count(n, one, many=None):
    return "%d %s" % (n, one if n == 1 else (many or one + "s"))


def repair_cell(r):
    steps = r.get("repair", {}).get("steps", [])
    parts = []
    for s in steps:
        name = s["step"]
        if name == "merge_points" and s["merged_points"]:
            parts.append("%d points merged" % s["merged_points"])
        elif name == "remove_faces_repeating_a_vertex" and s["removed_faces"]:
            parts.append("%d faces repeating a vertex removed" % s["removed_faces"])
        elif name == "orient" and s["flipped_faces"]:
            parts.append("%s flipped" % count(s["flipped_faces"], "face"))
        elif name == "split_non_manifold" and s["duplicated_points"]:
            split = []
            if s["non_manifold_edges"]:
                split.append(count(s["non_manifold_edges"], "non-manifold edge"))
            if s["non_manifold_vertices"]:
                split.append(count(s["non_manifold_vertices"], "non-manifold vertex", "non-manifold vertices"))
            parts.append("%s split (%s)" % (" and ".join(split), count(s["duplicated_points"], "copy", "copies")))
        elif name == "remove_degenerate_faces" and s["degenerate_faces"]:
            parts.append("%d of %s removed" % (s["degenerate_faces"] - s["left"], count(s["degenerate_faces"], "degenerate face")))
        elif name == "remove_needles" and s["needle_faces"]:
            parts.append("%d of %d needles removed" % (s["needle_faces"] - s["left"], s["needle_faces"]))
        elif name == "select_components" and len(s["component_sizes"]) > 1:
            sizes = s["component_sizes"]
            parts.append("largest of %d components kept (%d of %d triangles)" % (len(sizes), sizes[0], sum(sizes)))
    return ", ".join(parts) or "nothing to repair"


def result_cell(rc, r):
    if rc == "timeout":
        return "timeout"
    if rc < 0:
        last = r.get("stdout", ["-"])[-1] if r.get("stdout") else "-"
        return "crashed (signal %d) after '%s'" % (-rc, last.strip())
    status = r.get("status", "-")
    method = r.get("method", "")
    short = {"sphere map": "sphere", "disk map": "disk", "symmetric holomorphic forms": "forms (bordered)",
             "holomorphic forms of the closed": "forms (closed)"}
    for k, v in short.items():
        if method.startswith(k):
            method = v
    flipped = (r.get("distortion") or {}).get("flipped_faces")
    if status == "Success":
        text = "%s, genus %s" % (method, r.get("input", {}).get("genus"))
        if flipped is not None:
            text += ", %d flipped" % flipped
        return text
    return "exit %s: %s" % (rc, status)


def main():
    gcparam, out, folders = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(out, exist_ok=True)
    seen = {}
    files = []
    for folder in folders:
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            if not os.path.isfile(path) or name.endswith(".md"):
                continue
            digest = hashlib.sha256(open(path, "rb").read()).hexdigest()
            if digest in seen:
                continue
            seen[digest] = path
            files.append(path)
    print("| file | read | prepared | validation | --repair | result |")
    print("|---|---|---|---|---|---|")
    for path in files:
        tag = os.path.basename(path).replace(".", "_")
        rc, r = run(gcparam, path, out, tag, [])
        repair = "-"
        final_rc, final = rc, r
        if r.get("status") in REPAIRABLE:
            final_rc, final = run(gcparam, path, out, tag + "_repair", ["--repair"])
            repair = repair_cell(final)
        print("| `%s` | %s | %s | %s | %s | %s |" % (os.path.basename(path), read_cell(r), preparation_cell(r),
                                                    verdict(r), repair, result_cell(final_rc, final)))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
