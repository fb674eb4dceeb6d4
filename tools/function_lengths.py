#!/usr/bin/env python3
"""The length of every C++ function in src/, and a ratchet on the long ones.

A function's length counts its lines from the first line of its declaration (after any
`template <...>` line) to its closing brace. Lambdas and local classes count in the function
that holds them. The scanner matches braces in the text with comments, string and character
literals (raw strings included) blanked out, so it needs no compiler.

  tools/function_lengths.py                       every function over 80 lines, longest first
  tools/function_lengths.py --check ALLOWLIST     fails (exit 1) when a function is over 80
                                                  lines and not listed, a listed one grew, or a
                                                  listed one shrank (lower or remove its entry)
  tools/function_lengths.py --write ALLOWLIST     writes today's long functions into ALLOWLIST

The allowlist only shrinks: each line is `path name lines` (path relative to the tree).
"""
import argparse
import os
import re
import sys

LIMIT = 80
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE_SUFFIXES = (".cc", ".cpp", ".cxx", ".h", ".hpp")

_RAW_STRING = re.compile(r'R"([^()\\ ]{0,16})\(')
_KEYWORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype",
             "alignof", "noexcept", "static_assert", "requires"}


def blank_literals(text):
    """`text` with comments and the insides of literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)

    def blank(s):
        return "".join(c if c == "\n" else " " for c in s)

    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(blank(text[i:j]))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(blank(text[i:j]))
            i = j
        elif c == "R" and _RAW_STRING.match(text, i) and not _ident_char(text, i - 1):
            m = _RAW_STRING.match(text, i)
            end = text.find(")" + m.group(1) + '"', m.end())
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + blank(text[i + 2:j]))
            i = j
        elif c in "\"'":
            # A digit separator (1'000) is not a character literal.
            if c == "'" and i > 0 and text[i - 1].isalnum():
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + blank(text[i + 1:j - 1]) + c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def blank_directives(code):
    """`code` with preprocessor lines (and their continuations) blanked: a macro's braces are
    not code."""
    lines = code.split("\n")
    continued = False
    for k, line in enumerate(lines):
        if continued or line.lstrip().startswith("#"):
            continued = line.endswith("\\")
            lines[k] = " " * len(line)
    return "\n".join(lines)


def _ident_char(text, i):
    return i >= 0 and (text[i].isalnum() or text[i] == "_")


def _strip_template_prefix(head):
    """The head without leading `template <...>` clauses (nested angle brackets matched)."""
    while True:
        m = re.match(r"\s*template\s*<", head)
        if not m:
            return head
        depth, j = 1, m.end()
        while j < len(head) and depth:
            depth += {"<": 1, ">": -1}.get(head[j], 0)
            j += 1
        head = head[j:]


def _first_paren_depth0(head):
    depth = 0
    for i, c in enumerate(head):
        if c in "([":
            if c == "(" and depth == 0:
                return i
            depth += 1
        elif c in ")]":
            depth -= 1
    return -1


def _function_name(head):
    """The declarator's name ("World::Step", "operator()") if `head` declares a function."""
    body = _strip_template_prefix(head)
    if re.match(r"\s*(namespace|class|struct|union|enum|extern|typedef|using)\b", body):
        return None
    m = re.search(r"operator\s*(\(\s*\)|[^\s(]+)\s*\(", body)
    if m:
        start = body.rfind(" ", 0, m.start()) + 1
        prefix = re.search(r"[\w:~]*$", body[:m.start()]).group(0)
        return (prefix + "operator" + re.sub(r"\s", "", m.group(1))).strip(), start
    p = _first_paren_depth0(body)
    if p < 0 or "=" in re.sub(r"(==|!=|<=|>=|operator=)", "", body[:p]):
        return None
    m = re.search(r"(~?[A-Za-z_]\w*(\s*<[^()]*>)?(\s*::\s*~?[A-Za-z_]\w*(\s*<[^()]*>)?)*)\s*$",
                  body[:p])
    if not m:
        return None
    name = re.sub(r"\s", "", m.group(1))
    if name.split("::")[-1] in _KEYWORDS:
        return None
    return name, m.start()


def _is_member_brace_init(head):
    """In a constructor's initializer list, `x_{...}`: a brace that is not the body."""
    body = _strip_template_prefix(head)
    p = _first_paren_depth0(body)
    if p < 0:
        return False
    depth = 0
    for i in range(p, len(body)):
        depth += {"(": 1, ")": -1}.get(body[i], 0)
        if depth == 0:
            tail = body[i + 1:]
            break
    else:
        return False
    return re.match(r"[\s\w&]*:(?!:)", tail) is not None and \
        re.search(r"[\w>]\s*$", tail) is not None and \
        re.search(r"(const|noexcept|override|final|mutable)\s*$", tail) is None


