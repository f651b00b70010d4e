#!/usr/bin/env python3
"""Validates the spec files of the repository against grammar/schema/taskgrasp.schema.json.

Run by ctest (tests/grammar/CMakeLists.txt); needs python3-jsonschema and python3-yaml.

  schema_validate.py --root REPO [FILE ...]

Without FILE arguments it checks
  * every *.yaml / *.yml under specs/ and examples/ (and the valid helper documents in
    tests/bad_input/support/, and tests/grammar/accepted/: valid specs that show what no bundled
    spec does, such as `key: null`) is accepted by the schema: the schema must never reject a
    spec the loader accepts, since editors would then flag correct files;
  * the bad-input cases listed in MUST_REJECT below are rejected: mistakes the schema can see
    without loading anything (unknown keys, enum values, types), so that an over-permissive
    schema fails too.
Exit status 0 when all checks pass, 1 otherwise; each failure is printed as file:line:col.
"""

import argparse
import json
import pathlib
import sys

import jsonschema
import yaml

# Bad-input cases (tests/bad_input/) whose mistake is visible to the schema alone.
MUST_REJECT = [
    "unknown_key_hand.yaml",
    "unknown_key_joint.yaml",
    "unknown_key_task.yaml",
    "unknown_key_stage.yaml",
    "unknown_stage.yaml",
    "unknown_unit_kind.yaml",
    "unknown_units_value.yaml",
    "unknown_kind.yaml",
    "unknown_joint_type.yaml",
    "unknown_quality_index.yaml",
    "unknown_search_order.yaml",
    "unknown_length_unit.yaml",
    "inline_hand_unknown_key.yaml",
    "reference_unknown_key.yaml",
    "override_at_top_level.yaml",
    "sphere_unknown_key.yaml",
    "for_extra_key.yaml",
    "missing_kind.yaml",
    "missing_name.yaml",
    "missing_axis.yaml",
    "missing_limits.yaml",
    "missing_contacts.yaml",
    "no_contacts.yaml",
    "wrong_type_links.yaml",
    "wrong_type_point.yaml",
    "wrong_type_number.yaml",
    "wrong_type_bool.yaml",
    "wrong_type_contacts_map.yaml",
    "name_not_string.yaml",
    "negative_sigma.yaml",
    "negative_threshold.yaml",
    "negative_weight.yaml",
    "seed_too_large.yaml",
    "solve_threads_too_many.yaml",
    "region_outside.yaml",
    "region_u_for_s.yaml",
    "object_patch_with_link.yaml",
    "hand_collision_without_link.yaml",
    "geometry_two_shapes.yaml",
    "universal_missing_child_axis.yaml",
    "universal_with_limits.yaml",
    "rpy_and_rotation.yaml",
    "patch_degree_too_high.yaml",
    "box_negative.yaml",
    "not_a_map.yaml",
]


class SpecLoader(yaml.SafeLoader):
    """YAML as the loader reads it: timestamps stay strings (the loader has no dates)."""


SpecLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:timestamp"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


def location(text, path):
    """1-based (line, column) of the node at the JSON path `path` in the YAML `text`."""
    try:
        node = yaml.compose(text, Loader=SpecLoader)
    except yaml.YAMLError:
        return 1, 1
    for part in path:
        if isinstance(node, yaml.MappingNode):
            nxt = None
            for key, value in node.value:
                if key.value == part:
                    nxt = value
                    break
            if nxt is None:
                break
            node = nxt
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
        else:
            break
    if node is None:
        return 1, 1
    return node.start_mark.line + 1, node.start_mark.column + 1


def leaves(err):
    """The specific errors under an anyOf/oneOf failure: follow the alternative that got furthest
    into the document (deepest errors, then not just a type mismatch, then fewest), so a bad value inside a list item is
    reported as that value rather than as "the list is not valid under any of the schemas"."""
    if not err.context:
        return [err]
    branches = {}
    for c in err.context:
        branches.setdefault(c.relative_schema_path[0] if c.relative_schema_path else None, []).append(c)
    def score(errs):
        # A branch that fails only on the value's type (or pattern) is a different kind of
        # value altogether, the least likely to be what the author meant.
        meant = any(e.validator not in ("type", "pattern", "const", "enum") for e in errs)
        return (max(len(e.absolute_path) for e in errs), meant, -len(errs))
    best = max(branches.values(), key=score)
    out = []
    for c in best:
        out += leaves(c)
    return out


def errors_of(validator, path):
    """The schema errors of one file, as 'file:line:col: message' strings."""
    text = path.read_text(encoding="utf-8")
    try:
        doc = yaml.load(text, Loader=SpecLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        return [f"{path}:{line}:{col}: YAML syntax: {e}"]
    out = []
    for err in validator.iter_errors(doc):
        for leaf in leaves(err):
            line, col = location(text, list(leaf.absolute_path))
            where = "/".join(map(str, leaf.absolute_path)) or "(document)"
            msg = f"{path}:{line}:{col}: {where}: {leaf.message[:300]}"
            if msg not in out:
                out.append(msg)
    return sorted(out, key=lambda m: [int(x) if x.isdigit() else 0 for x in m[len(str(path)) + 1:].split(":")[:2]])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=pathlib.Path, default=pathlib.Path(__file__).resolve().parents[2])
    ap.add_argument("files", nargs="*", type=pathlib.Path)
    args = ap.parse_args()
    root = args.root.resolve()

    schema = json.loads((root / "grammar/schema/taskgrasp.schema.json").read_text(encoding="utf-8"))
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)

    failures = []
    if args.files:
        good, bad = list(args.files), []
    else:
        good = []
        for top in ("specs", "examples", "tests/bad_input/support", "tests/grammar/accepted"):
            d = root / top
            if d.is_dir():
                good += sorted(p for p in d.rglob("*") if p.suffix in (".yaml", ".yml") and p.is_file())
        bad = [root / "tests/bad_input" / name for name in MUST_REJECT]

    for path in good:
        errs = errors_of(validator, path)
        failures += errs
        print(f"{'FAIL' if errs else 'ok  '} {path.relative_to(root) if path.is_relative_to(root) else path}")
    for path in bad:
        if not path.is_file():
            failures.append(f"{path}: missing bad-input case")
            continue
        errs = errors_of(validator, path)
        if not errs:
            failures.append(f"{path}:1:1: the schema accepts this bad input; it should reject it")
        print(f"{'rejected' if errs else 'ACCEPTED'} {path.relative_to(root)}")

    for f in failures:
        print(f, file=sys.stderr)
    print(f"{len(good)} files validated, {len(bad)} bad inputs checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
