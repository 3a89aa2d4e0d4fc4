#!/usr/bin/env python3
"""Runs one case of the bad-input catalogue (tests/catalogue/cases/*.toml) against the isotrace
binary and checks its exit status and its message; docs/fuzzing.md, "The catalogue", says how
the cases are written. Exit 0: the case behaves as the catalogue says. Exit 77 (CTest's skip):
the case is marked `fix = "..."` (the behaviour it still lacks, in a few words) and still
behaves wrongly, or it cannot be staged here. Exit 1: a failure, including a marked case that now
behaves rightly (its mark must go)."""

import argparse
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
import tomllib

SKIP = 77
REQUIRED = ("name", "args", "exit", "message")
OPTIONAL = ("absent", "files", "generate", "fix", "why", "leaves_nothing", "max_cpu_seconds", "signal",
            "file_size_limit", "needs_non_root", "mkdir", "chmod", "written")


def load_cases(path):
    with open(path, "rb") as f:
        return tomllib.load(f).get("case", [])


def check_well_formed(paths, minimum):
    """Every case has the fields it needs and no others, names are unique, regexes compile."""
    problems, names, marked = [], set(), []
    for path in paths:
        with open(path, encoding="utf-8") as f:
            seen_by_cmake = len(re.findall(r'^name = "[^"]+"', f.read(), re.MULTILINE))
        if seen_by_cmake != len(load_cases(path)):
            problems.append(f"{path}: {seen_by_cmake} `name = \"...\"` lines at the start of a "
                            f"line for {len(load_cases(path))} cases: CMake would miss some")
        for case in load_cases(path):
            name = case.get("name", "?")
            for key in REQUIRED:
                if key not in case:
                    problems.append(f"{path}: {name}: no `{key}`")
            for key in case:
                if key not in REQUIRED + OPTIONAL:
                    problems.append(f"{path}: {name}: unknown field `{key}`")
            if name in names:
                problems.append(f"{path}: {name}: the name is used twice")
            names.add(name)
            try:
                re.compile(case.get("message", ""))
                re.compile(case.get("absent", ""))
                for want in case.get("written", {}).values():
                    re.compile(want.get("message", ""))
                    re.compile(want.get("absent", ""))
            except re.error as e:
                problems.append(f"{path}: {name}: message is not a regex: {e}")
            if "fix" in case:
                if not str(case["fix"]).strip() or "why" not in case:
                    problems.append(f"{path}: {name}: a `fix` names the missing behaviour and "
                                    f"says `why`")
                marked.append(f"{name} ({case['fix']})")
    if len(names) < minimum:
        problems.append(f"only {len(names)} cases; the catalogue promises at least {minimum}")
    for p in problems:
        print(p)
    print(f"{len(names)} cases, {len(marked)} marked to be fixed: {', '.join(marked) or 'none'}")
    return 1 if problems else 0


def expand(text, places):
    for key, value in places.items():
        text = text.replace("{" + key + "}", value)
    return text


def stage(case, work, places):
    """Writes the case's input files into its empty work folder."""
    for rel, spec in case.get("files", {}).items():
        if isinstance(spec, str):
            spec = {"text": spec}
        # latin-1 writes each character below U+0100 as that one byte: the way to state bytes
        # that are not UTF-8 (a lone 0xFF) in a TOML file, which must itself be UTF-8.
        data = spec["text"].encode(spec.get("encoding", "utf-8"))
        with open(os.path.join(work, rel), "wb") as f:
            f.write(data)
    gen = case.get("generate")
    if gen:
        # A large input from a repeated unit; "{i}" in the unit counts from 1.
        unit, count = gen["repeat"], gen["count"]
        body = "".join(unit.replace("{i}", str(i + 1)) for i in range(count)) if "{i}" in unit \
            else unit * count
        with open(os.path.join(work, gen["file"]), "w", encoding="utf-8") as f:
            f.write(gen.get("prefix", "") + body + gen.get("suffix", ""))
    for rel in case.get("mkdir", []):
        os.makedirs(os.path.join(work, rel), exist_ok=True)
    for rel, mode in case.get("chmod", {}).items():
        os.chmod(os.path.join(work, rel), int(mode, 8))


