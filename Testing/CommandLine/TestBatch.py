# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""`spectral-watermark batch`: a folder tree of bundled meshes, with one broken file and one name
in two folders. Checks the manifest and the files, that a rerun does nothing, that a changed or
missing file is redone, that a file the command did not write is not replaced, and that a run
killed at any moment and started again finishes with every file right.

With MPIEXEC (the `mpi` test), the same folder under `MPIEXEC -n 2`: the files and the
manifest's hashes are those of the serial run, bit for bit, both ranks work, a rerun does
nothing, and a run killed halfway and started again finishes with every file right."""

import csv
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)


program, data = sys.argv[1:3]
mpiexec = sys.argv[3] if len(sys.argv) > 3 else None
# Open MPI refuses to run as root unless told (the CI machine's user).
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
root = tempfile.mkdtemp(prefix="swm-batch-")
inputs = os.path.join(root, "in")
out = os.path.join(root, "out")
os.makedirs(os.path.join(inputs, "small"))
os.makedirs(os.path.join(inputs, "more", "deeper"))
shutil.copy(os.path.join(data, "elephant_cgal_2775v.off"), os.path.join(inputs, "small", "mesh.off"))
shutil.copy(os.path.join(data, "bunny_libigl_3485v.off"), os.path.join(inputs, "more", "mesh.off"))
shutil.copy(os.path.join(data, "spot_triangulated.obj"), os.path.join(inputs, "more", "deeper", "spot.obj"))
with open(os.path.join(inputs, "more", "broken.ply"), "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex 3\nend_header\n0 0\n")
with open(os.path.join(inputs, "notes.txt"), "w") as f:
    f.write("not a mesh: not read\n")
good = ["more/deeper/spot.obj", "more/mesh.off", "small/mesh.off"]


def batch_command(folder, *options, ranks=1):
    launch = [mpiexec, "-n", str(ranks)] if ranks > 1 else []
    return launch + [program, "batch", inputs, folder, "--key", "batch key", *options]


def batch(*options, folder=None, ranks=1):
    return subprocess.run(batch_command(folder or out, *options, ranks=ranks), text=True,
                          capture_output=True, timeout=600)


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def manifest(folder=None):
    with open(os.path.join(folder or out, "manifest.json")) as f:
        return {entry["input"]: entry for entry in json.load(f)["files"]}


def check_complete(messages):
    """Every good file is ok, its hashes are its files', and its message reads back."""
    entries = manifest()
    check(sorted(entries) == sorted(good + ["more/broken.ply"]), sorted(entries))
    broken = entries["more/broken.ply"]
    check(broken["status"] == "failed" and broken["error"] != "", broken)
    for name in good:
        e = entries[name]
        check(e["status"] == "ok" and e["error"] == "" and e["message"] == messages[name], e)
        check(e["output"] == "published/" + name and e["reference"] == "references/" + name + ".vtp", e)
        check(e["input_sha256"] == sha256(os.path.join(inputs, name)), e)
        check(e["output_sha256"] == sha256(os.path.join(out, e["output"])), e)
        check(e["reference_sha256"] == sha256(os.path.join(out, e["reference"])), e)
        check(0.0 < e["mrms"] < 0.001 and e["seconds"] > 0.0, e)
        read = subprocess.run([program, "extract", os.path.join(out, e["output"]), "--reference",
                               os.path.join(out, e["reference"]), "--key", "batch key",
                               "--expect", messages[name], "--json"],
                              text=True, capture_output=True)
        check(read.returncode == 0, read.stderr)
        found = json.loads(read.stdout)
        check(found["bit_errors"] == 0 and found["detected"], (name, found))
    return entries


