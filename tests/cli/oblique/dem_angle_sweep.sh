#!/bin/sh
# sweep.angles with a dem block: every point is the code's oblique replay at its angle — the same
# e_n, e_t and rebound angle as `collide` of that angle (the one engine door), in JSON and CSV.
set -eu
bin=$1 case=$2
"$bin" sweep "$case" -q -o sweep.json
"$bin" sweep "$case" -q --csv -o sweep.csv
python3 - "$bin" "$case" <<'PY'
import json, subprocess, sys
bin, case = sys.argv[1], sys.argv[2]
s = json.load(open("sweep.json"))
pts = s["points"]
assert len(pts) == 8, len(pts)
rows = open("sweep.csv").read().splitlines()
assert rows[0].startswith("angle_deg [deg],velocity [m/s],restitution,"), rows[0]
assert len(rows) == 9, len(rows)
c = json.load(open(case))
for k in (0, 7):
    p = pts[k]
    assert p["dem"]["code"] == "yade" and p["solver"]["method"] == "dem:yade", p["solver"]
    one = dict(c)
    one.pop("sweep")
    one["impact"] = {"velocity": p["velocity"], "angle_deg": p["angle_deg"]}
    json.dump(one, open("one.json", "w"))
    r = json.loads(subprocess.run([bin, "collide", "one.json", "-q"], check=True, capture_output=True, text=True).stdout)
    for key in ("restitution", "restitution_tangential", "rebound_angle_deg"):
        assert r[key] == p[key], (k, key, r[key], p[key])
    csv = rows[1 + k].split(",")
    assert float(csv[0]) == p["angle_deg"] and float(csv[2]) == p["restitution"], csv
print("ok")
PY
