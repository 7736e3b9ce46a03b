#!/usr/bin/env python3
"""Prepare the real-world benchmark files in a local cache, outside the repository.

    python3 benches/realworld/prepare.py [--mirror DIR] [--cache DIR] [--filter REGEX]

The instances of `instances.json` come from public repositories that this project
does not copy: every file is named by its repository, commit and path.  This script
reads them from local git copies of those repositories and writes them to the cache
(default `$ASPIRE_REALWORLD_CACHE`, else `~/.cache/aspire/realworld`):

    CACHE/<owner>+<name>/<commit>/<path>      one file of a repository
    CACHE/derived/<name>                      a file made from others (see below)

Nothing is downloaded.  `--mirror DIR` is where the git copies are: for a repository
`owner/name` either `DIR/owner+name/repo` (a git directory) or `DIR/owner+name`
(a clone) must hold the recorded commit; get one with

    git clone https://github.com/owner/name DIR/owner+name

*Derived* files are made by running clingo on files of the cache: the guess-and-check
examples of clingo (`examples/reify/gac`, kind `reify-gac`) reify the check program
before it is solved, and clingo's meta-encodings (`examples/reify/optimization`, kind
`reify`) solve the reification of a program; that reified program is what the
benchmark solves.  clingo runs through
`/work/shared/conformance/clingo_main.py` when it exists, else `python3 -m clingo`.

Exit status: 0 if every selected file is in the cache afterwards, 1 otherwise.
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_MIRROR = "/work/.mirror"
CLINGO_MAIN = "/work/shared/conformance/clingo_main.py"


def default_cache():
    env = os.environ.get("ASPIRE_REALWORLD_CACHE")
    if env:
        return env
    return os.path.join(os.path.expanduser("~"), ".cache", "aspire", "realworld")


def load_list(path=None):
    with open(path or os.path.join(HERE, "instances.json")) as f:
        return json.load(f)


def git_dir(mirror, repo):
    """The git directory holding `repo` ('owner/name') under `mirror`, or None."""
    base = os.path.join(mirror, repo.replace("/", "+"))
    for cand in (os.path.join(base, "repo"), os.path.join(base, ".git"), base):
        if os.path.isdir(cand) and (os.path.exists(os.path.join(cand, "HEAD"))):
            return cand
    return None


def clingo_cmd():
    if os.path.exists(CLINGO_MAIN):
        return [sys.executable, CLINGO_MAIN]
    return [sys.executable, "-m", "clingo"]


def source_path(cache, src, path):
    return os.path.join(cache, src["repo"].replace("/", "+"), src["commit"], path)


def resolve(cache, data, ref, default_source):
    """The cache path of a file reference: 'path' (of the default source),
    'alias:path' (of another source) or 'derived:name'."""
    if ":" in ref:
        alias, path = ref.split(":", 1)
    else:
        alias, path = default_source, ref
    if alias == "derived":
        return os.path.join(cache, "derived", path)
    return source_path(cache, data["sources"][alias], path)


INCLUDE = re.compile(r'^\s*#include\s+"([^"]+)"\s*\.', re.M)


def extract(mirror, cache, src, path, seen=None):
    """Copies one file of a source into the cache, and the files it `#include`s
    (relative to its folder). Returns an error message or None."""
    seen = set() if seen is None else seen
    if path in seen:
        return None
    seen.add(path)
    out = source_path(cache, src, path)
    if os.path.exists(out):
        return extract_includes(mirror, cache, src, path, out, seen)
    gd = git_dir(mirror, src["repo"])
    if gd is None:
        return "no git copy of %s under %s (git clone https://github.com/%s)" % (
            src["repo"], mirror, src["repo"])
    r = subprocess.run(["git", "--git-dir", gd, "show", "%s:%s" % (src["commit"], path)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if r.returncode != 0:
        return "%s@%s:%s: %s" % (src["repo"], src["commit"][:10], path,
                                 r.stderr.decode(errors="replace").strip())
    os.makedirs(os.path.dirname(out), exist_ok=True)
    tmp = out + ".part"
    with open(tmp, "wb") as f:
        f.write(r.stdout)
    os.replace(tmp, out)
    return extract_includes(mirror, cache, src, path, out, seen)


def extract_includes(mirror, cache, src, path, out, seen):
    with open(out, errors="replace") as f:
        text = f.read()
    for inc in INCLUDE.findall(text):
        rel = os.path.normpath(os.path.join(os.path.dirname(path), inc))
        err = extract(mirror, cache, src, rel, seen)
        if err:
            return err
    return None


def store(out, d, run):
    """Writes the output of clingo's `run` to `out` (atomically: a half-written file is
    never left behind), or returns the error of a failed run."""
    if run.returncode not in (0, 10, 20, 30):
        return "derive %s: %s" % (d["name"], run.stderr.decode(errors="replace")[-400:])
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out + ".part", "wb") as f:
        f.write(run.stdout)
    os.replace(out + ".part", out)
    return None


def derive_reify_gac(cache, data, d):
    """clingo's guess-and-check pipeline (examples/reify/gac/run.sh) up to the program
    that the last clingo call solves: the reified check program."""
    out = os.path.join(cache, "derived", d["name"])
    if os.path.exists(out):
        return None
    src = d["source"]
    get = lambda ref: resolve(cache, data, ref, src)  # noqa: E731
    consts = []
    for k, v in sorted(d.get("const", {}).items()):
        consts += ["-c", "%s=%s" % (k, v)]
    clingo = clingo_cmd()
    step1 = subprocess.run(clingo + ["--output=reify"] + consts + [get(d["domain"])] +
                           [get(f) for f in d["guess"]],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if step1.returncode not in (0, 10, 20, 30):
        return "derive %s: %s" % (d["name"], step1.stderr.decode(errors="replace")[-400:])
    pat = re.compile(r"^output\(guess\(.*\).*\)\.$")
    guesses = "\n".join(l for l in step1.stdout.decode().splitlines() if pat.match(l)) + "\n"
    step2 = subprocess.run(clingo + ["--output=reify", "--reify-sccs"] + consts +
                           ["-", get(d["guess_glue"])] + [get(f) for f in d["check"]],
                           input=guesses.encode(), stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
    return store(out, d, step2)


def derive_reify(cache, data, d):
    """`clingo --output=reify` of the given files (with the given extra options)."""
    out = os.path.join(cache, "derived", d["name"])
    if os.path.exists(out):
        return None
    get = lambda ref: resolve(cache, data, ref, d["source"])  # noqa: E731
    consts = []
    for k, v in sorted(d.get("const", {}).items()):
        consts += ["-c", "%s=%s" % (k, v)]
    r = subprocess.run(clingo_cmd() + ["--output=reify"] + d.get("options", []) + consts +
                       [get(f) for f in d["inputs"]], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE)
    return store(out, d, r)


def derived_inputs(d):
    if d.get("kind", "reify-gac") == "reify":
        return list(d["inputs"])
    return [d["domain"], d["guess_glue"]] + d["guess"] + d["check"]


def instance_refs(data, fam, inst):
    """File references of one instance, in command-line order."""
    return list(fam.get("encoding", [])) + list(inst.get("files", []))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mirror", default=DEFAULT_MIRROR, help="where the git copies are")
    ap.add_argument("--cache", default=default_cache(), help="where the files go")
    ap.add_argument("--filter", help="regex on instance names")
    ap.add_argument("--list", help="another instance list (default: instances.json)")
    args = ap.parse_args()
    data = load_list(args.list)
    errors = []
    needed_derived = set()
    count = 0
    for fam in data["families"]:
        for inst in fam["instances"]:
            if args.filter and not re.search(args.filter, inst["name"]):
                continue
            for ref in instance_refs(data, fam, inst):
                alias, path = ref.split(":", 1) if ":" in ref else (fam["source"], ref)
                if alias == "derived":
                    needed_derived.add(path)
                    continue
                err = extract(args.mirror, args.cache, data["sources"][alias], path)
                count += 1
                if err:
                    errors.append(err)
    for d in data.get("derived", []):
        if d["name"] not in needed_derived:
            continue
        for ref in derived_inputs(d):
            alias, path = ref.split(":", 1) if ":" in ref else (d["source"], ref)
            err = extract(args.mirror, args.cache, data["sources"][alias], path)
            if err:
                errors.append(err)
        if not errors:
            kind = d.get("kind", "reify-gac")
            err = (derive_reify if kind == "reify" else derive_reify_gac)(args.cache, data, d)
            if err:
                errors.append(err)
    for e in errors:
        print("error: " + e, file=sys.stderr)
    print("%d files checked, %d derived, cache %s, %d errors" % (
        count, len(needed_derived), args.cache, len(errors)))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
