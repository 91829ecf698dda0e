#!/usr/bin/python3
"""The unity-build rule made mechanical (issue 20): the libraries compile their .cpp files in
batches, each batch as one translation unit (cmake/unity_build.cmake), so two files of one library
must not define the same file-local name -- a function of the same signature, a constant, a type
or a using-alias in an anonymous namespace, or a `static` function at namespace scope -- or the
build breaks as soon as the two land in one batch. This finds every such pair at once, whatever
the batches are today.

    /usr/bin/python3 scripts/check_unity_names.py [ROOT]

Exit 0 when there is none; else 1, one line per clash: the name and the files (file:line).
"""
import os
import re
import sys

# Library -> its source folders (what each add_library compiles; tests are not unity builds).
LIBRARIES = {
    "airmotor_core": ["core/engine"],
    "airmotor_io": ["core/io"],
    "airmotor_widgets": ["widgets"],
    "airmotor_cli_lib": ["app/cli"],
    "airmotor_workbench_lib": ["app/docks", "app/workbench", "app/jobs", "app/dialogs"],
}
EXCLUDE: set = set()  # folders of another library inside a listed one

TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|R"(?P<d>[^(]*)\(.*?\)(?P=d)"|"(?:\\.|[^"\\\n])*"|'
                   r"'(?:\\.|[^'\\\n])*'", re.S)


def blank(m):
    # Keep the newlines so that line numbers stay right.
    return re.sub(r"[^\n]", " ", m.group(0)) if m.group(0)[0] in "/R\"'" else m.group(0)


def sources(root, folders):
    for folder in folders:
        base = os.path.join(root, folder)
        for dirpath, dirnames, files in os.walk(base):
            rel = os.path.relpath(dirpath, root)
            dirnames[:] = [d for d in dirnames if os.path.join(rel, d) not in EXCLUDE]
            for f in sorted(files):
                if f.endswith(".cpp"):
                    yield os.path.join(dirpath, f)


DECL = re.compile(
    r"(?:^|[;{}])\s*(?P<decl>(?:template\s*<[^{};]*>\s*)?"
    r"(?:(?P<static>static)\s+)?(?:inline\s+|constexpr\s+|const\s+)*"
    r"(?:(?P<kind>struct|class|enum\s+class|enum|using)\s+(?P<tname>\w+)"
    r"|[\w:<>,\s\*&]+?[\s\*&](?P<fname>\w+)\s*\((?P<params>[^;{}]*)\)\s*(?:const\s*)?(?:noexcept\s*)?\{"
    r"|[\w:<>,\s\*&]+?[\s\*&](?P<vname>k\w+|\w+)\s*(?:=|\{|\[)))", re.S)


def local_names(path):
    text = TOKEN.sub(blank, open(path, encoding="utf-8").read())
    # Depth of each anonymous namespace's body: a declaration counts when it starts right there.
    names = []
    depth, anon = 0, []
    kinds = []  # what each open brace is: "anon", "ns", "other"
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if c == "{":
            before = text[max(0, i - 200):i]
            if re.search(r"\bnamespace\s*$", before):
                kinds.append("anon")
            elif re.search(r"\bnamespace\s+[\w:]+\s*$", before):
                kinds.append("ns")
            else:
                kinds.append("other")
            i += 1
            if kinds[-1] in ("anon", "ns"):
                scan_scope(text, i, kinds[-1] == "anon", names, path)
            continue
        if c == "}":
            if kinds:
                kinds.pop()
        i += 1
    return names


def scan_scope(text, start, anonymous, names, path):
    """Declarations directly in the namespace body that starts at `start` (not nested deeper)."""
    depth = 0
    i = start
    statement = start
    while i < len(text):
        c = text[i]
        if c == "{":
            if depth == 0:
                head = text[statement:i]
                record(head + "{", statement, text, anonymous, names, path)
            depth += 1
        elif c == "}":
            if depth == 0:
                return
            depth -= 1
            if depth == 0:
                statement = i + 1
        elif c == ";" and depth == 0:
            record(text[statement:i + 1], statement, text, anonymous, names, path)
            statement = i + 1
        i += 1


HEAD = re.compile(
    r"^\s*(?:template\s*<[^{};]*>\s*)?(?P<static>static\s+)?(?:(?:inline|constexpr|const)\s+)*"
    r"(?:(?P<kind>struct|class|enum\s+class|enum|using)\s+(?P<tname>\w+)"
    r"|(?P<ret>[\w:<>,\s\*&]+?)[\s\*&](?P<fname>~?\w+)\s*\((?P<params>[^;{}]*)\)\s*(?:const\s*)?(?:noexcept\s*)?\{"
    r"|(?P<vtype>[\w:<>,\s\*&]+?)[\s\*&](?P<vname>\w+)\s*(?:=|\{|\[|;))", re.S)