def serial_checks():
    # The first run: the broken file fails alone, and the command says so.
    first = batch("--message", "0xc0ffee")
    print(first.stdout, first.stderr)
    check(first.returncode == 1 and "1 of 4 meshes failed" in first.stderr, first.stderr)
    same = {name: "0xc0ffee" for name in good}
    entries = check_complete(same)
    check("broken.ply" in entries["more/broken.ply"]["error"], entries["more/broken.ply"])

    # A rerun does nothing: every good file is skipped and left as it was.
    times = {name: os.stat(os.path.join(out, "published", name)).st_mtime_ns for name in good}
    again = batch("--message", "0xc0ffee")
    check(again.stdout.count("already watermarked, unchanged") == 3, again.stdout)
    check(all(os.stat(os.path.join(out, "published", n)).st_mtime_ns == t for n, t in times.items()),
          "a rerun rewrote a finished file")

    # A changed input and a missing output are redone; nothing else is.
    shutil.copy(os.path.join(data, "elephant_cgal_2775v.off"), os.path.join(inputs, "more", "mesh.off"))
    os.remove(os.path.join(out, "published", "more", "deeper", "spot.obj"))
    redo = batch("--message", "0xc0ffee")
    check(redo.stdout.count("already watermarked, unchanged") == 1, redo.stdout)
    check(redo.stdout.count(": watermarked, MRMS") == 2, redo.stdout)
    check_complete(same)

    # A file there that the command did not write is not replaced without --force.
    os.remove(os.path.join(out, "manifest.json"))
    kept = batch("--message", "0xc0ffee")
    check(kept.returncode == 1 and "does not say that this command wrote it" in kept.stdout, kept.stdout)
    forced = batch("--message", "0xc0ffee", "--force")
    check(forced.returncode == 1 and forced.stdout.count(": watermarked, MRMS") == 3, forced.stdout)

    # A message per file from a CSV file; a file it leaves out fails, and one it names that is not
    # there is refused up front.
    messages_file = os.path.join(root, "messages.csv")
    per_file = {"small/mesh.off": "0x1234", "more/mesh.off": "0xabcdef", "more/deeper/spot.obj": "0x0f0f"}
    with open(messages_file, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["input", "message"])
        for name, message in per_file.items():
            writer.writerow([name, message])
    each = batch("--messages", messages_file)
    check(each.returncode == 1 and each.stdout.count(": watermarked, MRMS") == 3, each.stdout)
    check("no message for it in" in manifest()["more/broken.ply"]["error"], manifest())
    check_complete(per_file)
    with open(messages_file, "a") as f:
        f.write("small/absent.off,0x1\n")
    absent = batch("--messages", messages_file)
    check(absent.returncode == 1 and "small/absent.off, which is not a mesh" in absent.stderr,
          absent.stderr)
    with open(messages_file, "w") as f:
        f.write("input,message\n")
        f.writelines("%s,%s\n" % item for item in per_file.items())

    # Killed at moments spread over a run, then started again: every file ends right.
    for delay in (0.4, 1.2):
        shutil.rmtree(out)
        run = subprocess.Popen([program, "batch", inputs, out, "--key", "batch key", "--messages",
                                messages_file], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        run.send_signal(signal.SIGKILL)
        run.wait()
        resumed = batch("--messages", messages_file)
        check(resumed.returncode == 1 and "1 of 4 meshes failed" in resumed.stderr,
              (delay, resumed.stdout, resumed.stderr))
        check_complete(per_file)

    # batch-extract: a published mesh where the manifest puts it is read against its own
    # reference; the same mesh under another name, and an unmarked mesh, against every one.
    suspects = os.path.join(root, "suspects")
    os.makedirs(os.path.join(suspects, "small"))
    os.makedirs(os.path.join(suspects, "elsewhere"))
    shutil.copy(os.path.join(out, "published", "small", "mesh.off"),
                os.path.join(suspects, "small", "mesh.off"))
    shutil.copy(os.path.join(out, "published", "more", "deeper", "spot.obj"),
                os.path.join(suspects, "elsewhere", "renamed.obj"))
    shutil.copy(os.path.join(data, "bunny_libigl_3485v.off"),
                os.path.join(suspects, "elsewhere", "unmarked.off"))
    found = subprocess.run([program, "batch-extract", suspects, out, "--key", "batch key",
                            "--json"], text=True, capture_output=True, timeout=600)
    check(found.returncode == 0, found.stderr)
    reports = {r["suspect"]: r for r in json.loads(found.stdout)["suspects"]}
    check(sorted(reports) == ["elsewhere/renamed.obj", "elsewhere/unmarked.off",
                              "small/mesh.off"], reports)
    own = reports["small/mesh.off"]
    check(own["matched_by"] == "manifest" and len(own["readings"]) == 1, own)
    check(own["readings"][0]["detected"] and own["readings"][0]["verified"]
          and own["readings"][0]["message"] == per_file["small/mesh.off"]
          and own["readings"][0]["list_rank"] == 0, own)
    renamed = reports["elsewhere/renamed.obj"]
    check(renamed["matched_by"] == "search" and len(renamed["readings"]) == 3, renamed)
    carried = [r for r in renamed["readings"] if r["detected"]]
    check([r["reference"] for r in carried] == ["references/more/deeper/spot.obj.vtp"]
          and carried[0]["verified"] and carried[0]["message"] == per_file["more/deeper/spot.obj"],
          renamed)
    unmarked = reports["elsewhere/unmarked.off"]
    check(len(unmarked["readings"]) == 3 and not any(r["detected"] for r in unmarked["readings"])
          and all(r["list_rank"] == -1 for r in unmarked["readings"]), unmarked)


def mpi_checks():
    """The same folder on two ranks: the serial run's files, bit for bit."""
    messages = {name: "0xc0ffee" for name in good}
    serial = os.path.join(root, "serial")
    alone = batch("--message", "0xc0ffee", folder=serial)
    check(alone.returncode == 1, alone.stderr)
    both = batch("--message", "0xc0ffee", ranks=2)
    print(both.stdout, both.stderr)
    check(both.returncode != 0 and "1 of 4 meshes failed" in both.stderr, both.stderr)
    check(" on rank 1, MRMS" in both.stdout, "rank 1 did no file: " + both.stdout)
    expected = manifest(serial)
    check_complete(messages)
    for name, entry in manifest().items():
        for field in ("status", "output_sha256", "reference_sha256", "message"):
            check(entry[field] == expected[name][field], (name, field, entry, expected[name]))
    again = batch("--message", "0xc0ffee", ranks=2)
    check(again.stdout.count("already watermarked, unchanged") == 3, again.stdout)
    for delay in (0.5, 1.2):
        shutil.rmtree(out)
        run = subprocess.Popen(batch_command(out, "--message", "0xc0ffee", ranks=2),
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        run.send_signal(signal.SIGTERM)  # mpirun passes it on to the ranks
        run.wait(timeout=60)
        resumed = batch("--message", "0xc0ffee", ranks=2)
        check(resumed.returncode != 0 and "1 of 4 meshes failed" in resumed.stderr,
              (delay, resumed.stdout, resumed.stderr))
        check_complete(messages)
        for name, entry in manifest().items():
            check(entry["output_sha256"] == expected[name]["output_sha256"], (delay, name))


if mpiexec:
    mpi_checks()
    print("batch on 2 ranks: the serial run's files, resumption and kills are right")
    sys.exit(0)
serial_checks()

# Folders inside each other are refused.
inside = subprocess.run([program, "batch", inputs, os.path.join(inputs, "out"), "--key", "k",
                         "--message", "0x1"], text=True, capture_output=True)
check(inside.returncode == 1 and "must not lie inside each other" in inside.stderr, inside.stderr)

# A linked file is mirrored where the link lies, not where it leads: its outputs stay inside
# OUTPUT_DIR, and the folder the link leads to gets nothing.
linked_in = os.path.join(root, "linked", "in")
linked_out = os.path.join(root, "linked", "out")
os.makedirs(os.path.join(linked_in, "sub"))
target_folder = os.path.join(root, "linked", "elsewhere")
os.makedirs(target_folder)
shutil.copy(os.path.join(data, "elephant_cgal_2775v.off"), os.path.join(target_folder, "e.off"))
os.symlink(os.path.join(target_folder, "e.off"), os.path.join(linked_in, "sub", "link.off"))
before = sorted(os.listdir(os.path.join(root, "linked")))
linked = subprocess.run([program, "batch", linked_in, linked_out, "--key", "k", "--message",
                         "0x1"], text=True, capture_output=True, timeout=600)
check(linked.returncode == 0, linked.stderr)
with open(os.path.join(linked_out, "manifest.json")) as f:
    linked_entries = json.load(f)["files"]
check([(e["input"], e["output"], e["reference"]) for e in linked_entries]
      == [("sub/link.off", "published/sub/link.off", "references/sub/link.off.vtp")], linked_entries)
check(os.path.isfile(os.path.join(linked_out, "published", "sub", "link.off")), linked.stdout)
check(os.listdir(target_folder) == ["e.off"] and sorted(os.listdir(os.path.join(root, "linked")))
      == sorted(before + ["out"]), "the batch wrote outside OUTPUT_DIR")
print("batch: manifest, files, resumption, kills, links and refusals are right")
