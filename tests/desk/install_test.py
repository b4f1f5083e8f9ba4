"""Installed like a Debian tool (docs/install.md): `cmake --install` of the existing build
folder (no rebuild) into a temporary prefix puts riprap in bin/ and templates, samples, docs and
scene.schema.json under share/riprap/; the installed riprap, run from a folder outside the
source tree on the installed samples, writes the same summary.json (outside "wall_time") as the
build tree's binary on the source samples, and a report (its templates are in the binary). Then
`cpack` builds the .deb, and `dpkg-deb -I` lists its Debian runtime dependencies.
usage: install_test.py RIPRAP BUILD_DIR SOURCE_DIR
"""
import glob
import json
import os
import re
import sys

from desk_util import Scratch, check, must

riprap, build, source = sys.argv[1], sys.argv[2], sys.argv[3]
SAMPLES = ["single-stone.json", "grab-above-water.json"]


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    check("wall_time" in s, out + ": no wall_time")
    del s["wall_time"]
    return s


with Scratch("install") as tmp:
    prefix = os.path.join(tmp, "prefix")
    must(["cmake", "--install", build, "--prefix", prefix])
    bin_riprap = os.path.join(prefix, "bin", "riprap")
    share = os.path.join(prefix, "share", "riprap")
    for f in ["templates/report.html", "templates/report.css", "docs/scene.md", "docs/README.md",
              "scene.schema.json"] + ["samples/" + s for s in SAMPLES]:
        check(os.path.isfile(os.path.join(share, f)), "not installed: share/riprap/" + f)
    check(os.access(bin_riprap, os.X_OK), "not installed: bin/riprap")
    with open(os.path.join(share, "scene.schema.json")) as f:
        check(json.load(f)["$schema"].endswith("2020-12/schema"), "installed schema")

    work = os.path.join(tmp, "elsewhere")
    os.makedirs(work)
    for name in SAMPLES:
        stem = name[:-5]
        # installed binary, installed sample, working folder outside the source tree
        # one-way: what is tested is the installation (the grab is a cloud, which auto runs
        # two-way, twice here)
        must([bin_riprap, "run", os.path.join(share, "samples", name), "--out", "inst-" + stem,
              "--quiet", "--set", "fluid.coupling=one_way"], cwd=work)
        must([riprap, "run", os.path.join(source, "samples", name), "--out",
              os.path.join(tmp, "build-" + stem), "--quiet", "--set", "fluid.coupling=one_way"])
        a, b = summary(os.path.join(work, "inst-" + stem)), summary(os.path.join(tmp, "build-" + stem))
        check(a == b, "%s: the installed riprap's summary.json differs from the build tree's" % name)
        check(os.path.getsize(os.path.join(work, "inst-" + stem, "report.html")) > 10000,
              "%s: the installed riprap wrote no report" % name)
    print("ok: installed into %s; %s give the same summary.json as the build tree" % (
        prefix, ", ".join(SAMPLES)))

    # the Debian package
    pkg = os.path.join(tmp, "pkg")
    must(["cpack", "-G", "DEB", "-B", pkg, "--config", os.path.join(build, "CPackConfig.cmake")])
    debs = glob.glob(os.path.join(pkg, "*.deb"))
    check(len(debs) == 1, "cpack made %s" % debs)
    info = must(["dpkg-deb", "-I", debs[0]])
    depends = re.search(r"^ Depends: (.*)$", info, re.M)
    check(depends, "no Depends in the .deb:\n" + info)
    deps = [d.strip().split(" ")[0] for d in depends.group(1).split(",")]
    for want in ("libc6", "libstdc++6", "libhdf5", "libvtk9", "libosmesa6", "libfmt9"):
        check(any(d.startswith(want) for d in deps), "Depends lacks %s: %s" % (want, deps))
    files = must(["dpkg-deb", "-c", debs[0]])
    for f in ("./usr/bin/riprap", "./usr/share/riprap/templates/report.html",
              "./usr/share/riprap/scene.schema.json"):
        check(f in files, "the .deb lacks " + f)
    print("ok: %s, Depends: %d packages (%s, ...)" % (
        os.path.basename(debs[0]), len(deps), ", ".join(deps[:6])))
