"""docs/format.md and the JSON Schemas in resources/schema/ document the same fields.

For every object kind of the schemas (each subschema with "properties"), the field table
of its section in docs/format.md (| field | type | units | default | constraints |) must
list exactly the schema's properties; every value an "enum" or "const" allows must be named
in the field's row; the complete examples must be copies of the sample files they name;
instructions (| op | members | meaning |) and conditions (| form |
meaning |) are checked against the schema's oneOf branches. Every table of the document
must be claimed by some schema location, so that a field documented for nothing fails too.

    format_docs_test.py --docs docs/format.md --schemas resources/schema
"""
import argparse
import json
import os
import re
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--docs", required=True)
ap.add_argument("--schemas", required=True)
args = ap.parse_args()

# Which section of docs/format.md documents which object kind of which schema.
SECTIONS = {
    "smobj.schema.json": {
        "Root": "",
        "description": "/$defs/description",
        "part": "/$defs/part",
        "geometry": "/$defs/geometry",
        "transform": "/$defs/transform",
        "material": "/$defs/material",
        "action": "/$defs/action",
        "command": "/$defs/command",
        "command parameter": "/$defs/command/properties/parameters/items",
        "command move": "/$defs/command/properties/moves/items",
        "position": "/$defs/position",
        "gesture": "/$defs/gesture",
        "variable": "/$defs/variable",
        "behaviour": "/$defs/behaviour",
    },
    "world.schema.json": {
        "world root": "",
        "transform": "/$defs/transform",
        "light": "/properties/lights/items",
        "place": "/properties/places/items",
        "object instance": "/properties/objects/items",
        "agent": "/properties/agents/items",
        "perception": "/properties/agents/items/properties/perception",
    },
}
INSTRUCTIONS = ("smobj.schema.json", "/$defs/instruction", "instruction")
CONDITIONS = ("smobj.schema.json", "/$defs/condition", "condition")
failures = []


def fail(message):
    failures.append(message)


# --- the document: sections and their tables --------------------------------------------

def read_tables(path):
    """{section heading: [(header cells, [row cells...]), ...]} for every table."""
    tables, heading, current = {}, None, None
    for line in open(path, encoding="utf-8"):
        line = line.rstrip("\n")
        m = re.match(r"^#+\s+(.*?)\s*$", line)
        if m:
            heading, current = m.group(1), None
            continue
        if not line.startswith("|"):
            current = None
            continue
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]
        if current is None:
            current = (cells, [])
            tables.setdefault(heading, []).append(current)
        elif not all(re.fullmatch(r":?-+:?", c) for c in cells):
            current[1].append(cells)
    return tables


def field_table(tables, section):
    for header, rows in tables.get(section, []):
        if header[:1] == ["field"]:
            return header, rows
    return None, None


def code_name(cell):
    m = re.fullmatch(r"`([^`]+)`", cell)
    return m.group(1) if m else None


# --- the schemas: object kinds and their properties --------------------------------------

def at(schema, pointer):
    node = schema
    for token in pointer.split("/")[1:]:
        node = node[token.replace("~1", "/").replace("~0", "~")]
    return node


def branches(node):
    return node["oneOf"] if "oneOf" in node else [node]


def properties(node):
    """Property name -> [subschemas] over every oneOf branch."""
    out = {}
    for branch in branches(node):
        for name, sub in branch.get("properties", {}).items():
            out.setdefault(name, []).append(sub)
    return out


def object_kinds(node, pointer=""):
    """Pointers of every subschema with properties (oneOf branches count as their parent)."""
    found = set()
    if isinstance(node, dict):
        if "properties" in node:
            found.add(re.sub(r"/oneOf/\d+$", "", pointer))
        for key, value in node.items():
            found |= object_kinds(value, pointer + "/" + key.replace("~", "~0").replace("/", "~1"))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            found |= object_kinds(value, "%s/%d" % (pointer, i))
    return found


def allowed_values(subs):
    values = []
    for sub in subs:
        for branch in branches(sub):
            values += [branch["const"]] if "const" in branch else branch.get("enum", [])
    return [v for v in values if isinstance(v, str)]


