#!/usr/bin/env python3
"""Runs every command the user documentation shows: each ```sh block of README.md and
docs/TUTORIAL.md, in that order, line by line in one shell (so `export` and `cd`
carry over), in a fresh folder that holds the repository's data/ and scripts/ and the
binary under test as build/apps/modsynth/modsynth. A block after a line
`<!-- file: NAME -->` is written to NAME first. A command passes when its exit status
is 0, or N when it ends with `# exit N`.

    docs_commands.py MODSYNTH_BINARY REPOSITORY [--skip-slow]

--skip-slow (the sanitizer build) leaves out the synths over a Timor module set: ten
times slower instrumented, they overrun the task's time limit; the uninstrumented run
of the suite runs them (as it runs cobra_module_sets, labelled speed for the same reason).
"""
import os
import re
import subprocess
import sys
import tempfile

DOCS = ["README.md", "docs/TUTORIAL.md"]
SLOW = ("data/catalogs/timor/",)


def blocks(text):
    """(kind, body, file name) per fenced block: kind 'sh' is run, a named block written."""
    out, lines, i, pending = [], text.split("\n"), 0, None
    while i < len(lines):
        m = re.match(r"<!-- file: (\S+) -->", lines[i].strip())
        if m:
            pending = m.group(1)
        elif lines[i].startswith("```"):
            info, body, i = lines[i][3:].strip(), [], i + 1
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            out.append((info, "\n".join(body) + "\n", pending))
            pending = None
        i += 1
    return out


def main():
    binary, repo = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    skip_slow = "--skip-slow" in sys.argv[3:]
    work = tempfile.mkdtemp(prefix="docs_commands_")
    for name in ("data", "scripts"):
        os.symlink(os.path.join(repo, name), os.path.join(work, name))
    os.makedirs(os.path.join(work, "build", "apps", "modsynth"))
    os.symlink(binary, os.path.join(work, "build", "apps", "modsynth", "modsynth"))
    script, commands = ["fails=0", "cd %s" % work], 0
    for doc in DOCS:
        for info, body, name in blocks(open(os.path.join(repo, doc)).read()):
            if name:
                script.append("cat > %s <<'DOCS_EOF'\n%sDOCS_EOF" % (name, body))
            if info != "sh":
                continue
            for line in body.split("\n"):
                if not line.strip() or line.lstrip().startswith("#"):
                    continue
                if skip_slow and any(mark in line for mark in SLOW):
                    print("skipped (slow under the sanitizers): %s" % line)
                    continue
                m = re.search(r"#\s*exit (\d+)\s*$", line)
                expect = int(m.group(1)) if m else 0
                commands += 1
                shown = line.replace("'", "'\\''")
                script.append("{ %s\n} >>commands.log 2>&1\nrc=$?; [ $rc = %d ] || { echo 'FAIL (%s, exit '$rc'): %s'; "
                              "fails=$((fails + 1)); }" % (line, expect, doc, shown))
    script.append('echo "docs_commands: %d commands, $fails failed"; [ $fails = 0 ]' % commands)
    r = subprocess.run(["bash", "-c", "\n".join(script)], cwd=work)
    if r.returncode != 0:
        log = os.path.join(work, "commands.log")
        if os.path.exists(log):
            sys.stdout.write(open(log).read()[-4000:])
    subprocess.run(["rm", "-rf", work])
    return r.returncode


if __name__ == "__main__":
    sys.exit(main())
