#!/usr/bin/env python3
"""proofs/check_names.py -- keeps the mapping table of proofs/README.md true.

Every name the README puts in backticks (outside ``` blocks) is checked:
  * a path (has a '/' or a file suffix): the file exists (from the repository
    root, or from proofs/);
  * a test name Suite.Name: a TEST / TEST_F / RC_GTEST_PROP (Suite, Name) in
    tests/, or a ctest test added under that name;
  * a C++ qualified name a::b::c: every part is a word of include/ src/ tests/
    (hexcmap:: and std:: parts aside), and the last part is declared there
    (a word followed by '(' or a declaration keyword);
  * a plain identifier (template arguments stripped: contract_cell<1>): a
    name of the proofs/*.v code (comments aside: a lemma, a definition, a
    binder; coqc has checked that every name used there is declared), or of
    check.sh, else a word of the C++ code.
Backticked text with spaces or operators (formulas, code) is not a name and
is skipped.  Exit status 1, with the names not found, when any check fails.
"""
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def strip_comments(name, text):
    if name.endswith((".h", ".hpp", ".cpp")):
        text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
        text = re.sub(r"//[^\n]*", " ", text)
        return re.sub(r"^\s*#[^\n]*", " ", text, flags=re.M)  # preprocessor lines
    return re.sub(r"#[^\n]*", " ", text)  # CMake comments


def sources(dirs, exts):
    out = []
    for d in dirs:
        for base, _, files in os.walk(os.path.join(root, d)):
            for f in files:
                if f.endswith(exts):
                    out.append(strip_comments(f, read(os.path.join(base, f))))
    return "\n".join(out)


cpp = sources(["include", "src", "tests", "examples"], (".h", ".hpp", ".cpp", ".txt", ".cmake"))
cpp_words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", cpp))

coq_names = set()
coq_words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", read(os.path.join(here, "check.sh"))))
for f in os.listdir(here):
    if f.endswith(".v"):
        text = read(os.path.join(here, f))
        text = re.sub(r"\(\*.*?\*\)", " ", text, flags=re.S)
        coq_words.update(re.findall(r"[A-Za-z_][A-Za-z0-9_']*", text))
        coq_names.update(re.findall(
            r"\b(?:Theorem|Lemma|Corollary|Proposition|Fact|Remark|Definition|Fixpoint|Inductive|Record|Notation|Let)\s+([A-Za-z_][A-Za-z0-9_']*)", text))
        # record fields and constructors
        for body in re.findall(r"\bRecord\s+\w+\s*:=\s*(?:\w+\s*)?\{(.*?)\}", text, flags=re.S):
            coq_names.update(re.findall(r"([A-Za-z_][A-Za-z0-9_']*)\s*:", body))
        for body in re.findall(r"\bInductive\s+\w+[^:]*:=(.*?)\.", text, flags=re.S):
            coq_names.update(re.findall(r"\|\s*([A-Za-z_][A-Za-z0-9_']*)", body))
            coq_names.update(re.findall(r":=\s*([A-Za-z_][A-Za-z0-9_']*)", ":=" + body))

readme = read(os.path.join(here, "README.md"))
readme = re.sub(r"```.*?```", " ", readme, flags=re.S)
tokens = re.findall(r"`([^`\n]+)`", readme)

tests_text = sources(["tests"], (".cpp", ".txt", ".cmake"))
missing = []
checked = 0


def declared_cpp(name, text=None):
    text = cpp if text is None else text
    return re.search(r"\b" + re.escape(name) + r"\s*(\(|<|\{|=|;|\[)", text) or \
        re.search(r"\b(struct|class|using|enum|namespace)\s+(class\s+)?" + re.escape(name) + r"\b", text)


def scope_bodies(name):
    """The bodies of the structs, classes and namespaces called `name`."""
    bodies = []
    for mt in re.finditer(r"\b(struct|class|namespace)\s+" + re.escape(name) + r"\b[^;{]*\{", cpp):
        depth, i = 1, mt.end()
        while i < len(cpp) and depth:
            depth += {"{": 1, "}": -1}.get(cpp[i], 0)
            i += 1
        bodies.append(cpp[mt.end():i])
    return bodies


def qualified_ok(parts):
    if not parts:
        return True
    if len(parts) == 1:
        return declared_cpp(parts[0])
    # each scope declares the next part (or the code spells the name out)
    if re.search(r"\b" + re.escape("::".join(parts)) + r"\b", cpp):
        return True
    bodies = scope_bodies(parts[0])
    return any(declared_cpp(parts[1], b) for b in bodies) and \
        (len(parts) == 2 or qualified_ok(parts[1:]))


for tok in tokens:
    t = tok.strip()
    if re.search(r"\s", t) and not re.fullmatch(r"[\w./-]+", t):
        continue
    if t.startswith(".") and "/" not in t:
        continue  # a suffix (`.v`), not a file
    if "/" in t or re.search(r"\.(h|cpp|v|sh|py|md|ml|txt|cmake)$", t):
        path = t.split(":")[0]
        checked += 1
        if not (os.path.exists(os.path.join(root, path)) or os.path.exists(os.path.join(here, path))):
            missing.append(("file", t))
        continue
    m = re.fullmatch(r"([A-Z][A-Za-z0-9_]*)\.([A-Z][A-Za-z0-9_]*)", t)
    if m:
        checked += 1
        suite, name = m.groups()
        pat = r"(TEST|TEST_F|TEST_P|RC_GTEST_PROP)\(\s*" + suite + r"\s*,\s*" + name + r"\b"
        if not (re.search(pat, tests_text) or re.search(r"NAME\s+" + re.escape(t) + r"\b", tests_text)):
            missing.append(("test", t))
        continue
    bare = re.sub(r"<[^<>]*>", "", t)
    bare = re.sub(r"\(\)$", "", bare)
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*(::[A-Za-z_~][A-Za-z0-9_]*)*", bare):
        continue
    checked += 1
    if "::" in bare:
        parts = [p for p in bare.split("::") if p not in ("hexcmap", "std", "detail", "CGAL")]
        if not all(p in cpp_words for p in parts) or not qualified_ok(parts):
            missing.append(("C++", t))
        continue
    if bare in coq_names or bare in coq_words or bare in cpp_words:
        continue
    missing.append(("name", t))

for kind, t in missing:
    print(f"proofs/README.md: {kind} `{t}` not found", file=sys.stderr)
if missing:
    print(f"check_names: {len(missing)} of {checked} names not found", file=sys.stderr)
    sys.exit(1)
print(f"check_names: {checked} names in proofs/README.md found in the code and the proofs")
