#!/usr/bin/env python3
"""Checks of tools/check_docs.py on hand-written pages: it passes good links and command lines
and fails a broken link, image or anchor, an unknown flag or subcommand (standard library only).

Usage: MMSIM_BINARY=build/mmsim /usr/bin/python3 tests/docs/check_docs_test.py
Without MMSIM_BINARY the command-line checks are skipped and say so.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools")
SCRIPT = os.path.join(TOOLS, "check_docs.py")
sys.path.insert(0, TOOLS)
import check_docs  # noqa: E402

MMSIM = os.environ.get("MMSIM_BINARY", "")
FENCE = "```"


class Slugs(unittest.TestCase):
    def test_github_slugs(self):
        self.assertEqual(check_docs.github_slug("Our numbers beside the paper's"),
                         "our-numbers-beside-the-papers")
        self.assertEqual(check_docs.github_slug("Force control and pushing (Figs. 6, 7, 11)"),
                         "force-control-and-pushing-figs-6-7-11")
        self.assertEqual(check_docs.github_slug("§0 Project choices"), "0-project-choices")
        self.assertEqual(check_docs.github_slug("The `mmsim` command line"),
                         "the-mmsim-command-line")
        self.assertEqual(check_docs.github_slug("A [link](x.md) and **bold**"),
                         "a-link-and-bold")


class Fixture(unittest.TestCase):
    """A throw-away repository with docs/page.md and tools/figures/a.png; check() writes its
    README.md and runs the checker on it."""

    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="check_docs_test_")
        os.makedirs(os.path.join(self.root, "docs"))
        os.makedirs(os.path.join(self.root, "tools", "figures"))
        open(os.path.join(self.root, "tools", "figures", "a.png"), "wb").close()
        self.write("docs/page.md", "# A page\n\n## Same\n\n## Same\n\nText.\n")

    def tearDown(self):
        shutil.rmtree(self.root)

    def write(self, rel, text):
        with open(os.path.join(self.root, rel), "w", encoding="utf-8") as f:
            f.write(text)

    def check(self, readme, *extra):
        self.write("README.md", readme)
        args = [sys.executable, SCRIPT, "--root", self.root]
        args += ["--mmsim", MMSIM] if MMSIM else ["--links-only"]
        done = subprocess.run([*args, *extra], capture_output=True, text=True)
        return done.returncode, done.stdout + done.stderr

    def assert_passes(self, readme):
        code, out = self.check(readme)
        self.assertEqual(code, 0, out)

    def assert_fails(self, readme, *expected):
        code, out = self.check(readme)
        self.assertEqual(code, 1, out)
        for text in expected:
            self.assertIn(text, out)


class Links(Fixture):
    def test_good_links_images_and_anchors_pass(self):
        self.assert_passes(
            "# Top\n\n![fig](tools/figures/a.png) [page](docs/page.md) [sec](docs/page.md#same)\n"
            "[second](docs/page.md#same-1) [here](#top) [folder](tools/) [web](https://x.org/y)\n"
            "[ref]: docs/page.md#a-page\n")

    def test_broken_link_fails_with_file_and_line(self):
        self.assert_fails("# Top\n\nfine\n[gone](docs/missing.md)\n",
                          "README.md:4: link 'docs/missing.md'")

    def test_broken_image_fails(self):
        self.assert_fails("![fig](tools/figures/b.png)\n", "tools/figures/b.png")

    def test_link_split_over_lines_is_checked(self):
        self.assert_fails("see [the\npage](docs/nope.md)\n", "README.md:1:")

    def test_broken_anchor_fails(self):
        self.assert_fails("[sec](docs/page.md#nope)\n", "no heading with the anchor '#nope'")
        self.assert_fails("[sec](docs/page.md#same-2)\n", "'#same-2'")
        self.assert_fails("# Top\n[here](#bottom)\n", "'#bottom'")

    def test_link_outside_the_repository_fails(self):
        self.assert_fails("[up](../elsewhere.md)\n", "outside the repository")

    def test_links_in_code_are_not_links(self):
        self.assert_passes(f"`[a](nope.md)`\n\n{FENCE}md\n[b](nope.md)\n{FENCE}\n")

    def test_heading_in_a_code_block_is_no_anchor(self):
        self.assert_fails(f"{FENCE}sh\n# comment\n{FENCE}\n[c](#comment)\n", "'#comment'")


@unittest.skipUnless(MMSIM, "MMSIM_BINARY not set: no mmsim to parse command lines with")
class CommandLines(Fixture):
    def test_good_command_lines_pass(self):
        self.assert_passes(
            f"{FENCE}sh\n"
            "build/mmsim run scenarios/paper/fig6_force_regulation.yaml --out results --set seed=2\n"
            "MMSIM_X=1 nice build/mmsim sweep f.yaml --param 'a.b[1]=1,2' \\\n"
            "  --jobs 2   # a comment\n"
            "parallel build/mmsim study run s.yaml --shard {}/4 ::: 0 1 2 3\n"
            "build/mmsim schema > schema.json\n"
            "cmake --build build   # not mmsim\n"
            f"{FENCE}\n\n"
            "Use `mmsim study merge` or `mmsim reproduce --video`; `mmsim run --help`.\n")

    def test_unknown_flag_fails(self):
        self.assert_fails(f"{FENCE}sh\nbuild/mmsim run f.yaml --no-such-flag\n{FENCE}\n",
                          "README.md:2:", "--no-such-flag")

    def test_unknown_flag_after_a_continuation_fails(self):
        self.assert_fails(f"{FENCE}bash\nbuild/mmsim run f.yaml \\\n  --outt results\n{FENCE}\n",
                          "--outt")

    def test_wrong_value_type_fails(self):
        self.assert_fails("Run `mmsim suite d --jobs many`.\n", "--jobs")

    def test_unknown_subcommand_fails_inline_and_in_a_block(self):
        self.assert_fails("Use `mmsim study merj`.\n", "mmsim study merj")
        self.assert_fails(f"{FENCE}console\n$ mmsim rn f.yaml\noutput line\n{FENCE}\n", "mmsim rn")

    def test_missing_argument_of_a_command_line_fails(self):
        self.assert_fails(f"{FENCE}sh\nbuild/mmsim sweep f.yaml\n{FENCE}\n", "--param")

    def test_a_binary_that_would_run_the_commands_is_refused(self):
        fake = os.path.join(self.root, "mmsim")
        self.write("mmsim", "#!/bin/sh\nexit 2\n")
        os.chmod(fake, 0o755)
        self.write("README.md", "text\n")
        done = subprocess.run([sys.executable, SCRIPT, "--root", self.root, "--mmsim", fake],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
        self.assertIn("MMSIM_PARSE_ONLY", done.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
