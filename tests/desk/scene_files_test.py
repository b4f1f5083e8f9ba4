"""`riprap schema` and `riprap init` (docs/scene.md, "Editors" and "Starting scenes").

A real validator from Debian (python3-jsonschema, draft 2020-12) checks that
  - the schema is a valid draft 2020-12 schema and every key in it has a type (riprap warns
    about keys no probe reaches);
  - every samples/*.json and every `riprap init --preset P` output validates;
  - every broken scene of tests/data/broken that the validator refuses for a wrong type, a
    value out of range, a name not in its list or an unknown key also fails the schema (the
    checks across keys, e.g. a release inside the domain, are the validator's alone);
and that every `init` output runs as written (exit 0, every stone reaches the bed).
usage: scene_files_test.py RIPRAP SOURCE_DIR
"""
import glob
import json
import os
import re
import sys

import jsonschema

from desk_util import Scratch, check, load_scene, must, run

riprap, source = sys.argv[1], sys.argv[2]
PRESETS = ["point", "bag", "grab", "side_dump", "barge"]

rc, text, err = run([riprap, "schema"])
check(rc == 0, "riprap schema exited %d: %s" % (rc, err))
check(err.strip() == "", "riprap schema warned (a key no probe reaches):\n" + err)
schema = json.loads(text)
check(schema.get("$schema") == "https://json-schema.org/draft/2020-12/schema", "not draft 2020-12")
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)


def errors(doc):
    return ["/" + "/".join(map(str, e.absolute_path)) + ": " + e.message
            for e in validator.iter_errors(doc)]


# 1. samples and init outputs validate
samples = sorted(glob.glob(os.path.join(source, "samples", "*.json")))
check(len(samples) >= 5, "too few samples found in %s" % source)
for path in samples:
    e = errors(load_scene(path))
    check(not e, "%s does not validate against riprap schema:\n%s" % (path, "\n".join(e)))

with Scratch("init") as tmp:
    for preset in PRESETS:
        text = must([riprap, "init", "--preset", preset])
        check(text.lstrip().startswith("//"), "init %s: no comment at the top" % preset)
        check(text.count("//") >= 10, "init %s: a starting scene should explain its keys" % preset)
        scene = os.path.join(tmp, preset + ".json")
        with open(scene, "w") as f:
            f.write(text)
        e = errors(load_scene(scene))
        check(not e, "init --preset %s does not validate:\n%s" % (preset, "\n".join(e)))
        must([riprap, "check", scene])
        # runs as written; one-way but for the point preset: auto takes two-way for most of
        # these clouds and plumes (minutes together), which tests/twoway covers
        out = os.path.join(tmp, "out-" + preset)
        pin = [] if preset == "point" else ["--set", "fluid.coupling=one_way"]
        must([riprap, "run", scene, "--out", out, "--quiet"] + pin)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        ran = s["scene"]["release"]["preset"]
        check(ran == preset, "init %s ran preset %s" % (preset, ran))
        check(s["run"]["stones"] > 0 and s["run"]["landed"] == s["run"]["stones"],
              "init %s: %s of %s stones landed" % (preset, s["run"]["landed"], s["run"]["stones"]))
    rc, _, err = run([riprap, "init", "--preset", "catapult"])
    check(rc == 2, "init with an unknown preset exited %d" % rc)

# 2. broken scenes: the validator's reason decides what the schema must refuse. Its message is
# "POINTER: VALUE is not allowed; ALLOWED" (or "unknown key"); these ALLOWED texts are the
# getters' own (scene/json_reader.cpp): a type, a range or a list of names.
SCHEMA_REASON = re.compile(
    r"unknown key|is not allowed; (a number|an integer|did you mean|one of|true or false|"
    r"a string|an array of 3 numbers|a point \[x, y\]|expected a JSON object)")
refused = 0
for path in sorted(glob.glob(os.path.join(source, "tests", "data", "broken", "*.json"))):
    rc, out, err = run([riprap, "check", path])
    check(rc == 2, "%s: riprap check exited %d" % (path, rc))
    if not SCHEMA_REASON.search(err):
        continue
    try:
        doc = load_scene(path)
    except ValueError:
        continue  # not JSON at all
    e = errors(doc)
    check(e, "%s is refused by the validator (%s) but passes the schema" % (
        os.path.basename(path), err.strip()))
    refused += 1
    print("%-32s refused by both: %s" % (os.path.basename(path), e[0][:90]))
check(refused >= 12, "only %d broken scenes are type/range/unknown-key mistakes" % refused)
print("ok: %d samples, %d init presets valid; %d broken scenes refused by the schema" % (
    len(samples), len(PRESETS), refused))
