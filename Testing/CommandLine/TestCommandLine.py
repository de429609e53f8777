# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""spectral-watermark, as a user runs it: exit codes, messages and files."""

import json
import math
import os
import pty
import select
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

PROGRAM = sys.argv[1]
DATA = sys.argv[2]
BUNNY = os.path.join(DATA, "bunny_libigl_3485v.off")


def run(*args):
    return subprocess.run([PROGRAM, *args], capture_output=True, text=True, timeout=600)



def binary_ply_of_off(off_bytes):
    """A binary little-endian PLY of an OFF mesh's points and triangles."""
    lines = [l for l in off_bytes.decode().split("\n") if l.strip() and not l.startswith("#")]
    vertex_count, face_count = map(int, lines[1].split()[:2])
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
              "property float y\nproperty float z\nelement face %d\n"
              "property list uchar int vertex_indices\nend_header\n" % (vertex_count, face_count))
    body = b"".join(struct.pack("<3f", *map(float, l.split()[:3]))
                    for l in lines[2:2 + vertex_count])
    body += b"".join(struct.pack("<B3i", 3, *map(int, l.split()[1:4]))
                     for l in lines[2 + vertex_count:2 + vertex_count + face_count])
    return header.encode() + body

def run_in_terminal(args, interrupt_on=None):
    """Runs the program with standard error on a pseudo-terminal, as in a user's shell; sends
    Ctrl-C's signal once `interrupt_on` has appeared there. Returns the exit status and what
    standard error showed."""
    master, slave = pty.openpty()
    process = subprocess.Popen([PROGRAM, *args], stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    shown = b""
    interrupted = False
    deadline = time.monotonic() + 600
    while time.monotonic() < deadline:
        ready, _, _ = select.select([master], [], [], 0.2)
        if not ready:
            if process.poll() is not None:
                break
            continue
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the program closed the terminal's last writer: it ended
            break
        if not chunk:
            break
        shown += chunk
        if interrupt_on and not interrupted and interrupt_on.encode() in shown:
            process.send_signal(signal.SIGINT)
            interrupted = True
    process.wait(timeout=600)
    os.close(master)
    return process.returncode, shown.decode(errors="replace")


class CommandLine(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="swm-cli-")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def path(self, name):
        return os.path.join(self.folder, name)

    def test_help_lists_every_subcommand(self):
        result = run("--help")
        self.assertEqual(result.returncode, 0)
        for command in ("patches", "embed", "extract", "attack", "metrics", "bench", "demo"):
            self.assertIn(command, result.stdout)
            sub = run(command, "--help")
            self.assertEqual(sub.returncode, 0, sub.stderr)
            self.assertIn("--", sub.stdout)

    def test_unknown_options_and_missing_arguments_are_errors(self):
        result = run("patches", BUNNY, self.path("out.vtp"), "--bogus")
        self.assertEqual(result.returncode, 1)
        self.assertIn("bogus", result.stderr)
        self.assertEqual(run("patches").returncode, 1)
        self.assertEqual(run().returncode, 1)
        self.assertEqual(run("nonsense").returncode, 1)

    def test_patches_prints_sizes_and_writes_the_key(self):
        out = self.path("bunny.vtp")
        result = run("patches", BUNNY, out, "--patch-size", "300", "--seeds", "10,2000")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("patches cover", result.stdout)
        lines = [l.split() for l in result.stdout.splitlines()[2:] if l.split()[0].isdigit()]
        self.assertGreaterEqual(len(lines), 8)
        self.assertEqual(lines[0][1], "10")
        # The patches partition the bunny: every vertex in one, each of at least 300.
        self.assertTrue(all(int(l[2]) >= 300 for l in lines))
        self.assertEqual(sum(int(l[2]) for l in lines), 3485)
        self.assertTrue(os.path.getsize(out) > 0)
        self.assertEqual(os.listdir(self.folder), ["bunny.vtp"])

    def test_outputs_are_never_overwritten_without_force(self):
        out = self.path("bunny.vtp")
        self.assertEqual(run("patches", BUNNY, out).returncode, 0)
        before = os.path.getmtime(out)
        again = run("patches", BUNNY, out)
        self.assertNotEqual(again.returncode, 0)
        self.assertIn("--force", again.stderr)
        self.assertEqual(os.path.getmtime(out), before)
        self.assertEqual(run("patches", BUNNY, out, "--force").returncode, 0)
        # An input is never an output, even with --force.
        same = run("patches", out, out, "--force")
        self.assertNotEqual(same.returncode, 0)
        self.assertIn("input", same.stderr)

    def paused_embed(self, step, name, out, ref):
        """Starts an embed whose writer stops at `step` of writing `name`; returns the process
        and the temporary file it stopped at."""
        env = dict(os.environ, SWM_TEST_PAUSE_WRITE=f"{step}:{name}")
        process = subprocess.Popen([PROGRAM, "embed", BUNNY, out, "--reference", ref,
                                    "--key", "k", "--message", "0xbeef", "--patch-size", "500",
                                    "--no-metrics", "--force"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                   env=env)
        for line in process.stderr:
            if line.startswith("swm-test: paused "):
                return process, line.split(maxsplit=3)[3].strip()
        process.wait()
        self.fail(f"the embed never paused at {step}:{name} (exit {process.returncode})")

    def test_a_killed_embed_leaves_no_output_behind(self):
        # Files are written under temporary names and renamed into place, so a run killed at
        # any moment leaves neither a partial mesh nor a partial reference under its final name.
        # The writer's test hook stops it at known steps, so each kill lands where it says.
        out, ref = self.path("bunny_w.ply"), self.path("bunny_ref.vtp")
        for step, name in (("created", "bunny_w.ply"), ("written", "bunny_w.ply"),
                           ("created", "bunny_ref.vtp"), ("written", "bunny_ref.vtp")):
            with self.subTest(step=step, file=name):
                process, temporary = self.paused_embed(step, name, out, ref)
                self.assertEqual(os.path.dirname(temporary), self.folder)
                self.assertTrue(os.path.basename(temporary).startswith("."), temporary)
                size = os.path.getsize(temporary)
                if step == "created":
                    self.assertEqual(size, 0)
                else:
                    self.assertGreater(size, 0)
                process.kill()
                process.wait()
                self.assertFalse(os.path.exists(self.path(name)), name)
                if name == "bunny_ref.vtp":
                    # Killed after the mesh was renamed into place: that file is complete.
                    self.assertEqual(run("metrics", BUNNY, out, "--no-msdm2").returncode, 0)
                else:
                    self.assertFalse(os.path.exists(ref))
                # SIGKILL leaves the hidden temporary file, and only that.
                self.assertTrue(os.path.exists(temporary), temporary)
                os.remove(temporary)
        complete = run("embed", BUNNY, out, "--reference", ref, "--key", "k", "--message",
                       "0xbeef", "--patch-size", "500", "--no-metrics", "--force")
        self.assertEqual(complete.returncode, 0, complete.stderr)
        self.assertEqual(sorted(os.listdir(self.folder)), ["bunny_ref.vtp", "bunny_w.ply"])
        extracted = run("extract", out, "--reference", ref, "--key", "k", "--no-align")
        self.assertEqual(extracted.returncode, 0, extracted.stderr)

    def test_bad_requests_fail_with_a_message_and_no_file(self):
        out = self.path("bunny.vtp")
        bad_seed = run("patches", BUNNY, out, "--seeds", "1,99999")
        self.assertEqual(bad_seed.returncode, 1)
        self.assertIn("seed vertex 99999", bad_seed.stderr)
        wrong_format = run("patches", BUNNY, self.path("bunny.ply"))
        self.assertNotEqual(wrong_format.returncode, 0)
        self.assertIn(".vtp", wrong_format.stderr)
        missing = run("patches", self.path("absent.off"), out)
        self.assertEqual(missing.returncode, 1, missing.stderr)
        self.assertIn("absent.off", missing.stderr)
        folder = run("embed", self.folder, self.path("out.ply"), "--reference", self.path("r.vtp"),
                     "--key", "k", "--message", "0xf")
        self.assertEqual(folder.returncode, 1, folder.stderr)
        self.assertIn(self.folder, folder.stderr)

        broken = self.path("broken.off")
        with open(broken, "w") as f:
            f.write("OFF\n3 1 0\n0 0 0\n")
        truncated = run("patches", broken, out)
        self.assertEqual(truncated.returncode, 1)
        self.assertIn("broken.off", truncated.stderr)
        self.assertEqual(sorted(os.listdir(self.folder)), ["broken.off"])

    def test_embed_writes_the_mesh_and_the_reference(self):
        out, ref = self.path("bunny.ply"), self.path("bunny_ref.vtp")
        result = run("embed", BUNNY, out, "--reference", ref, "--key", "cli key",
                     "--message", "0xdeadbeef", "--patch-size", "500")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("distortion: RMS vertex displacement", result.stdout)
        self.assertIn("distortion: MRMS", result.stdout)
        self.assertIn("MSDM2", result.stdout)
        self.assertIn("32 bits", result.stdout)
        self.assertNotIn("cli key", result.stdout + result.stderr)
        self.assertEqual(sorted(os.listdir(self.folder)), ["bunny.ply", "bunny_ref.vtp"])
        # The same through a key file and through the environment.
        key_file = self.path("key.txt")
        with open(key_file, "w") as f:
            f.write("cli key\n")
        again = run("embed", BUNNY, self.path("b2.ply"), "--reference", self.path("r2.vtp"),
                    "--key-file", key_file, "--message", "0xdeadbeef", "--patch-size", "500")
        self.assertEqual(again.returncode, 0, again.stderr)
        with open(out, "rb") as a, open(self.path("b2.ply"), "rb") as b:
            self.assertEqual(a.read(), b.read(), "the same key must give the same file")
        env = dict(os.environ, SPECTRAL_WATERMARK_KEY="cli key")
        third = subprocess.run([PROGRAM, "embed", BUNNY, self.path("b3.ply"), "--reference",
                                self.path("r3.vtp"), "--message", "0xdeadbeef",
                                "--patch-size", "500"], capture_output=True, text=True, env=env)
        self.assertEqual(third.returncode, 0, third.stderr)

    def test_embed_refuses_bad_requests_and_leaves_nothing(self):
        ref = self.path("ref.vtp")
        cases = [
            (["--message", "0xfeed"], "no key"),
            (["--key", "k", "--message", "0xfe_d"], "not a hexadecimal digit"),
            (["--key", "k", "--message", "feed"], "must be 0x"),
            (["--key", "k", "--message", "0x" + "f" * 200, "--patch-size", "300"], "at most"),
        ]
        for extra, expected in cases:
            result = run("embed", BUNNY, self.path("out.ply"), "--reference", ref, *extra)
            self.assertEqual(result.returncode, 1, extra)
            self.assertIn(expected, result.stderr, extra)
        empty = self.path("empty.key")
        open(empty, "w").close()
        result = run("embed", BUNNY, self.path("out.ply"), "--reference", ref,
                     "--key-file", empty, "--message", "0xfeed")
        self.assertIn("is empty", result.stderr)
        self.assertEqual(sorted(os.listdir(self.folder)), ["empty.key"])
        copy = self.path("copy.off")
        shutil.copy(BUNNY, copy)
        same = run("embed", copy, copy, "--reference", ref, "--key", "k", "--message", "0xf",
                   "--force")
        self.assertNotEqual(same.returncode, 0)
        self.assertIn("input", same.stderr)
        wrong_ref = run("embed", BUNNY, self.path("o.ply"), "--reference", self.path("r.vtk"),
                        "--key", "k", "--message", "0xf")
        self.assertIn(".vtp", wrong_ref.stderr)

    def embedded(self):
        out, ref = self.path("bunny.ply"), self.path("bunny_ref.vtp")
        result = run("embed", BUNNY, out, "--reference", ref, "--key", "cli key",
                     "--message", "0xdeadbeefcafe", "--patch-size", "500", "--chip-rate", "3")
        self.assertEqual(result.returncode, 0, result.stderr)
        return out, ref

    def test_extract_reads_the_message_and_the_verdict(self):
        out, ref = self.embedded()
        result = run("extract", out, "--reference", ref, "--key", "cli key", "--no-align",
                     "--expect", "0xdeadbeefcafe")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("message: 0xdeadbeefcafe", result.stdout)
        self.assertIn("WATERMARK DETECTED", result.stdout)
        self.assertIn("bit errors: 0 of 48", result.stdout)
        self.assertIn("message verified: its checksum matches", result.stdout)
        self.assertRegex(result.stdout, r"channel: 0\.\d\d of the embedded amplitude left, "
                         r"Eb/N0 [\d.]+ dB, capacity \d+ bits for a 48-bit message\n")
        report = json.loads(run("extract", out, "--reference", ref, "--key", "cli key",
                                "--no-align", "--expect", "0xdeadbeefcafe", "--json").stdout)
        channel = report["channel"]
        self.assertGreater(channel["gain"], 0.5)
        self.assertLess(channel["gain"], 1.0)
        self.assertGreater(channel["capacity_bits"], 48)
        self.assertGreater(channel["eb_n0_db"], 10)
        self.assertEqual(len(channel["part_gain"]), 4)
        self.assertEqual(len(channel["part_snr"]), 4)
        for key in ("detected", "verified", "message", "bits", "false_alarm_probability",
                    "detection_score", "list_rank", "bit_errors", "patches"):
            self.assertIn(key, report)
        self.assertTrue(report["detected"])
        self.assertTrue(report["verified"])
        self.assertEqual(report["list_rank"], 0)
        self.assertEqual(report["bit_errors"], 0)
        self.assertEqual(report["bits"], bin(0xdeadbeefcafe)[2:].zfill(48))
        self.assertGreater(len(report["patches"]), 0)
        for patch in report["patches"]:
            self.assertEqual(patch["coverage"], 1.0)
            self.assertGreater(patch["correlation"], 0.5)
        wrong = json.loads(run("extract", out, "--reference", ref, "--key", "other key",
                               "--no-align", "--json").stdout)
        self.assertFalse(wrong["detected"])
        self.assertFalse(wrong["verified"])
        self.assertEqual(wrong["list_rank"], -1)
        # The most likely payload alone: the same message, and a bound without the list's
        # factor H_16 = 3.38.
        alone = json.loads(run("extract", out, "--reference", ref, "--key", "cli key",
                               "--no-align", "--list-size", "1", "--json").stdout)
        self.assertEqual(alone["message"], report["message"])
        self.assertAlmostEqual(report["log10_false_alarm_probability"]
                               - alone["log10_false_alarm_probability"],
                               math.log10(sum(1 / r for r in range(1, 17))), places=6)
        refused = run("extract", out, "--reference", ref, "--key", "cli key", "--list-size", "0")
        self.assertNotEqual(refused.returncode, 0)
        self.assertIn("--list-size", refused.stderr)
        self.assertGreater(wrong["false_alarm_probability"], 1e-6)
        self.assertNotIn("bit_errors", wrong)
        self.assertNotIn("channel", wrong)
        # With the wrong key, the message's channel carries nothing: out of reach, and said so.
        lost = run("extract", out, "--reference", ref, "--key", "other key", "--no-align",
                   "--expect", "0xdeadbeefcafe")
        self.assertIn("out of reach, no code reads it reliably", lost.stdout)

    def test_the_papers_preset_round_trips_and_is_never_read_as_ours(self):
        out, ref = self.path("paper.ply"), self.path("paper_ref.vtp")
        result = run("embed", BUNNY, out, "--reference", ref, "--key", "cli key",
                     "--message", "0xdeadbeefcafe", "--patch-size", "500", "--preset",
                     "ohbuchi2002")
        self.assertEqual(result.returncode, 0, result.stderr)
        # The paper's payload is the message alone, from coefficient 0; the chip rate is chosen
        # from the 500-vertex patches: 3.
        self.assertIn("message: 48 bits, chip rate 3, coefficients 0 to 143", result.stdout)
        attacked = self.path("paper_moved.ply")
        self.assertEqual(run("attack", out, attacked, "--type", "similarity").returncode, 0)
        found = run("extract", attacked, "--reference", ref, "--key", "cli key",
                    "--expect", "0xdeadbeefcafe")
        self.assertEqual(found.returncode, 0, found.stderr)
        self.assertIn("bit errors: 0 of 48", found.stdout)
        ours = run("extract", out, "--reference", ref, "--key", "cli key", "--no-align",
                   "--preset", "spectralwatermark")
        self.assertEqual(ours.returncode, 1)
        self.assertIn("read with the method that made it", ours.stderr)
        unknown = run("embed", BUNNY, self.path("x.ply"), "--reference", self.path("x.vtp"),
                      "--key", "k", "--message", "0x1", "--preset", "ohbuchi")
        self.assertNotEqual(unknown.returncode, 0)
        self.assertIn("--preset", unknown.stderr)
        self.assertFalse(os.path.exists(self.path("x.ply")))

    def test_paper_choices_replace_one_departure_at_a_time(self):
        out, ref = self.path("mixed.ply"), self.path("mixed_ref.vtp")
        result = run("embed", BUNNY, out, "--reference", ref, "--key", "cli key",
                     "--message", "0xdeadbeefcafe", "--patch-size", "500",
                     "--paper-choices", "band-skips-constant,checksum")
        self.assertEqual(result.returncode, 0, result.stderr)
        # The band starts at the constant coefficient 0, and the payload is the message alone.
        self.assertIn("coefficients 0 to", result.stdout)
        found = run("extract", out, "--reference", ref, "--key", "cli key", "--no-align",
                    "--expect", "0xdeadbeefcafe", "--paper-choices", "shape-response")
        self.assertEqual(found.returncode, 0, found.stderr)
        self.assertIn("bit errors: 0 of 48", found.stdout)
        # The layout is the reference's: extraction cannot change it, nor take unknown names.
        layout = run("extract", out, "--reference", ref, "--key", "cli key", "--no-align",
                     "--paper-choices", "chip-interleaving")
        self.assertEqual(layout.returncode, 1)
        self.assertIn("chosen at embedding", layout.stderr)
        unknown = run("embed", BUNNY, self.path("y.ply"), "--reference", self.path("y.vtp"),
                      "--key", "k", "--message", "0x1", "--paper-choices", "windowing")
        self.assertNotEqual(unknown.returncode, 0)
        self.assertIn("unknown paper choice 'windowing'", unknown.stderr)
        self.assertFalse(os.path.exists(self.path("y.ply")))

    def test_a_terminal_shows_progress_and_ctrl_c_stops_cleanly(self):
        try:
            master, slave = pty.openpty()
        except OSError as error:
            # The chroots of Utilities/release-chroot.sh and plain-vtk.sh bind /dev without
            # /dev/pts; the Debian 12 step of CI runs this test.
            self.skipTest("no pseudo-terminal can be opened here: %s" % error)
        os.close(master)
        os.close(slave)
        large = os.path.join(DATA, "bunny_closed_34835v.off")
        out, ref = self.path("w.ply"), self.path("w.vtp")
        status, shown = run_in_terminal(["embed", large, out, "--reference", ref, "--key", "k",
                                         "--message", "0xabc"])
        self.assertEqual(status, 0, shown)
        # Stage, bar, percent and elapsed time, redrawn on one line that is cleared at the end.
        self.assertRegex(shown, r"embed \[#*-*\] +\d+%  \d+:\d\d elapsed")
        self.assertIn("\r\x1b[K", shown)
        self.assertTrue(os.path.exists(out) and os.path.exists(ref))
        # --quiet, before or after the subcommand, and a standard error that is no terminal
        # show none.
        for quiet in (["--quiet", "embed"], ["embed", "-q"]):
            status, shown = run_in_terminal([*quiet, BUNNY, self.path("q.ply"), "--reference",
                                             self.path("q.vtp"), "--key", "k", "--message",
                                             "0xabc", "--force"])
            self.assertEqual(status, 0, shown)
            self.assertNotIn("elapsed", shown)
        piped = run("embed", large, self.path("p.ply"), "--reference", self.path("p.vtp"),
                    "--key", "k", "--message", "0xabc")
        self.assertEqual(piped.returncode, 0, piped.stderr)
        self.assertNotIn("elapsed", piped.stderr)
        # Ctrl-C during the embedding: status 130, a message, and no file at all, not even a
        # temporary one.
        os.remove(out)
        os.remove(ref)
        before = set(os.listdir(self.folder))
        status, shown = run_in_terminal(["embed", large, out, "--reference", ref, "--key", "k",
                                         "--message", "0xabc"], interrupt_on="embed [")
        self.assertEqual(status, 130, shown)
        self.assertIn("interrupted (Ctrl-C)", shown)
        self.assertEqual(set(os.listdir(self.folder)), before)

    def test_extract_errors_exit_non_zero(self):
        out, ref = self.embedded()
        bad_expect = run("extract", out, "--reference", ref, "--key", "k", "--no-align",
                         "--expect", "0x12")
        self.assertEqual(bad_expect.returncode, 1)
        self.assertIn("48", bad_expect.stderr)
        not_reference = run("extract", out, "--reference", out, "--key", "k", "--no-align")
        self.assertEqual(not_reference.returncode, 1)
        self.assertIn("reference", not_reference.stderr)
        spot = BUNNY.replace("bunny_libigl_3485v.off", "spot_triangulated.obj")
        other = run("extract", spot, "--reference", ref, "--key", "cli key", "--json")
        self.assertEqual(other.returncode, 0, other.stderr)
        self.assertFalse(json.loads(other.stdout)["detected"])
        raw = run("extract", spot, "--reference", ref, "--key", "k", "--no-align", "--no-resample")
        self.assertEqual(raw.returncode, 1)
        self.assertIn("points", raw.stderr)
        self.assertNotEqual(run("extract", out, "--key", "k").returncode, 0)

    def test_attack_chains_and_lists_its_types(self):
        usage = run("attack", "--help").stdout
        for kind in ("noise", "smooth", "quantize", "similarity", "simplify", "subdivide", "crop",
                     "sinc", "remesh"):
            self.assertIn("--type " + kind, usage)
        out = self.path("attacked.ply")
        result = run("attack", BUNNY, out, "--type", "simplify", "--ratio", "0.5",
                     "--type", "noise", "--amplitude", "0.002", "--seed", "3")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("simplify", result.stdout)
        again = self.path("again.ply")
        run("attack", BUNNY, again, "--type", "simplify", "--ratio", "0.5",
            "--type", "noise", "--amplitude", "0.002", "--seed", "3")
        with open(out, "rb") as a, open(again, "rb") as b:
            self.assertEqual(a.read(), b.read(), "the same seed must give the same file")
        for bad, message in ((["--type", "melt"], "unknown attack type"),
                             (["--type", "noise", "--ratio", "0.5"], "not a parameter"),
                             (["--ratio", "0.5"], "before any --type"),
                             (["--type", "noise", "--amplitude", "loud"], "wants a number"),
                             (["--type", "simplify", "--ratio", "1.5"],
                              "must be between 0 and 0.999"),
                             (["--type", "subdivide", "--scheme", "sqrt3"],
                              "is midpoint, loop or butterfly"),
                             ([], "at least one --type")):
            result = run("attack", BUNNY, self.path("x.ply"), *bad)
            self.assertEqual(result.returncode, 1, bad)
            self.assertIn(message, result.stderr, bad)

    def test_metrics_measure_an_attack(self):
        noisy = self.path("noisy.ply")
        self.assertEqual(run("attack", BUNNY, noisy, "--type", "noise", "--amplitude",
                             "0.003").returncode, 0)
        result = run("metrics", BUNNY, noisy, "--json")
        self.assertEqual(result.returncode, 0, result.stderr)
        report = json.loads(result.stdout)
        self.assertGreater(report["mrms"], 0.0)
        self.assertGreaterEqual(report["hausdorff"], report["mrms"])
        self.assertTrue(report["same_cells"])
        self.assertGreater(report["vertex_snr_db"], 20.0)
        self.assertGreater(report["msdm2"], 0.0)
        self.assertLess(report["msdm2"], 1.0)
        # Identical meshes: zero distance, infinite SNR (null in JSON).
        same = json.loads(run("metrics", BUNNY, BUNNY, "--json", "--no-msdm2").stdout)
        self.assertLess(same["mrms"], 1e-12)
        self.assertIsNone(same["vertex_snr_db"])
        self.assertIsNone(same["msdm2"])
        # A remeshed copy has other cells: no SNR, and the text says why.
        remeshed = self.path("remeshed.ply")
        self.assertEqual(run("attack", BUNNY, remeshed, "--type", "remesh").returncode, 0)
        text = run("metrics", BUNNY, remeshed, "--no-msdm2")
        self.assertEqual(text.returncode, 0, text.stderr)
        self.assertIn("not defined", text.stdout)
        # The distortion map is written once, and never over an input.
        distortion_map = self.path("map.vtp")
        self.assertEqual(run("metrics", BUNNY, noisy, "--map", distortion_map).returncode, 0)
        self.assertTrue(os.path.exists(distortion_map))
        again = run("metrics", BUNNY, noisy, "--map", distortion_map)
        self.assertEqual(again.returncode, 1)
        self.assertIn("--force", again.stderr)
        over = run("metrics", BUNNY, noisy, "--map", noisy, "--force")
        self.assertEqual(over.returncode, 1)
        missing = run("metrics", BUNNY, self.path("nothing.ply"))
        self.assertNotEqual(missing.returncode, 0)

    def test_extract_aligns_and_resamples_an_attacked_mesh(self):
        out, ref = self.embedded()
        attacked = self.path("attacked.stl")
        self.assertEqual(run("attack", out, attacked, "--type", "simplify", "--ratio", "0.5",
                             "--type", "similarity", "--seed", "5").returncode, 0)
        report = json.loads(run("extract", attacked, "--reference", ref, "--key", "cli key",
                                "--expect", "0xdeadbeefcafe", "--json").stdout)
        self.assertTrue(report["detected"])
        self.assertEqual(report["bit_errors"], 0)
        self.assertTrue(report["aligned"])
        self.assertTrue(report["resampled"])
        self.assertLess(report["alignment_error"], 1e-3)
        self.assertTrue(report["alignment_ok"])
        self.assertGreater(report["alignment_inliers"], 0.99)
        self.assertAlmostEqual(report["alignment_overlap"], 1.0, delta=0.05)
        self.assertGreater(report["coverage"], 0.95)
        self.assertEqual(len(report["alignment_matrix"]), 16)
        text = run("extract", attacked, "--reference", ref, "--key", "cli key").stdout
        self.assertIn("aligned: error", text)
        self.assertNotIn("alignment failed", text)
        self.assertIn("resampled:", text)
        # Half of it cut away: found, and read.
        half = self.path("half.ply")
        self.assertEqual(run("attack", out, half, "--type", "crop", "--fraction", "0.5",
                             "--seed", "2", "--type", "similarity", "--seed", "3").returncode, 0)
        report = json.loads(run("extract", half, "--reference", ref, "--key", "cli key",
                                "--expect", "0xdeadbeefcafe", "--json").stdout)
        self.assertTrue(report["alignment_ok"])
        self.assertLess(report["alignment_error"], 1e-3)
        self.assertAlmostEqual(report["alignment_overlap"], 0.5, delta=0.1)
        # Started from the identity, far from the similarity, instead of searching: the fit fails,
        # and says so.
        turned = run("extract", half, "--reference", ref, "--key", "cli key", "--json",
                     "--initial-transform", "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1")
        self.assertEqual(turned.returncode, 0, turned.stderr)
        self.assertFalse(json.loads(turned.stdout)["alignment_ok"])
        text = run("extract", half, "--reference", ref, "--key", "cli key",
                   "--initial-transform", "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1").stdout
        self.assertIn("alignment failed: error", text)
        bad = run("extract", attacked, "--reference", ref, "--key", "k", "--initial-transform", "1,2,3")
        self.assertNotEqual(bad.returncode, 0)

    def hostile_inputs(self, reference_file):
        """Broken, degenerate and hostile mesh files, by name."""
        with open(reference_file, "rb") as f:
            reference = f.read()
        tetra = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
        faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
        with open(BUNNY, "rb") as f:
            bunny = f.read()
        ply = os.path.join(DATA, "bun_zipper_res4.ply")
        with open(ply, "rb") as f:
            small_ply = f.read()
        binary_ply = binary_ply_of_off(bunny)
        files = {
            "empty.off": b"",
            "empty.ply": b"",
            "empty.obj": b"",
            "empty.vtp": b"",
            "points_only.off": ("OFF\n4 0 0\n" + tetra).encode(),
            "lines_only.vtk": b"# vtk DataFile Version 3.0\nlines\nASCII\nDATASET POLYDATA\n"
                              b"POINTS 3 float\n0 0 0 1 0 0 0 1 0\nLINES 1 4\n3 0 1 2\n",
            "strips_only.vtk": b"# vtk DataFile Version 3.0\nstrips\nASCII\nDATASET POLYDATA\n"
                               b"POINTS 4 float\n0 0 0 1 0 0 0 1 0 1 1 0\n"
                               b"TRIANGLE_STRIPS 1 5\n4 0 1 2 3\n",
            "nan.off": ("OFF\n4 4 0\n0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + faces).encode(),
            "inf.obj": b"v 0 0 0\nv 1 0 0\nv 0 inf 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n"
                       b"f 2 3 4\n",
            "one_point.off": ("OFF\n4 4 0\n" + "1 1 1\n" * 4 + faces).encode(),
            "zero_area.off": ("OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n" + faces).encode(),
            "bad_index.off": ("OFF\n4 1 0\n" + tetra + "3 0 1 7\n").encode(),
            "not_a_mesh.ply": b"this is not a mesh at all\n" * 20,
            "truncated.off": bunny[: len(bunny) // 2],
            "truncated.ply": small_ply[: len(small_ply) // 2],
            "truncated_binary.ply": binary_ply[: len(binary_ply) // 2],
            # OBJ has no counts, so a cut file is a smaller mesh; a face past the vertices and
            # bytes that are no OBJ are what can be caught.
            "bad_index.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 99\n",
            "not_a_mesh.obj": bytes(range(256)) * 40,
            "truncated.vtp": reference[: len(reference) // 2],
            "corrupted.vtp": reference[:600] + b"\x00garbage\xff" * 50 + reference[1200:],
            "directory.off": None,
        }
        paths = {}
        for name, content in files.items():
            path = self.path(name)
            if content is None:
                os.mkdir(path)
            else:
                with open(path, "wb") as f:
                    f.write(content)
            paths[name] = path
        paths["missing.off"] = self.path("missing.off")
        return paths

    def test_hostile_inputs_fail_cleanly_in_every_subcommand(self):
        out, ref = self.embedded()
        inputs = self.hostile_inputs(ref)
        results = self.path("results")
        os.mkdir(results)
        commands = {
            "patches": lambda mesh: ["patches", mesh, os.path.join(results, "p.vtp")],
            "embed": lambda mesh: ["embed", mesh, os.path.join(results, "w.ply"), "--reference",
                                   os.path.join(results, "r.vtp"), "--key", "k",
                                   "--message", "0xf"],
            "attack": lambda mesh: ["attack", mesh, os.path.join(results, "a.ply"),
                                    "--type", "noise"],
            "metrics": lambda mesh: ["metrics", BUNNY, mesh],
            "extract": lambda mesh: ["extract", mesh, "--reference", ref, "--key", "k"],
            "extract reference": lambda mesh: ["extract", out, "--reference", mesh, "--key", "k"],
        }
        for name, path in sorted(inputs.items()):
            for command, arguments in commands.items():
                result = run(*arguments(path))
                where = "%s on %s" % (command, name)
                # 1 for every error: ours, and the parser's (a missing or unreadable file).
                self.assertEqual(result.returncode, 1, where + ": " + result.stderr)
                self.assertTrue(result.stderr.strip(), where + " gave no message")
                self.assertNotIn("Segmentation", result.stderr, where)
                self.assertEqual(os.listdir(results), [], where + " left a file")

    def unusual_inputs(self):
        """Usable meshes that are not tidy: extreme scales, duplicates, many components."""
        with open(BUNNY) as f:
            lines = [l for l in f.read().split("\n") if l.strip() and not l.startswith("#")]
        vertex_count, face_count = map(int, lines[1].split()[:2])
        vertices = [list(map(float, l.split())) for l in lines[2:2 + vertex_count]]
        faces = [list(map(int, l.split()))[1:] for l in lines[2 + vertex_count:][:face_count]]

        def off(points, polygons):
            text = ["OFF", "%d %d 0" % (len(points), len(polygons))]
            text += ["%.17g %.17g %.17g" % tuple(p) for p in points]
            text += ["3 %d %d %d" % tuple(f) for f in polygons]
            return "\n".join(text) + "\n"

        # Every 50th triangle gets its own copies of its corners: duplicate vertices, small
        # holes in the bunny and 140 separate triangles.
        split_points, split_faces = list(vertices), []
        for i, face in enumerate(faces):
            if i % 50:
                split_faces.append(face)
            else:
                split_faces.append([len(split_points) + k for k in range(3)])
                split_points += [vertices[j] for j in face]
        # 300 tiny tetrahedra beside the bunny.
        crowd_points, crowd_faces = list(vertices), list(faces)
        for k in range(300):
            x, y, s, b = 0.3 + 0.01 * (k % 20), 0.01 * (k // 20), 0.003, len(crowd_points)
            crowd_points += [[x, y, 0], [x + s, y, 0], [x, y + s, 0], [x, y, s]]
            crowd_faces += [[b, b + 2, b + 1], [b, b + 1, b + 3], [b, b + 3, b + 2],
                            [b + 1, b + 2, b + 3]]
        meshes = {
            "scaled_1e30.off": off([[c * 1e30 for c in p] for p in vertices], faces),
            "scaled_1e-30.off": off([[c * 1e-30 for c in p] for p in vertices], faces),
            "duplicate_faces.off": off(vertices, faces + faces[::7]),
            "duplicate_vertices.off": off(split_points, split_faces),
            "many_components.off": off(crowd_points, crowd_faces),
        }
        paths = {}
        for name, text in meshes.items():
            paths[name] = self.path(name)
            with open(paths[name], "w") as f:
                f.write(text)
        # Bundled assets as studios make them: a game character in 179 pieces, split at its
        # seams, with 12 pinched vertices; a body of 3 parts, open at the mouth.
        paths["pinched_split_wuson.off"] = os.path.join(DATA, "Wuson.off")
        paths["three_parts_open_human.obj"] = os.path.join(DATA, "human_neutral.obj")
        return paths

    def test_unusual_but_usable_inputs_work_in_every_subcommand(self):
        # With the defaults, the patches follow the mesh: the game character's largest piece,
        # of 272 vertices, is one patch.
        for name, mesh in sorted(self.unusual_inputs().items()):
            stem = os.path.join(self.folder, os.path.splitext(name)[0])
            marked, ref = stem + "_w.ply", stem + "_ref.vtp"
            embed = run("embed", mesh, marked, "--reference", ref, "--key", "k",
                        "--message", "0xbeef")
            self.assertEqual(embed.returncode, 0, name + ": " + embed.stderr)
            attacked = stem + "_noisy.ply"
            attack = run("attack", marked, attacked, "--type", "noise", "--amplitude", "0.0005")
            self.assertEqual(attack.returncode, 0, name + ": " + attack.stderr)
            metrics = run("metrics", mesh, marked, "--json")
            self.assertEqual(metrics.returncode, 0, name + ": " + metrics.stderr)
            self.assertLess(json.loads(metrics.stdout)["mrms"], 1e-3, name)
            found = run("extract", attacked, "--reference", ref, "--key", "k",
                        "--expect", "0xbeef", "--json")
            self.assertEqual(found.returncode, 0, name + ": " + found.stderr)
            report = json.loads(found.stdout)
            self.assertEqual(report["bit_errors"], 0, name)
            self.assertTrue(report["detected"], name)

    def test_pieces_too_small_for_the_patch_size_asked_for_are_a_clear_error(self):
        wuson = os.path.join(DATA, "Wuson.off")
        marked, ref = self.path("wuson_w.ply"), self.path("wuson_ref.vtp")
        embed = run("embed", wuson, marked, "--reference", ref, "--key", "k", "--message", "0xbeef",
                    "--patch-size", "1000")
        self.assertEqual(embed.returncode, 1, embed.stderr)
        self.assertIn("no patch of 1000 vertices fits", embed.stderr)
        self.assertFalse(os.path.exists(marked) or os.path.exists(ref))

    def test_unwritable_outputs_fail_cleanly(self):
        blocker = self.path("a_file")
        open(blocker, "w").close()
        for target in (os.path.join(blocker, "out.ply"), self.path("no/such/folder/out.ply")):
            for arguments in (["embed", BUNNY, target, "--reference", self.path("r.vtp"),
                               "--key", "k", "--message", "0xf"],
                              ["embed", BUNNY, self.path("w.ply"), "--reference",
                               target.replace(".ply", ".vtp"), "--key", "k", "--message", "0xf"],
                              ["attack", BUNNY, target, "--type", "noise"],
                              ["patches", BUNNY, target.replace(".ply", ".vtp")]):
                result = run(*arguments)
                self.assertEqual(result.returncode, 1, arguments)
                self.assertIn("out.", result.stderr, arguments)
                self.assertEqual(sorted(os.listdir(self.folder)), ["a_file"], arguments)

    def test_demo_runs_on_the_bundled_bunny(self):
        result = run("demo", "--out", self.folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("bunny", result.stdout)
        for row in ("uniform noise 0.3%", "Laplacian smoothing x30", "similarity transform",
                    "simplified by half", "20% cropped, similarity"):
            line = [l for l in result.stdout.splitlines() if l.startswith(row)][0]
            self.assertIn(" 0/64", line, line)
            self.assertIn("yes", line, line)
        wrong = [l for l in result.stdout.splitlines() if l.startswith("none, but a wrong key")][0]
        self.assertIn(" no ", wrong)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[3:], verbosity=2)