tables = read_tables(args.docs)
claimed = set()
for schema_file, sections in SECTIONS.items():
    schema = json.load(open(os.path.join(args.schemas, schema_file), encoding="utf-8"))
    # Instructions (with play's argument items) and conditions have tables of their own.
    special = {p for f, p, _ in (INSTRUCTIONS, CONDITIONS) if f == schema_file}
    for kind in sorted(object_kinds(schema)):
        inside_special = any(kind == s or kind.startswith(s + "/") for s in special)
        if kind not in sections.values() and not inside_special:
            fail("%s: %s has fields but no section of %s documents it"
                 % (schema_file, kind or "the root", args.docs))
    for section, pointer in sections.items():
        header, rows = field_table(tables, section)
        if header is None:
            fail("%s: section '%s' has no field table (for %s%s)"
                 % (args.docs, section, schema_file, pointer))
            continue
        claimed.add(section)
        documented = {}
        for row in rows:
            name = code_name(row[0])
            if name is None:
                fail("%s: section '%s': row %r does not name a field as `name`"
                     % (args.docs, section, row[0]))
                continue
            if len(row) != len(header) or any(c == "" for c in row[1:2]):
                fail("%s: section '%s': field `%s` lacks a type" % (args.docs, section, name))
            documented[name] = " | ".join(row[1:])
        props = properties(at(schema, pointer))
        for name in sorted(set(props) - set(documented)):
            fail("%s: `%s` of %s%s is not documented in section '%s'"
                 % (args.docs, name, schema_file, pointer, section))
        for name in sorted(set(documented) - set(props)):
            fail("%s: section '%s' documents `%s`, which %s%s does not have"
                 % (args.docs, section, name, schema_file, pointer))
        for name in sorted(set(documented) & set(props)):
            for value in allowed_values(props[name]):
                if "`%s`" % value not in documented[name] and '"%s"' % value not in documented[name]:
                    fail("%s: section '%s': `%s` may be \"%s\" (schema) but its row does not say so"
                         % (args.docs, section, name, value))

# --- instructions ------------------------------------------------------------------------
schema = json.load(open(os.path.join(args.schemas, INSTRUCTIONS[0]), encoding="utf-8"))
claimed.add(INSTRUCTIONS[2])
documented = {}
for header, rows in tables.get(INSTRUCTIONS[2], []):
    if header[:2] == ["op", "members"]:
        for row in rows:
            members = re.sub(r"`\{[^`]*\}`", "", row[1])  # argument items, checked below
            documented[code_name(row[0])] = {m for m in re.findall(r"`([A-Za-z_]\w*)`", members)}
            if "`{name, value}`" in row[1]:
                documented[code_name(row[0]) + " argument"] = {"name", "value"}
if not documented:
    fail("%s: section 'instruction' has no | op | members | table" % args.docs)
for branch in at(schema, INSTRUCTIONS[1])["oneOf"]:
    op = branch["properties"]["op"]["const"]
    members = set(branch["properties"]) - {"op"} - ({"comment"} if op != "comment" else set())
    if op not in documented:
        fail("%s: instruction '%s' (schema) is not documented" % (args.docs, op))
        continue
    if members != documented.pop(op):
        fail("%s: instruction '%s' has members %s in the schema" % (args.docs, op, sorted(members)))
    items = branch["properties"].get("arguments", {}).get("items")
    if items is not None and set(items["properties"]) != documented.pop(op + " argument", None):
        fail("%s: the arguments of '%s' have members %s in the schema"
             % (args.docs, op, sorted(items["properties"])))
for op in documented:
    fail("%s: documents instruction '%s', which the schema does not have" % (args.docs, op))

# --- conditions --------------------------------------------------------------------------
claimed.add(CONDITIONS[2])
forms = []
for header, rows in tables.get(CONDITIONS[2], []):
    if header[:1] == ["form"]:
        forms = [set(re.findall(r'"(\w+)":', row[0])) for row in rows]
if not forms:
    fail("%s: section 'condition' has no | form | table" % args.docs)
for branch in at(schema, CONDITIONS[1])["oneOf"]:
    keys = set(branch["properties"])
    if keys in forms:
        forms.remove(keys)
    else:
        fail("%s: the condition form with members %s (schema) is not documented"
             % (args.docs, sorted(keys)))
for keys in forms:
    fail("%s: documents a condition form with members %s that the schema lacks"
         % (args.docs, sorted(keys)))

# --- the complete examples are the sample files they say they are -----------------------
root = os.path.dirname(os.path.dirname(os.path.abspath(args.docs)))
text = open(args.docs, encoding="utf-8").read()
examples = re.findall(r"<!-- file: (\S+)[^>]*-->\n```json\n(.*?)```", text, re.S)
if len(examples) < 2:
    fail("%s: expected a complete object and a complete world example" % args.docs)
for path, block in examples:
    try:
        same = open(os.path.join(root, path), encoding="utf-8").read() == block
    except OSError as e:
        fail("%s: the example names %s, which cannot be read: %s" % (args.docs, path, e))
        continue
    if not same:
        fail("%s: the example of %s differs from the file (copy the file in again)"
             % (args.docs, path))

# --- every field table belongs to something ----------------------------------------------
for section, section_tables in tables.items():
    for header, _ in section_tables:
        if header[:1] == ["field"] and section not in claimed:
            fail("%s: the field table of section '%s' documents no schema object"
                 % (args.docs, section))

for f in failures:
    print(f)
print("format_docs_test: %d problem(s)" % len(failures) if failures else
      "format_docs_test: docs and schemas agree")
sys.exit(1 if failures else 0)