def functions(text):
    """(name, first line, last line) of every function defined in C++ `text`."""
    code = blank_directives(blank_literals(text))
    line_starts = [0] + [i + 1 for i, c in enumerate(code) if c == "\n"]

    def line_of(pos):
        lo, hi = 0, len(line_starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if line_starts[mid] <= pos:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1

    found = []
    # Scopes in which a brace may open a function: the file, namespaces, classes.
    # Each entry: (kind, class name or None).
    scopes = [("namespace", None)]
    head_start = 0
    i, n = 0, len(code)
    while i < n:
        c = code[i]
        if c in ";":
            head_start = i + 1
        elif c == "}":
            if len(scopes) > 1:
                scopes.pop()
            head_start = i + 1
        elif c == "{":
            head = code[head_start:i]
            # An access label ("public:") is not part of a declaration.
            head = re.sub(r"\b(public|private|protected)\s*:(?!:)", "", head)
            if _is_member_brace_init(head):
                i = _matching_brace(code, i) + 1
                continue
            stripped = _strip_template_prefix(head)
            named = _function_name(head)
            if re.match(r'\s*(namespace\b|extern\s*"\s*")', stripped):
                scopes.append(("namespace", None))
                head_start = i + 1
            elif re.match(r"\s*(class|struct|union)\b", stripped) and named is None:
                m = re.match(r"\s*(?:class|struct|union)\s+(?:\[\[[^\]]*\]\]\s*)?(\w+)",
                             stripped)
                scopes.append(("class", m.group(1) if m else None))
                head_start = i + 1
            else:
                end = _matching_brace(code, i)
                if named is not None:
                    enclosing = [s[1] for s in scopes if s[0] == "class" and s[1]]
                    qualified = "::".join(enclosing + [named[0]])
                    first = _first_line(code, head_start, i, line_of)
                    found.append((qualified, first, line_of(end)))
                i = end + 1
                head_start = i
                continue
        i += 1
    return found


def _first_line(code, head_start, brace, line_of):
    """The line of a declaration's first token after its template clauses."""
    head = code[head_start:brace]
    cleaned = re.sub(r"\b(public|private|protected)\s*:(?!:)",
                     lambda m: " " * len(m.group(0)), head)
    rest = _strip_template_prefix(cleaned)
    offset = len(cleaned) - len(rest)
    m = re.search(r"\S", rest)
    return line_of(head_start + offset + (m.start() if m else 0))


def _matching_brace(code, i):
    depth = 0
    for j in range(i, len(code)):
        if code[j] == "{":
            depth += 1
        elif code[j] == "}":
            depth -= 1
            if depth == 0:
                return j
    return len(code) - 1


def scan(root, folder="src"):
    """(path, name, lines, first line) of every function under root/folder."""
    rows = []
    for dirpath, _, files in os.walk(os.path.join(root, folder)):
        for f in sorted(files):
            if not f.endswith(SOURCE_SUFFIXES):
                continue
            path = os.path.join(dirpath, f)
            rel = os.path.relpath(path, root)
            with open(path, encoding="utf-8") as fh:
                for name, first, last in functions(fh.read()):
                    rows.append((rel, name, last - first + 1, first))
    return rows


def long_functions(rows, limit=LIMIT):
    return sorted((r for r in rows if r[2] > limit), key=lambda r: (-r[2], r[0], r[1]))


def read_allowlist(path):
    entries = {}
    with open(path, encoding="utf-8") as fh:
        for number, line in enumerate(fh, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            parts = line.split()
            if len(parts) != 3 or not parts[2].isdigit():
                raise SystemExit(f"{path}:{number}: expected 'path name lines', found {line!r}")
            entries[(parts[0], parts[1])] = (int(parts[2]), number)
    return entries


def check(rows, allowlist_path, limit=LIMIT):
    """The problems (one line each) that fail the ratchet."""
    allowed = read_allowlist(allowlist_path)
    lengths = {}
    for path, name, lines, first in rows:
        key = (path, name)
        if key not in lengths or lines > lengths[key][0]:
            lengths[key] = (lines, first)
    problems = []
    for path, name, lines, first in long_functions(rows, limit):
        if (path, name) not in allowed:
            problems.append(f"{path}:{first}: {name} is {lines} lines (limit {limit}): split it")
    for (path, name), (listed, number) in sorted(allowed.items()):
        where = f"{allowlist_path}:{number}"
        if (path, name) not in lengths:
            problems.append(f"{where}: {path} {name} not found: remove it from the list")
            continue
        lines, first = lengths[(path, name)]
        if lines <= limit:
            problems.append(f"{where}: {path}:{first}: {name} is {lines} lines now, within the "
                            f"limit: remove it from the list")
        elif lines > listed:
            problems.append(f"{path}:{first}: {name} grew from {listed} to {lines} lines: "
                            f"split it")
        elif lines < listed:
            problems.append(f"{where}: {path}:{first}: {name} shrank from {listed} to {lines} "
                            f"lines: lower its entry to {lines}")
    return problems


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=ROOT, help="the source tree (default: this one)")
    parser.add_argument("--limit", type=int, default=LIMIT)
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--check", metavar="ALLOWLIST")
    group.add_argument("--write", metavar="ALLOWLIST")
    args = parser.parse_args(argv)
    rows = scan(args.root)
    if args.check:
        problems = check(rows, args.check, args.limit)
        for p in problems:
            print(p)
        listed = len(read_allowlist(args.check))
        print(f"function_lengths: {len(rows)} functions, {listed} listed in {args.check}, "
              f"{len(problems)} problem(s)")
        return 1 if problems else 0
    long = long_functions(rows, args.limit)
    if args.write:
        with open(args.write, "w", encoding="utf-8") as fh:
            fh.write(f"# Functions in src/ longer than {args.limit} lines, each with its length: "
                     f"a ratchet\n# (tools/function_lengths.py --check). Split one, then remove "
                     f"its line; never add one.\n")
            for path, name, lines, _ in sorted(long):
                fh.write(f"{path} {name} {lines}\n")
        return 0
    for path, name, lines, first in long:
        print(f"{lines:4d}  {path}:{first}  {name}")
    print(f"{len(long)} of {len(rows)} functions are longer than {args.limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
