#!/usr/bin/env python3
"""Inline www/{index.html, style.css, app.js, pkg/*} into one HTML file.

The wasm-bindgen glue (an ES module) and app.js are joined into one inline
module script: the glue's `export` keywords are dropped and app.js's import
line is replaced by a namespace object. The wasm goes into a non-executable
<script type="application/wasm-base64"> data block that app.js decodes. The
page's CSP is replaced by one that allows exactly these inline blocks by
their SHA-256 hashes (no 'unsafe-inline', no 'unsafe-eval').
Usage: build-offline.py WWW_DIR OUT_FILE
"""
import base64
import hashlib
import pathlib
import re
import sys

APP_IMPORT = 'import init, * as jc from "./pkg/jumpcalc.js";'


def fail(msg):
    sys.exit(f"build-offline: {msg}")


def transform_glue(glue):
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


def sha256(text):
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode()).digest()).decode() + "'"


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    www = pathlib.Path(sys.argv[1])
    out = pathlib.Path(sys.argv[2])
    html = (www / "index.html").read_text()
    css = (www / "style.css").read_text()
    app = (www / "app.js").read_text()
    glue = (www / "pkg" / "jumpcalc.js").read_text()
    wasm = (www / "pkg" / "jumpcalc_bg.wasm").read_bytes()

    if APP_IMPORT not in app:
        fail(f"app.js no longer starts with {APP_IMPORT!r}")
    app = app.replace(APP_IMPORT, "const init = __jc.default;\nconst jc = __jc;", 1)
    # app.js in a block so that its names cannot clash with the glue's.
    script = "\n" + transform_glue(glue) + "\n// ---- app.js\n{\n" + app + "\n}\n"
    if "</script" in script.lower():
        fail("inline script contains </script")
    style = "\n" + css + "\n"
    if "</style" in style.lower():
        fail("inline style contains </style")

    csp = (
        "default-src 'none'; "
        f"script-src {sha256(script)} 'wasm-unsafe-eval'; "
        f"style-src {sha256(style)}; "
        "img-src data: blob:; object-src 'none'; base-uri 'none'; form-action 'none'"
    )
    b64 = base64.b64encode(wasm).decode()
    wrapped = "\n".join(b64[i : i + 100] for i in range(0, len(b64), 100))

    subs = [
        (r'<meta http-equiv="Content-Security-Policy"[^>]*>', f'<meta http-equiv="Content-Security-Policy" content="{csp}">'),
        (r'<link rel="stylesheet" href="style.css">', f"<style>{style}</style>"),
        (
            r'<script type="module" src="app.js"></script>',
            f'<script type="application/wasm-base64" id="jumpcalc-wasm">\n{wrapped}\n</script>\n'
            f'<script type="module">{script}</script>',
        ),
    ]
    for pattern, repl in subs:
        html, n = re.subn(pattern, lambda _m, r=repl: r, html, count=1)
        if n != 1:
            fail(f"index.html has no {pattern!r}")
    if re.search(r'\b(src|href)="(?!#|data:|blob:)[^"]+"', html):
        fail("the offline page still references an external file: " + re.search(r'\b(src|href)="[^"]+"', html).group(0))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(html)
    print(f"build-offline: {out} {out.stat().st_size} bytes (wasm {len(wasm)} bytes)")


if __name__ == "__main__":
    main()
