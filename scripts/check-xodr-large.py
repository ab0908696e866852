"""check-xodr's four steps for files too large for its schema step (a whole country's .xodr).

../shared/tools/check-xodr validates against the ASAM OpenDRIVE 1.8 XSD (XSD 1.1) with the
pure-Python validator qc-opendrive uses; on a 47 MB file that takes hours, nearly all of it in
the XSD's 31 identity constraints (xs:key / xs:unique / xs:keyref), which that validator checks in
quadratic time. This runs the same steps with the same tools, the schema step split in two:

1. every ASAM qc-opendrive rule but its schema rule, with the checker's own code;
2. the 1.8 XSD with its identity constraints taken out (xmlschema, XSD 1.1, as qc-opendrive), then
   those constraints, read from the XSD, evaluated with lxml's XPath on the file;
3. netconvert --opendrive-files;
4. pyxodr at 0.5 m, the largest gap between linked lanes' centre lines (check-xodr's measure).

Run with the Python of check-xodr's venv (it must have run once):
    ~/.cache/roadgen-validators/venv/bin/python scripts/check-xodr-large.py FILE [--max-gap M]
Prints `key: value` lines like check-xodr and `result: PASS` or `result: FAIL (...)`.
"""

import collections
import os
import re
import subprocess
import sys
import tempfile
import warnings
import xml.etree.ElementTree as ET

XS = "{http://www.w3.org/2001/XMLSchema}"


def qc_rules(path, work):
    """Step 1: qc-opendrive's rules, its schema rule replaced by a no-op (step 2 does it)."""
    import logging
    from qc_baselib import Configuration, Result
    from qc_opendrive import constants, main
    from qc_opendrive.checks import schema

    schema.valid_schema.check_rule = lambda checker_data: None
    logging.disable(logging.INFO)
    cfg = os.path.join(work, "qc.xml")
    out = os.path.join(work, "qc.xqar")
    with open(cfg, "w") as f:
        f.write(
            '<?xml version="1.0" encoding="UTF-8"?><Config>'
            f'<Param name="InputFile" value="{path}"/>'
            f'<CheckerBundle application="xodrBundle"><Param name="resultFile" value="{out}"/>'
            "</CheckerBundle></Config>"
        )
    config = Configuration()
    config.load_from_file(xml_file_path=cfg)
    result = Result()
    result.register_checker_bundle(
        name=constants.BUNDLE_NAME,
        description="OpenDrive checker bundle",
        version=constants.BUNDLE_VERSION,
        summary="",
    )
    result.set_result_version(version=constants.BUNDLE_VERSION)
    main.run_checks(config, result)
    result.write_to_file(out, generate_summary=True)
    res = ET.parse(out).getroot()
    status = collections.Counter(
        c.get("status")
        for c in res.iter("Checker")
        if c.get("checkerId") != "check_asam_xodr_xml_valid_schema"
    )
    levels = collections.Counter(int(i.get("level")) for i in res.iter("Issue"))
    print("qc_rules_without_schema:", ", ".join(f"{v} {k}" for k, v in sorted(status.items())))
    print(f"qc_errors: {levels[1]}\nqc_warnings: {levels[2]}")
    for c in res.iter("Checker"):
        if c.findall(".//Issue") or c.get("status") == "error":
            print(f"  {c.get('checkerId')}: {c.get('status')}, {len(c.findall('.//Issue'))} issues")
    return levels[1] == 0 and status["error"] == 0