SKIP = {"namespace", "return", "if", "for", "while", "switch", "operator", "extern", "friend"}


def record(head, offset, text, anonymous, names, path):
    m = HEAD.match(head)
    if not m:
        return
    line = text.count("\n", 0, offset + len(head) - len(head.lstrip())) + 1
    if m.group("tname"):
        kind = m.group("kind")
        if kind == "using":
            # A using-declaration (using a::b;) may be repeated; an alias clashes only when the
            # two name different types.
            alias = re.match(r"\s*using\s+\w+\s*=\s*([^;]*);", head[m.start("kind"):] if False else
                             head[head.find("using"):])
            if anonymous and alias:
                names.append(("alias", m.group("tname"), re.sub(r"\s+", "", alias.group(1)), path,
                              line))
            return
        if anonymous:
            names.append(("type", m.group("tname"), "", path, line))
        return
    if m.group("fname"):
        name = m.group("fname")
        ret = (m.group("ret") or "").split()
        if name in SKIP or "::" in name or (ret and ret[-1] in SKIP) or (ret and ret[0] == "namespace"):
            return
        if anonymous or m.group("static"):
            params = re.sub(r"\s+", " ", re.sub(r"=[^,]*", "", m.group("params"))).strip()
            params = ",".join(re.sub(r"\s*\w+$", "", p.strip()) for p in params.split(","))
            names.append(("function", name, params, path, line))
        return
    if m.group("vname") and anonymous:
        vtype = (m.group("vtype") or "").split()
        if vtype and vtype[0] not in SKIP and vtype[0] != "namespace":
            names.append(("name", m.group("vname"), "", path, line))


def self_test():
    """The checker on a made-up library: it must find each kind of clash and nothing else."""
    import tempfile
    root = tempfile.mkdtemp()
    os.makedirs(os.path.join(root, "widgets"))
    files = {
        "a.cpp": "namespace airmotor {\nnamespace {\nint lineOf(const char* t, int o) { return o; }\n"
                 "constexpr int kChunk = 64;\nstruct Reader { int x; };\nusing Clock = int;\n"
                 "void f(int a) {}\n}  // namespace\nstatic double g(double v) { return v; }\n"
                 "void shared() {}\n}  // namespace airmotor\n",
        "b.cpp": "namespace airmotor {\nnamespace {\n// int lineOf(const char* t, int o) in a comment\n"
                 "int lineOf(const char* text, int offset) { return 1; }\nconstexpr int kChunk = 1 << 16;\n"
                 "class Reader {};\nusing Clock = int;\nvoid f(double a) {}\n}  // namespace\n"
                 "static double g(double x) { return x; }\nvoid shared() {}\n}  // namespace airmotor\n",
    }
    for name, text in files.items():
        with open(os.path.join(root, "widgets", name), "w") as f:
            f.write(text)
    found = []
    for kind, name, params, path, line in local_names(os.path.join(root, "widgets", "a.cpp")):
        found.append((kind, name))
    expected = [("function", "lineOf"), ("name", "kChunk"), ("type", "Reader"), ("alias", "Clock"),
                ("function", "f"), ("function", "g")]
    if sorted(found) != sorted(expected):
        print("self-test: a.cpp gave", found)
        return 1
    import io
    import contextlib
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = check(root)
    lines = out.getvalue().splitlines()
    # lineOf, kChunk, Reader and g clash; Clock (same type), f (other signature), shared (not
    # file-local) do not.
    want = {"'lineOf'", "'kChunk'", "'Reader'", "'g'"}
    got = {l.split()[2] for l in lines}
    if rc != 1 or got != want:
        print("self-test: expected clashes %s, got %s" % (sorted(want), lines))
        return 1
    print("self-test passed")
    return 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--self-test":
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return check(root)


def check(root):
    clashes = 0
    for library, folders in LIBRARIES.items():
        seen = {}
        for path in sources(root, folders):
            for kind, name, params, p, line in local_names(path):
                where = "%s:%d" % (os.path.relpath(p, root), line)
                if kind == "alias":  # the same alias of the same type is allowed
                    key = ("alias", name)
                    if key in seen and seen[key][0] != params:
                        print("%s: alias '%s' names two types: %s and %s"
                              % (library, name, seen[key][1], where))
                        clashes += 1
                    seen.setdefault(key, (params, where))
                    continue
                key = (name, params) if kind == "function" else (name, "")
                if key in seen and not seen[key].startswith(os.path.relpath(p, root) + ":"):
                    print("%s: %s '%s' is defined file-locally twice: %s and %s"
                          % (library, kind, name, seen[key], where))
                    clashes += 1
                else:
                    seen.setdefault(key, where)
    return 1 if clashes else 0


if __name__ == "__main__":
    sys.exit(main())
