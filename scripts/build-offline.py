#!/usr/bin/env python3
"""Inline the page (www/) into one HTML file that works from file:// offline.

The page is a small graph of ES modules (www/app.js and www/js/*.js) plus
the wasm-bindgen glue (www/pkg/jumpcalc.js, with the JS snippets it imports
from www/pkg/snippets/) and the wasm. Two bundles are
made by concatenation, dependencies first: the page's (inline module
script) and the worker's (www/js/worker.js; a non-executable text block that
the page turns into a Blob-URL worker). In each, the glue's `export`
keywords are dropped, the glue import line `import init, * as jc from
".../pkg/jumpcalc.js";` becomes a namespace object, local `import` lines go,
and `export` keywords of the modules are dropped. The modules share one
block scope, so a top-level name defined twice fails the build. The wasm
goes into a non-executable base64 block that the page compiles once and
posts to the workers. The served page's inline early-start script (the
only inline script of index.html) moves after the wasm and worker blocks it
reads. The page's CSP is replaced by one that allows exactly
the inline blocks by their SHA-256 hashes (no 'unsafe-inline', no
'unsafe-eval') and Blob-URL workers.
Usage: build-offline.py WWW_DIR OUT_FILE
"""
import base64
import hashlib
import pathlib
import re
import sys

GLUE_IMPORT = re.compile(r'^import init, \* as jc from "(?:\./|\.\./)pkg/jumpcalc\.js";$', re.M)
LOCAL_IMPORT = re.compile(r'^import\s+(?:\{[^}]*\}|[\w$]+)\s+from\s+"(\.{1,2}/[^"]+)";[ \t]*$', re.M)
TOP_DECL = re.compile(r"^(?:export\s+)?(?:async\s+)?(?:function\*?|class|const|let|var)\s+([A-Za-z_$][\w$]*)", re.M)


def fail(msg):
    sys.exit(f"build-offline: {msg}")


SNIPPET_IMPORT = re.compile(r"^import \{ ([\w$, ]+) \} from '\./(snippets/[^']+\.js)';$", re.M)


def inline_snippets(glue, pkg):
    """Replace each `import { a, b } from './snippets/...';` of the glue by the
    snippet's text in a function scope (its top-level names stay its own)."""

    def inline(m):
        names = [n.strip() for n in m.group(1).split(",")]
        text = (pkg / m.group(2)).read_text()
        text = re.sub(r"^export\s+(?=(?:async\s+)?(?:function|class|const|let)\b)", "", text, flags=re.M)
        if re.search(r"^\s*(export|import)\b", text, flags=re.M):
            fail(f"{m.group(2)}: an import/export this script does not handle")
        return f"const {{ {', '.join(names)} }} = (() => {{\n{text}\nreturn {{ {', '.join(names)} }};\n}})();"

    return SNIPPET_IMPORT.sub(inline, glue)


def transform_glue(glue, pkg):
    glue = inline_snippets(glue, pkg)
    names = []

    def strip(m):
        names.append(m.group(2))
        return m.group(1)

    glue = re.sub(r"^export ((?:async )?(?:function\*?|class|const|let) ([A-Za-z_$][\w$]*))", strip, glue, flags=re.M)
    tail = "export { initSync, __wbg_init as default };"
    if tail not in glue:
        fail("wasm-bindgen glue has no recognisable export list (has the CLI version changed?)")
    if re.search(r"^\s*(export|import)\b", glue.replace(tail, ""), flags=re.M):
        fail("wasm-bindgen glue has an import/export this script does not handle")
    members = ", ".join(sorted(set(names)) + ["initSync", "default: __wbg_init"])
    glue = glue.replace(tail, f"const __jc = Object.freeze({{ {members} }});")
    return glue