def schema_valid(path):
    """Step 2: the XSD without its identity constraints, then the constraints themselves."""
    import xmlschema
    from lxml import etree
    import qc_opendrive.schema as s
    from qc_opendrive.schema.schema_files import SCHEMA_FILES

    core = os.path.join(os.path.dirname(s.__file__), SCHEMA_FILES["1.8.0"])
    doc = etree.parse(path)
    with tempfile.TemporaryDirectory() as d:
        folder = os.path.dirname(core)
        for name in os.listdir(folder):
            text = open(os.path.join(folder, name), encoding="utf-8").read()
            text = re.sub(r"<xs:(key|keyref|unique)\b[^>]*>.*?</xs:\1>", "", text, flags=re.S)
            open(os.path.join(d, name), "w", encoding="utf-8").write(text)
        errs = list(xmlschema.XMLSchema11(os.path.join(d, os.path.basename(core))).iter_errors(doc))
    print(f"xsd_errors: {len(errs)} (1.8 XSD without its identity constraints)")
    for e in errs[:5]:
        print(f"  line {e.sourceline}: {e.reason}")
    root, problems, keys = doc.getroot(), 0, {}
    cons = list(etree.parse(core).iter(XS + "key", XS + "unique", XS + "keyref"))

    def values(c):
        fields = [f.get("xpath") for f in c.findall(XS + "field")]
        out = []
        for node in root.xpath(c.find(XS + "selector").get("xpath")):
            found = [node.xpath(f) for f in fields]
            if all(found):
                out.append(tuple(str(v[0]) for v in found))
        return out

    for c in cons:
        if c.tag != XS + "keyref":
            v = values(c)
            problems += sum(1 for m in collections.Counter(v).values() if m > 1)
            keys[c.get("name")] = set(v)
    for c in cons:
        if c.tag == XS + "keyref":
            problems += sum(1 for x in values(c) if x not in keys[c.get("refer")])
    print(f"xsd_identity_errors: {problems} ({len(cons)} key/unique/keyref constraints)")
    return not errs and problems == 0


def netconvert(path, work):
    """Step 3: SUMO's import."""
    bin_dir = os.path.dirname(sys.executable)
    log = os.path.join(work, "netconvert.log")
    with open(log, "w") as f:
        rc = subprocess.call(
            [
                os.path.join(bin_dir, "netconvert"),
                "--aggregate-warnings",
                "1000000000",
                "--opendrive-files",
                path,
                "-o",
                os.path.join(work, "imported.net.xml"),
            ],
            stdout=f,
            stderr=subprocess.STDOUT,
        )
    text = open(log, errors="replace").read()
    print(f"netconvert_rc: {rc}")
    print(f"netconvert_errors: {text.count('Error')}")
    print(f"netconvert_warnings: {text.count('Warning')}")
    return rc == 0 and "Error" not in text


def pyxodr_gap(path, max_gap):
    """Step 4: check-xodr's lane gap measure."""
    import numpy as np

    warnings.simplefilter("ignore")
    from pyxodr.road_objects.network import RoadNetwork

    net = RoadNetwork(path, resolution=0.5)
    roads = net.get_roads()
    worst = 0.0
    for r in roads:
        for ls in r.lane_sections:
            for ln in ls.lanes:
                c = ln.centre_line
                for links, end in ((ln.successor_data, -1), (ln.predecessor_data, 0)):
                    for other, cp in links:
                        g = float(np.linalg.norm(c[end][:2] - other.centre_line[cp.index][:2]))
                        worst = max(worst, g)
    print(f"pyxodr_roads: {len(roads)}")
    print(f"pyxodr_max_lane_link_gap_m: {worst:.3f}")
    return not 0 <= max_gap < worst


def main():
    args = sys.argv[1:]
    max_gap = 0.1
    if "--max-gap" in args:
        k = args.index("--max-gap")
        max_gap = float(args[k + 1])
        del args[k : k + 2]
    if len(args) != 1 or not os.path.isfile(args[0]):
        sys.exit(__doc__)
    path = os.path.realpath(args[0])
    print(f"file: {path}")
    failed = []
    with tempfile.TemporaryDirectory() as work:
        for name, ok in (
            ("asam-qc", lambda: qc_rules(path, work)),
            ("xsd", lambda: schema_valid(path)),
            ("netconvert", lambda: netconvert(path, work)),
            ("pyxodr", lambda: pyxodr_gap(path, max_gap)),
        ):
            try:
                passed = ok()
            except Exception as e:  # a file the tool cannot read fails that step, as in check-xodr
                print(f"{name}: FAILED {type(e).__name__}: {str(e)[:200]}")
                passed = False
            if not passed:
                failed.append(name)
    print("result: PASS" if not failed else f"result: FAIL ({' '.join(failed)})")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
