#!/usr/bin/env python3
"""Checks the Markdown docs: every relative link and image resolves, every #anchor names a
heading of its page, and every `mmsim ...` command line parses with the real binary.

    tools/check_docs.py                          # README.md and docs/*.md, with build/mmsim
    tools/check_docs.py --mmsim out/mmsim FILE.md ...
    tools/check_docs.py --links-only             # no binary needed
    tools/check_docs.py -v                       # and print each command line it checks

Links: inline links and images `[text](target)`, `![alt](target)` and reference definitions
`[label]: target`, outside code. A target with a scheme (https:, mailto:) is not checked; any
other is a path relative to its page that must exist inside the repository. An anchor
(`page.md#slug`, `#slug`) must be the GitHub slug of a heading of that page (lower case,
punctuation dropped, spaces to hyphens, -1, -2 ... for repeats) or an HTML id/name in it.

Command lines: every line of a sh/bash/shell/console code block (console: the lines after
`$ `), and every inline code span, whose command is mmsim (`mmsim`, `build/mmsim`, any path
ending in /mmsim; after VAR=value assignments and wrappers such as `parallel` or `nice`). The
arguments end at a shell operator (`|`, `>`, `;`, `&&` ...) or GNU parallel's `:::`; parallel's
`{}` stands for 0. Each line is parsed by the binary with MMSIM_PARSE_ONLY=1 (main.cc: parse,
then exit 0 without running), so an unknown subcommand or flag, a missing argument or a value
of the wrong type fails. An inline span that only names subcommands (`mmsim study merge`, a
mention in prose rather than a command line) is checked against the subcommands that
`--help` lists.

Exit status: 0 when everything resolves and parses, 1 otherwise (one line per problem,
`file:line: ...`), 2 on bad use.
"""
import argparse
import functools
import glob
import os
import re
import shlex
import subprocess
import sys
import urllib.parse

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHELL_FENCES = {"sh", "bash", "shell", "console", "sh-session", "shell-session"}
WRAPPERS = {"parallel", "nice", "time", "env", "sudo", "xvfb-run", "exec", "command"}
ENV_ASSIGNMENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*=")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})\s*([^`\s]*)")
ATX_HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
# [text](target "title") and ![alt](target); the text may hold one level of brackets.
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^)\s]+)(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE_DEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(\S+)", re.M)
# A code span may wrap a line but not cross a blank one.
CODE_SPAN = re.compile(r"(?<!`)(`+)(?!`)((?:(?!\n[ \t]*\n).)+?)(?<!`)\1(?!`)", re.S)
HTML_ID = re.compile(r"<[^>]*\b(?:id|name)\s*=\s*\"([^\"]+)\"", re.I)


class Page:
    """One Markdown file split into prose (code blocks blanked, so offsets keep their line)
    and the lines of its shell code blocks."""

    def __init__(self, path):
        self.path = path
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        prose, self.shell_lines, headings = [], [], []
        fence, fence_info = None, ""
        for number, line in enumerate(lines, 1):
            match = FENCE.match(line)
            if fence is None and match:
                fence, fence_info = match.group(1), match.group(2).lower()
                prose.append("")
                continue
            if fence is not None:
                if line.strip().startswith(fence[0] * len(fence)) and not line.strip().strip(fence[0]):
                    fence = None
                elif fence_info in SHELL_FENCES:
                    self.shell_lines.append((number, line, fence_info))
                prose.append("")
                continue
            prose.append(line)
            heading = ATX_HEADING.match(line)
            if heading:
                headings.append(heading.group(2))
            elif (re.match(r"^ {0,3}(=+|-+)\s*$", line) and number >= 2 and prose[-2].strip()
                  and not prose[-2].lstrip().startswith(("|", "-", "*", "#"))):
                headings.append(prose[-2].strip())  # a setext heading
        self.prose = "\n".join(prose)
        self.anchors = set(HTML_ID.findall(self.prose))
        seen = {}
        for heading in headings:
            slug = github_slug(heading)
            count = seen.get(slug, 0)
            seen[slug] = count + 1
            self.anchors.add(slug if count == 0 else f"{slug}-{count}")

    def line_of(self, offset):
        return self.prose.count("\n", 0, offset) + 1


def github_slug(heading):
    """The id GitHub gives a heading: its text without markup, lower case, with every
    character that is not a letter, digit, '_', '-' or space dropped and spaces made '-'."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links and images: their text
    text = re.sub(r"<[^>]+>", "", text)                        # inline HTML
    text = text.replace("`", "").replace("*", "")
    text = re.sub(r"[^\w\- ]", "", text.strip().lower())
    return text.replace(" ", "-")


@functools.lru_cache(maxsize=None)
def load_page(path):
    return Page(path)


def check_links(page, problems):
    text = page.prose
    spans = [(m.start(), m.end()) for m in CODE_SPAN.finditer(text)]

    def in_code(offset):
        return any(start <= offset < end for start, end in spans)

    targets = [(m.start(), m.group(1)) for m in INLINE_LINK.finditer(text)]
    targets += [(m.start(), m.group(1)) for m in REFERENCE_DEF.finditer(text)]
    for offset, target in targets:
        if in_code(offset):
            continue
        where = f"{rel(page.path)}:{page.line_of(offset)}"
        target = target.strip("<>")
        if SCHEME.match(target):
            continue
        path_part, _, anchor = target.partition("#")
        path_part = urllib.parse.unquote(path_part)
        if path_part:
            resolved = os.path.normpath(os.path.join(os.path.dirname(page.path), path_part))
            if os.path.relpath(resolved, REPO).startswith(".."):
                problems.append(f"{where}: link '{target}' points outside the repository")
                continue
            if not os.path.exists(resolved):
                problems.append(f"{where}: link '{target}': no file or folder "
                                f"{rel(resolved)}")
                continue
        else:
            resolved = page.path
        if anchor and resolved.endswith(".md") and os.path.isfile(resolved):
            anchors = load_page(resolved).anchors
            if urllib.parse.unquote(anchor) not in anchors:
                near = sorted(a for a in anchors if a[:4] == anchor[:4])
                hint = f"; similar: {', '.join(near[:5])}" if near else ""
                problems.append(f"{where}: link '{target}': no heading with the anchor "
                                f"'#{anchor}' in {rel(resolved)}{hint}")


def command_lines(page):
    """(line number, command text, is_inline) for every candidate command line of a page."""
    lines, pending, pending_line = [], "", 0
    for number, line, info in page.shell_lines:
        if info in ("console", "sh-session", "shell-session"):
            if not line.lstrip().startswith("$ ") and not pending:
                continue
            line = re.sub(r"^\s*\$ ", "", line)
        if not pending:
            pending_line = number
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
            continue
        lines.append((pending_line, pending + line, False))
        pending = ""
    for match in CODE_SPAN.finditer(page.prose):
        content = " ".join(match.group(2).split())
        if re.match(r"^(\S*/)?mmsim(\s|$)", content):
            lines.append((page.line_of(match.start()), content, True))
    return lines


def mmsim_arguments(text):
    """The arguments given to mmsim in a shell line, or None when mmsim is not its command."""
    lexer = shlex.shlex(text, posix=True, punctuation_chars=True)
    lexer.whitespace_split = True
    lexer.commenters = "#"
    try:
        tokens = list(lexer)
    except ValueError:  # an unclosed quote: not a shell line we can read
        return None
    i = 0
    while i < len(tokens) and ENV_ASSIGNMENT.match(tokens[i]):
        i += 1
    while i < len(tokens) and os.path.basename(tokens[i]) in WRAPPERS:
        i += 1
        while i < len(tokens) and tokens[i].startswith("-"):
            i += 1
    if i >= len(tokens) or os.path.basename(tokens[i]) != "mmsim":
        return None
    args = []
    for token in tokens[i + 1:]:
        if token == ":::" or re.fullmatch(r"[|&;<>()]+", token) or re.match(r"^\d?>", token):
            break
        args.append(token.replace("{}", "0"))
    return args


class Mmsim:
    def __init__(self, binary):
        self.binary = binary
        self.env = dict(os.environ, MMSIM_PARSE_ONLY="1")

    def run(self, args, parse_only=True):
        env = self.env if parse_only else {k: v for k, v in self.env.items()
                                           if k != "MMSIM_PARSE_ONLY"}
        try:
            done = subprocess.run([self.binary, *args], env=env, cwd=REPO, capture_output=True,
                                  text=True, timeout=20, stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            return 124, "timed out (does this mmsim know MMSIM_PARSE_ONLY?)"
        message = (done.stderr.strip() or done.stdout.strip()).split("\n")[0]
        return done.returncode, message

    @functools.lru_cache(maxsize=None)
    def parse(self, args):
        return self.run(list(args))

    @functools.lru_cache(maxsize=None)
    def subcommands(self, path):
        """The subcommands `mmsim PATH... --help` lists."""
        done = subprocess.run([self.binary, *path, "--help"], env=self.env, cwd=REPO,
                              capture_output=True, text=True, timeout=20)
        names, in_list = set(), False
        for line in done.stdout.split("\n"):
            if re.match(r"^subcommands:\s*$", line, re.I):
                in_list = True
            elif in_list and re.match(r"^  \S", line):
                names.add(line.split()[0])
            elif in_list and line.strip() and not line.startswith(" "):
                in_list = False
        return frozenset(names)

    def supports_parse_only(self):
        code, _ = self.run(["run", "/nonexistent/check_docs_probe.yaml"])
        return code == 0


def check_command(mmsim, page, number, args, inline, problems):
    where = f"{rel(page.path)}:{number}"
    shown = " ".join(["mmsim", *args])
    path = []
    for arg in args:
        if arg not in mmsim.subcommands(tuple(path)):
            break
        path.append(arg)
    if inline and path == args:
        return  # a mention of (sub)commands, each listed by --help
    code, message = mmsim.parse(tuple(args))
    if code != 0:
        problems.append(f"{where}: `{shown}` does not parse (exit {code}): {message}")


def rel(path):
    return os.path.relpath(path, REPO)


def main():
    global REPO
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", help="Markdown files (default: README.md, docs/*.md)")
    parser.add_argument("--root", default=REPO,
                        help="the repository links must stay inside, and whose README.md and "
                             "docs/*.md are the default files (default: this script's tree)")
    parser.add_argument("--mmsim", default=os.path.join(REPO, "build", "mmsim"),
                        help="the mmsim binary that parses the command lines (default: build/mmsim)")
    parser.add_argument("--links-only", action="store_true", help="check the links only")
    parser.add_argument("--verbose", "-v", action="store_true",
                        help="print each command line checked")
    args = parser.parse_args()
    REPO = os.path.abspath(args.root)
    files = args.files or [os.path.join(REPO, "README.md"),
                           *sorted(glob.glob(os.path.join(REPO, "docs", "*.md")))]
    files = [os.path.abspath(f) for f in files]
    for f in files:
        if not os.path.isfile(f):
            print(f"check_docs: no file {f}", file=sys.stderr)
            return 2
    mmsim = None
    if not args.links_only:
        if not os.access(args.mmsim, os.X_OK):
            print(f"check_docs: no mmsim binary at {args.mmsim} (build the mmsim target, pass "
                  "--mmsim, or use --links-only)", file=sys.stderr)
            return 2
        mmsim = Mmsim(os.path.abspath(args.mmsim))
        if not mmsim.supports_parse_only():
            print(f"check_docs: {args.mmsim} ignores MMSIM_PARSE_ONLY (an older build?); "
                  "refusing to run the docs' commands for real", file=sys.stderr)
            return 2
    problems, commands = [], 0
    for f in files:
        page = load_page(f)
        check_links(page, problems)
        if mmsim is None:
            continue
        for number, text, inline in command_lines(page):
            mm_args = mmsim_arguments(text)
            if mm_args is None:
                continue
            commands += 1
            if args.verbose:
                print(f"{rel(f)}:{number}: mmsim {' '.join(mm_args)}"
                      f"{'  (inline)' if inline else ''}")
            check_command(mmsim, page, number, mm_args, inline, problems)
    for problem in problems:
        print(problem)
    checked = f"{len(files)} files" + ("" if mmsim is None else f", {commands} mmsim command lines")
    print(f"check_docs: {checked}: {len(problems) or 'no'} problem{'' if len(problems) == 1 else 's'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