def bundle(entry):
    """The modules reachable from `entry` (a Path), dependencies first, as one script body."""
    order, seen, stack = [], set(), []

    def visit(path):
        path = path.resolve()
        if path in seen:
            return
        if path in stack:
            fail(f"import cycle through {path.name}")
        stack.append(path)
        text = path.read_text()
        for m in LOCAL_IMPORT.finditer(text):
            visit(path.parent / m.group(1))
        stack.pop()
        seen.add(path)
        order.append((path, text))

    visit(entry)
    names, parts = {}, []
    for path, text in order:
        if re.search(r"\bimport\s*\(", text):
            fail(f"{path.name}: dynamic import() cannot be bundled")
        text = GLUE_IMPORT.sub("const init = __jc.default;\nconst jc = __jc;", text)
        text = LOCAL_IMPORT.sub("", text)
        if re.search(r"^\s*import\b", text, flags=re.M):
            fail(f"{path.name}: an import this script does not handle")
        text = re.sub(r"^export\s+\{[^}]*\};?[ \t]*$", "", text, flags=re.M)
        text = re.sub(r"^export\s+(?=(?:async\s+)?(?:function|class|const|let|var)\b)", "", text, flags=re.M)
        if re.search(r"^\s*export\b", text, flags=re.M):
            fail(f"{path.name}: an export this script does not handle")
        for m in TOP_DECL.finditer(text):
            n = m.group(1)
            if n in ("init", "jc") and "__jc" in m.group(0):
                continue
            if n in names and names[n] != path.name:
                fail(f"top-level name {n!r} is defined in both {names[n]} and {path.name}")
            names[n] = path.name
        parts.append(f"// ---- {path.name}\n{text}")
    return "\n".join(parts)


def sha256(text):
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode()).digest()).decode() + "'"


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    www = pathlib.Path(sys.argv[1])
    out = pathlib.Path(sys.argv[2])
    html = (www / "index.html").read_text()
    css = (www / "style.css").read_text()
    glue = transform_glue((www / "pkg" / "jumpcalc.js").read_text(), www / "pkg")
    wasm = (www / "pkg" / "jumpcalc_bg.wasm").read_bytes()

    # The page's modules in one block so that their names cannot clash with the glue's.
    script = "\n" + glue + "\n{\n" + bundle(www / "app.js") + "\n}\n"
    # Chromium refuses module workers from blob: URLs of a file:// page, so the
    # worker bundle is a classic script: no import/export, and no import.meta.
    worker = "\n" + glue + "\n{\n" + bundle(www / "js" / "worker.js") + "\n}\n"
    worker = worker.replace("import.meta.url", "self.location.href")
    if "import.meta" in worker:
        fail("worker script uses import.meta beyond import.meta.url")
    # The served page's inline early start (the only inline script of index.html):
    # its CSP must allow it by hash; here it moves after the blocks it reads.
    boots = re.findall(r"<script>(.*?)</script>\n", html, flags=re.S)
    if len(boots) != 1:
        fail(f"index.html has {len(boots)} inline <script> blocks, expected 1 (the early start)")
    early = boots[0]
    if sha256(early) not in html:
        fail(f"index.html's CSP does not allow its inline script: put {sha256(early)} in its script-src")
    for name, text in (("inline script", script), ("worker script", worker), ("boot script", early)):
        if "</script" in text.lower():
            fail(f"{name} contains </script")
    style = "\n" + css + "\n"
    if "</style" in style.lower():
        fail("inline style contains </style")

    csp = (
        "default-src 'none'; "
        f"script-src {sha256(early)} {sha256(script)} 'wasm-unsafe-eval'; "
        "worker-src blob:; "
        f"style-src {sha256(style)}; "
        "img-src data: blob:; object-src 'none'; base-uri 'none'; form-action 'none'"
    )
    b64 = base64.b64encode(wasm).decode()
    wrapped = "\n".join(b64[i : i + 100] for i in range(0, len(b64), 100))

    subs = [
        (r"<script>.*?</script>\n", ""),
        (r'<meta http-equiv="Content-Security-Policy"[^>]*>', f'<meta http-equiv="Content-Security-Policy" content="{csp}">'),
        (r'<link rel="stylesheet" href="style.css">', f"<style>{style}</style>"),
        (
            r'<script type="module" src="app.js"></script>',
            f'<script type="text/plain" id="jumpcalc-worker-src">{worker}</script>\n'
            f'<script type="application/wasm-base64" id="jumpcalc-wasm">\n{wrapped}\n</script>\n'
            f"<script>{early}</script>\n"
            f'<script type="module">{script}</script>',
        ),
    ]
    html = re.sub(r'<!-- Fetch the module graph[^>]*-->\n', "", html)
    html = re.sub(r'<link rel="(?:module)?preload"[^>]*>\n', "", html)
    for pattern, repl in subs:
        html, n = re.subn(pattern, lambda _m, r=repl: r, html, count=1, flags=re.S)
        if n != 1:
            fail(f"index.html has no {pattern!r}")
    if re.search(r'\b(src|href)="(?!#|data:|blob:)[^"]+"', html):
        fail("the offline page still references an external file: " + re.search(r'\b(src|href)="[^"]+"', html).group(0))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(html)
    print(f"build-offline: {out} {out.stat().st_size} bytes (wasm {len(wasm)} bytes)")


if __name__ == "__main__":
    main()
