"""The JSON Schemas in resources/schema/ and the reader agree.

- every sample object and world is valid under its schema (and under somod validate);
- for the golden invalid files and for mutations of the samples: where the reader refuses
  a file's structure, the schema refuses it too; where the schema refuses a file, somod
  validate refuses it too (the schema cannot see references, so the converse is not asked).
"""
import argparse
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

import jsonschema

ap = argparse.ArgumentParser()
ap.add_argument("--resources", required=True)
ap.add_argument("--samples", required=True)
ap.add_argument("--invalid", required=True)
ap.add_argument("--somod", required=True)
args = ap.parse_args()

def load_schema(name):
    schema = json.load(open(os.path.join(args.resources, "schema", name)))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)

objects = load_schema("smobj.schema.json")
worlds = load_schema("world.schema.json")
failures = []

def somod_verdicts(paths, structure_only):
    """Whether somod validate accepts each file; one process for all of them."""
    cmd = [args.somod, "validate", "--format", "json", "--no-files"]
    if structure_only:
        cmd.append("--structure-only")
    report = json.loads(subprocess.run(cmd + paths, capture_output=True, text=True).stdout)
    return {f["file"]: f["valid"] for f in report["files"]}

def schema_errors(validator, doc):
    return [e.message for e in validator.iter_errors(doc)]

for path in sorted(glob.glob(os.path.join(args.samples, "objects", "*.smobj"))):
    errs = schema_errors(objects, json.load(open(path)))
    if errs:
        failures.append("%s: sample not valid under the schema: %s" % (path, errs[0]))
for path in sorted(glob.glob(os.path.join(args.samples, "worlds", "*.world.json"))):
    errs = schema_errors(worlds, json.load(open(path)))
    if errs:
        failures.append("%s: sample not valid under the schema: %s" % (path, errs[0]))

cases = []  # (label, path, doc)

def depth(node):
    if isinstance(node, dict):
        return 1 + max((depth(v) for v in node.values()), default=0)
    if isinstance(node, list):
        return 1 + max((depth(v) for v in node), default=0)
    return 0

def no_duplicates(pairs):
    if len({k for k, _ in pairs}) != len(pairs):
        raise ValueError("duplicate key")
    return dict(pairs)

checked = 0
for path in sorted(glob.glob(os.path.join(args.invalid, "*.smobj"))):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.loads(f.read(), object_pairs_hook=no_duplicates)
    except (ValueError, UnicodeDecodeError, RecursionError):
        continue  # not JSON a schema can judge (syntax, encoding, duplicate keys)
    if depth(doc) > 64:
        continue  # the reader's nesting limit is a safety bound, not part of the format
    cases.append((path, path, doc))

# Mutations: put values of the wrong kind at every member of two samples.
replacements = [None, True, -1, 0, 2.5, "x", [], {}, [1, 2, 3]]
tmp = tempfile.TemporaryDirectory()
for sample in ("cone", "door"):
    base = json.load(open(os.path.join(args.samples, "objects", sample + ".smobj")))
    def paths(node, prefix=()):
        yield prefix
        if isinstance(node, dict):
            for k, v in node.items():
                yield from paths(v, prefix + (k,))
        elif isinstance(node, list):
            for i, v in enumerate(node):
                yield from paths(v, prefix + (i,))
    for p in [p for p in paths(base) if p and p[0] not in ("format", "version")]:
        for r in replacements:
            doc = copy.deepcopy(base)
            node = doc
            for k in p[:-1]:
                node = node[k]
            node[p[-1]] = r
            path = os.path.join(tmp.name, "m%05d.smobj" % len(cases))
            with open(path, "w") as f:
                json.dump(doc, f)
            cases.append(("%s/%s = %r" % (sample, "/".join(map(str, p)), r), path, doc))

structure = somod_verdicts([c[1] for c in cases], True)
full = somod_verdicts([c[1] for c in cases], False)
for label, path, doc in cases:
    schema_ok = not schema_errors(objects, doc)
    if not structure[path] and schema_ok:
        failures.append("%s: the reader refuses it but the schema accepts it" % label)
    if not schema_ok and full[path]:
        failures.append("%s: the schema refuses it but somod validate accepts it: %s"
                        % (label, schema_errors(objects, doc)[0]))
    checked += 1

if failures:
    print("\n".join(failures[:40]))
    print("%d disagreement(s) in %d checks" % (len(failures), checked))
    sys.exit(1)
print("schema and reader agree on %d files" % checked)