def run(case, binary, work, places):
    args = [binary] + [expand(a, places) for a in case["args"]]
    limit = case.get("file_size_limit")

    def before_exec():
        if limit is not None:
            # Ignored, SIGXFSZ stays ignored across exec: a write past the limit then fails with
            # EFBIG, which is what a full disk looks like to the program.
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    start = time.monotonic()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.Popen(args, cwd=work, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, preexec_fn=before_exec)
    sig = case.get("signal")
    if sig:
        try:
            proc.wait(timeout=sig["after"])
        except subprocess.TimeoutExpired:
            proc.send_signal(getattr(signal, "SIG" + sig["name"]))
    try:
        out, _ = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
    seconds = time.monotonic() - start
    # The CPU time of the one child waited for: unlike the wall time it does not shrink with
    # the number of cores, so it tells a render that ran from a check made before it anywhere.
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    # A death by signal reads as the shell reports it, 128 + the signal's number.
    code = proc.returncode if proc.returncode >= 0 else 128 - proc.returncode
    return code, out.decode("utf-8", "replace"), seconds, cpu


def verdict(case, code, out, cpu, work, inputs):
    wrong = []
    expected = case["exit"] if isinstance(case["exit"], list) else [case["exit"]]
    if code not in expected:
        wrong.append(f"exit status {code}, expected {' or '.join(map(str, expected))}")
    if not re.search(case["message"], out, re.MULTILINE):
        wrong.append(f"the output does not match /{case['message']}/")
    if "absent" in case and re.search(case["absent"], out, re.MULTILINE):
        wrong.append(f"the output matches /{case['absent']}/, which it must not")
    if "max_cpu_seconds" in case and cpu > case["max_cpu_seconds"]:
        wrong.append(f"took {cpu:.2f} s of CPU, more than {case['max_cpu_seconds']} s")
    # What a written file holds, for the inputs whose harm is in the output (a report that
    # embeds a file of the machine) rather than in the message.
    for rel, want in case.get("written", {}).items():
        try:
            with open(os.path.join(work, rel), "rb") as f:
                text = f.read().decode("utf-8", "replace")
        except OSError as e:
            wrong.append(f"{rel}: not written ({e.strerror})")
            continue
        if "message" in want and not re.search(want["message"], text, re.MULTILINE):
            wrong.append(f"{rel} does not match /{want['message']}/")
        if "absent" in want and re.search(want["absent"], text, re.MULTILINE):
            wrong.append(f"{rel} matches /{want['absent']}/, which it must not")
    if case.get("leaves_nothing"):
        left = []
        for root, dirs, files in os.walk(work):
            for name in dirs + files:
                rel = os.path.relpath(os.path.join(root, name), work)
                if rel not in inputs:
                    left.append(rel)
        if left:
            wrong.append("left behind: " + ", ".join(sorted(left)))
    return wrong


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin")
    ap.add_argument("--source", required=True)
    ap.add_argument("--work")
    ap.add_argument("--cases", required=True, nargs="+")
    ap.add_argument("--check-all", type=int, metavar="MINIMUM")
    ap.add_argument("--case", dest="name")
    a = ap.parse_args()
    if a.check_all is not None:
        return check_well_formed(a.cases, a.check_all)

    case = next((c for f in a.cases for c in load_cases(f) if c["name"] == a.name), None)
    if case is None:
        print(f"no case named {a.name}")
        return 1
    if case.get("needs_non_root") and os.geteuid() == 0:
        print("skipped: the case needs a user that permissions bind, and this runs as root")
        return SKIP
    work = os.path.join(a.work, a.name)
    if os.path.exists(work):
        for root, dirs, _ in os.walk(work):
            for d in dirs:
                os.chmod(os.path.join(root, d), 0o755)
        shutil.rmtree(work)
    os.makedirs(work)
    places = {"work": work, "source": a.source, "scenes": os.path.join(a.source, "scenes")}
    stage(case, work, places)
    inputs = set()
    for root, dirs, files in os.walk(work):
        inputs.update(os.path.relpath(os.path.join(root, n), work) for n in dirs + files)

    code, out, seconds, cpu = run(case, a.bin, work, places)
    print("$ isotrace " + " ".join(expand(x, places) for x in case["args"]))
    print(out if len(out) < 4000 else out[:4000] + "\n[... output cut]")
    print(f"exit status {code}, {seconds:.2f} s, {cpu:.2f} s of CPU")
    wrong = verdict(case, code, out, cpu, work, inputs)
    if "fix" in case:
        if wrong:
            print(f"KNOWN: still to be fixed ({case['fix']}): {case['why']}")
            for w in wrong:
                print("  still: " + w)
            return SKIP
        print(f"FIXED: the case now behaves as the catalogue says; remove its `fix = "
              f"\"{case['fix']}\"` mark so that it guards the fix")
        return 1
    for w in wrong:
        print("FAIL: " + w)
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
