#!/usr/bin/env python3
"""Lists the C++ functions longer than a maximum (60 lines by default).

    function_length.py [--max N] [--list] ROOT FOLDER...

Reads every .cpp/.hpp/.h/.cc file under ROOT/FOLDER (recursively) and
counts each function's lines from the line where its signature starts to
the line of its closing brace. Exits 1 if any function is longer than N
(each is printed as "file:line: name: L lines"), 0 otherwise; --list prints
every function with its length.

How it finds functions: comments, string and character literals and
preprocessor lines are blanked out; then every '{' whose enclosing scope is
a namespace, a class or the file, and whose header (the text since the last
';', '{' or '}') ends in a parameter list -- optionally followed by const,
noexcept, override, a trailing return type or a constructor's initialiser
list -- opens a function. Lambdas and blocks inside a function count as
part of it. Brace initialisers in class scope ("x_{0};") are not functions.
"""
import os
import re
import sys

EXTENSIONS = (".cpp", ".hpp", ".h", ".cc", ".hh")
CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "try", "return"}


def blank(text):
    """The text with comments, literals and preprocessor lines replaced by
    spaces (newlines kept, so that line numbers stay)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == "\n":
            line_start = True
            out.append(c)
            i += 1
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            k = text.find("(", i)
            delim = ")" + text[i + 2:k] + '"'
            j = text.find(delim, k)
            j = n if j < 0 else j + len(delim)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def function_name(header):
    """The function's name from its header, or None if it is no function."""
    h = " ".join(header.split())
    if not h or "=" in re.sub(r"operator\s*\S+|->|[<>!=]=", "", h.split("(")[0]):
        return None
    if re.match(r"^(namespace|class|struct|union|enum|extern\s+\"C\"\s*$)", h):
        return None
    # Strip a constructor's initialiser list: "Name(...) : a_(x), b_(y)".
    depth, cut = 0, None
    for k, ch in enumerate(h):
        if ch in "(<[":
            depth += 1
        elif ch in ")>]":
            depth -= 1
        elif ch == ":" and depth == 0 and h[k - 1:k + 1] != "::" and h[k:k + 2] != "::":
            cut = k
            break
    sig = h[:cut] if cut is not None else h
    if cut is not None and not re.search(r"[)\w]\s*$", h):
        return None
    m = re.search(r"([~\w:]+(?:operator\s*[^\s(]+)?)\s*\([^()]*(?:\([^()]*\)[^()]*)*\)\s*"
                  r"(?:const|noexcept|override|final|mutable|volatile|&|&&|->\s*[\w:<>,\s*&]+|\s)*$", sig)
    if not m:
        return None
    name = m.group(1)
    if name.split("::")[-1] in CONTROL or name in CONTROL:
        return None
    return name


def functions(path):
    """(name, first line, last line) of every function in the file."""
    text = blank(open(path, encoding="utf-8", errors="replace").read())
    result = []
    scopes = []  # per open brace: "function", "scope" (namespace/class) or "block"
    header_start = 0
    for i, c in enumerate(text):
        if c == "{":
            inside_function = any(s[0] == "function" for s in scopes)
            kind = "block"
            if not inside_function:
                header = text[header_start:i]
                name = function_name(header)
                if name:
                    first = text.count("\n", 0, header_start + len(header) - len(header.lstrip())) + 1
                    kind = ("function", name, first)
                elif re.search(r"\b(namespace|class|struct|union|enum)\b", header) or \
                        re.match(r"\s*extern\s*$", header):
                    kind = "scope"
            scopes.append(kind if isinstance(kind, tuple) else (kind,))
            header_start = i + 1
        elif c == "}":
            if scopes:
                s = scopes.pop()
                if s[0] == "function":
                    result.append((s[1], s[2], text.count("\n", 0, i) + 1))
            header_start = i + 1
        elif c == ";":
            header_start = i + 1
    return result


def main(argv):
    limit, show_all, args = 60, False, []
    it = iter(argv)
    for a in it:
        if a == "--max":
            limit = int(next(it))
        elif a == "--list":
            show_all = True
        else:
            args.append(a)
    if len(args) < 2:
        sys.exit(__doc__)
    root, folders = args[0], args[1:]
    too_long = 0
    for folder in folders:
        base = os.path.join(root, folder)
        if not os.path.isdir(base):
            sys.exit("function_length.py: %s is not a folder" % base)
        for d, _, files in sorted(os.walk(base)):
            for f in sorted(files):
                if not f.endswith(EXTENSIONS):
                    continue
                path = os.path.join(d, f)
                for name, first, last in functions(path):
                    n = last - first + 1
                    rel = os.path.relpath(path, root)
                    if n > limit:
                        too_long += 1
                        print("%s:%d: %s: %d lines (at most %d)" % (rel, first, name, n, limit))
                    elif show_all:
                        print("%s:%d: %s: %d lines" % (rel, first, name, n))
    print("function_length.py: %d function(s) longer than %d lines in %s" %
          (too_long, limit, " ".join(folders)))
    return 1 if too_long else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
