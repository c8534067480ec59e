#!/usr/bin/python3
"""Extracts the examples from the user docs so that the tests run them and they cannot rot.

  extract_examples.py cpp DOCS_DIR OUT_DIR   writes OUT_DIR/NAME.cpp for every ```cpp block
                                             whose first line is `// example: NAME`
  extract_examples.py sh DOCS_DIR            runs every ```sh block (set -e) in a fresh
                                             directory with $STRATA_BIN on PATH
"""
import os, pathlib, re, subprocess, sys, tempfile

FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.S | re.M)


def blocks(docs_dir, language):
    for md in sorted(pathlib.Path(docs_dir).glob("*.md")):
        for m in FENCE.finditer(md.read_text()):
            if m.group(1) == language:
                yield md, m.group(2)


def extract_cpp(docs_dir, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    names = []
    for md, code in blocks(docs_dir, "cpp"):
        first = code.splitlines()[0] if code else ""
        m = re.match(r"// example: (\w+)", first)
        if not m:
            continue
        path = pathlib.Path(out_dir) / (m.group(1) + ".cpp")
        if not path.exists() or path.read_text() != code:
            path.write_text(code)
        names.append(m.group(1))
    print(";".join(names), end="")


def run_sh(docs_dir):
    env = dict(os.environ)
    env["PATH"] = os.environ["STRATA_BIN"] + os.pathsep + env["PATH"]
    failures = 0
    count = 0
    for md, code in blocks(docs_dir, "sh"):
        count += 1
        with tempfile.TemporaryDirectory() as work:
            r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", code], cwd=work, env=env,
                               capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            failures += 1
            print(f"FAILED example in {md.name}:\n{code}\nstdout:\n{r.stdout[-2000:]}\nstderr:\n{r.stderr[-2000:]}")
    print(f"{count - failures} of {count} shell examples passed")
    return 1 if failures or count == 0 else 0


if __name__ == "__main__":
    if sys.argv[1] == "cpp":
        extract_cpp(sys.argv[2], sys.argv[3])
    else:
        sys.exit(run_sh(sys.argv[2]))
