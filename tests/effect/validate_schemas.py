#!/usr/bin/python3
"""Validates effect and chain files against docs/schemas/*.schema.json (JSON Schema 2020-12).

    validate_schemas.py REPO_ROOT

Every effects/*/effect.json, assets/chains/*.json, the fixtures under tests/effect/fixtures/ and
the chains of tests/golden/chains/ must validate; the bad files listed in MUST_FAIL must not (so the schemas stay as strict as the
loader where a schema can be). Exits 1 listing every problem. Run by fx_test_effect through
Debian's /usr/bin/python3 with python3-jsonschema (tools/install-deps.sh installs it).
"""
import glob
import json
import os
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("python3-jsonschema is missing: run tools/install-deps.sh")

# Bad files whose problem a schema can see (the rest need the loader: cross-references, files).
MUST_FAIL = {
    "effect": ["unknown_key", "wrong_type", "unknown_format", "no_passes", "size_both",
               "bad_computed", "glsl_names", "pass_names", "input_type", "repeat_type",
               "repeat_too_many", "many_errors", "scene_buffer", "missing_texture_file",
               "level_syntax", "level_use"],
    "chain": ["unknown_key", "wrong_types", "instance_name", "not_an_object"],
}


def main():
    root = sys.argv[1]
    schemas = {}
    for kind in ("effect", "chain"):
        with open(os.path.join(root, "docs", "schemas", kind + ".schema.json")) as f:
            schema = json.load(f)
        jsonschema.Draft202012Validator.check_schema(schema)
        schemas[kind] = jsonschema.Draft202012Validator(schema)

    def files(pattern):
        return sorted(glob.glob(os.path.join(root, pattern)))

    good = {
        "effect": files("effects/*/effect.json") + files("tests/effect/fixtures/effects/*/effect.json"),
        "chain": files("assets/chains/*.json") + files("tests/effect/fixtures/chains/*.json") +
                 files("tests/golden/chains/*.chain.json"),
    }
    problems = []
    for kind, paths in good.items():
        if not any("/tests/effect/fixtures/" in p for p in paths):
            problems.append("no %s fixtures found under tests/effect/fixtures" % kind)
        for path in paths:
            with open(path) as f:
                doc = json.load(f)
            for e in sorted(schemas[kind].iter_errors(doc), key=lambda e: list(e.absolute_path)):
                where = "/".join(str(p) for p in e.absolute_path)
                problems.append("%s: /%s: %s" % (os.path.relpath(path, root), where, e.message))
    checked = sum(len(p) for p in good.values())

    bad_dir = os.path.join(root, "tests", "effect", "bad")
    for kind, names in MUST_FAIL.items():
        for name in names:
            path = os.path.join(bad_dir, name, "effect.json") if kind == "effect" else \
                os.path.join(bad_dir, name + ".chain.json")
            try:
                with open(path) as f:
                    doc = json.load(f)
            except (OSError, ValueError) as e:
                problems.append("%s: cannot read: %s" % (os.path.relpath(path, root), e))
                continue
            if schemas[kind].is_valid(doc):
                problems.append("%s: the %s schema accepts it, but the loader rejects it"
                                % (os.path.relpath(path, root), kind))
            checked += 1

    for p in problems:
        print(p)
    print("%d files checked, %d problems" % (checked, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
